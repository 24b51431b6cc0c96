#include "algorithms/localization/voting.hpp"

#include <stdexcept>
#include <string>

#include "algorithms/localization/mode_uncertainty.hpp"

namespace tactus::localization {

namespace {

Se2 patch_frame(const Observation& o, bool use_orientation) {
  return {o.position_m.x(), o.position_m.y(), use_orientation ? o.theta : 0.0};
}

void check_params(const VotingParams& p) {
  if (p.neighbors < 1) throw std::invalid_argument("voting: neighbors must be >= 1");
  if (!(p.epsilon_kpa > 0.0)) throw std::invalid_argument("voting: epsilon_kpa must be > 0");
  if (p.grid_rotations != 1 && p.grid_rotations != 2 && p.grid_rotations != 4) {
    throw std::invalid_argument("voting: grid_rotations must be 1, 2 or 4");
  }
  if (p.grid_rotations > 1 && !p.use_patch_orientation) {
    throw std::invalid_argument("voting: grid_rotations > 1 needs use_patch_orientation");
  }
}

}  // namespace

Appearance rotate_patch(const Appearance& patch, int quarter_turns) {
  Appearance out = patch;
  for (int q = 0; q < ((quarter_turns % 4) + 4) % 4; ++q) {
    const Appearance in = out;
    // Content at offset (dx, dy) = (dc, dr) moves to (-dy, dx): new(r, c) = old(-c, r).
    for (int r = -1; r <= 1; ++r) {
      for (int c = -1; c <= 1; ++c) out[(r + 1) * 3 + (c + 1)] = in[(-c + 1) * 3 + (r + 1)];
    }
  }
  return out;
}

VotingModel make_voting_model(const VotingParams& params, Eigen::MatrixXd appearances_kpa,
                              Eigen::Matrix2Xd rel_position_m, std::vector<double> rel_theta,
                              ReachableAngles reachable) {
  check_params(params);
  const auto n = appearances_kpa.cols();
  if (appearances_kpa.rows() != kPatchCells || rel_position_m.cols() != n ||
      static_cast<Eigen::Index>(rel_theta.size()) != n) {
    throw std::invalid_argument("voting model: " + std::to_string(n) + " appearances of " +
                                std::to_string(appearances_kpa.rows()) + " values, " +
                                std::to_string(rel_position_m.cols()) + " positions, " +
                                std::to_string(rel_theta.size()) + " angles; expected equal counts of " +
                                std::to_string(kPatchCells) + "-value appearances");
  }
  VotingModel m;
  m.params = params;
  m.appearances = NearestNeighbors(std::move(appearances_kpa));
  m.rel_position_m = std::move(rel_position_m);
  m.rel_theta = std::move(rel_theta);
  m.reachable = std::move(reachable);
  return m;
}

VotingModel fit_voting(const std::vector<TrainingGrasp>& grasps, const VotingParams& params) {
  check_params(params);
  const int turns = params.grid_rotations;
  const int step = 4 / turns;  // quarter turns between stored copies
  ReachableAngles reachable = ReachableAngles::from_training(grasps, params.prior);
  // Which copies of a grasp's patches are stored: the unturned one always, a turned one when the
  // object angle it stands for is reachable.
  std::vector<std::vector<char>> keep(grasps.size(), std::vector<char>(static_cast<std::size_t>(turns), 1));
  std::size_t n = 0;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    for (int t = 1; t < turns; ++t) {
      keep[i][static_cast<std::size_t>(t)] =
          reachable.contains(grasps[i].object_pose.theta + t * step * 0.5 * kPi) ? 1 : 0;
    }
    for (char k : keep[i]) n += k ? grasps[i].observations.size() : 0;
  }
  Eigen::MatrixXd app(kPatchCells, static_cast<Eigen::Index>(n));
  Eigen::Matrix2Xd rel(2, static_cast<Eigen::Index>(n));
  std::vector<double> rel_theta;
  rel_theta.reserve(n);
  Eigen::Index j = 0;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const auto& g = grasps[i];
    for (const auto& o : g.observations) {
      // The object's pose seen from the patch: T_patch^-1 * T_obj.
      const Se2 r = patch_frame(o, params.use_patch_orientation).inverse() * g.object_pose;
      for (int t = 0; t < turns; ++t) {
        if (!keep[i][static_cast<std::size_t>(t)]) continue;
        app.col(j) = rotate_patch(o.appearance_kpa, t * step);
        rel.col(j) = r.translation();
        rel_theta.push_back(r.theta);
        ++j;
      }
    }
  }
  return make_voting_model(params, std::move(app), std::move(rel), std::move(rel_theta), std::move(reachable));
}

namespace {

// The votes of one observation; returns how many were cast.
std::size_t vote(const VotingModel& model, const Observation& o, const Se2& to_common, double weight,
                 std::vector<Neighbor>& nn, Se2Kde& votes) {
  const VotingParams& p = model.params;
  model.appearances.k_nearest(o.appearance_kpa, p.neighbors, nn);
  const Se2 frame = to_common * patch_frame(o, p.use_patch_orientation);
  for (const auto& m : nn) {
    const Se2 rel{model.rel_position_m(0, m.index), model.rel_position_m(1, m.index),
                  model.rel_theta[static_cast<std::size_t>(m.index)]};
    votes.add(frame * rel, weight / (m.distance + p.epsilon_kpa));
  }
  return nn.size();
}

// Cells closer than this in the common frame are one measurement site (one cell seen in several
// frames); cell pitches are 2 cm, re-grasps move by centimetres.
constexpr double kSameSiteM = 0.002;

}  // namespace

void cast_votes(const VotingModel& model, const std::vector<Observation>& observations,
                const Se2& to_common, Se2Kde& votes) {
  std::vector<Neighbor> nn;
  nn.reserve(static_cast<std::size_t>(model.params.neighbors));
  for (const auto& o : observations) vote(model, o, to_common, 1.0, nn, votes);
}

PoseEstimate infer_voting(const VotingModel& model, const std::vector<ObservedGrasp>& grasps) {
  PoseEstimate est;
  est.score_name = "density";
  est.observation_count = observation_count(grasps);
  if (model.size() == 0 || est.observation_count == 0) return est;
  Se2Kde votes(model.params.bandwidth);
  votes.reserve(static_cast<std::size_t>(est.observation_count * model.params.neighbors));
  std::vector<Neighbor> nn;
  nn.reserve(static_cast<std::size_t>(model.params.neighbors));
  std::vector<Eigen::Vector2d> site_positions;
  std::vector<int> site_of_vote;
  site_of_vote.reserve(static_cast<std::size_t>(est.observation_count * model.params.neighbors));
  for (const auto& g : grasps) {
    for (const auto& o : g.observations) {
      const Eigen::Vector2d at = g.to_common.apply(o.position_m);
      int site = 0;
      while (site < static_cast<int>(site_positions.size()) &&
             (site_positions[static_cast<std::size_t>(site)] - at).squaredNorm() > kSameSiteM * kSameSiteM) {
        ++site;
      }
      if (site == static_cast<int>(site_positions.size())) site_positions.push_back(at);
      site_of_vote.insert(site_of_vote.end(), vote(model, o, g.to_common, g.weight, nn, votes), site);
    }
  }
  est.vote_count = static_cast<int>(votes.size());
  est.modes = find_modes(votes, model.params.mean_shift);
  attach_particle_uncertainty(votes, est.modes, site_of_vote);
  model.reachable.rank(est.modes);
  if (est.modes.empty()) return est;
  est.valid = true;
  est.pose = est.modes.front().pose;
  return est;
}

}  // namespace tactus::localization
