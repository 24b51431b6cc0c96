#pragma once
// Cross-validation of the in-hand localization methods on a grasp dataset (thesis 4.2.2):
//
// loo   leave-one-out: for every grasp, a model from all the others localizes it alone.
// l10o  leave-ten-out: the grasps are shuffled with the seed and cut into groups of `group_size`
//       (the last group keeps the remainder); for every group, a model from all other grasps
//       localizes the group's observations combined. To combine them they must share a frame:
//       each grasp g of the group is mapped into the hand plane of the group's reference grasp r
//       (its lowest index) by the known rigid motion T_r T_g^-1 - "the same object pose observed
//       |group| times", as if the sensor had that many times the cells - and the one estimate is
//       compared with r's true pose. This uses the held-out grasps' true relative poses (which a
//       robot would not know); it measures what denser observations buy, as the thesis intends.
//
// Errors: position |p_est - p_true| in cm; angle the smallest angle in degrees, modulo the
// object's symmetry (dataset symmetry_deg) and with wrap-around (359 vs 1 degree: 2 degrees).
// A grasp or group without any observation counts as failed and is scored at the hand origin with
// angle 0 (so failures raise the mean instead of vanishing from it).
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/localization/localizer.hpp"
#include "engine/io/grasp_dataset.hpp"

namespace tactus::tasks {

enum class CrossValidation { kLeaveOneOut, kLeaveGroupOut };
std::string cross_validation_name(CrossValidation cv);  // "loo", "l10o"

struct LocalizationSetup {
  localization::Method method = localization::Method::kVoting;
  localization::LocalizerParams params;
  localization::FeatureParams features;
  io::FrameChoice frames = io::FrameChoice::kLast;
  // Use the grasps' exploratory stages (a re-grasp further along the handle, frames with a
  // hand_pose) as well: in the model, each stage with its own true pose; in inference, every
  // stage mapped into the grasp's first hand plane by its commanded hand_pose. Off: the thesis's
  // single grasp (exploratory frames ignored).
  bool explore = false;
  std::uint64_t seed = 0;  // l10o grouping and every random draw of the methods
};

// How often the best mode's reported covariance covers the true error, over the trials with an
// estimate. Per axis (x, y, angle): |error| within 1 and 2 standard deviations (a Gaussian: 68.3 %
// and 95.4 %). Position in 2-D: Mahalanobis distance within 1 and 2 (a 2-D Gaussian: 39.3 % and
// 86.5 %). The angle error is the signed smallest difference modulo the object's symmetry.
struct UncertaintyCalibration {
  int trials = 0;
  int x_1sd = 0, x_2sd = 0, y_1sd = 0, y_2sd = 0, angle_1sd = 0, angle_2sd = 0;
  int position_1sd = 0, position_2sd = 0;
  double mean_sd_x_cm = 0.0, mean_sd_y_cm = 0.0, mean_sd_angle_deg = 0.0;
  double mean_weight = 0.0;  // mean evidence share of the best mode
};

struct LocalizationTrial {
  std::vector<int> grasp_indices;   // dataset "index" values localized together; reference first
  Se2 truth;                        // true pose of the (reference) grasp, SI
  localization::PoseEstimate estimate;
  double position_error_cm = 0.0;
  double angle_error_deg = 0.0;
};

struct LocalizationEvaluation {
  std::string object;
  localization::Method method = localization::Method::kVoting;
  CrossValidation cv = CrossValidation::kLeaveOneOut;
  int group_size = 1;
  int grasp_count = 0;
  double mean_position_error_cm = 0.0;
  double mean_angle_error_deg = 0.0;
  int failed = 0;
  UncertaintyCalibration calibration;
  std::vector<LocalizationTrial> trials;
};

// SI pose <-> the files' cm / degrees.
Se2 pose_from_in_hand(const scene::InHandPose& p);
scene::InHandPose in_hand_from_pose(const Se2& p);

// The observations of a grasp (features of its chosen frame).
std::vector<localization::Observation> grasp_observations(const io::GraspRecord& grasp,
                                                          const LocalizationSetup& setup);

// What one grasp contributes to a model: the chosen image of its first stage with its true pose,
// and with setup.explore the mean image of every further stage that has a true pose.
std::vector<localization::TrainingGrasp> grasp_training_parts(const io::GraspRecord& grasp,
                                                              const LocalizationSetup& setup);
// What one grasp gives to localize from, in its first hand plane: the chosen image of its first
// stage (with frames kFuse: every frame on its own) and with setup.explore every further stage
// mapped by its commanded hand_pose.
std::vector<localization::ObservedGrasp> grasp_observed_parts(const io::GraspRecord& grasp,
                                                              const LocalizationSetup& setup);

// Adds one trial's best mode to a calibration (error = estimate - truth).
void add_to_calibration(UncertaintyCalibration& c, const localization::PoseMode& best, const Se2& truth,
                        double symmetry_rad);
// Turns the sums of add_to_calibration into means (call once, after the last trial).
void finish_calibration(UncertaintyCalibration& c);

// Training grasps for a model (every grasp needs a true pose; InputError names the one without).
std::vector<localization::TrainingGrasp> training_grasps(const io::GraspDataset& data,
                                                         const std::vector<int>& positions,
                                                         const LocalizationSetup& setup);

// The l10o groups as positions into data.grasps (not "index" values), each sorted ascending.
std::vector<std::vector<int>> leave_group_out_groups(int grasp_count, int group_size, std::uint64_t seed);

// Runs the cross-validation. Needs >= 2 grasps, all with true poses (InputError otherwise) and,
// for l10o, group_size < grasp count.
LocalizationEvaluation evaluate_localization(const io::GraspDataset& data, const LocalizationSetup& setup,
                                             CrossValidation cv, int group_size = 10);

// One line of the thesis's Tables 4.1 / 4.2: both schemes for one object and method.
struct LocalizationTableRow {
  std::string object;
  localization::Method method = localization::Method::kVoting;
  double loo_position_cm = 0.0, loo_angle_deg = 0.0;
  double l10o_position_cm = 0.0, l10o_angle_deg = 0.0;
};
LocalizationTableRow localization_table_row(const io::GraspDataset& data, const LocalizationSetup& setup,
                                            int group_size = 10);

}  // namespace tactus::tasks
