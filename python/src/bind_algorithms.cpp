// tactus.dmp and tactus.reps: the learning core (algorithms/dmp, algorithms/learning) and the file
// writers of `tactus-headless dmp ...` / `reps ...`, so files written from Python are the CLI's bytes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <limits>
#include <optional>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/dmp/coupled_dmp.hpp"
#include "algorithms/dmp/dmp_fit.hpp"
#include "algorithms/dmp/dmp_rollout.hpp"
#include "algorithms/learning/reps.hpp"
#include "bindings.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/dmp_csv.hpp"
#include "engine/io/dmp_json.hpp"
#include "engine/io/policy_json.hpp"
#include "engine/io/reps_csv.hpp"

namespace tactus::python {

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A 2-D float array (rows, cols) from any array-like; TypeError/ValueError naming `what` otherwise.
Eigen::MatrixXd matrix_arg(const py::handle& obj, const std::string& what, Eigen::Index cols = -1) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::type_error(what + ": expected a 2-D array of numbers");
  if (a.ndim() != 2) value_error(what + ": expected a 2-D array (rows, columns), got " + std::to_string(a.ndim()) + " dimensions");
  if (cols >= 0 && a.shape(1) != cols) {
    value_error(what + ": expected " + std::to_string(cols) + " columns, got " + std::to_string(a.shape(1)));
  }
  Eigen::MatrixXd m = Eigen::Map<const RowMatrix>(a.data(), a.shape(0), a.shape(1));
  return m;
}

Eigen::VectorXd vector_arg(const py::handle& obj, const std::string& what, Eigen::Index size = -1) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::type_error(what + ": expected a 1-D array of numbers");
  if (a.ndim() != 1) value_error(what + ": expected a 1-D array, got " + std::to_string(a.ndim()) + " dimensions");
  if (size >= 0 && a.shape(0) != size) {
    value_error(what + ": " + std::to_string(a.shape(0)) + " values; the model has " + std::to_string(size) + " dimensions");
  }
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

py::dict trajectory_dict(const dmp::Trajectory& tr) {
  py::dict d;
  d["t"] = tr.times_s;
  d["phase"] = tr.phase;
  d["positions"] = tr.positions;
  d["velocities"] = tr.velocities;
  d["accelerations"] = tr.accelerations;
  return d;
}

dmp::Trajectory trajectory_from(const py::dict& d) {
  for (const char* k : {"t", "phase", "positions", "velocities", "accelerations"}) {
    if (!d.contains(k)) value_error(std::string("trajectory: missing '") + k + "' (a dict from Dmp.rollout)");
  }
  dmp::Trajectory tr;
  tr.times_s = vector_arg(d["t"], "trajectory['t']");
  tr.phase = vector_arg(d["phase"], "trajectory['phase']", tr.times_s.size());
  tr.positions = matrix_arg(d["positions"], "trajectory['positions']");
  tr.velocities = matrix_arg(d["velocities"], "trajectory['velocities']", tr.positions.cols());
  tr.accelerations = matrix_arg(d["accelerations"], "trajectory['accelerations']", tr.positions.cols());
  if (tr.positions.rows() != tr.times_s.size() || tr.velocities.rows() != tr.times_s.size() ||
      tr.accelerations.rows() != tr.times_s.size()) {
    value_error("trajectory: positions, velocities and accelerations need one row per time");
  }
  return tr;
}

// The `dmp rollout` command's checks and call (headless/cmd_dmp.cpp), with Python names.
dmp::Trajectory rollout_like_cli(const dmp::Dmp& d, const std::optional<Eigen::VectorXd>& start_in,
                                 const std::optional<Eigen::VectorXd>& goal_in, std::optional<double> tau_in, double dt,
                                 std::optional<double> duration_in) {
  const std::string where = "tactus.dmp.Dmp.rollout";
  const Eigen::VectorXd start = start_in ? vector_arg(py::cast(*start_in), where + ": start", d.dims()) : d.demo_start();
  const Eigen::VectorXd goal = goal_in ? vector_arg(py::cast(*goal_in), where + ": goal", d.dims()) : d.demo_goal();
  const double tau = checked_number(where, "tau", tau_in.value_or(d.demo_tau()), 1e-6, 1e6);
  checked_number(where, "dt", dt, 1e-6, 1.0);
  const double duration = checked_number(where, "duration", duration_in.value_or(1.0 / tau), 0.0, 86400.0);
  if (dt > dmp::max_stable_step_s(d.gains(), tau)) {
    value_error(where + ": dt: " + io::format_number(dt) + " s is too large for tau " + io::format_number(tau) +
                "; allowed: at most " + io::format_number(dmp::max_stable_step_s(d.gains(), tau)) +
                " s (1/(tau alpha_x)), or the spring-damper becomes unstable");
  }
  if (duration / dt > 1e7) value_error(where + ": duration / dt gives more than 10^7 rows; use a larger step");
  py::gil_scoped_release release;
  return dmp::rollout(d, d.execution(start, goal, tau), dt, duration);
}

// tactus.dmp.CoupledDmp: a motion DMP, a sensory DMP (the desired sensation on the same phase) and
// the feedback coupling, stepped one control step at a time with the sensed values.
struct PyCoupled {
  dmp::CoupledDmp dmp;
  std::optional<dmp::CoupledDmpState> state;
};

py::dict coupled_state_dict(const dmp::CoupledDmpState& s) {
  py::dict d;
  d["t"] = s.t_s;
  d["phase"] = s.z;
  d["position"] = s.position;
  d["velocity"] = s.velocity;
  d["acceleration"] = s.acceleration;
  d["feedback_forcing"] = s.feedback_forcing;
  d["desired_sensation"] = s.desired_sensation;
  d["desired_sensation_rate"] = s.desired_sensation_rate;
  return d;
}

py::dict reps_update_dict(const learning::RepsUpdate& u) {
  py::dict out;
  out["eta"] = u.eta;
  out["kl"] = u.kl;
  out["mean"] = u.mean;
  out["cov"] = u.cov;
  out["bound_active"] = u.bound_active;
  out["dual"] = u.dual;
  out["effective_samples"] = u.effective_samples;
  out["floored_eigenvalues"] = u.floored_eigenvalues;
  out["weights"] = u.weights;
  out["iterations"] = u.iterations;
  return out;
}

}  // namespace

void bind_algorithms(py::module_& m) {
  // ---------------------------------------------------------------- dmp
  py::module_ dmpm = m.def_submodule("dmp", "Dynamic movement primitives (algorithms/dmp).");
  py::class_<dmp::Dmp>(dmpm, "Dmp", "A fitted DMP (one transformation system per dimension, shared phase).")
      .def_property_readonly("dims", &dmp::Dmp::dims)
      .def_property_readonly("kernels", &dmp::Dmp::kernels)
      .def_property_readonly("weights", [](const dmp::Dmp& d) { return Eigen::MatrixXd(d.weights()); }, "kernels x dims (a copy)")
      .def_property_readonly("demo_start", [](const dmp::Dmp& d) { return Eigen::VectorXd(d.demo_start()); })
      .def_property_readonly("demo_goal", [](const dmp::Dmp& d) { return Eigen::VectorXd(d.demo_goal()); })
      .def_property_readonly("demo_duration_s", &dmp::Dmp::demo_duration_s)
      .def_property_readonly("demo_tau", &dmp::Dmp::demo_tau)
      .def_property_readonly("goal_scaling", &dmp::Dmp::goal_scaling)
      .def_property_readonly("max_stable_dt_s",
                             [](const dmp::Dmp& d) { return dmp::max_stable_step_s(d.gains(), d.demo_tau()); })
      .def(
          "rollout",
          [](const dmp::Dmp& d, const std::optional<Eigen::VectorXd>& start, const std::optional<Eigen::VectorXd>& goal,
             std::optional<double> tau, double dt, std::optional<double> duration) {
            return trajectory_dict(rollout_like_cli(d, start, goal, tau, dt, duration));
          },
          py::arg("start") = py::none(), py::arg("goal") = py::none(),
           py::arg("tau") = py::none(), py::arg("dt") = 0.002, py::arg("duration") = py::none(),
           "Runs the DMP with a fixed step as `tactus-headless dmp rollout` does (same checks and\n"
           "integration): returns a dict of new arrays t (n,), phase (n,), positions, velocities,\n"
           "accelerations (n, dims). Defaults: the demonstrated start, goal and tau; duration 1/tau.")
      .def("to_json", [](const dmp::Dmp& d) { return io::dmp_to_json(d).dump(); }, "the Dmp object of the file formats")
      .def_static(
          "from_json", [](const std::string& text) { return io::dmp_from_json(nlohmann::ordered_json::parse(text), "Dmp"); },
          py::arg("text"));

  py::class_<PyCoupled>(dmpm, "CoupledDmp",
                        "A motion DMP coupled to a sensory DMP (the desired sensation on the same phase) through\n"
                        "phase-wise feedback weights, as a skill runs it: forcing f_m += sum_j w(z) (y_j - y_bar_j).")
      .def(py::init([](const dmp::Dmp& motion, const dmp::Dmp& sensory) {
             if (motion.kernels() != sensory.kernels()) {
               value_error("tactus.dmp.CoupledDmp: the motion DMP has " + std::to_string(motion.kernels()) +
                           " kernels, the sensory DMP " + std::to_string(sensory.kernels()) + "; they share one phase and basis");
             }
             return PyCoupled{dmp::CoupledDmp(motion, sensory, dmp::FeedbackWeights(motion.kernels(), sensory.dims(), motion.dims())),
                              std::nullopt};
           }),
           py::arg("motion"), py::arg("sensory"), "Zero feedback until set_phase_weights.")
      .def_property_readonly("motion_dims", [](const PyCoupled& c) { return c.dmp.motion_dims(); })
      .def_property_readonly("sensed_dims", [](const PyCoupled& c) { return c.dmp.sensed_dims(); })
      .def(
          "set_phase_weights",
          [](PyCoupled& c, const py::object& theta, const std::vector<int>& phase_of_kernel, int phases) {
            const std::string where = "tactus.dmp.CoupledDmp.set_phase_weights";
            checked_integer(where, "phases", phases, 1, 1000);
            if (static_cast<Eigen::Index>(phase_of_kernel.size()) != c.dmp.motion().kernels()) {
              value_error(where + ": phase_of_kernel: " + std::to_string(phase_of_kernel.size()) + " entries; the DMPs have " +
                          std::to_string(c.dmp.motion().kernels()) + " kernels");
            }
            for (int p : phase_of_kernel) {
              if (p < -1 || p >= phases) value_error(where + ": phase_of_kernel: " + std::to_string(p) + " is not -1 .. phases - 1");
            }
            const Eigen::Index n = dmp::FeedbackWeights::phase_weight_count(c.dmp.sensed_dims(), c.dmp.motion_dims(), phases);
            c.dmp.set_phase_weights(vector_arg(theta, where + ": theta", n), dmp::PhaseMap(phase_of_kernel, phases));
          },
          py::arg("theta"), py::arg("phase_of_kernel"), py::arg("phases"),
          "Feedback weights per (motion dim, sensed dim, phase), index (m * sensed_dims + j) * phases + s, on\n"
          "the kernels of each phase (phase_of_kernel[i]: the phase of kernel i, -1 for none).")
      .def(
          "start",
          [](PyCoupled& c, double dt, std::optional<Eigen::VectorXd> start, std::optional<Eigen::VectorXd> goal,
             std::optional<double> tau) {
            const std::string where = "tactus.dmp.CoupledDmp.start";
            const dmp::Dmp& m = c.dmp.motion();
            const Eigen::VectorXd s0 = start ? vector_arg(py::cast(*start), where + ": start", m.dims()) : m.demo_start();
            const Eigen::VectorXd g = goal ? vector_arg(py::cast(*goal), where + ": goal", m.dims()) : m.demo_goal();
            const double t = checked_number(where, "tau", tau.value_or(m.demo_tau()), 1e-6, 1e6);
            checked_number(where, "dt", dt, 1e-6, 1.0);
            if (dt > dmp::max_stable_step_s(m.gains(), t)) {
              value_error(where + ": dt: " + io::format_number(dt) + " s is too large for tau " + io::format_number(t) +
                          "; allowed: at most " + io::format_number(dmp::max_stable_step_s(m.gains(), t)) + " s");
            }
            c.state = c.dmp.start(m.execution(s0, g, t), dt);
            return coupled_state_dict(*c.state);
          },
          py::arg("dt"), py::arg("start") = py::none(), py::arg("goal") = py::none(), py::arg("tau") = py::none(),
          "Starts a run (motion from start to goal at tau; the sensory DMP as demonstrated): the first state.")
      .def(
          "step",
          [](PyCoupled& c, const py::object& sensed) {
            if (!c.state) value_error("tactus.dmp.CoupledDmp.step: call start() first");
            c.dmp.step(vector_arg(sensed, "tactus.dmp.CoupledDmp.step: sensed", c.dmp.sensed_dims()), *c.state);
            return coupled_state_dict(*c.state);
          },
          py::arg("sensed"), "One control step with the sensed values (sensed_dims,): the new state (a dict of new arrays).");

  dmpm.def(
      "fit",
      [](const py::list& demos, int kernels, double ridge) {
        checked_integer("tactus.dmp.fit", "kernels", kernels, 1, 1000);
        checked_number("tactus.dmp.fit", "ridge", ridge, 0.0, 1.0);
        if (demos.empty()) value_error("tactus.dmp.fit: demos: give at least one demonstration");
        std::vector<dmp::Demonstration> ds;
        for (std::size_t i = 0; i < demos.size(); ++i) {
          const std::string what = "tactus.dmp.fit: demos[" + std::to_string(i) + "]";
          dmp::Demonstration d;
          d.name = "demo " + std::to_string(i);
          const py::handle item = demos[i];
          if (py::isinstance<py::tuple>(item) && py::len(item) == 2) {
            const auto t = item.cast<py::tuple>();
            d.times_s = vector_arg(t[0], what + "[0] (times)");
            d.positions = matrix_arg(t[1], what + "[1] (positions)");
          } else {
            const Eigen::MatrixXd a = matrix_arg(item, what + " (columns t, dims...)");
            if (a.cols() < 2) value_error(what + ": needs a time column and at least one dimension");
            d.times_s = a.col(0);
            d.positions = a.rightCols(a.cols() - 1);
          }
          if (d.positions.rows() != d.times_s.size()) {
            value_error(what + ": " + std::to_string(d.times_s.size()) + " times but " +
                        std::to_string(d.positions.rows()) + " rows of positions");
          }
          if (!ds.empty() && d.dims() != ds.front().dims()) {
            value_error(what + ": " + std::to_string(d.dims()) + " dimensions, demos[0] has " + std::to_string(ds.front().dims()));
          }
          d.validate();
          ds.push_back(std::move(d));
        }
        dmp::DmpFitOptions options;
        options.kernels = kernels;
        options.ridge = ridge;
        py::gil_scoped_release release;
        return dmp::fit_dmp(ds, options);
      },
      py::arg("demos"), py::arg("kernels") = 50, py::arg("ridge") = 1e-8,
      "Fits a DMP to demonstrations, as `dmp fit`: each is an (n, 1 + dims) array whose first column is t\n"
      "(the CSV layout) or a tuple (t (n,), positions (n, dims)).");
  dmpm.def(
      "read_demo_csv",
      [](const std::filesystem::path& path) {
        io::DemoCsv csv = io::read_demo_csv(path);
        return py::make_tuple(csv.columns, csv.demo.times_s, csv.demo.positions);
      },
      py::arg("path"), "A demonstration CSV (t, dims...) as (columns, t, positions), checked as `dmp fit` does.");
  dmpm.def(
      "load_model",
      [](const std::filesystem::path& path) {
        io::DmpModel model = io::load_dmp_model(path);
        return py::make_tuple(model.columns, model.dmp);
      },
      py::arg("path"), "A model file of `dmp fit` (tactus.dmp-model) as (columns, Dmp).");
  dmpm.def(
      "save_model",
      [](const std::filesystem::path& path, const dmp::Dmp& d, const std::vector<std::string>& columns) {
        if (static_cast<Eigen::Index>(columns.size()) != d.dims()) {
          value_error("tactus.dmp.save_model: columns: " + std::to_string(columns.size()) + " names; the DMP has " +
                      std::to_string(d.dims()) + " dimensions");
        }
        io::save_dmp_model(path, io::DmpModel{columns, d});
      },
      py::arg("path"), py::arg("dmp"), py::arg("columns"), "Writes a tactus.dmp-model file (atomically), as `dmp fit --out`.");
  dmpm.def(
      "write_trajectory_csv",
      [](const std::filesystem::path& path, const std::vector<std::string>& columns, const py::dict& trajectory, bool derivatives) {
        const dmp::Trajectory tr = trajectory_from(trajectory);
        if (static_cast<Eigen::Index>(columns.size()) != tr.positions.cols()) {
          value_error("tactus.dmp.write_trajectory_csv: columns: " + std::to_string(columns.size()) +
                      " names for " + std::to_string(tr.positions.cols()) + " dimensions");
        }
        io::write_trajectory_csv(path, columns, tr, derivatives);
      },
      py::arg("path"), py::arg("columns"), py::arg("trajectory"), py::arg("derivatives") = false,
      "Writes a rollout as `dmp rollout --out` does (same bytes; atomically).");

  // ---------------------------------------------------------------- reps
  py::module_ repsm = m.def_submodule("reps", "Episodic relative entropy policy search (algorithms/learning).");
  py::class_<learning::GaussianPolicy>(repsm, "GaussianPolicy", "A Gaussian search distribution over episode parameters.")
      .def(py::init([](const py::object& mean, const py::object& cov) {
             const Eigen::VectorXd mu = vector_arg(mean, "tactus.reps.GaussianPolicy: mean");
             const Eigen::MatrixXd c = matrix_arg(cov, "tactus.reps.GaussianPolicy: cov", mu.size());
             if (c.rows() != mu.size()) value_error("tactus.reps.GaussianPolicy: cov must be dims x dims");
             return learning::GaussianPolicy(mu, c);
           }),
           py::arg("mean"), py::arg("cov"))
      .def_static(
          "isotropic",
          [](const py::object& mean, double sigma) {
            checked_number("tactus.reps.GaussianPolicy.isotropic", "sigma", sigma, 1e-12, 1e12);
            return learning::GaussianPolicy::isotropic(vector_arg(mean, "tactus.reps.GaussianPolicy.isotropic: mean"), sigma);
          },
          py::arg("mean"), py::arg("sigma"))
      .def_property_readonly("mean", [](const learning::GaussianPolicy& p) { return Eigen::VectorXd(p.mean()); })
      .def_property_readonly("cov", [](const learning::GaussianPolicy& p) { return Eigen::MatrixXd(p.cov()); })
      .def_property_readonly("dims", &learning::GaussianPolicy::dims)
      .def(
          "sample",
          [](const learning::GaussianPolicy& p, long long count, long long seed) {
            checked_integer("tactus.reps.GaussianPolicy.sample", "count", count, 1, 1000000);
            checked_integer("tactus.reps.GaussianPolicy.sample", "seed", seed, 0, std::numeric_limits<long long>::max());
            Rng rng(static_cast<std::uint64_t>(seed));
            return p.sample(static_cast<Eigen::Index>(count), rng);
          },
          py::arg("count"), py::arg("seed") = 0,
          "count x dims draws (a new array); the same draws as `reps sample --count N --seed S`.")
      .def("log_density", [](const learning::GaussianPolicy& p, const py::object& theta) {
        return p.log_density(vector_arg(theta, "tactus.reps.GaussianPolicy.log_density: theta", p.dims()));
      });

  repsm.def(
      "update",
      [](const py::object& thetas, const py::object& rewards, double epsilon, double cov_floor_rel, double cov_floor_abs) {
        learning::RepsOptions options;
        options.epsilon = checked_number("tactus.reps.update", "epsilon", epsilon, 1e-9, 50.0);
        options.cov_floor_relative = checked_number("tactus.reps.update", "cov_floor_rel", cov_floor_rel, 0.0, 0.5);
        options.cov_floor_absolute = checked_number("tactus.reps.update", "cov_floor_abs", cov_floor_abs, 1e-300, 1e6);
        const Eigen::MatrixXd th = matrix_arg(thetas, "tactus.reps.update: thetas");
        const Eigen::VectorXd r = vector_arg(rewards, "tactus.reps.update: rewards");
        if (r.size() != th.rows()) {
          value_error("tactus.reps.update: " + std::to_string(r.size()) + " rewards for " + std::to_string(th.rows()) +
                      " rows of thetas; give one reward per episode");
        }
        learning::RepsUpdate u = learning::reps_update(th, r, options);
        py::dict out = reps_update_dict(u);
        out["epsilon"] = options.epsilon;
        out["samples"] = r.size();
        out["policy"] = u.policy();
        return out;
      },
      py::arg("thetas"), py::arg("rewards"), py::arg("epsilon") = 0.5, py::arg("cov_floor_rel") = 1e-9,
      py::arg("cov_floor_abs") = 1e-12,
      "One REPS update from N episodes (thetas (N, dims), rewards (N,)), as `reps update`: a dict with the\n"
      "CLI's fields (eta, kl, mean, cov, bound_active, dual, effective_samples, floored_eigenvalues, weights)\n"
      "and the new `policy` (GaussianPolicy).");
  repsm.def(
      "read_samples",
      [](const std::filesystem::path& path) {
        io::RepsSamples s = io::read_reps_samples(path);
        return py::make_tuple(s.parameters, s.thetas, s.rewards);
      },
      py::arg("path"), "An episode CSV (reward, theta_1, ...) as (parameter names, thetas, rewards).");
  repsm.def(
      "save_policy",
      [](const std::filesystem::path& path, const learning::GaussianPolicy& p, std::optional<std::vector<std::string>> names) {
        std::vector<std::string> n;
        if (names) {
          n = *names;
        } else {
          for (Eigen::Index i = 0; i < p.dims(); ++i) n.push_back("theta_" + std::to_string(i + 1));
        }
        if (static_cast<Eigen::Index>(n.size()) != p.dims()) {
          value_error("tactus.reps.save_policy: parameters: " + std::to_string(n.size()) + " names for " +
                      std::to_string(p.dims()) + " dimensions");
        }
        io::save_policy(path, io::PolicyFile{n, p});
      },
      py::arg("path"), py::arg("policy"), py::arg("parameters") = py::none(),
      "Writes a tactus.gaussian-policy file as `reps update --policy-out` (atomically).");
  repsm.def(
      "load_policy",
      [](const std::filesystem::path& path) {
        io::PolicyFile f = io::load_policy(path);
        return py::make_tuple(f.parameters, f.policy);
      },
      py::arg("path"), "A tactus.gaussian-policy file as (parameter names, GaussianPolicy).");
  repsm.def(
      "write_samples_csv",
      [](const std::filesystem::path& path, const std::vector<std::string>& header, const py::object& values) {
        const Eigen::MatrixXd v = matrix_arg(values, "tactus.reps.write_samples_csv: values",
                                             static_cast<Eigen::Index>(header.size()));
        io::write_csv_atomic(path, header, v);
      },
      py::arg("path"), py::arg("header"), py::arg("values"),
      "Writes a CSV as `reps sample --out` does (header, one row per episode; atomically).");
}

}  // namespace tactus::python
