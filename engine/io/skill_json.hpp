#pragma once
// Skill files (`tactus-headless skill build --out SKILL`): one JSON document a person can keep,
// share and load in either front end.
//
//   {"format": "tactus.skill", "version": 1, "task": "scrape", "scene": "scrape",
//    "object": "spatula", "demonstrations": ["demos/demo_00.jsonl", ...],
//    "layout": {"pads": [...]},
//    "alignment": {"method": "true-pose" | "none", "reference_pose": {"x_m", "y_m", "theta_rad"}},
//    "pca": {...PcaModel...}, "component_scale": [k],
//    "motion": {...Dmp x, y, z...}, "sensory": {...Dmp of the normalized components...},
//    "phases": {...PhaseMap...},
//    "phase_summary": {"boundaries_normalized": [S + 1], "demo_boundaries_s": [[S + 1] per demo]},
//    "hand_orientation_xyzw": [4],
//    "feedback": {"components": k, "phases": S, "motion_dims": 3, "size": 18,
//                 "order": "index (motion * components + component) * phases + phase",
//                 "theta": [18] | null}}
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/tasks/skill.hpp"

namespace tactus::io {

inline constexpr const char* kSkillFormat = "tactus.skill";
inline constexpr int kSkillVersion = 1;

nlohmann::ordered_json skill_to_json(const tasks::Skill& skill);
tasks::Skill skill_from_json(const nlohmann::ordered_json& doc, const std::string& source);
void save_skill(const std::filesystem::path& path, const tasks::Skill& skill);  // atomic
tasks::Skill load_skill(const std::filesystem::path& path);
tasks::Skill parse_skill(const std::string& text, const std::string& source);

}  // namespace tactus::io
