#include "engine/report/skill_report.hpp"

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"

namespace tactus::report {

using Json = nlohmann::ordered_json;

Demonstrations read_demonstrations(const std::filesystem::path& dir, bool allow_incomplete, const std::string& who) {
  Demonstrations out;
  std::string refused;
  for (const auto& f : io::recording_files(dir)) {
    io::Recording r = io::read_recording(f);
    // A version 1 file cannot say; refusing it would strand every older data set.
    const bool incomplete = !io::is_complete(r) && r.version >= 2;
    if (incomplete && !allow_incomplete) {
      refused += "\n  " + f.string() + ": " + io::completeness(r);
      continue;
    }
    out.recordings.push_back(std::move(r));
    out.names.push_back(f.string());
  }
  if (!refused.empty()) {
    throw InputError(who + ": incomplete demonstrations in '" + dir.string() + "'" + refused +
                     "\n(re-record them, remove them, or pass --allow-incomplete to use them anyway)");
  }
  return out;
}

Json skill_build_json(const std::filesystem::path& out, const std::vector<std::string>& names,
                      const std::vector<io::Recording>& demos, const tasks::Skill& skill,
                      const tasks::SkillBuildReport& build) {
  Json j;
  j["skill"] = out.string();
  j["demonstrations"] = names.size();
  Json used = Json::array();
  for (std::size_t d = 0; d < demos.size(); ++d) used.push_back({{"file", names[d]}, {"completeness", io::completeness(demos[d])}});
  j["demonstrations_used"] = used;
  j["frames"] = build.clusters.size();
  j["components"] = skill.components();
  Json ratio = Json::array();
  for (int c = 0; c < skill.components(); ++c) ratio.push_back(skill.pca.explained_variance_ratio()[c]);
  j["explained_variance_ratio"] = ratio;
  j["phase_boundaries_normalized"] = skill.phase_summary.boundaries_normalized;
  Json per_demo = Json::array();
  for (const auto& b : skill.phase_summary.demo_boundaries_s) per_demo.push_back(b);
  j["phase_boundaries_s"] = per_demo;
  j["feedback_weights"] = skill.feedback_size();
  j["alignment"] = tasks::alignment_name(skill.alignment);
  if (skill.alignment == tasks::Alignment::kVoting) {
    // How far each demonstration's first-image estimate is from the recorded truth.
    Json errors = Json::array();
    for (std::size_t d = 0; d < demos.size(); ++d) {
      const auto& truth = demos[d].frames.front().object_in_hand;
      if (!truth) continue;
      const Se2 t{0.01 * truth->x_cm, 0.01 * truth->y_cm, deg_to_rad(truth->angle_deg)};
      const Se2& e = build.first_pose[d];
      errors.push_back({{"demo", d}, {"position_error_cm", 100.0 * std::hypot(e.x - t.x, e.y - t.y)},
                        {"angle_error_deg", std::abs(rad_to_deg(angle_diff(e.theta, t.theta)))}});
    }
    j["alignment_first_image_errors"] = errors;
  }
  return j;
}

}  // namespace tactus::report
