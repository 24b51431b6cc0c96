#pragma once
// JSON forms of the learning core's DMP objects, for skill files and the `dmp` commands, and the
// DMP model file written by `tactus-headless dmp fit`. Every loader checks every field and throws
// InputError naming the field path; a loaded object round-trips to the same doubles.
//
// Dmp (object):
//   {"dims": D, "kernels": m, "alpha_z": .., "alpha_x": .., "beta_x": .., "demo_duration_s": ..,
//    "start": [D], "goal": [D], "goal_scaling": [D booleans],
//    "kernel_centres": [m], "kernel_widths": [m], "weights": [D lists of m]}   (weights[d][i])
// PhaseMap: {"phases": S, "phase_of_kernel": [m integers, -1 = no feedback]}
// FeedbackWeights: {"kernels": m, "sensed_dims": n, "motion_dims": D,
//                   "w_hat": [D lists of n lists of m]}                         (w_hat[d][j][i])
// Model file: {"format": "tactus.dmp-model", "version": 1, "time_column": "t",
//              "columns": [D names], "dmp": Dmp}
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/dmp/dmp.hpp"
#include "algorithms/dmp/feedback_weights.hpp"
#include "algorithms/dmp/phase_map.hpp"

namespace tactus::io {

// `where` names the value in messages (e.g. "skill.json: motion"). Callers holding an
// nlohmann::json can pass nlohmann::ordered_json(j).
nlohmann::ordered_json dmp_to_json(const dmp::Dmp& dmp);
dmp::Dmp dmp_from_json(const nlohmann::ordered_json& j, const std::string& where);

nlohmann::ordered_json phase_map_to_json(const dmp::PhaseMap& map);
dmp::PhaseMap phase_map_from_json(const nlohmann::ordered_json& j, const std::string& where);

nlohmann::ordered_json feedback_to_json(const dmp::FeedbackWeights& w);
dmp::FeedbackWeights feedback_from_json(const nlohmann::ordered_json& j, const std::string& where);

struct DmpModel {
  std::vector<std::string> columns;  // one name per DMP dimension (the demonstration's CSV header)
  dmp::Dmp dmp;
};

inline constexpr const char* kDmpModelFormat = "tactus.dmp-model";
inline constexpr int kDmpModelVersion = 1;

nlohmann::ordered_json dmp_model_to_json(const DmpModel& model);
DmpModel dmp_model_from_json(const nlohmann::ordered_json& doc, const std::string& source);
void save_dmp_model(const std::filesystem::path& path, const DmpModel& model);  // atomic
DmpModel load_dmp_model(const std::filesystem::path& path);

}  // namespace tactus::io
