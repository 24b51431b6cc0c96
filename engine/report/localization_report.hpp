#pragma once
// What `tactus-headless localize`, `localize fit` and `localize infer` print, built here (below the
// front ends) so the CLI and the Python package (tactus.localization) return the same JSON; a field
// added here shows in both.
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/localization/localizer.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus::report {

// {threshold_kpa, frames, explore, seed, params} of a setup (params: the method's own).
nlohmann::ordered_json localization_setup_json(const tasks::LocalizationSetup& s);
// {x_cm, y_cm, angle_deg} of a pose in the hand plane.
nlohmann::ordered_json pose_cm_deg_json(const Se2& p);
// {observations, estimate, mode_count, modes (at most max_modes)}.
nlohmann::ordered_json estimate_json(const localization::PoseEstimate& e, int max_modes);

// `localize --json`: the cross-validation of `setup` on `data` (read from `data_path`).
nlohmann::ordered_json localization_evaluation_json(const std::string& data_path, const io::GraspDataset& data,
                                                    const tasks::LocalizationSetup& setup,
                                                    const tasks::LocalizationEvaluation& ev, const std::string& cv_name,
                                                    int max_modes);

// `localize fit`: fits the model of `setup` on every grasp of `data`, fits its spread scale by the
// inner cross-validation on those grasps (tasks::model_spread_scale), writes both to `out_path`
// (atomically) and returns what the command prints (with `spread_scale`).
nlohmann::ordered_json fit_localization_model(const std::string& data_path, const io::GraspDataset& data,
                                              const tasks::LocalizationSetup& setup, const std::string& out_path);

// `localize infer`: localizes every grasp of `data` on its own with a saved model (PHOR's draws
// from `seed`; with `explore`, also from the grasps' exploratory frames), scales every mode's
// covariance by the model file's spread_scale (none stored: factor 1) and returns what the command
// prints, `spread_scale` saying which factors were applied and where they came from.
nlohmann::ordered_json infer_localization(const std::string& model_path, const io::LocalizationModelFile& file,
                                          const std::string& data_path, const io::GraspDataset& data, int max_modes,
                                          std::uint64_t seed, bool explore = false);

}  // namespace tactus::report
