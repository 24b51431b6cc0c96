// tactus-headless sensor synth-log / sensor fit: press logs of a sensor file and the calibration
// of a sensor's model from them (docs/sensors.md).
#include <filesystem>

#include "algorithms/common/error.hpp"
#include "algorithms/sensor_fit/press_protocol.hpp"
#include "algorithms/sensor_fit/sensor_fit.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/heatmap_png.hpp"
#include "engine/sensors/press_log.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

Json parameter_json(const sensor_fit::ParameterReport& r) {
  Json j{{"name", r.name}, {"start", r.start}, {"value", r.value}, {"std_error", r.std_error}, {"determined", r.determined}};
  if (!r.determined) j["why"] = r.why;
  if (!std::isfinite(r.std_error)) j["std_error"] = nullptr;
  return j;
}

// A one-pad image of per-taxel values at the sensor's taxel centres.
TactileImage taxel_image(const sensors::SensorFile& sensor, const Eigen::VectorXd& values) {
  sensors::TactileSensorParams one = sensor.params;
  one.pads[0].offset_m.setZero();
  auto both = sensors::make_layout(one, Eigen::Vector2d::Zero());
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(both->pads[0]);
  return TactileImage(layout, values);
}

void write_report(const std::filesystem::path& dir, const sensors::SensorFile& base, const sensor_fit::FitResult& fit,
                  const Json& summary) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError("sensor fit: --report: cannot create directory '" + dir.string() + "'");
  io::write_file_atomic(dir / "report.json", summary.dump(2) + "\n");
  Eigen::MatrixXd residuals(fit.press_rms_before.size(), 3);
  for (Eigen::Index i = 0; i < residuals.rows(); ++i) {
    residuals(i, 0) = static_cast<double>(i);
    residuals(i, 1) = fit.press_rms_before[i];
    residuals(i, 2) = fit.press_rms_after[i];
  }
  io::write_csv_atomic(dir / "residuals.csv", {"press", "rms_before_counts", "rms_after_counts"}, residuals);
  const Eigen::VectorXd& g = fit.params.gain;
  io::HeatmapStyle gain_style;
  gain_style.title = "per-taxel gain (" + base.name + ", fitted)";
  gain_style.unit = "gain";
  gain_style.value_format = "%.2f";
  gain_style.min_value = std::min(0.8, g.minCoeff());
  gain_style.max_kpa = std::max(1.2, g.maxCoeff());
  io::write_heatmap_png(dir / "gain_map.png", taxel_image(base, g), gain_style);
  const Eigen::VectorXd& o = fit.params.offset_counts;
  io::HeatmapStyle offset_style;
  offset_style.title = "per-taxel offset (" + base.name + ", fitted)";
  offset_style.unit = "counts";
  offset_style.value_format = "%.1f";
  offset_style.min_value = std::min(-1.0, o.minCoeff());
  offset_style.max_kpa = std::max(1.0, o.maxCoeff());
  io::write_heatmap_png(dir / "offset_map.png", taxel_image(base, o), offset_style);
}

}  // namespace

Command sensor_synth_log_command() {
  CommandSpec spec{
      "sensor synth-log",
      "a press log (CSV) of a known sensor, the input format of `sensor fit`",
      "Presses an indenter into the sensor's foam model (algorithms/sensor_fit/press_model.hpp) and\n"
      "writes the raw frames with the indenter's shape, position, depth and force (docs/sensors.md\n"
      "documents the columns). Protocols: ball = the thesis-style presses of a 2 cm ball near one\n"
      "taxel after another (section 4.2.1); mixed = balls and flat punches of several sizes anywhere.",
      {{"--sensor", "NAME|PATH", "the sensor file (assets/sensors NAME or a path); required"},
       {"--presses", "N", "number of presses, 1 .. 100000 (default 128)"},
       {"--protocol", "ball|mixed", "press protocol (default ball)"},
       {"--force-range", "LO,HI", "press forces in newtons, uniform (default 2,20)"},
       {"--no-depth", "", "leave depth_mm empty (the depth is not measured)"},
       {"--seed", "N", "seed of positions, forces and noise (default 0)"},
       {"--out", "LOG.csv", "the log to write; required"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const auto sensor = sensors::load_sensor(args.text("--sensor"));
            sensor_fit::ProtocolOptions o;
            o.presses = static_cast<int>(args.integer_or("--presses", 128, 1, 100000));
            o.protocol = args.choice_or("--protocol", {"ball", "mixed"}, "ball") == "ball" ? sensor_fit::Protocol::kBall
                                                                                         : sensor_fit::Protocol::kMixed;
            if (args.has("--force-range")) {
              const auto r = args.numbers("--force-range");
              if (r.size() != 2 || !(r[0] > 0.0) || !(r[1] >= r[0]) || r[1] > 1000.0) {
                throw InputError(args.prefix() + ": --force-range: expected LO,HI with 0 < LO <= HI <= 1000 newtons");
              }
              o.force_min_n = r[0];
              o.force_max_n = r[1];
            }
            o.measure_depth = !args.has("--no-depth");
            const std::filesystem::path out = args.text("--out");
            const auto model = sensors::press_model_for(sensor);
            const auto truth = sensors::fit_params_for(sensor);
            const auto presses = sensor_fit::synthesize_presses(model, truth, o, args.seed());
            io::write_file_atomic(out, sensors::format_press_log(presses, "tactus sensor press log (docs/sensors.md)\nsynthesised: sensor " +
                                                                              sensor.name + ", protocol " + args.text_or("--protocol", "ball") +
                                                                              ", seed " + std::to_string(args.seed())));
            Json result{{"sensor", sensor.name}, {"taxels", model.taxels().taxels()}, {"presses", presses.size()}, {"out", out.string()}};
            print_result(result, args.has("--json"));
            return 0;
          }};
}

Command sensor_fit_command() {
  CommandSpec spec{
      "sensor fit",
      "fit a sensor's foam, material law, per-taxel gains/offsets and noise to a press log",
      "Levenberg-Marquardt on the raw counts (and measured depths) of the log, starting from\n"
      "--sensor (docs/sensors.md: the model, the gauge of the gains, what `determined` means).\n"
      "Writes the fitted sensor file to --out; --report DIR adds report.json, residuals.csv and\n"
      "gain_map.png / offset_map.png.",
      {{"--log", "PRESSES.csv", "the press log; required"},
       {"--sensor", "NAME|PATH", "the base sensor file (start values and fixed electronics); required"},
       {"--out", "FITTED.toml", "the fitted sensor file; required"},
       {"--report", "DIR", "write the report into DIR (created)"},
       {"--iterations", "N", "at most N iterations, 1 .. 1000 (default 60)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            sensor_fit::FitOptions options;
            options.max_iterations = static_cast<int>(args.integer_or("--iterations", 60, 1, 1000));
            const auto base = sensors::load_sensor(args.text("--sensor"));
            const std::filesystem::path out = args.text("--out");
            const auto model = sensors::press_model_for(base);
            const auto presses = sensors::read_press_log(args.text("--log"), model.taxels().taxels(),
                                                         static_cast<int>(model.constants().max_count()));
            progress("sensor fit: " + std::to_string(presses.size()) + " presses, " + std::to_string(model.taxels().taxels()) + " taxels");
            const auto fit = sensor_fit::fit_sensor(model, presses, sensors::fit_params_for(base), options);
            auto fitted = sensors::with_fit(base, fit.params);
            fitted.name = base.name + "-fitted";
            fitted.description = "fitted by tactus-headless sensor fit to " + std::filesystem::path(args.text("--log")).filename().string() +
                                 " from " + base.name;
            io::write_file_atomic(out, sensors::format_sensor_file(fitted));
            Json result;
            result["sensor"] = base.name;
            result["presses"] = presses.size();
            result["iterations"] = fit.iterations;
            result["rms_before_counts"] = fit.rms_before_counts;
            result["rms_after_counts"] = fit.rms_after_counts;
            result["noise_counts"] = fit.params.noise_counts;
            result["condition_number"] = std::isfinite(fit.condition_number) ? Json(fit.condition_number) : Json(nullptr);
            result["weakest_direction"] = fit.weakest_direction;
            Json globals = Json::object(), undetermined = Json::array();
            int gains_undetermined = 0, offsets_undetermined = 0;
            for (const auto& p : fit.parameters) {
              const bool per_taxel = p.name.rfind("gain[", 0) == 0 || p.name.rfind("offset[", 0) == 0;
              if (!per_taxel) globals[p.name] = parameter_json(p);
              if (!p.determined) {
                undetermined.push_back(p.name);
                if (p.name.rfind("gain[", 0) == 0) ++gains_undetermined;
                if (p.name.rfind("offset[", 0) == 0) ++offsets_undetermined;
              }
            }
            result["parameters"] = globals;
            result["gains_undetermined"] = gains_undetermined;
            result["offsets_undetermined"] = offsets_undetermined;
            result["undetermined"] = undetermined;
            result["out"] = out.string();
            if (args.has("--report")) {
              Json summary = result;
              Json all = Json::array();
              for (const auto& p : fit.parameters) all.push_back(parameter_json(p));
              summary["all_parameters"] = all;
              write_report(args.text("--report"), base, fit, summary);
              result["report"] = args.text("--report");
            }
            print_result(result, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
