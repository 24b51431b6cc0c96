#include <chrono>
#include <functional>

#include "engine/scene/scene_spec.hpp"
#include "engine/world/world.hpp"
#include "algorithms/common/error.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

struct Measurement {
  std::string name;
  std::string unit;
  std::function<double(double budget_s)> run;  // returns the figure of merit
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Real-time factor of a scene stepped without sensors.
double scene_rtf(const std::string& scene_name, double budget_s) {
  const auto spec = scene::load_scene(scene_name);
  world::World world(spec, 0);
  const auto t0 = std::chrono::steady_clock::now();
  long long steps = 0;
  while (seconds_since(t0) < budget_s) {
    for (int i = 0; i < 100; ++i) world.step();
    steps += 100;
  }
  return static_cast<double>(steps) * world.dt() / seconds_since(t0);
}

std::vector<Measurement> measurements() {
  return {
      {"scrape_physics_rtf", "x real time", [](double b) { return scene_rtf("scrape", b); }},
      {"grasp_physics_rtf", "x real time", [](double b) { return scene_rtf("grasp", b); }},
  };
}

}  // namespace

Command bench_command() {
  CommandSpec spec{"bench",
                   "measure the figures of merit (real-time factors, per-step costs) on this machine",
                   "Each measurement runs for about --seconds of wall time on one core. The Google\n"
                   "Benchmark suite (build/release/tactus-bench) measures the algorithms in detail.",
                   {{"--seconds", "S", "wall time per measurement, 0.1 .. 60 (default 2)"},
                    {"--only", "NAME", "run one measurement"},
                    {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const double budget = args.number_or("--seconds", 2.0, 0.1, 60.0);
            const std::string only = args.text_or("--only", "");
            const auto all = measurements();
            bool found = only.empty();
            Json out = Json::object();
            for (const auto& m : all) {
              if (!only.empty() && m.name != only) continue;
              found = true;
              progress("bench: " + m.name + " ...");
              out[m.name] = {{"value", m.run(budget)}, {"unit", m.unit}};
            }
            if (!found) {
              std::string names;
              for (const auto& m : all) names += (names.empty() ? "" : ", ") + m.name;
              throw InputError("tactus-headless bench: --only: unknown measurement '" + only + "' (known: " + names + ")");
            }
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
