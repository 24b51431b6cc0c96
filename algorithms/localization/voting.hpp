#pragma once
// The appearance-based voting scheme (thesis 2.3, after Glasner et al.).
//
// Model: for every training observation, its appearance and the pose of the object relative to
// the observation's own frame (origin at the cell, x along the patch's strongest gradient):
//   p_rel = R(-theta_patch) (p_obj - p_patch),   theta_rel = theta_obj - theta_patch.
// Inference: each observed patch finds its K nearest appearances and casts one vote per match,
//   p_obj = p_patch + R(theta_patch) p_rel,      theta_obj = theta_patch + theta_rel,
// weighted 1 / (d + eps) by the appearance distance d; the votes form a Gaussian KDE on
// R^2 x SO(2) whose modes, found by mean shift, are the pose hypotheses.
//
// The thesis writes p_rel = p_obj - p_patch in hand coordinates. That offset is only right when
// the new grasp has the same angle as the training grasp; expressing it in the patch's frame makes
// the vote follow the patch when the object is turned (docs/localization.md). With
// use_patch_orientation = false every patch frame has angle 0 and the two forms coincide.
//
// Grid rotations (an extension, grid_rotations = 2 or 4; 1 is the thesis): on a square grid a
// 3 x 3 patch turned by a quarter turn about its centre cell is exactly the patch the same grasp
// would give with the object turned by a quarter turn about that cell, and in the patch-frame form
// its relative pose is unchanged. Each training patch is therefore also stored turned by 180
// degrees (2) or by 90, 180 and 270 degrees (4), which multiplies the angles the model has seen
// without any new grasp. Half turns are exact for any rectangular pitch, quarter turns only for
// equal pitch in x and y (approximate for the thesis's calibrated 2.12 x 2.00 cm). Needs
// use_patch_orientation.
//
// Reachable angles (prior.from_training, default on; see reachable_angles.hpp): a turned copy is
// stored only when the object angle it stands for is reachable (near a training grasp's angle or
// in a narrow gap between two), and reachable modes are ranked first. Without it, the half-turned copies of a
// long handle's patches vote for the flipped pose, which no reachable grasp has.
#include <Eigen/Core>
#include <vector>

#include "algorithms/localization/grasp_observations.hpp"
#include "algorithms/localization/kde_se2.hpp"
#include "algorithms/localization/mean_shift.hpp"
#include "algorithms/localization/nearest_neighbors.hpp"
#include "algorithms/localization/pose_estimate.hpp"
#include "algorithms/localization/reachable_angles.hpp"

namespace tactus::localization {

struct VotingParams {
  int neighbors = 5;            // K nearest appearances per observed patch
  double epsilon_kpa = 0.01;    // eps of the vote weight 1 / (d + eps), d in kPa
  // 2 cm, 20 degrees: the best of 1/10, 2/20 and 3/30 in synthetic leave-one-out trials.
  Se2Bandwidth bandwidth{0.02, 0.3490658503988659};
  bool use_patch_orientation = true;
  int grid_rotations = 4;       // 1, 2 or 4 (see above)
  MeanShiftParams mean_shift;
  AnglePriorParams prior;
};

struct VotingModel {
  VotingParams params;
  NearestNeighbors appearances;        // 9 x N appearance set, kPa
  Eigen::Matrix2Xd rel_position_m;     // 2 x N, object origin in the patch frame
  std::vector<double> rel_theta;       // N, object angle in the patch frame
  ReachableAngles reachable;           // from the training grasps (every angle: no restriction)

  [[nodiscard]] int size() const { return appearances.size(); }
};

// The patch turned by `quarter_turns` x 90 degrees counter-clockwise in the hand plane (x along
// the columns, y along the rows).
Appearance rotate_patch(const Appearance& patch, int quarter_turns);

VotingModel fit_voting(const std::vector<TrainingGrasp>& grasps, const VotingParams& params);
// A model from its stored parts (model files); checks the sizes agree.
VotingModel make_voting_model(const VotingParams& params, Eigen::MatrixXd appearances_kpa,
                              Eigen::Matrix2Xd rel_position_m, std::vector<double> rel_theta,
                              ReachableAngles reachable = {});

// Adds the votes of `observations` (in a hand plane that `to_common` maps to the common frame)
// to `votes`, whose bandwidth the caller chose.
void cast_votes(const VotingModel& model, const std::vector<Observation>& observations,
                const Se2& to_common, Se2Kde& votes);

// Every mode carries its weight and covariance (mode_uncertainty.hpp: the votes' spread over the
// number of distinct cell positions that voted for it).
PoseEstimate infer_voting(const VotingModel& model, const std::vector<ObservedGrasp>& grasps);

}  // namespace tactus::localization
