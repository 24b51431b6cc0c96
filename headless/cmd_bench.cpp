#include <time.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "algorithms/common/error.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/learning.hpp"
#include "engine/tasks/reproduction.hpp"
#include "engine/tasks/skill.hpp"
#include "engine/world/world.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

// The machine is often shared, so every figure is given per CPU second of the measuring thread
// (what one core delivers) as well as per wall second (what this run got).
struct Clock {
  std::chrono::steady_clock::time_point wall0 = std::chrono::steady_clock::now();
  double cpu0 = thread_cpu_s();
  static double thread_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
  [[nodiscard]] double wall_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  }
  [[nodiscard]] double cpu_s() const { return thread_cpu_s() - cpu0; }
};

struct Figure {
  double per_cpu = 0.0;   // the figure of merit per CPU second of one core
  double per_wall = 0.0;  // the same per wall second of this run
  Json extra = Json::object();
};

struct Options {
  double budget_s = 2.0;
  int threads = 2;
  std::string skill_path;  // empty: build one from scripted demonstrations
};

struct Measurement {
  std::string name;
  std::string unit;
  std::string what;
  std::function<Figure(const Options&)> run;
};

// Real-time factor of a scene at its physics rate, optionally with the tactile sensor attached
// (frames at the scene's sensor rate, 50 Hz by default).
Figure scene_rtf(const scene::SceneSpec& spec, bool tactile, double budget_s) {
  world::World world(spec, 0);
  std::unique_ptr<sensors::TactileSensor> sensor;
  if (tactile) sensor = std::make_unique<sensors::TactileSensor>(world, spec.tactile);
  const Clock clock;
  long long steps = 0;
  while (clock.cpu_s() < budget_s) {
    for (int i = 0; i < 100; ++i) world.step();
    steps += 100;
  }
  const double sim_s = static_cast<double>(steps) * world.dt();
  return {sim_s / clock.cpu_s(), sim_s / clock.wall_s(), {{"physics_step_us", 1e6 * clock.cpu_s() / steps}}};
}

Figure scene_rtf(const std::string& scene_name, bool tactile, double budget_s) {
  return scene_rtf(scene::load_scene(scene_name), tactile, budget_s);
}

// The two floors of the scrape figure: the gripper alone (palm and jaws on their slides, nothing
// in contact), and the held spatula with Bullet's least solver work (one iteration). Together they
// show where a step's time goes and what no setting of the held scene can go below.
Figure scrape_without_tool_rtf(double budget_s) {
  auto spec = scene::load_scene("scrape");
  spec.objects.clear();
  return scene_rtf(spec, false, budget_s);
}

Figure scrape_one_iteration_rtf(double budget_s) {
  auto spec = scene::load_scene("scrape");
  spec.physics.solver_iterations = 1;
  return scene_rtf(spec, false, budget_s);
}

// One complete frame of both pads (pressure model, column scan ends, electronics) from the state
// of the spatula held in the scrape scene after it settled, in microseconds.
Figure tactile_frame_us(double budget_s) {
  const auto spec = scene::load_scene("scrape");
  world::World world(spec, 0);
  sensors::TactileSensor sensor(world, spec.tactile);
  for (int i = 0; i < 500; ++i) world.step();
  const Eigen::VectorXd& settled = sensor.read_now().pressure.pressure_kpa;
  const long pressed_cells = (settled.array() > 0.0).count();
  const Clock clock;
  long long frames = 0;
  while (clock.cpu_s() < budget_s) {
    for (int i = 0; i < 100; ++i) (void)sensor.read_now();
    frames += 100;
  }
  return {1e6 * clock.cpu_s() / frames, 1e6 * clock.wall_s() / frames, {{"pressed_cells", pressed_cells}}};
}

// The loop a Python user writes (bench/python_loop.py measures the same in Python): 20 physics
// steps of the scrape scene with the sensor attached, then a copy of the latest tactile frame, in
// microseconds per iteration.
Figure step20_tactile_loop_us(double budget_s) {
  const auto spec = scene::load_scene("scrape");
  world::World world(spec, 0);
  sensors::TactileSensor sensor(world, spec.tactile);
  double checksum = 0.0;
  const Clock clock;
  long long loops = 0;
  while (clock.cpu_s() < budget_s) {
    for (int k = 0; k < 10; ++k) {
      for (int i = 0; i < 20; ++i) world.step();
      const sensors::TactileFrame frame = sensor.latest();
      checksum += frame.t;
    }
    loops += 10;
  }
  return {1e6 * clock.cpu_s() / static_cast<double>(loops), 1e6 * clock.wall_s() / static_cast<double>(loops),
          {{"iterations", loops}, {"frames", sensor.frame_count()}, {"frame_t_sum_s", checksum}}};
}

tasks::Skill bench_skill(const Options& o) {
  if (!o.skill_path.empty()) return io::load_skill(o.skill_path);
  // The README's recipe at a smaller size: 4 scripted demonstrations, default build options.
  const auto dir = std::filesystem::temp_directory_path() / ("tactus-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto scene = scene::load_scene("scrape");
  std::vector<io::Recording> demos;
  std::vector<std::string> names;
  for (int d = 0; d < 4; ++d) {
    const auto path = dir / ("demo_" + std::to_string(d) + ".jsonl");
    tasks::record_scrape_demonstration(scene, tasks::ScrapeScript{}, 1000 + d, path);
    demos.push_back(io::read_recording(path));
    names.push_back(path.filename().string());
  }
  std::filesystem::remove_all(dir);
  return tasks::build_skill(demos, names, tasks::SkillBuildOptions{});
}

// One learning run of the thesis's size (6 updates x 20 episodes, plus the evaluation set and the
// zero-feedback baseline) on scrape-elevated with `threads` workers. Per-core figures use the
// process's CPU time, since the episodes run on worker threads.
Figure learning_run(const Options& o) {
  const tasks::Skill skill = bench_skill(o);
  tasks::LearnOptions lo;
  lo.runs = 1;
  lo.threads = o.threads;
  const double cpu0 = tasks::process_cpu_seconds();
  const tasks::LearnResult r = tasks::learn_feedback(skill, scene::load_scene("scrape-elevated"), lo, 1);
  const double cpu_s = tasks::process_cpu_seconds() - cpu0;
  const double episodes = static_cast<double>(r.episodes_run);
  return {r.wall_s, r.wall_s,
          {{"threads", o.threads},
           {"episodes", r.episodes_run},
           {"cpu_s", cpu_s},
           {"episodes_per_cpu_s", episodes / cpu_s},
           {"episode_real_time_factor_per_core", r.simulated_s / cpu_s},
           {"wall_s_on_2_idle_cores_estimate", cpu_s / 2.0},
           {"mean_reward_before", r.sets.front().mean},
           {"mean_reward_after", r.sets.back().mean},
           {"zero_feedback", r.zero_feedback_mean}}};
}

std::vector<Measurement> measurements() {
  return {
      {"scrape_physics_rtf", "x real time", "scrape scene at 1 kHz, no tactile sensing (target 200)",
       [](const Options& o) { return scene_rtf("scrape", false, o.budget_s); }},
      {"scrape_tactile_rtf", "x real time", "scrape scene at 1 kHz with 50 Hz tactile frames (target 100)",
       [](const Options& o) { return scene_rtf("scrape", true, o.budget_s); }},
      {"scrape_gripper_only_rtf", "x real time", "scrape scene without the spatula: the gripper alone, no contacts",
       [](const Options& o) { return scrape_without_tool_rtf(o.budget_s); }},
      {"scrape_one_iteration_rtf", "x real time", "scrape scene with 1 solver iteration instead of 10 (a floor, not a setting)",
       [](const Options& o) { return scrape_one_iteration_rtf(o.budget_s); }},
      {"grasp_physics_rtf", "x real time", "grasp scene at 1 kHz, no tactile sensing",
       [](const Options& o) { return scene_rtf("grasp", false, o.budget_s); }},
      {"tactile_frame_us", "us per frame", "one frame of both 8x8 pads, held spatula (target 100)",
       [](const Options& o) { return tactile_frame_us(o.budget_s); }},
      {"step20_tactile_loop", "us per iteration", "scrape scene: 20 physics steps, then a copy of the latest tactile frame (bench/python_loop.py runs it in Python)",
       [](const Options& o) { return step20_tactile_loop_us(o.budget_s); }},
      {"learning_run_s", "s per run", "one 6 x 20 REPS run on scrape-elevated (target 20 on 2 cores)", learning_run},
  };
}

}  // namespace

Command bench_command() {
  CommandSpec spec{"bench",
                   "measure the figures of merit (real-time factors, per-frame costs, a learning run) on this machine",
                   "Each measurement runs for about --seconds of CPU time of one core and reports its figure per\n"
                   "CPU second (`value`, what one core delivers, robust on a shared machine) and per wall second\n"
                   "(`wall_value`). learning_run_s is one complete learning run (skill built from 4 scripted\n"
                   "demonstrations unless --skill is given); its `value` is wall time. The Google Benchmark\n"
                   "suite (build/release/tactus-bench) measures the algorithms in detail.",
                   {{"--seconds", "S", "CPU time per measurement, 0.1 .. 60 (default 2)"},
                    {"--only", "NAME", "run one measurement"},
                    {"--skill", "SKILL", "skill file for learning_run_s (default: build one)"},
                    {"--threads", "T", "worker threads of learning_run_s, 1 .. 256 (default 2)"},
                    {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            Options o;
            o.budget_s = args.number_or("--seconds", 2.0, 0.1, 60.0);
            o.threads = static_cast<int>(args.integer_or("--threads", 2, 1, 256));
            o.skill_path = args.text_or("--skill", "");
            const std::string only = args.text_or("--only", "");
            const auto all = measurements();
            bool found = only.empty();
            Json out = Json::object();
            for (const auto& m : all) {
              if (!only.empty() && m.name != only) continue;
              found = true;
              progress("bench: " + m.name + " ...");
              const Figure f = m.run(o);
              Json j = {{"value", f.per_cpu}, {"wall_value", f.per_wall}, {"unit", m.unit}, {"what", m.what}};
              for (const auto& [k, v] : f.extra.items()) j[k] = v;
              out[m.name] = j;
            }
            if (!found) {
              std::string names;
              for (const auto& m : all) names += (names.empty() ? "" : ", ") + m.name;
              throw InputError("tactus-headless bench: --only: unknown measurement '" + only + "' (known: " + names + ")");
            }
            out["machine_load_note"] = "value: per CPU second of one core; wall_value: per wall second of this run";
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
