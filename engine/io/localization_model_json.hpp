#pragma once
// Localization model files (`tactus-headless localize fit --out MODEL`): one JSON document with
// the method, its parameters and its learned data, so a model can be reused on new grasps.
//
//   {"format": "tactus.localization-model", "version": 1, "method": "voting" | "icp" | "phor",
//    "object": "hammer", "symmetry_deg": 0,
//    "features": {"threshold_kpa": 2, "frames": "last"},   (+ "fuse_phases": ["rest"] with "fuse")
//    "trained_on": {"file": "grasps.jsonl", "grasps": 40},
//    "spread_scale": {"position": 1.4, "angle": 1.2, "trials": 20, "folds": 5},
//    "params": {...the method's parameters...},
//    "model": voting: {"appearance_kpa": [[9]...], "relative_pose": [[x_m, y_m, theta_rad]...]}
//             icp:    {"points_m": [[x, y]...], "appearance_kpa": [[9]...]}
//             phor:   {"codebook_kpa": [[9]...], "correction": [x_m, y_m, theta_rad],
//                      "nodes": [{"children": [..], "parent": p, "to_parent": [[x, y, theta]...]}]}}
//
// spread_scale: the factors by which `localize infer` scales every mode's covariance (position
// block by position^2, angle by angle^2), fitted when the model was made by an inner
// cross-validation on its own training grasps (tasks::model_spread_scale; `trials` errors from
// `folds` folds; folds 0: not calibrated, factors 1). Files written before it was stored have
// none and read as factor 1 (SpreadScaleRecord absent), which infer reports.
//
// Values are SI (metres, radians) or carry their unit in the name. Loading checks every field and
// throws InputError naming the file and the field path; a saved model loads to the same doubles.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/localization/localizer.hpp"
#include "engine/io/grasp_dataset.hpp"

namespace tactus::io {

inline constexpr const char* kLocalizationModelFormat = "tactus.localization-model";
inline constexpr int kLocalizationModelVersion = 1;

// The stored calibration of a model's reported spread (see spread_scale above).
struct SpreadScaleRecord {
  double position = 1.0;
  double angle = 1.0;
  int trials = 0;  // held-out errors the factors were fitted on
  int folds = 0;   // inner cross-validation folds (0: not calibrated)
};

struct LocalizationModelFile {
  std::string object;
  double symmetry_deg = 0.0;
  localization::FeatureParams features;
  FrameChoice frames = FrameChoice::kLast;
  // frames kFuse: the phases whose frames vote at inference (absent in older files: rest only).
  std::vector<FramePhase> fuse_phases{FramePhase::kRest};
  std::string trained_on_file;
  int trained_on_grasps = 0;
  localization::LocalizationModel model;
  std::optional<SpreadScaleRecord> spread_scale;  // absent: an older file, factor 1
};

nlohmann::ordered_json localization_model_to_json(const LocalizationModelFile& file);
LocalizationModelFile localization_model_from_json(const nlohmann::ordered_json& doc, const std::string& source);

// Parameter blocks, shared with the CLI's --json output.
nlohmann::ordered_json voting_params_json(const localization::VotingParams& p);
nlohmann::ordered_json icp_params_json(const localization::IcpParams& p);
nlohmann::ordered_json phor_params_json(const localization::PhorParams& p);

void write_localization_model(const std::filesystem::path& path, const LocalizationModelFile& file);  // atomic
LocalizationModelFile read_localization_model(const std::filesystem::path& path);

}  // namespace tactus::io
