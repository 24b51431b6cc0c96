#pragma once
// The in-hand localization experiment of the thesis (section 4.2), end to end in simulation:
// 40 grasps of each tool at random reachable in-hand poses with one grip force (grasp
// collection), then leave-one-out (Table 4.1) and leave-ten-out (Table 4.2) cross-validation of
// every method, with the thesis's figures beside ours.
//
//   tasks::LocalizationReproductionOptions o;           // the thesis's setup by default
//   o.methods = {localization::Method::kVoting};        // e.g. only the voting scheme
//   const tasks::LocalizationReproduction r = tasks::reproduce_localization(o);
//   std::string md = tasks::localization_table_markdown(r, tasks::CrossValidation::kLeaveOneOut);
//   tasks::write_localization_reproduction(r, "out/localization");   // tables, CSV, figure, datasets
//
// Same options, same results, byte for byte, whatever `threads` is: every object's grasps are
// collected from their own seed (derived from `seed` and the object's position in the list), and
// every evaluation draws from the setup's seed only.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/io/grasp_dataset.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus::tasks {

struct LocalizationReproductionOptions {
  std::vector<std::string> objects{"hammer", "screwdriver", "tape", "saw", "spatula"};  // names or paths
  std::vector<localization::Method> methods{localization::Method::kPhor, localization::Method::kVoting,
                                            localization::Method::kIcp};  // column order of the tables
  int grasps_per_object = 40;
  int group_size = 10;               // leave-ten-out
  double grip_force_n = 15.0;        // one force for every grasp (thesis 4.2.1)
  std::string scene = "grasp";       // gripper, table and sensor settings
  std::uint64_t seed = 1;            // grasp poses, simulation noise, l10o groups, PHOR draws
  // Features and method parameters (the library defaults); `method` and `seed` are set per row.
  LocalizationSetup setup{};
  // New evidence beside the thesis's protocol (the Tables 4.1 / 4.2 above stay single-frame):
  // frames recorded per grasp at rest, and a re-grasp `regrasp_cm` further along the handle for
  // the objects in `regrasp_objects` (grasp_collection.hpp). When either is set, every
  // evaluation runs a second time with `evidence_setup` (frames fused, exploration used).
  int frames_per_grasp = 1;
  std::optional<double> regrasp_cm;
  std::vector<std::string> regrasp_objects{"hammer"};
  // Also the frames of the closing, the settling and a small lift (GraspCollectionOptions::phases),
  // fused by the evidence protocol (their votes weighted by pressure; every phase votes, whatever
  // evidence_setup.fuse_phases says).
  bool phases = false;
  LocalizationSetup evidence_setup = [] {
    LocalizationSetup s;
    s.frames = io::FrameChoice::kFuse;
    s.explore = true;
    return s;
  }();
  int threads = 0;                   // workers over objects and methods; 0: hardware threads
  // Progress lines (called from one thread at a time, possibly not the caller's).
  std::function<void(const std::string&)> progress{};
};

// The seed of object `position`'s grasp collection (the dataset header records it, so
// `tactus-headless grasps --object NAME --count 40 --force F --seed SEED` rebuilds the file).
std::uint64_t reproduction_object_seed(std::uint64_t seed, int position);

struct LocalizationReproductionObject {
  std::string object;
  io::GraspDataset data;
  std::vector<LocalizationEvaluation> loo, l10o;  // one per method, in options.methods order
  // With new evidence (has_new_evidence): the same with options.evidence_setup; else empty.
  std::vector<LocalizationEvaluation> loo_evidence, l10o_evidence;
};

// Whether options ask for more than the thesis's single frame per grasp.
bool has_new_evidence(const LocalizationReproductionOptions& options);

struct LocalizationReproduction {
  LocalizationReproductionOptions options;       // as given (progress dropped)
  std::vector<LocalizationReproductionObject> objects;
  std::vector<LocalizationTableRow> rows;        // object-major, methods in options.methods order
};

LocalizationReproduction reproduce_localization(const LocalizationReproductionOptions& options);

// The thesis's Tables 4.1 / 4.2 (mean absolute errors, cm and degrees, 40 grasps of each tool):
// one row per tool and method; nothing for an object the thesis did not use.
struct ThesisLocalizationFigure {
  double position_cm = 0.0, angle_deg = 0.0;
};
std::optional<ThesisLocalizationFigure> thesis_localization_figure(const std::string& object,
                                                                   localization::Method method,
                                                                   CrossValidation cv);

// Tables 4.1 (loo) and 4.2 (l10o): one row per object plus the average, per method its position
// and angle error, each as "ours (thesis)". Markdown with a caption and notes (failed grasps, what
// is compared), and CSV with one line per object, method and the average
// (object,method,cv,position_cm,angle_deg,failed,trials,thesis_position_cm,thesis_angle_deg).
// `evidence`: the tables of the new-evidence protocol (needs has_new_evidence).
std::string localization_table_markdown(const LocalizationReproduction& r, CrossValidation cv, bool evidence = false);
std::string localization_table_csv(const LocalizationReproduction& r, CrossValidation cv, bool evidence = false);

// Calibration of the reported uncertainty (UncertaintyCalibration) per object, method, scheme
// and protocol, raw and calibrated spread, then every object pooled (object "all"): Markdown
// with the Gaussian's rates beside it, and CSV (object,method,cv,protocol,spread,trials,
// x_1sd,x_2sd,x_3sd,y_1sd,...,position_3sd,mean_sd_x_cm,mean_sd_y_cm,mean_sd_angle_deg,mean_weight,
// mean_position_scale,mean_angle_scale), fractions in [0, 1].
std::string uncertainty_calibration_markdown(const LocalizationReproduction& r);
std::string uncertainty_calibration_csv(const LocalizationReproduction& r);

// The command that computes `options`'s tables alone: `tactus-headless reproduce localization
// --seed S` plus every option that differs from the defaults (`reproduce all` runs this same
// computation with its own seed; the tables' caption names it).
std::string localization_reproduction_command(const LocalizationReproductionOptions& options);

// Writes into `dir` (created if needed; every file atomically): table_4_1.md, table_4_1.csv,
// table_4_2.md, table_4_2.csv, uncertainty_calibration.md, uncertainty_calibration.csv, with new
// evidence also table_4_1_evidence.md/.csv and table_4_2_evidence.md/.csv, fig_2_3_aligned_clouds.png (model cloud and a held-out grasp's
// observations aligned by ICP, after the thesis's Fig. 2.3), and grasps_NAME.jsonl per object.
// Returns the paths written, in that order.
std::vector<std::filesystem::path> write_localization_reproduction(const LocalizationReproduction& r,
                                                                   const std::filesystem::path& dir);

// The Fig. 2.3 analogue alone: for each of up to two objects (the first and, if present, the saw),
// the ICP model cloud of all grasps but one (object frame, cm) and that grasp's observations
// moved by the ICP alignment and by the true pose.
void write_aligned_cloud_figure(const LocalizationReproduction& r, const std::filesystem::path& path);

}  // namespace tactus::tasks
