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
  // frames kFuse: the phases whose frames vote (io::FramePhase; files without phases have rest
  // frames only). A closing, settling or lift frame's votes count by its total pressure over
  // the mean total pressure of the stage's rest frames, at most 1 (a frame taken as the jaws first
  // touch presses little and shows little of the object); rest frames count 1.
  // Default rest only: the closing, settling and lift frames show the object before it settled or
  // while it slips, and fusing them made the hammer's loo error worse (docs/localization.md).
  std::vector<io::FramePhase> fuse_phases{io::FramePhase::kRest};
  std::uint64_t seed = 0;  // l10o grouping and every random draw of the methods
  // Calibration of the reported spread (beyond the thesis; see SpreadScale): an inner
  // cross-validation on TRAINING grasps only (up to `calibration_trials` of them, cut into
  // `calibration_folds` folds, each localized alone by a model of the other training grasps) fits a
  // scale of the position and of the angle spread, and every held-out mode's covariance is scaled
  // by it. The held-out groups are dealt into at most 5 blocks (group t into block t % 5; with 5
  // groups or fewer, as leave-ten-out has, each group is its block), and a block's scale comes
  // from the grasps outside it: a scale never sees the grasps it is applied to. 0 folds: the raw
  // spread.
  int calibration_folds = 5;
  int calibration_trials = 20;
};

// Scales of a method's reported spread, fitted on held-out errors (cov -> D cov D with
// D = diag(position, position, angle)), and how many errors they came from.
struct SpreadScale {
  double position = 1.0;
  double angle = 1.0;
  int trials = 0;
  int folds = 0;  // inner cross-validation folds that fitted it (0: not calibrated)
};

// The scale s > 0 that makes the coverage of `normalized` (|error| over the reported sd, or the
// 2-D Mahalanobis distance) at 1, 2 and 3 s closest to a Gaussian's in `dimension` 1 or 2 (least
// squares over the three levels, evaluated between the scales where a value crosses a level; the
// lower end of the middle one of the best intervals). Non-finite values count as outside every
// level; 1 when no value is finite and positive.
double fit_spread_scale(const std::vector<double>& normalized, int dimension);

// Fits both scales from the best modes of held-out trials (estimate - truth, angle modulo the
// symmetry).
SpreadScale fit_spread_scales(const std::vector<localization::PoseMode>& best, const std::vector<Se2>& truth,
                              double symmetry_rad);
// The spread scales of a model of EVERY grasp of `data` (what `localize fit` stores in the model
// file): the same inner cross-validation as each fold of evaluate_localization runs, on all the
// grasps (up to setup.calibration_trials of them held out in setup.calibration_folds folds, each
// localized alone by a model of the others; seeded by setup.seed). calibration_folds 0, or fewer
// than 2 grasps: scale 1 with 0 trials and 0 folds.
SpreadScale model_spread_scale(const io::GraspDataset& data, const LocalizationSetup& setup);
// Scales every mode's covariance of `estimate`.
void apply_spread_scale(localization::PoseEstimate& estimate, const SpreadScale& scale);

// How often the best mode's reported covariance covers the true error, over the trials with an
// estimate. Per axis (x, y, angle): |error| within 1 and 2 standard deviations (a Gaussian: 68.3 %
// and 95.4 %). Position in 2-D: Mahalanobis distance within 1 and 2 (a 2-D Gaussian: 39.3 % and
// 86.5 %). The angle error is the signed smallest difference modulo the object's symmetry.
// And within 3 (99.7 % per axis, 98.9 % in 2-D).
struct UncertaintyCalibration {
  int trials = 0;
  int x_1sd = 0, x_2sd = 0, x_3sd = 0, y_1sd = 0, y_2sd = 0, y_3sd = 0, angle_1sd = 0, angle_2sd = 0, angle_3sd = 0;
  int position_1sd = 0, position_2sd = 0, position_3sd = 0;
  double mean_sd_x_cm = 0.0, mean_sd_y_cm = 0.0, mean_sd_angle_deg = 0.0;
  double mean_weight = 0.0;  // mean evidence share of the best mode
  // Mean of the folds' fitted spread scales (1 when the spread was not calibrated).
  double mean_position_scale = 1.0, mean_angle_scale = 1.0;
};

// Expected coverage of a Gaussian within 1, 2, 3 sd: per axis, and for a 2-D position.
inline constexpr double kGaussianCoverage1d[3] = {0.6827, 0.9545, 0.9973};
inline constexpr double kGaussianCoverage2d[3] = {0.3935, 0.8647, 0.9889};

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
  UncertaintyCalibration calibration;      // of the reported (calibrated when setup asks) spread
  UncertaintyCalibration calibration_raw;  // of the methods' own spread, before any scale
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
