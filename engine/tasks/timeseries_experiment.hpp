#pragma once
// The tactile time-series experiment (thesis 3.4, 4.3): how similar are recorded in-hand actions?
//
// For every series (a recording of tasks::record_inhand_action, or any recording of a held tool):
//   1. localize the object on the FIRST image only: the voting scheme with a model fitted on a
//      grasp dataset of the object (SeriesLocalization::kVoting), or the simulator's true pose of
//      the first frame (kTruePose, the recordings' object_in_hand; an option and the fallback
//      when no model is given);
//   2. align every image of the series with one reference pose (ImageWarper by
//      alignment_motion(estimated, reference));
//   3. subtract the first image (so the grip before the action does not count);
//   4. standardize every cell over the series (mean 0, deviation 1);
// then the DTW kernel similarity of every pair of series (Sakoe-Chiba window optional), its
// cosine normalization (so long, slow series do not look more similar to everything), and how
// well it separates the actions: leave-one-out 1-nearest-neighbour accuracy with the recording's
// task as the class, and the mean similarity within and between actions.
//
// The pairs of the DTW matrix are independent: they run on `threads` threads and give the same
// bits as tactus::dtw_similarity_matrix on one.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/common/se2.hpp"
#include "algorithms/localization/localizer.hpp"
#include "algorithms/tactile/similarity.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/recording.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/inhand_actions.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus::tasks {

enum class SeriesLocalization { kVoting, kTruePose };
std::string series_localization_name(SeriesLocalization s);                 // "voting", "true-pose"
SeriesLocalization series_localization_from_name(const std::string& name);  // InputError naming the choices

struct TimeseriesOptions {
  SeriesLocalization localization = SeriesLocalization::kVoting;
  LocalizationSetup setup;        // features and parameters of the localization model
  // The half-turn rival of a long handle (thesis 4.2.2) would align a push as a pull. A robot would
  // settle it with a coarse cue from vision (as the thesis suggests); here: of the voting modes,
  // the best one within +-90 degrees of the reference angle. False: the best mode, whatever its angle.
  bool angle_prior = true;
  // Pose every series is aligned to (object frame in the hand plane, SI). Unset: the object's grip
  // point at the pad centre with the handle along hand x (origin at -grip_point).
  std::optional<Se2> reference_pose;
  int window_frames = -1;         // Sakoe-Chiba half-width in frames; < 0: none
  KernelParams kernel;            // gamma_c applies to standardized (unitless) values
  int threads = 1;
};

struct SeriesInfo {
  std::string name;               // file name (or as given)
  std::string task;               // the recording's task, e.g. "push"
  int class_index = 0;            // order of first appearance of the task
  int frames = 0;
  double duration_s = 0.0;
  Se2 true_first_pose;            // SI, from object_in_hand (zeros if the recording has none)
  bool has_true_pose = false;
  Se2 estimated_pose;             // what the images were aligned from
  bool localized = true;          // false: no observation on the first image (aligned as if at the reference)
  double position_error_cm = 0.0; // estimated vs true first pose (when both exist)
  double angle_error_deg = 0.0;
};

struct TimeseriesResult {
  std::vector<std::string> classes;    // task names, class index order
  std::vector<SeriesInfo> series;
  Eigen::MatrixXd dtw;                 // raw DTW similarity (sums of kernel values)
  Eigen::MatrixXd similarity;          // cosine-normalized: dtw_ij / sqrt(dtw_ii dtw_jj)
  double loo_1nn_accuracy = 0.0;       // on `similarity`
  double loo_1nn_accuracy_raw = 0.0;   // on `dtw`
  double within_mean = 0.0;            // mean of similarity over pairs i != j of the same task
  double between_mean = 0.0;           // ... of different tasks
  std::vector<double> class_within_mean;  // per class
  double mean_position_error_cm = 0.0; // of the first-image localization (series with a true pose)
  double mean_angle_error_deg = 0.0;
  int failed_localizations = 0;
  std::string localization;            // "voting" or "true-pose" (what was used)
};

// The frames of a recording as a cells x n matrix (kPa).
Eigen::MatrixXd recording_frames(const io::Recording& recording);

// Steps 2-4 for one series: aligned by alignment_motion(estimated, reference), first image
// subtracted, cells standardized.
Eigen::MatrixXd prepare_series(const Eigen::MatrixXd& frames, const SensorLayout& layout, const Se2& estimated,
                               const Se2& reference);

// Mean similarity within and between classes over the off-diagonal pairs (NaN where none).
void within_between(const Eigen::MatrixXd& similarity, const std::vector<int>& classes, double& within,
                    double& between, std::vector<double>& class_within);

// The DTW matrix of prepared series on `threads` threads (same bits as dtw_similarity_matrix).
Eigen::MatrixXd dtw_matrix(const KernelSimilarity& kernel, const std::vector<Eigen::MatrixXd>& series,
                           int window_frames, int threads);

// Runs the experiment. `model` is needed for kVoting (InputError otherwise); `object` gives the
// default reference pose and the symmetry for the localization errors. Needs >= 2 recordings on
// one layout.
TimeseriesResult run_timeseries_experiment(const std::vector<io::Recording>& recordings,
                                           const std::vector<std::string>& names, const scene::ObjectModel& object,
                                           const localization::LocalizationModel* model,
                                           const TimeseriesOptions& options);

// Files of a result in `dir`: similarity.csv (cosine-normalized), dtw_raw.csv, series.csv (one
// row per series: class, frames, duration, true and estimated first pose, errors), and
// fig4_3.png (heat map, series in file order: the first block push, then pull). Returns the
// paths written, atomically each.
std::vector<std::filesystem::path> write_timeseries_files(const std::filesystem::path& dir,
                                                          const TimeseriesResult& result);

// The whole experiment from nothing: a grasp dataset of the object (collect_grasps) and a voting
// model fitted on all of it, the recorded actions (record_inhand_actions), the analysis and its
// files. Layout of `dir`: grasps_<object>.jsonl, actions/push_NN.jsonl and pull_NN.jsonl, and the
// files of write_timeseries_files.
struct TimeseriesReproductionOptions {
  std::string scene = "grasp";
  std::string object = "screwdriver";
  ActionSetOptions actions;             // count per action, protocol
  GraspCollectionOptions grasps;        // for the localization model (see default_grasp_options)
  TimeseriesOptions analysis;
  int threads = 1;                      // actions and DTW pairs
  std::optional<std::filesystem::path> existing_actions;  // analyse these recordings instead of recording new ones
};

// The grasp dataset options of the experiment: 40 grasps (as the thesis's datasets) whose poses
// cover the actions' start poses (grip point within +-4 cm of the pad centre, handle within
// +-45 degrees).
GraspCollectionOptions default_grasp_options();

struct TimeseriesReproduction {
  TimeseriesResult result;
  std::vector<ActionSummary> actions;   // empty when existing recordings were analysed
  std::vector<std::filesystem::path> files;
  std::filesystem::path dataset_file;   // empty with true-pose localization
  double grasps_s = 0, actions_s = 0, analysis_s = 0;  // wall time of each step
};

using StepProgress = std::function<void(const std::string&)>;

TimeseriesReproduction reproduce_timeseries(const TimeseriesReproductionOptions& options, std::uint64_t seed,
                                            const std::filesystem::path& dir, const StepProgress& progress = {});

}  // namespace tactus::tasks
