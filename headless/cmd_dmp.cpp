// tactus-headless dmp fit / dmp rollout: DMPs from the user's own CSV demonstrations.
#include <cmath>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/dmp_fit.hpp"
#include "algorithms/dmp/dmp_rollout.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/dmp_csv.hpp"
#include "engine/io/dmp_json.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

Json list_json(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Json named_json(const std::vector<std::string>& names, const Eigen::VectorXd& v) {
  Json o = Json::object();
  for (std::size_t i = 0; i < names.size(); ++i) o[names[i]] = v[static_cast<Eigen::Index>(i)];
  return o;
}

// Linear interpolation of column `d` of a fixed-step trajectory at time t.
double sample_at(const dmp::Trajectory& tr, Eigen::Index d, double t) {
  const double dt = tr.times_s.size() > 1 ? tr.times_s[1] : 1.0;
  const double k = std::clamp(t / dt, 0.0, static_cast<double>(tr.times_s.size() - 1));
  const auto i = static_cast<Eigen::Index>(std::floor(k));
  if (i + 1 >= tr.times_s.size()) return tr.positions(tr.times_s.size() - 1, d);
  const double u = k - static_cast<double>(i);
  return (1.0 - u) * tr.positions(i, d) + u * tr.positions(i + 1, d);
}

// Replays a demonstration with the fitted DMP (its own start, goal and tau) and measures the RMS
// distance at its time stamps.
Json reproduction_json(const dmp::Dmp& model, const dmp::Demonstration& demo) {
  const Eigen::VectorXd start = demo.positions.row(0).transpose();
  const Eigen::VectorXd goal = demo.positions.row(demo.samples() - 1).transpose();
  const double tau = 1.0 / demo.duration_s();
  const double dt = std::min(demo.duration_s() / 2000.0, 0.5 * dmp::max_stable_step_s(model.gains(), tau));
  const dmp::Trajectory tr = dmp::rollout(model, model.execution(start, goal, tau), dt, demo.duration_s());
  Eigen::VectorXd rms = Eigen::VectorXd::Zero(demo.dims());
  for (Eigen::Index d = 0; d < demo.dims(); ++d) {
    for (Eigen::Index i = 0; i < demo.samples(); ++i) {
      const double e = sample_at(tr, d, demo.times_s[i] - demo.times_s[0]) - demo.positions(i, d);
      rms[d] += e * e;
    }
    rms[d] = std::sqrt(rms[d] / static_cast<double>(demo.samples()));
  }
  const Eigen::VectorXd extent =
      (demo.positions.colwise().maxCoeff() - demo.positions.colwise().minCoeff()).transpose();
  Eigen::VectorXd percent(demo.dims());
  for (Eigen::Index d = 0; d < demo.dims(); ++d) percent[d] = extent[d] > 0 ? 100.0 * rms[d] / extent[d] : 0.0;
  Json j;
  j["demo"] = demo.name;
  j["samples"] = demo.samples();
  j["duration_s"] = demo.duration_s();
  j["rms_error"] = list_json(rms);
  j["rms_error_percent_of_extent"] = list_json(percent);
  return j;
}

Eigen::VectorXd vector_option(const Args& args, const char* flag, const std::vector<std::string>& columns) {
  const std::vector<double> v = args.numbers(flag);
  if (v.size() != columns.size()) {
    std::string names;
    for (const auto& c : columns) names += (names.empty() ? "" : ",") + c;
    throw InputError(args.prefix() + ": " + flag + ": " + std::to_string(v.size()) + " values; the model has " +
                     std::to_string(columns.size()) + " dimensions (" + names + ")");
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

Command dmp_fit_command() {
  CommandSpec spec{
      "dmp fit",
      "learn a DMP from one or more demonstration CSV files and save it as JSON",
      "Demonstration CSV: a header line, first column t (seconds, strictly increasing, any rate, need\n"
      "not start at 0), then one column per dimension (e.g. t,x,y,z), at least 2 rows; '#' lines are\n"
      "comments. All demonstrations must have the same columns; each is normalized by its own\n"
      "duration, velocities and accelerations come from 3-point finite differences on its time\n"
      "stamps. The model (format tactus.dmp-model, see docs/learning-core.md) keeps the column names,\n"
      "the mean start, goal and duration. The output reports how closely the DMP replays each\n"
      "demonstration (RMS error, also in percent of the dimension's extent).",
      {{"--demo", "FILE.csv", "demonstration file", true},
       {"--kernels", "M", "number of Gaussian kernels, 1 .. 1000 (50 in the thesis)"},
       {"--out", "SKILL.json", "model file to write (atomically)"},
       {"--ridge", "R", "relative ridge of the regression, 0 .. 1 (default 1e-8)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::vector<std::string> files = args.texts("--demo");
            if (files.empty()) throw InputError(args.prefix() + ": missing required option --demo FILE.csv");
            dmp::DmpFitOptions options;
            options.kernels = static_cast<int>(args.integer("--kernels", 1, 1000));
            options.ridge = args.number_or("--ridge", 1e-8, 0.0, 1.0);
            const std::string out_path = args.text("--out");
            std::vector<dmp::Demonstration> demos;
            std::vector<std::string> columns;
            for (const auto& f : files) {
              io::DemoCsv csv = io::read_demo_csv(f);
              if (demos.empty()) {
                columns = csv.columns;
              } else if (csv.columns != columns) {
                std::string a, b;
                for (const auto& c : columns) a += (a.empty() ? "" : ",") + c;
                for (const auto& c : csv.columns) b += (b.empty() ? "" : ",") + c;
                throw InputError(f + ": columns t," + b + " differ from " + files.front() + " (t," + a +
                                 "); all demonstrations need the same columns");
              }
              demos.push_back(std::move(csv.demo));
            }
            dmp::DmpFitReport report;
            dmp::Dmp model = dmp::fit_dmp(demos, options, &report);
            Json out;
            out["model"] = out_path;
            out["columns"] = columns;
            out["kernels"] = model.kernels();
            out["demos"] = demos.size();
            out["samples"] = report.samples;
            out["duration_s"] = model.demo_duration_s();
            out["tau"] = model.demo_tau();
            Json scaling = Json::object();
            for (std::size_t d = 0; d < columns.size(); ++d) scaling[columns[d]] = static_cast<bool>(model.goal_scaling()[d]);
            out["goal_scaling"] = scaling;
            out["start"] = named_json(columns, model.demo_start());
            out["goal"] = named_json(columns, model.demo_goal());
            Json rep = Json::array();
            for (const auto& d : demos) rep.push_back(reproduction_json(model, d));
            out["reproduction"] = rep;
            io::save_dmp_model(out_path, io::DmpModel{columns, std::move(model)});
            print_result(out, args.has("--json"));
            return 0;
          }};
}

Command dmp_rollout_command() {
  CommandSpec spec{
      "dmp rollout",
      "run a saved DMP with a fixed step, optionally to a new goal or at a new tau, and write CSV",
      "Writes the layout of the demonstrations: t,<columns> (t from 0 in steps of DT), with\n"
      "--derivatives also d_<column> (velocity) and dd_<column> (acceleration). Integration: the\n"
      "forcing is held over each step, velocity then position advance by semi-implicit Euler, the phase\n"
      "by its exact exponential. A dimension whose demonstrations moved from start to goal scales\n"
      "with the new displacement (a = (goal - start) / (demo goal - demo start)); a dimension that\n"
      "returned near its start (goal_scaling false in the model) keeps its shape, shifted.",
      {{"--model", "SKILL.json", "model written by dmp fit"},
       {"--goal", "V1,V2,...", "goal, one value per dimension (default: the demonstrated goal)"},
       {"--start", "V1,V2,...", "start, one value per dimension (default: the demonstrated start)"},
       {"--tau", "T", "speed, 1e-6 .. 1e6 1/s; the movement lasts about 1/T s (default 1/demo duration)"},
       {"--dt", "DT", "step in seconds, 1e-6 .. 1, at most 1/(tau alpha_x) (default 0.002)"},
       {"--duration", "S", "seconds to run, 0 .. 86400 (default 1/tau)"},
       {"--derivatives", "", "also write velocity and acceleration columns"},
       {"--out", "FILE.csv", "trajectory file to write (atomically)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::string model_path = args.text("--model");
            const std::string out_path = args.text("--out");
            const io::DmpModel model = io::load_dmp_model(model_path);
            const dmp::Dmp& d = model.dmp;
            const Eigen::VectorXd start = args.has("--start") ? vector_option(args, "--start", model.columns) : d.demo_start();
            const Eigen::VectorXd goal = args.has("--goal") ? vector_option(args, "--goal", model.columns) : d.demo_goal();
            const double tau = args.number_or("--tau", d.demo_tau(), 1e-6, 1e6);
            const double dt = args.number_or("--dt", 0.002, 1e-6, 1.0);
            const double duration = args.number_or("--duration", 1.0 / tau, 0.0, 86400.0);
            if (dt > dmp::max_stable_step_s(d.gains(), tau)) {
              throw InputError(args.prefix() + ": --dt: " + io::format_number(dt) + " s is too large for tau " +
                               io::format_number(tau) + "; allowed: at most " +
                               io::format_number(dmp::max_stable_step_s(d.gains(), tau)) +
                               " s (1/(tau alpha_x)), or the spring-damper becomes unstable");
            }
            if (duration / dt > 1e7) {
              throw InputError(args.prefix() + ": --duration / --dt gives more than 10^7 rows; use a larger step");
            }
            const dmp::Trajectory tr = dmp::rollout(d, d.execution(start, goal, tau), dt, duration);
            io::write_trajectory_csv(out_path, model.columns, tr, args.has("--derivatives"));
            const Eigen::Index last = tr.times_s.size() - 1;
            Json out;
            out["out"] = out_path;
            out["rows"] = tr.times_s.size();
            out["tau"] = tau;
            out["dt_s"] = dt;
            out["duration_s"] = tr.times_s[last];
            out["final_phase"] = tr.phase[last];
            out["start"] = named_json(model.columns, start);
            out["goal"] = named_json(model.columns, goal);
            out["final"] = named_json(model.columns, tr.positions.row(last).transpose());
            out["final_goal_error"] = (tr.positions.row(last).transpose() - goal).cwiseAbs().maxCoeff();
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
