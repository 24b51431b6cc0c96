#include "algorithms/localization/phor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "algorithms/localization/kmeans.hpp"
#include "algorithms/localization/mode_uncertainty.hpp"

namespace tactus::localization {

namespace {

void check_params(const PhorParams& p) {
  if (p.codebook_size < 1) throw std::invalid_argument("phor: codebook_size must be >= 1");
  if (p.kmeans_iterations < 1) throw std::invalid_argument("phor: kmeans_iterations must be >= 1");
  if (p.particles < 1) throw std::invalid_argument("phor: particles must be >= 1");
}

// Draws are particles picked by weight, without the kernel's noise: every hop of the tree would
// otherwise add a bandwidth of noise, and angular noise grows into position noise through the
// lever arm of the relative offsets (centimetres per 15 degrees). Kernels still smooth every
// density that is evaluated (products, modes).
Se2 draw(const Se2Kde& k, Rng& rng) { return k.particle(k.sample_index(rng)); }
Se2 draw(const std::vector<Se2>& particles, Rng& rng) { return particles[rng.below(particles.size())]; }

// The product of densities by importance sampling from their equal mixture.
Se2Kde product(const std::vector<Se2Kde>& factors, int particles, Rng& rng) {
  const Se2Bandwidth h = factors.front().bandwidth();
  const std::size_t n = factors.size();
  std::vector<Se2> samples;
  std::vector<double> log_w;
  samples.reserve(static_cast<std::size_t>(particles));
  log_w.reserve(static_cast<std::size_t>(particles));
  std::vector<double> logs(n);
  for (int s = 0; s < particles; ++s) {
    const Se2 x = draw(factors[static_cast<std::size_t>(s) % n], rng);
    double sum_log = 0.0, max_log = -std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < n; ++c) {
      logs[c] = factors[c].log_density_cutoff(x);
      sum_log += logs[c];
      max_log = std::max(max_log, logs[c]);
    }
    // x was drawn from one of the factors, so the mixture is > 0 at x up to the cutoff.
    double mix = 0.0;
    if (std::isfinite(max_log)) {
      for (std::size_t c = 0; c < n; ++c) mix += std::exp(logs[c] - max_log);
    }
    samples.push_back(x);
    log_w.push_back(mix > 0.0 ? sum_log - (max_log + std::log(mix / static_cast<double>(n)))
                              : -std::numeric_limits<double>::infinity());
  }
  const double top = *std::max_element(log_w.begin(), log_w.end());
  Se2Kde out(h);
  out.reserve(samples.size());
  for (std::size_t s = 0; s < samples.size(); ++s) {
    // Underflowed products (no overlap at all) all get the same weight instead of none.
    const double w = std::isfinite(top) ? std::exp(log_w[s] - top) : 1.0;
    out.add(samples[s], w);
  }
  return out;
}

bool finite(const Se2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

}  // namespace

Se2 average_pose(const Se2& a, const Se2& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y), wrap_angle(a.theta + 0.5 * angle_diff(b.theta, a.theta))};
}

PhorModel fit_phor(const std::vector<TrainingGrasp>& grasps, const PhorParams& params, Rng& rng) {
  check_params(params);
  std::vector<Se2> poses;
  std::vector<const Observation*> obs;
  for (const auto& g : grasps) {
    const Se2 to_object = g.object_pose.inverse();
    for (const auto& o : g.observations) {
      poses.push_back(to_object * o.frame());
      obs.push_back(&o);
    }
  }
  if (poses.empty()) throw std::invalid_argument("phor: the training grasps have no observations");
  Eigen::MatrixXd app(kPatchCells, static_cast<Eigen::Index>(obs.size()));
  for (std::size_t j = 0; j < obs.size(); ++j) app.col(static_cast<Eigen::Index>(j)) = obs[j]->appearance_kpa;
  const KMeansResult km = kmeans(app, params.codebook_size, rng, params.kmeans_iterations);

  PhorModel m;
  m.params = params;
  m.codebook_kpa = km.centers;
  const int k = static_cast<int>(km.centers.cols());
  std::vector<Se2Kde> density(static_cast<std::size_t>(k), Se2Kde(params.bandwidth));
  for (std::size_t j = 0; j < poses.size(); ++j) {
    density[static_cast<std::size_t>(km.labels[j])].add(poses[j]);
  }
  m.nodes.resize(static_cast<std::size_t>(k));

  // Random pairing, level by level (Fisher-Yates shuffle of the primitives first).
  std::vector<int> level(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) level[static_cast<std::size_t>(i)] = i;
  for (std::size_t i = level.size(); i > 1; --i) std::swap(level[i - 1], level[rng.below(i)]);
  while (level.size() > 1) {
    std::vector<int> next;
    for (std::size_t i = 0; i < level.size(); i += 2) {
      if (i + 1 == level.size()) {
        next.push_back(level[i]);
        continue;
      }
      const int a = level[i], b = level[i + 1];
      const int p = static_cast<int>(m.nodes.size());
      m.nodes.push_back({{a, b}, -1, {}});
      Se2Kde parent(params.bandwidth);
      parent.reserve(static_cast<std::size_t>(params.particles));
      for (int s = 0; s < params.particles; ++s) {
        const Se2 sa = draw(density[static_cast<std::size_t>(a)], rng);
        const Se2 sb = draw(density[static_cast<std::size_t>(b)], rng);
        const Se2 avg = average_pose(sa, sb);
        parent.add(avg);
        m.nodes[static_cast<std::size_t>(a)].to_parent.push_back(sa.inverse() * avg);
        m.nodes[static_cast<std::size_t>(b)].to_parent.push_back(sb.inverse() * avg);
      }
      m.nodes[static_cast<std::size_t>(a)].parent = p;
      m.nodes[static_cast<std::size_t>(b)].parent = p;
      density.push_back(std::move(parent));
      next.push_back(p);
    }
    level = std::move(next);
  }
  // Step 4: the training observations are one scene with the object at the origin.
  m.correction = Se2::identity();
  std::vector<ObservedGrasp> scene;
  for (const auto& g : grasps) scene.push_back({g.observations, g.object_pose.inverse()});
  const PoseEstimate top = infer_phor(m, scene, rng);
  if (!top.valid) throw std::logic_error("phor: no top belief from the training observations");
  m.correction = top.pose.inverse();
  m.reachable = ReachableAngles::from_training(grasps, params.prior);
  return m;
}

void validate_phor_model(const PhorModel& m) {
  check_params(m.params);
  const int k = m.primitive_count();
  const int n = static_cast<int>(m.nodes.size());
  const auto fail = [](const std::string& what) { throw std::invalid_argument("phor model: " + what); };
  if (m.codebook_kpa.rows() != kPatchCells || k < 1) {
    fail("the codebook needs at least one entry of " + std::to_string(kPatchCells) + " values");
  }
  if (!m.codebook_kpa.allFinite()) fail("the codebook has a value that is not a finite number");
  if (n < k) fail(std::to_string(n) + " nodes for " + std::to_string(k) + " primitive features");
  if (!finite(m.correction)) fail("the correction is not finite");
  for (int i = 0; i < n; ++i) {
    const PhorNode& node = m.nodes[static_cast<std::size_t>(i)];
    const std::string name = "node " + std::to_string(i);
    if (i < k && !node.children.empty()) fail(name + " is a primitive feature and cannot have children");
    if (i >= k && node.children.empty()) fail(name + " is a meta-feature without children");
    for (int c : node.children) {
      if (c < 0 || c >= i) fail(name + ": child " + std::to_string(c) + " must come before its parent");
      if (m.nodes[static_cast<std::size_t>(c)].parent != i) {
        fail(name + ": child " + std::to_string(c) + " does not name it as parent");
      }
    }
    if (i == n - 1) {
      if (node.parent != -1) fail("the last node is the top feature and has no parent");
      continue;
    }
    if (node.parent <= i || node.parent >= n) fail(name + ": parent must be a later node");
    if (node.to_parent.empty()) fail(name + ": no compatibility particles");
    for (const auto& p : node.to_parent) {
      if (!finite(p)) fail(name + ": a compatibility particle is not finite");
    }
  }
}

PoseEstimate infer_phor(const PhorModel& m, const std::vector<ObservedGrasp>& grasps, Rng& rng) {
  PoseEstimate est;
  est.score_name = "density";
  est.observation_count = observation_count(grasps);
  const std::size_t n = m.nodes.size();
  const Se2Bandwidth h = m.params.bandwidth;
  std::vector<Se2Kde> belief(n, Se2Kde(h));
  for (const auto& g : grasps) {
    for (const auto& o : g.observations) {
      const int c = nearest_center(m.codebook_kpa, o.appearance_kpa);
      belief[static_cast<std::size_t>(c)].add(g.to_common * o.frame());
    }
  }
  for (std::size_t i = static_cast<std::size_t>(m.primitive_count()); i < n; ++i) {
    std::vector<Se2Kde> messages;
    for (int c : m.nodes[i].children) {
      const Se2Kde& from = belief[static_cast<std::size_t>(c)];
      if (from.empty() || from.total_weight() <= 0.0) continue;
      const auto& psi = m.nodes[static_cast<std::size_t>(c)].to_parent;
      Se2Kde msg(h);
      msg.reserve(static_cast<std::size_t>(m.params.particles));
      for (int s = 0; s < m.params.particles; ++s) msg.add(draw(from, rng) * draw(psi, rng));
      messages.push_back(std::move(msg));
    }
    if (messages.size() == 1) {
      belief[i] = std::move(messages.front());
    } else if (messages.size() > 1) {
      belief[i] = product(messages, m.params.particles, rng);
    }
  }
  const Se2Kde& top = belief.back();
  est.vote_count = static_cast<int>(top.size());
  if (top.empty() || top.total_weight() <= 0.0) return est;
  est.modes = find_modes(top, m.params.mean_shift);
  attach_particle_uncertainty(top, est.modes);
  for (auto& mode : est.modes) {
    mode.covariance = right_composed_covariance(mode.covariance, mode.pose, m.correction);
    mode.pose = mode.pose * m.correction;
  }
  m.reachable.rank(est.modes);
  if (est.modes.empty()) return est;
  est.valid = true;
  est.pose = est.modes.front().pose;
  return est;
}

}  // namespace tactus::localization
