#pragma once
// Action phases from tactile images (thesis section 3.3.2): kernel similarity of all frames ->
// affinity -> Shi-Malik spectral clustering into k clusters, plus, for time-ordered series, the
// k contiguous phases in time order that a skill attaches its feedback weights to ("phase s covers
// [t_s, t_{s+1})").
//
// The clusters are the thesis's result; the contiguous phases are found on the same affinity by
// the exact minimum normalized cut over contiguous segments (contiguous_segmentation.hpp), per
// series, so two phases that look alike (moving down and moving back in the air) still become
// the first and the last segment. Each phase reports the cluster most of its frames belong to.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/tactile/affinity.hpp"
#include "algorithms/tactile/kmeans.hpp"
#include "algorithms/tactile/similarity.hpp"
#include "algorithms/tactile/tactile_series.hpp"

namespace tactus {

struct PhaseOptions {
  KernelParams kernel;
  AffinityOptions affinity;  // default: kernel distance with local scaling (see affinity.hpp)
  KMeansOptions kmeans;
  std::uint64_t seed = 0;    // k-means++ seeding
};

struct PhaseSegment {
  int first_frame = 0;  // index of its first frame in the series
  int end_frame = 0;    // one past its last frame
  double start_s = 0.0; // time of its first frame
  double end_s = 0.0;   // start of the next phase; for the last phase its last frame's time plus
                        // the last frame period, so that every frame interval belongs to one phase
  int cluster = 0;      // spectral cluster of most of its frames (lowest on ties)
  double cluster_share = 0.0;  // fraction of its frames in that cluster
};

struct SeriesPhases {
  std::vector<PhaseSegment> phases;  // k, in time order
  std::vector<double> boundaries_s;  // k + 1: phases[s] covers [boundaries_s[s], boundaries_s[s+1])
  [[nodiscard]] int phase_of_frame(int frame) const;
};

struct ActionPhases {
  Eigen::MatrixXd similarity;        // kernel similarity of all frames (series concatenated)
  Eigen::MatrixXd affinity;          // graph weights derived from it
  std::vector<int> clusters;         // spectral cluster per frame, numbered by first appearance
  Eigen::VectorXd eigenvalues;       // k smallest of L u = lambda D u
  std::vector<SeriesPhases> series;  // contiguous phases of each input series
};

// All series must share the cell count (their frames are clustered together) and have
// non-decreasing time stamps; 1 <= k <= the frames of the shortest series. Throws
// std::invalid_argument.
ActionPhases find_action_phases(const std::vector<TactileSeries>& series, int k,
                                const PhaseOptions& options = {});
ActionPhases find_action_phases(const TactileSeries& series, int k, const PhaseOptions& options = {});

// The contiguous phases of one time-ordered series from its affinity block and cluster labels.
SeriesPhases contiguous_phases(const Eigen::MatrixXd& affinity, const Eigen::VectorXd& t_s,
                               const std::vector<int>& clusters, int k);

}  // namespace tactus
