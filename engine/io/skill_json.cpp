#include "engine/io/skill_json.hpp"

#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/dmp_json.hpp"
#include "engine/io/json_fields.hpp"
#include "engine/io/layout_json.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/io/pca_json.hpp"

namespace tactus::io {

namespace jf = json_fields;
using Json = nlohmann::ordered_json;

Json skill_to_json(const tasks::Skill& s) {
  Json j;
  j["format"] = kSkillFormat;
  j["version"] = kSkillVersion;
  j["task"] = s.task;
  j["scene"] = s.scene;
  j["object"] = s.object;
  j["demonstrations"] = s.demonstrations;
  j["layout"] = layout_to_json(*s.layout);
  j["alignment"] = {{"method", tasks::alignment_name(s.alignment)},
                    {"reference_pose",
                     {{"x_m", s.reference_pose.x}, {"y_m", s.reference_pose.y}, {"theta_rad", s.reference_pose.theta}}}};
  // A voting skill carries its model, so the file alone executes it anywhere.
  if (s.alignment == tasks::Alignment::kVoting && s.localizer) j["alignment"]["localization_model"] = localization_model_to_json(*s.localizer);
  j["pca"] = pca_to_json(s.pca);
  j["component_scale"] = jf::vector_json(s.component_scale);
  j["motion"] = dmp_to_json(s.motion);
  j["sensory"] = dmp_to_json(s.sensory);
  j["phases"] = phase_map_to_json(s.phases);
  Json demo_bounds = Json::array();
  for (const auto& b : s.phase_summary.demo_boundaries_s) demo_bounds.push_back(b);
  j["phase_summary"] = {{"boundaries_normalized", s.phase_summary.boundaries_normalized}, {"demo_boundaries_s", demo_bounds}};
  const auto& q = s.hand_orientation;
  j["hand_orientation_xyzw"] = {q.x(), q.y(), q.z(), q.w()};
  j["feedback"] = {{"components", s.components()},
                   {"phases", s.phase_count()},
                   {"motion_dims", s.motion.dims()},
                   {"size", s.feedback_size()},
                   {"order", "index (motion * components + component) * phases + phase"},
                   {"theta", s.feedback_theta.size() > 0 ? jf::vector_json(s.feedback_theta) : Json(nullptr)}};
  return j;
}

tasks::Skill skill_from_json(const Json& doc, const std::string& source) {
  jf::require_format(doc, kSkillFormat, kSkillVersion, source);
  const auto at = [&](const std::string& f) { return source + ": " + f; };
  tasks::Skill s(dmp_from_json(jf::member(doc, "motion", source), at("motion")),
                 dmp_from_json(jf::member(doc, "sensory", source), at("sensory")),
                 phase_map_from_json(jf::member(doc, "phases", source), at("phases")));
  s.task = jf::text(jf::member(doc, "task", source), at("task"));
  s.scene = jf::text(jf::member(doc, "scene", source), at("scene"));
  s.object = jf::text(jf::member(doc, "object", source), at("object"));
  const Json& demos = jf::member(doc, "demonstrations", source);
  if (!demos.is_array()) throw InputError(at("demonstrations") + ": expected a list of file names");
  for (std::size_t i = 0; i < demos.size(); ++i) s.demonstrations.push_back(jf::text(demos[i], at("demonstrations[" + std::to_string(i) + "]")));
  s.layout = layout_from_json(jf::member(doc, "layout", source), at("layout"));
  const Json& al = jf::member(doc, "alignment", source);
  try {
    s.alignment = tasks::alignment_from_name(jf::text(jf::member(al, "method", at("alignment")), at("alignment.method")));
  } catch (const InputError& e) {
    throw InputError(at("alignment.method") + ": " + e.what());
  }
  if (s.alignment == tasks::Alignment::kVoting) {
    s.localizer = std::make_shared<const LocalizationModelFile>(
        localization_model_from_json(jf::member(al, "localization_model", at("alignment")), at("alignment.localization_model")));
  }
  const Json& ref = jf::member(al, "reference_pose", at("alignment"));
  s.reference_pose = {jf::finite_number(jf::member(ref, "x_m", at("alignment.reference_pose")), at("alignment.reference_pose.x_m")),
                      jf::finite_number(jf::member(ref, "y_m", at("alignment.reference_pose")), at("alignment.reference_pose.y_m")),
                      jf::finite_number(jf::member(ref, "theta_rad", at("alignment.reference_pose")), at("alignment.reference_pose.theta_rad"))};
  s.pca = pca_from_json(jf::member(doc, "pca", source), at("pca"));
  s.component_scale = jf::vector(jf::member(doc, "component_scale", source), at("component_scale"), s.sensory.dims());
  if ((s.component_scale.array() <= 0).any()) throw InputError(at("component_scale") + ": scales must be positive");
  if (s.pca.dims() != s.layout->total_cells()) {
    throw InputError(at("pca") + ": " + std::to_string(s.pca.dims()) + " cells, the layout has " + std::to_string(s.layout->total_cells()));
  }
  if (s.pca.count() < s.sensory.dims()) throw InputError(at("pca") + ": fewer components than the sensory DMP's dimensions");
  if (!dmp::shares_phase(s.motion, s.sensory)) throw InputError(at("sensory") + ": does not share the motion DMP's phase");
  if (s.phases.kernels() != s.motion.kernels()) throw InputError(at("phases") + ": kernel count differs from the motion DMP's");
  const Json& ps = jf::member(doc, "phase_summary", source);
  const Eigen::VectorXd bn = jf::vector(jf::member(ps, "boundaries_normalized", at("phase_summary")), at("phase_summary.boundaries_normalized"),
                                        s.phases.phases() + 1);
  s.phase_summary.boundaries_normalized.assign(bn.data(), bn.data() + bn.size());
  const Json& db = jf::member(ps, "demo_boundaries_s", at("phase_summary"));
  if (!db.is_array()) throw InputError(at("phase_summary.demo_boundaries_s") + ": expected a list");
  for (std::size_t i = 0; i < db.size(); ++i) {
    const Eigen::VectorXd b = jf::vector(db[i], at("phase_summary.demo_boundaries_s[" + std::to_string(i) + "]"), s.phases.phases() + 1);
    s.phase_summary.demo_boundaries_s.emplace_back(b.data(), b.data() + b.size());
  }
  const Eigen::VectorXd q = jf::vector(jf::member(doc, "hand_orientation_xyzw", source), at("hand_orientation_xyzw"), 4);
  if (std::abs(q.norm() - 1.0) > 1e-6) throw InputError(at("hand_orientation_xyzw") + ": not a unit quaternion (norm " + std::to_string(q.norm()) + ")");
  s.hand_orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
  const Json& fb = jf::member(doc, "feedback", source);
  const Json& theta = jf::member(fb, "theta", at("feedback"));
  if (!theta.is_null()) s.feedback_theta = jf::vector(theta, at("feedback.theta"), s.feedback_size());
  return s;
}

tasks::Skill parse_skill(const std::string& text, const std::string& source) {
  return skill_from_json(jf::parse(text, source), source);
}

void save_skill(const std::filesystem::path& path, const tasks::Skill& skill) {
  write_file_atomic(path, skill_to_json(skill).dump(1) + "\n");
}

tasks::Skill load_skill(const std::filesystem::path& path) { return parse_skill(read_file(path), path.string()); }

}  // namespace tactus::io
