#include "engine/io/dmp_json.hpp"

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/json_fields.hpp"

namespace tactus::io {

namespace jf = json_fields;
using Json = nlohmann::ordered_json;

namespace {

std::string field(const std::string& where, const std::string& key) { return where + "." + key; }

// Re-throws errors of the model constructors (sizes, ranges) with the value's location.
template <class F>
auto located(const std::string& where, F&& make) {
  try {
    return make();
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

}  // namespace

Json dmp_to_json(const dmp::Dmp& d) {
  Json j;
  j["dims"] = d.dims();
  j["kernels"] = d.kernels();
  j["alpha_z"] = d.canonical().alpha_z;
  j["alpha_x"] = d.gains().alpha_x;
  j["beta_x"] = d.gains().beta_x;
  j["demo_duration_s"] = d.demo_duration_s();
  j["start"] = jf::vector_json(d.demo_start());
  j["goal"] = jf::vector_json(d.demo_goal());
  Json scaling = Json::array();
  for (bool b : d.goal_scaling()) scaling.push_back(b);
  j["goal_scaling"] = scaling;
  j["kernel_centres"] = jf::vector_json(d.basis().centres());
  j["kernel_widths"] = jf::vector_json(d.basis().widths());
  j["weights"] = jf::matrix_json(d.weights().transpose());
  return j;
}

dmp::Dmp dmp_from_json(const Json& j, const std::string& where) {
  jf::require_object(j, where);
  const auto get = [&](const char* key) -> const Json& { return jf::member(j, key, where); };
  const Eigen::Index dims = jf::integer(get("dims"), 1, 100000, field(where, "dims"));
  const Eigen::Index m = jf::integer(get("kernels"), 1, 100000, field(where, "kernels"));
  dmp::CanonicalSystem canonical;
  canonical.alpha_z = jf::finite_number(get("alpha_z"), field(where, "alpha_z"));
  dmp::DmpGains gains;
  gains.alpha_x = jf::finite_number(get("alpha_x"), field(where, "alpha_x"));
  gains.beta_x = jf::finite_number(get("beta_x"), field(where, "beta_x"));
  const double duration = jf::finite_number(get("demo_duration_s"), field(where, "demo_duration_s"));
  Eigen::VectorXd start = jf::vector(get("start"), field(where, "start"), dims);
  Eigen::VectorXd goal = jf::vector(get("goal"), field(where, "goal"), dims);
  const Json& gs = get("goal_scaling");
  if (!gs.is_array() || static_cast<Eigen::Index>(gs.size()) != dims) {
    throw InputError(field(where, "goal_scaling") + ": expected a list of " + std::to_string(dims) +
                     " booleans");
  }
  std::vector<bool> scaling;
  for (std::size_t d = 0; d < gs.size(); ++d) {
    scaling.push_back(jf::boolean(gs[d], field(where, "goal_scaling") + "[" + std::to_string(d) + "]"));
  }
  Eigen::VectorXd centres = jf::vector(get("kernel_centres"), field(where, "kernel_centres"), m);
  Eigen::VectorXd widths = jf::vector(get("kernel_widths"), field(where, "kernel_widths"), m);
  Eigen::MatrixXd weights = jf::matrix(get("weights"), field(where, "weights"), dims, m).transpose();
  return located(where, [&] {
    return dmp::Dmp(canonical, gains, dmp::KernelBasis(std::move(centres), std::move(widths)),
                    std::move(weights), std::move(start), std::move(goal), std::move(scaling), duration);
  });
}

Json phase_map_to_json(const dmp::PhaseMap& map) {
  Json j;
  j["phases"] = map.phases();
  j["phase_of_kernel"] = map.phase_of_kernel();
  return j;
}

dmp::PhaseMap phase_map_from_json(const Json& j, const std::string& where) {
  const int phases = static_cast<int>(jf::integer(jf::member(j, "phases", where), 1, 100000, field(where, "phases")));
  const Json& list = jf::member(j, "phase_of_kernel", where);
  if (!list.is_array()) throw InputError(field(where, "phase_of_kernel") + ": expected a list of integers");
  std::vector<int> phase;
  for (std::size_t i = 0; i < list.size(); ++i) {
    phase.push_back(static_cast<int>(jf::integer(list[i], -1, phases - 1,
                                                 field(where, "phase_of_kernel") + "[" + std::to_string(i) + "]")));
  }
  return located(where, [&] { return dmp::PhaseMap(std::move(phase), phases); });
}

Json feedback_to_json(const dmp::FeedbackWeights& w) {
  Json j;
  j["kernels"] = w.kernels();
  j["sensed_dims"] = w.sensed_dims();
  j["motion_dims"] = w.motion_dims();
  Json per_motion = Json::array();
  for (Eigen::Index d = 0; d < w.motion_dims(); ++d) {
    per_motion.push_back(jf::matrix_json(w.matrix().middleCols(d * w.sensed_dims(), w.sensed_dims()).transpose()));
  }
  j["w_hat"] = per_motion;
  return j;
}

dmp::FeedbackWeights feedback_from_json(const Json& j, const std::string& where) {
  const Eigen::Index m = jf::integer(jf::member(j, "kernels", where), 1, 100000, field(where, "kernels"));
  const Eigen::Index n = jf::integer(jf::member(j, "sensed_dims", where), 1, 100000, field(where, "sensed_dims"));
  const Eigen::Index dims = jf::integer(jf::member(j, "motion_dims", where), 1, 100000, field(where, "motion_dims"));
  const Json& list = jf::member(j, "w_hat", where);
  if (!list.is_array() || static_cast<Eigen::Index>(list.size()) != dims) {
    throw InputError(field(where, "w_hat") + ": expected " + std::to_string(dims) +
                     " entries (one per motion dimension), each a list of " + std::to_string(n) +
                     " lists of " + std::to_string(m) + " numbers");
  }
  // Read (and size-check) every block before allocating the whole: the declared sizes alone could
  // ask for terabytes.
  std::vector<Eigen::MatrixXd> blocks;
  for (Eigen::Index d = 0; d < dims; ++d) {
    blocks.push_back(
        jf::matrix(list[static_cast<std::size_t>(d)], field(where, "w_hat") + "[" + std::to_string(d) + "]", n, m));
  }
  Eigen::MatrixXd w_hat(m, n * dims);
  for (Eigen::Index d = 0; d < dims; ++d) w_hat.middleCols(d * n, n) = blocks[static_cast<std::size_t>(d)].transpose();
  return located(where, [&] { return dmp::FeedbackWeights(std::move(w_hat), n, dims); });
}

Json dmp_model_to_json(const DmpModel& model) {
  Json doc;
  doc["format"] = kDmpModelFormat;
  doc["version"] = kDmpModelVersion;
  doc["time_column"] = "t";
  doc["columns"] = model.columns;
  doc["dmp"] = dmp_to_json(model.dmp);
  return doc;
}

DmpModel dmp_model_from_json(const Json& doc, const std::string& source) {
  jf::require_format(doc, kDmpModelFormat, kDmpModelVersion, source);
  const Json& cols = jf::member(doc, "columns", source);
  if (!cols.is_array()) throw InputError(source + ": columns: expected a list of names");
  std::vector<std::string> columns;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    columns.push_back(jf::text(cols[i], source + ": columns[" + std::to_string(i) + "]"));
  }
  dmp::Dmp d = dmp_from_json(jf::member(doc, "dmp", source), source + ": dmp");
  if (static_cast<Eigen::Index>(columns.size()) != d.dims()) {
    throw InputError(source + ": columns: " + std::to_string(columns.size()) + " names for a DMP of " +
                     std::to_string(d.dims()) + " dimensions");
  }
  return DmpModel{std::move(columns), std::move(d)};
}

void save_dmp_model(const std::filesystem::path& path, const DmpModel& model) {
  write_file_atomic(path, dmp_model_to_json(model).dump(2) + "\n");
}

DmpModel load_dmp_model(const std::filesystem::path& path) {
  const std::string source = path.string();
  return dmp_model_from_json(jf::parse(read_file(path), source), source);
}

}  // namespace tactus::io
