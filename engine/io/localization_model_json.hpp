#pragma once
// Localization model files (`tactus-headless localize fit --out MODEL`): one JSON document with
// the method, its parameters and its learned data, so a model can be reused on new grasps.
//
//   {"format": "tactus.localization-model", "version": 1, "method": "voting" | "icp" | "phor",
//    "object": "hammer", "symmetry_deg": 0,
//    "features": {"threshold_kpa": 2, "frames": "last"},
//    "trained_on": {"file": "grasps.jsonl", "grasps": 40},
//    "params": {...the method's parameters...},
//    "model": voting: {"appearance_kpa": [[9]...], "relative_pose": [[x_m, y_m, theta_rad]...]}
//             icp:    {"points_m": [[x, y]...], "appearance_kpa": [[9]...]}
//             phor:   {"codebook_kpa": [[9]...], "correction": [x_m, y_m, theta_rad],
//                      "nodes": [{"children": [..], "parent": p, "to_parent": [[x, y, theta]...]}]}}
//
// Values are SI (metres, radians) or carry their unit in the name. Loading checks every field and
// throws InputError naming the file and the field path; a saved model loads to the same doubles.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/localization/localizer.hpp"
#include "engine/io/grasp_dataset.hpp"

namespace tactus::io {

inline constexpr const char* kLocalizationModelFormat = "tactus.localization-model";
inline constexpr int kLocalizationModelVersion = 1;

struct LocalizationModelFile {
  std::string object;
  double symmetry_deg = 0.0;
  localization::FeatureParams features;
  FrameChoice frames = FrameChoice::kLast;
  std::string trained_on_file;
  int trained_on_grasps = 0;
  localization::LocalizationModel model;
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
