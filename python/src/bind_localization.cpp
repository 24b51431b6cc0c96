// tactus.localization: cross-validation, fit and inference of in-hand localization, returning what
// `tactus-headless localize / localize fit / localize infer --json` print (engine/report builds
// that JSON for both). The options are the CLI's, with the same defaults and ranges.
#include <pybind11/stl.h>

#include <algorithm>
#include <limits>
#include <optional>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "bindings.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/report/localization_report.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus::python {

namespace {

namespace loc = localization;
using Json = nlohmann::ordered_json;

py::object to_python(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

std::string choice(const std::string& where, const std::string& name, const std::string& v,
                   const std::vector<std::string>& allowed) {
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
  value_error(where + ": " + name + ": '" + v + "' is not allowed; choose one of " + list);
}

// The method options of `localize` (headless/cmd_localize.cpp, method_options()), keyword names
// without the dashes. Unset: the command's default (some depend on the method).
struct MethodOptions {
  double threshold_kpa = 2.0;
  std::string frames = "last";
  bool explore = false;
  std::optional<int> neighbors;
  std::optional<double> bandwidth_cm, bandwidth_deg;
  std::optional<std::string> relative_pose;
  std::optional<int> grid_rotations, mean_shift_starts;
  std::string angle_prior = "training";
  double angle_margin_deg = 20.0, angle_gap_deg = 120.0;
  std::optional<std::string> icp_init;
  std::optional<int> icp_starts;
  std::optional<double> icp_weight;
  std::optional<int> icp_iterations, codebook, particles;
  int calibration_folds = 5, calibration_trials = 20;
  std::optional<std::string> fuse_phases;
};

MethodOptions options_from(const py::kwargs& kw, const std::string& where) {
  MethodOptions o;
  for (const auto& [key, value] : kw) {
    const auto k = key.cast<std::string>();
    try {
    if (k == "threshold_kpa") o.threshold_kpa = value.cast<double>();
    else if (k == "frames") o.frames = value.cast<std::string>();
    else if (k == "explore") o.explore = value.cast<bool>();
    else if (k == "neighbors") o.neighbors = value.cast<int>();
    else if (k == "bandwidth_cm") o.bandwidth_cm = value.cast<double>();
    else if (k == "bandwidth_deg") o.bandwidth_deg = value.cast<double>();
    else if (k == "relative_pose") o.relative_pose = value.cast<std::string>();
    else if (k == "grid_rotations") o.grid_rotations = value.cast<int>();
    else if (k == "mean_shift_starts") o.mean_shift_starts = value.cast<int>();
    else if (k == "angle_prior") o.angle_prior = value.cast<std::string>();
    else if (k == "angle_margin_deg") o.angle_margin_deg = value.cast<double>();
    else if (k == "angle_gap_deg") o.angle_gap_deg = value.cast<double>();
    else if (k == "icp_init") o.icp_init = value.cast<std::string>();
    else if (k == "icp_starts") o.icp_starts = value.cast<int>();
    else if (k == "icp_weight") o.icp_weight = value.cast<double>();
    else if (k == "icp_iterations") o.icp_iterations = value.cast<int>();
    else if (k == "codebook") o.codebook = value.cast<int>();
    else if (k == "particles") o.particles = value.cast<int>();
    else if (k == "calibration_folds") o.calibration_folds = value.cast<int>();
    else if (k == "calibration_trials") o.calibration_trials = value.cast<int>();
    else if (k == "fuse_phases") o.fuse_phases = value.cast<std::string>();
    else {
      throw py::type_error(where + ": unknown option '" + k +
                           "' (allowed: threshold_kpa, frames, explore, neighbors, bandwidth_cm, bandwidth_deg, relative_pose, "
                           "grid_rotations, mean_shift_starts, angle_prior, angle_margin_deg, angle_gap_deg, icp_init, "
                           "icp_starts, icp_weight, icp_iterations, codebook, particles, calibration_folds, calibration_trials, "
                           "fuse_phases)");
    }
    } catch (const py::cast_error&) {
      throw py::type_error(where + ": " + k + ": wrong type " + std::string(py::str(py::type::of(value).attr("__name__"))));
    }
  }
  return o;
}

// The CLI's setup_from(), on keyword options: same defaults, ranges and cross-checks.
tasks::LocalizationSetup setup_from(const MethodOptions& o, loc::Method method, std::uint64_t seed, const std::string& where) {
  using M = loc::Method;
  const auto only = [&](bool given, const char* name, std::initializer_list<M> methods, const char* names) {
    if (given && std::find(methods.begin(), methods.end(), method) == methods.end()) {
      value_error(where + ": " + name + " applies to " + names + " only, not to method " + loc::method_name(method));
    }
  };
  only(o.neighbors.has_value(), "neighbors", {M::kVoting}, "voting");
  only(o.relative_pose.has_value(), "relative_pose", {M::kVoting}, "voting");
  only(o.grid_rotations.has_value(), "grid_rotations", {M::kVoting}, "voting");
  only(o.bandwidth_cm.has_value(), "bandwidth_cm", {M::kVoting, M::kPhor}, "voting and phor");
  only(o.bandwidth_deg.has_value(), "bandwidth_deg", {M::kVoting, M::kPhor}, "voting and phor");
  only(o.mean_shift_starts.has_value(), "mean_shift_starts", {M::kVoting, M::kPhor}, "voting and phor");
  only(o.icp_init.has_value(), "icp_init", {M::kIcp}, "icp");
  only(o.icp_starts.has_value(), "icp_starts", {M::kIcp}, "icp");
  only(o.icp_weight.has_value(), "icp_weight", {M::kIcp}, "icp");
  only(o.icp_iterations.has_value(), "icp_iterations", {M::kIcp}, "icp");
  only(o.codebook.has_value(), "codebook", {M::kPhor}, "phor");
  only(o.particles.has_value(), "particles", {M::kPhor}, "phor");

  tasks::LocalizationSetup s;
  s.method = method;
  s.seed = seed;
  s.features.threshold_kpa = checked_number(where, "threshold_kpa", o.threshold_kpa, 0.0, 1000.0);
  s.frames = io::frame_choice_from_name(choice(where, "frames", o.frames, {"last", "mean", "fuse"}));
  s.explore = o.explore;
  s.calibration_folds = static_cast<int>(checked_integer(where, "calibration_folds", o.calibration_folds, 0, 100));
  s.calibration_trials = static_cast<int>(checked_integer(where, "calibration_trials", o.calibration_trials, 1, 100000));
  if (o.fuse_phases) {
    if (s.frames != io::FrameChoice::kFuse) value_error(where + ": fuse_phases needs frames='fuse'");
    s.fuse_phases.clear();
    std::size_t start = 0;
    const std::string& list = *o.fuse_phases;
    while (start <= list.size()) {
      const std::size_t end = std::min(list.find(',', start), list.size());
      const std::string name = list.substr(start, end - start);
      try {
        s.fuse_phases.push_back(io::frame_phase_from_name(name));
      } catch (const InputError& e) {
        value_error(where + ": fuse_phases: " + e.what());
      }
      start = end + 1;
    }
  }
  auto& v = s.params.voting;
  v.neighbors = static_cast<int>(checked_integer(where, "neighbors", o.neighbors.value_or(5), 1, 1000));
  v.use_patch_orientation = choice(where, "relative_pose", o.relative_pose.value_or("patch"), {"patch", "hand"}) == "patch";
  v.grid_rotations = static_cast<int>(checked_integer(where, "grid_rotations", o.grid_rotations.value_or(v.use_patch_orientation ? 4 : 1), 1, 4));
  if (v.grid_rotations == 3) value_error(where + ": grid_rotations: '3' is not allowed; choose 1|2|4");
  if (v.grid_rotations > 1 && !v.use_patch_orientation) {
    value_error(where + ": grid_rotations " + std::to_string(v.grid_rotations) +
                " needs relative_pose='patch' (turned patches keep their pose only in the patch's frame)");
  }
  auto& p = s.params.phor;
  const bool voting = method == M::kVoting;
  const double h_cm = checked_number(where, "bandwidth_cm", o.bandwidth_cm.value_or(voting ? 2.0 : 1.0), 0.01, 100.0);
  const double h_deg = checked_number(where, "bandwidth_deg", o.bandwidth_deg.value_or(voting ? 20.0 : 15.0), 0.1, 180.0);
  v.bandwidth = {h_cm / 100.0, deg_to_rad(h_deg)};
  p.bandwidth = v.bandwidth;
  const int starts = static_cast<int>(checked_integer(where, "mean_shift_starts", o.mean_shift_starts.value_or(64), 0, 1000000));
  v.mean_shift.max_starts = starts;
  p.mean_shift.max_starts = starts;
  p.codebook_size = static_cast<int>(checked_integer(where, "codebook", o.codebook.value_or(32), 1, 10000));
  p.particles = static_cast<int>(checked_integer(where, "particles", o.particles.value_or(1000), 10, 100000));
  loc::AnglePriorParams prior;
  prior.from_training = choice(where, "angle_prior", o.angle_prior, {"training", "any"}) == "training";
  prior.margin_rad = deg_to_rad(checked_number(where, "angle_margin_deg", o.angle_margin_deg, 0.0, 180.0));
  prior.fill_gap_rad = deg_to_rad(checked_number(where, "angle_gap_deg", o.angle_gap_deg, 0.0, 360.0));
  v.prior = prior;
  p.prior = prior;
  s.params.icp.prior = prior;
  auto& i = s.params.icp;
  i.init = loc::icp_init_from_name(choice(where, "icp_init", o.icp_init.value_or("multistart"), {"identity", "centroid", "multistart"}));
  i.starts = static_cast<int>(checked_integer(where, "icp_starts", o.icp_starts.value_or(12), 1, 360));
  i.appearance_weight_cm_per_kpa = checked_number(where, "icp_weight", o.icp_weight.value_or(0.001), 0.0, 1000.0);
  i.max_iterations = static_cast<int>(checked_integer(where, "icp_iterations", o.icp_iterations.value_or(50), 1, 10000));
  return s;
}

loc::Method method_arg(const std::string& where, const std::string& method) {
  return loc::method_from_name(choice(where, "method", method, {"voting", "icp", "phor"}));
}

std::uint64_t seed_arg(const std::string& where, long long seed) {
  return static_cast<std::uint64_t>(checked_integer(where, "seed", seed, 0, std::numeric_limits<long long>::max()));
}

}  // namespace

void bind_localization(py::module_& m) {
  py::module_ l = m.def_submodule("localization", "In-hand localization (algorithms/localization, engine/tasks).");
  l.def(
      "cross_validate",
      [](const std::string& data, const std::string& method, const std::string& cv, std::optional<int> group_size,
         int modes, long long seed, const py::kwargs& kw) {
        const std::string where = "tactus.localization.cross_validate";
        const auto mth = method_arg(where, method);
        const std::string cv_name = choice(where, "cv", cv, {"loo", "l10o"});
        const auto setup = setup_from(options_from(kw, where), mth, seed_arg(where, seed), where);
        if (cv_name == "loo" && group_size) {
          value_error(where + ": group_size applies to cv='l10o' only (leave-one-out holds out one grasp)");
        }
        const int gs = static_cast<int>(checked_integer(where, "group_size", group_size.value_or(10), 1, 100000000));
        const int max_modes = static_cast<int>(checked_integer(where, "modes", modes, 0, 1000));
        Json j;
        {
          py::gil_scoped_release release;
          const io::GraspDataset d = io::read_grasp_dataset(data);
          const auto kind = cv_name == "loo" ? tasks::CrossValidation::kLeaveOneOut : tasks::CrossValidation::kLeaveGroupOut;
          const auto ev = tasks::evaluate_localization(d, setup, kind, gs);
          j = report::localization_evaluation_json(data, d, setup, ev, cv_name, max_modes);
        }
        return to_python(j);
      },
      py::arg("data"), py::arg("method"), py::arg("cv") = "loo", py::arg("group_size") = py::none(), py::arg("modes") = 3,
      py::arg("seed") = 0,
      "Cross-validates a method on a grasp dataset file, as `localize --data FILE --method M --cv loo|l10o`;\n"
      "returns the dict it prints with --json. Method options as keywords (threshold_kpa, frames, neighbors,\n"
      "bandwidth_cm, bandwidth_deg, relative_pose, grid_rotations, mean_shift_starts, angle_prior,\n"
      "angle_margin_deg, angle_gap_deg, icp_init, icp_starts, icp_weight, icp_iterations, codebook, particles).");
  l.def(
      "fit",
      [](const std::string& data, const std::string& method, const std::string& out, long long seed, const py::kwargs& kw) {
        const std::string where = "tactus.localization.fit";
        const auto setup = setup_from(options_from(kw, where), method_arg(where, method), seed_arg(where, seed), where);
        Json j;
        {
          py::gil_scoped_release release;
          const io::GraspDataset d = io::read_grasp_dataset(data);
          j = report::fit_localization_model(data, d, setup, out);
        }
        return to_python(j);
      },
      py::arg("data"), py::arg("method"), py::arg("out"), py::arg("seed") = 0,
      "Fits a model on every grasp of a dataset file and writes it to `out`, as `localize fit` (same bytes);\n"
      "returns what it prints with --json. Method options as for cross_validate.");
  l.def(
      "infer",
      [](const std::string& model, const std::string& data, int modes, long long seed, bool explore) {
        const std::string where = "tactus.localization.infer";
        const int max_modes = static_cast<int>(checked_integer(where, "modes", modes, 0, 1000));
        const std::uint64_t s = seed_arg(where, seed);
        Json j;
        {
          py::gil_scoped_release release;
          const io::LocalizationModelFile file = io::read_localization_model(model);
          const io::GraspDataset d = io::read_grasp_dataset(data);
          if (d.object != file.object) {
            throw InputError(data + ": the grasps are of '" + d.object + "' but " + model + " was fit on '" + file.object + "'");
          }
          j = report::infer_localization(model, file, data, d, max_modes, s, explore);
        }
        return to_python(j);
      },
      py::arg("model"), py::arg("data"), py::arg("modes") = 3, py::arg("seed") = 0, py::arg("explore") = false,
      "Localizes every grasp of a dataset file with a saved model, as `localize infer` (explore: as --explore);\n"
      "returns what it prints.");
}

}  // namespace tactus::python
