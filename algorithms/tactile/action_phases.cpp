#include "algorithms/tactile/action_phases.hpp"

#include <stdexcept>
#include <string>

#include "algorithms/common/rng.hpp"
#include "algorithms/tactile/contiguous_segmentation.hpp"
#include "algorithms/tactile/spectral_clustering.hpp"

namespace tactus {

int SeriesPhases::phase_of_frame(int frame) const {
  for (std::size_t s = 0; s < phases.size(); ++s) {
    if (frame >= phases[s].first_frame && frame < phases[s].end_frame) return static_cast<int>(s);
  }
  throw std::invalid_argument("phases: frame " + std::to_string(frame) + " is outside the series");
}

SeriesPhases contiguous_phases(const Eigen::MatrixXd& affinity, const Eigen::VectorXd& t_s,
                               const std::vector<int>& clusters, int k) {
  const Eigen::Index n = affinity.rows();
  if (t_s.size() != n || static_cast<Eigen::Index>(clusters.size()) != n) {
    throw std::invalid_argument("phases: " + std::to_string(t_s.size()) + " times and " +
                                std::to_string(clusters.size()) + " labels for " +
                                std::to_string(n) + " frames");
  }
  const std::vector<int> bounds = contiguous_ncut_segments(affinity, k);
  SeriesPhases out;
  int max_cluster = 0;
  for (int c : clusters) max_cluster = std::max(max_cluster, c);
  for (int s = 0; s < k; ++s) {
    PhaseSegment seg;
    seg.first_frame = bounds[static_cast<std::size_t>(s)];
    seg.end_frame = bounds[static_cast<std::size_t>(s) + 1];
    seg.start_s = t_s[seg.first_frame];
    if (seg.end_frame < n) {
      seg.end_s = t_s[seg.end_frame];
    } else {
      const double period = n >= 2 ? t_s[n - 1] - t_s[n - 2] : 0.0;
      seg.end_s = t_s[n - 1] + period;
    }
    std::vector<int> votes(static_cast<std::size_t>(max_cluster) + 1, 0);
    for (int f = seg.first_frame; f < seg.end_frame; ++f) ++votes[static_cast<std::size_t>(clusters[static_cast<std::size_t>(f)])];
    int best = 0;
    for (int c = 1; c <= max_cluster; ++c) {
      if (votes[static_cast<std::size_t>(c)] > votes[static_cast<std::size_t>(best)]) best = c;
    }
    seg.cluster = best;
    seg.cluster_share = static_cast<double>(votes[static_cast<std::size_t>(best)]) /
                        static_cast<double>(seg.end_frame - seg.first_frame);
    out.boundaries_s.push_back(seg.start_s);
    out.phases.push_back(seg);
  }
  out.boundaries_s.push_back(out.phases.back().end_s);
  return out;
}

ActionPhases find_action_phases(const std::vector<TactileSeries>& series, int k,
                                const PhaseOptions& options) {
  if (series.empty()) throw std::invalid_argument("phases: no series");
  int shortest = series.front().size();
  for (std::size_t i = 0; i < series.size(); ++i) {
    const TactileSeries& s = series[i];
    if (!s.layout || s.cells() != series.front().cells()) {
      throw std::invalid_argument("phases: series " + std::to_string(i) +
                                  " has a different cell count than series 0");
    }
    for (Eigen::Index f = 1; f < s.t_s.size(); ++f) {
      if (s.t_s[f] < s.t_s[f - 1]) {
        throw std::invalid_argument("phases: series " + std::to_string(i) +
                                    ": time stamps decrease at frame " + std::to_string(f));
      }
    }
    shortest = std::min(shortest, s.size());
  }
  if (k < 1 || k > shortest) {
    throw std::invalid_argument("phases: k must be 1 .. " + std::to_string(shortest) +
                                " (frames of the shortest series), got " + std::to_string(k));
  }
  ActionPhases out;
  const KernelSimilarity kernel(*series.front().layout, options.kernel);
  out.similarity = kernel.matrix(concatenate_frames(series));
  out.affinity = affinity_from_similarity(out.similarity, options.affinity);
  Rng rng(options.seed);
  SpectralClustering clustering = shi_malik_clustering(out.affinity, k, rng, options.kmeans);
  out.clusters = std::move(clustering.labels);
  out.eigenvalues = clustering.embedding.eigenvalues;
  Eigen::Index start = 0;
  for (const TactileSeries& s : series) {
    const Eigen::Index n = s.size();
    const std::vector<int> block_clusters(out.clusters.begin() + start,
                                          out.clusters.begin() + start + n);
    out.series.push_back(
        contiguous_phases(out.affinity.block(start, start, n, n), s.t_s, block_clusters, k));
    start += n;
  }
  return out;
}

ActionPhases find_action_phases(const TactileSeries& series, int k, const PhaseOptions& options) {
  return find_action_phases(std::vector<TactileSeries>{series}, k, options);
}

}  // namespace tactus
