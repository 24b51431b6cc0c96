#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/episode.hpp"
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
  std::string peer_path;   // --peer: a peer simulator's timing program (e.g. the MuJoCo one)
  std::string peer_model;  // --peer-model: its model file
  int rounds = 5;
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
  const auto arm = robot::attach_scene_robot(world);  // scenes with [robot]: the arm carries the gripper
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

// The scrape scene with the pads as an elastic foundation (pad_contact = "foundation").
Figure scrape_foundation_rtf(double budget_s) {
  auto spec = scene::load_scene("scrape");
  spec.physics.pad_contact = scene::PhysicsSpec::PadContact::kFoundation;
  return scene_rtf(spec, true, budget_s);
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

// The episode runner's CPU cost per tactile frame (20 ms of simulated closed-loop control) on
// scrape-elevated without feedback: the figure a Python environment step is compared with
// (bench/python_env_step.py).
Figure scrape_episode_frame_us(const Options& o) {
  const tasks::Skill skill = bench_skill(o);
  const tasks::EpisodeRunner runner(skill, scene::load_scene("scrape-elevated"));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(skill.feedback_size());
  const Clock clock;
  long long frames = 0, episodes = 0;
  while (clock.cpu_s() < o.budget_s || episodes == 0) {
    frames += runner.run(zero, static_cast<std::uint64_t>(1 + episodes)).frames;
    ++episodes;
  }
  return {1e6 * clock.cpu_s() / static_cast<double>(frames), 1e6 * clock.wall_s() / static_cast<double>(frames),
          {{"episodes", episodes}, {"frames", frames}}};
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

// --- The peer comparison (--peer) ------------------------------------------------------------
// A peer simulator's timing program (shared/peers/mujoco/bench.c: `PEER MODEL SIM_SECONDS` prints
// one JSON line) runs as a child process, so bench needs no peer library to build. Its CPU time
// comes from the kernel (wait4), not from its own wall clock, and the start-up (loading the model)
// is measured by a one-step run and subtracted, so both sides are per CPU second of stepping.
struct PeerRun {
  double cpu_s = 0.0;   // user + system CPU of the child
  double wall_s = 0.0;  // wall time of the child, start-up included
  Json report;          // the peer's JSON line
};

PeerRun run_peer(const std::string& peer, const std::string& model, double sim_s) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("bench --peer: pipe: ") + std::strerror(errno));
  const std::string secs = io::format_number(sim_s);
  const auto wall0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("bench --peer: fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl(peer.c_str(), peer.c_str(), model.c_str(), secs.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string out;
  std::array<char, 4096> buf{};
  for (;;) {
    const ssize_t n = ::read(fds[0], buf.data(), buf.size());
    if (n > 0) out.append(buf.data(), static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  ::close(fds[0]);
  int status = 0;
  rusage ru{};
  while (::wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {}
  PeerRun r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  const std::string cmd = peer + " " + model + " " + secs;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw InputError("tactus-headless bench: --peer: '" + cmd + "' failed (" +
                     (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : std::string("killed by a signal")) +
                     (WIFEXITED(status) && WEXITSTATUS(status) == 127 ? ": cannot execute it" : "") + "); output: " +
                     out.substr(0, 300));
  }
  const auto line_end = out.find('\n');
  r.report = Json::parse(out.substr(0, line_end), nullptr, false);
  if (r.report.is_discarded() || !r.report.is_object() || !r.report.contains("real_time_factor")) {
    throw InputError("tactus-headless bench: --peer: '" + cmd +
                     "' did not print one JSON line with \"real_time_factor\"; it printed: " + out.substr(0, 300));
  }
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Tactus's scrape scene with 50 Hz frames and the peer's scene, alternately, `rounds` times, each
// side for about `budget_s` of CPU time: on a loaded machine the load changes within a run, and
// alternating gives both sides the same share of it.
Json peer_comparison(const Options& o) {
  const PeerRun startup = run_peer(o.peer_path, o.peer_model, 0.001);
  // Size the peer's runs from a short one, so each takes about the budget.
  const PeerRun probe = run_peer(o.peer_path, o.peer_model, 1.0);
  const double probe_rtf = 1.0 / std::max(probe.cpu_s - startup.cpu_s, 1e-3);
  const double peer_sim_s = std::clamp(std::round(probe_rtf * o.budget_s), 1.0, 600.0);
  std::vector<double> ours, ours_wall, peer, peer_wall, ratio, foundation, foundation_ratio;
  Json rounds = Json::array();
  for (int k = 0; k < o.rounds; ++k) {
    progress("bench: peer comparison, round " + std::to_string(k + 1) + " of " + std::to_string(o.rounds) + " ...");
    const Figure t = scene_rtf("scrape", true, o.budget_s);
    const Figure f = scrape_foundation_rtf(o.budget_s);
    const PeerRun base = run_peer(o.peer_path, o.peer_model, 0.001);
    const PeerRun p = run_peer(o.peer_path, o.peer_model, peer_sim_s);
    const double peer_cpu = std::max(p.cpu_s - base.cpu_s, 1e-6);
    const double peer_rtf = peer_sim_s / peer_cpu;
    const double peer_rtf_wall = p.report.value("real_time_factor", 0.0);
    ours.push_back(t.per_cpu);
    ours_wall.push_back(t.per_wall);
    peer.push_back(peer_rtf);
    peer_wall.push_back(peer_rtf_wall);
    ratio.push_back(t.per_cpu / peer_rtf);
    foundation.push_back(f.per_cpu);
    foundation_ratio.push_back(f.per_cpu / peer_rtf);
    rounds.push_back({{"tactus_rtf", t.per_cpu},
                      {"tactus_rtf_wall", t.per_wall},
                      {"tactus_foundation_rtf", f.per_cpu},
                      {"peer_rtf", peer_rtf},
                      {"peer_rtf_wall", peer_rtf_wall},
                      {"ratio", t.per_cpu / peer_rtf}});
  }
  Json peer_report = probe.report;
  return {{"tactus", "scrape_tactile_rtf: scrape scene at 1 kHz with 50 Hz tactile frames, per CPU second; "
                     "tactus_foundation_rtf: the same with pad_contact = \"foundation\""},
          {"peer", o.peer_path + " " + o.peer_model + " " + io::format_number(peer_sim_s) +
                       " (per CPU second of stepping: the child's CPU time less a one-step run's)"},
          {"peer_version", peer_report.value("peer", std::string("?"))},
          {"peer_active_taxels", peer_report.value("active_taxels", -1)},
          {"rounds", rounds},
          {"tactus_rtf_median", median(ours)},
          {"peer_rtf_median", median(peer)},
          {"ratio_median", median(ratio)},
          {"tactus_foundation_rtf_median", median(foundation)},
          {"foundation_ratio_median", median(foundation_ratio)},
          {"tactus_rtf_wall_median", median(ours_wall)},
          {"peer_rtf_wall_median", median(peer_wall)},
          {"peer_startup_cpu_s", startup.cpu_s}};
}

std::vector<Measurement> measurements() {
  return {
      {"scrape_physics_rtf", "x real time", "scrape scene at 1 kHz, no tactile sensing (target 200)",
       [](const Options& o) { return scene_rtf("scrape", false, o.budget_s); }},
      {"scrape_tactile_rtf", "x real time", "scrape scene at 1 kHz with 50 Hz tactile frames (target 90 and twice the MuJoCo peer, issue 19)",
       [](const Options& o) { return scene_rtf("scrape", true, o.budget_s); }},
      {"scrape_foundation_tactile_rtf", "x real time", "scrape scene with pad_contact = \"foundation\" (the pads as an elastic foundation) at 1 kHz with 50 Hz tactile frames",
       [](const Options& o) { return scrape_foundation_rtf(o.budget_s); }},
      {"scrape_gripper_only_rtf", "x real time", "scrape scene without the spatula: the gripper alone, no contacts",
       [](const Options& o) { return scrape_without_tool_rtf(o.budget_s); }},
      {"scrape_one_iteration_rtf", "x real time", "scrape scene with 1 solver iteration instead of 10 (a floor, not a setting)",
       [](const Options& o) { return scrape_one_iteration_rtf(o.budget_s); }},
      {"scrape_arm_tactile_rtf", "x real time", "scrape-arm scene (the 7-DoF arm carrying the gripper) at 1 kHz with 50 Hz tactile frames (target 30)",
       [](const Options& o) { return scene_rtf("scrape-arm", true, o.budget_s); }},
      {"grasp_physics_rtf", "x real time", "grasp scene at 1 kHz, no tactile sensing",
       [](const Options& o) { return scene_rtf("grasp", false, o.budget_s); }},
      {"tactile_frame_us", "us per frame", "one frame of both 8x8 pads, held spatula (target 100)",
       [](const Options& o) { return tactile_frame_us(o.budget_s); }},
      {"scrape_episode_frame_us", "us per frame", "one 20 ms frame of a scrape-elevated episode (EpisodeRunner, no feedback)",
       scrape_episode_frame_us},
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
                   "suite (build/release/tactus-bench) measures the algorithms in detail.\n"
                   "--peer PATH measures scrape_tactile_rtf beside a peer simulator of the same scene in the\n"
                   "same run (README, Benchmarks): e.g. the MuJoCo peer built from shared/peers/mujoco.",
                   {{"--seconds", "S", "CPU time per measurement, 0.1 .. 60 (default 2)"},
                    {"--only", "NAME", "run one measurement"},
                    {"--skill", "SKILL", "skill file for learning_run_s and scrape_episode_frame_us (default: build one)"},
                    {"--threads", "T", "worker threads of learning_run_s, 1 .. 256 (default 2)"},
                    {"--peer", "PATH", "compare with a peer's timing program instead (e.g. the MuJoCo peer, shared/peers/mujoco): run it and scrape_tactile_rtf alternately"},
                    {"--peer-model", "FILE", "the peer's model file (default: gripper.xml next to the peer program)"},
                    {"--rounds", "N", "rounds of the peer comparison, 1 .. 50 (default 5)"},
                    {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            Options o;
            o.budget_s = args.number_or("--seconds", 2.0, 0.1, 60.0);
            o.threads = static_cast<int>(args.integer_or("--threads", 2, 1, 256));
            o.skill_path = args.text_or("--skill", "");
            const std::string only = args.text_or("--only", "");
            o.rounds = static_cast<int>(args.integer_or("--rounds", 5, 1, 50));
            if (!args.has("--peer") && (args.has("--peer-model") || args.has("--rounds"))) {
              throw InputError("tactus-headless bench: --peer-model and --rounds need --peer PATH");
            }
            if (args.has("--peer")) {
              namespace fs = std::filesystem;
              o.peer_path = args.text("--peer");
              if (!fs::is_regular_file(o.peer_path) || ::access(o.peer_path.c_str(), X_OK) != 0) {
                throw InputError("tactus-headless bench: --peer: '" + o.peer_path +
                                 "' is not an executable file (build the peer first: shared/peers/mujoco/README.md)");
              }
              o.peer_model = args.text_or("--peer-model", (fs::path(o.peer_path).parent_path() / "gripper.xml").string());
              if (!fs::is_regular_file(o.peer_model)) {
                throw InputError("tactus-headless bench: --peer-model: '" + o.peer_model + "': no such file");
              }
              Json out = {{"peer_comparison", peer_comparison(o)}};
              out["machine_load_note"] = "rtf: per CPU second of stepping; _wall: per wall second of this run";
              print_result(out, args.has("--json"));
              return 0;
            }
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
