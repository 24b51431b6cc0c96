#include <cmath>
#include <filesystem>
#include <optional>
#include <thread>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/io/json_fields.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/learning_checkpoint.hpp"
#include "headless/commands.hpp"
#include "headless/json_util.hpp"
#include "headless/skill_figures.hpp"

namespace tactus::cli {

namespace {

Json learn_json(const std::string& scene, const tasks::Skill& skill, const tasks::LearnResult& r) {
  Json j = learning_sets_json(scene, r);
  // Final weights per phase: [phase][motion dim][component], their mean magnitude per phase, and
  // the standard error of every weight over runs in the same layout (docs/scraping.md).
  const int k = skill.components(), d = static_cast<int>(skill.motion.dims());
  const auto by_phase = [&](const Eigen::VectorXd& values) {
    const char* axis[] = {"x", "y", "z"};
    Json phases = Json::array();
    for (int ph = 0; ph < skill.phase_count(); ++ph) {
      Json p;
      for (int m = 0; m < d; ++m) {
        Json comps = Json::array();
        for (int c = 0; c < k; ++c) comps.push_back(values[tasks::feedback_index(skill, m, c, ph)]);
        p[m < 3 ? axis[m] : std::to_string(m)] = comps;
      }
      phases.push_back(p);
    }
    return phases;
  };
  Json phases = by_phase(r.final_mean_over_runs);
  const std::vector<double> magnitude = tasks::mean_abs_weight_by_phase(skill, r.final_mean_over_runs);
  for (std::size_t ph = 0; ph < magnitude.size(); ++ph) phases[ph]["mean_abs_weight"] = magnitude[ph];
  j["final_weights_by_phase"] = phases;
  j["final_weights_by_phase_standard_error"] = by_phase(r.final_standard_error);
  Json runs = Json::array();
  for (const auto& m : r.final_mean) runs.push_back(std::vector<double>(m.data(), m.data() + m.size()));
  j["final_weights_per_run"] = runs;
  j["episodes"] = r.episodes_run;
  j["simulated_s"] = r.simulated_s;
  return j;
}

// The wall clock of a learning: printed, and in DIR/timing.json, never in the result files (which
// are the same bytes for the same seed, resumed or not).
Json timing_json(const std::string& scene, const tasks::LearnResult& r) {
  return {{"scene", scene},
          {"wall_s", r.wall_s},
          {"episodes_per_s", r.wall_s > 0 ? static_cast<double>(r.episodes_run) / r.wall_s : 0.0},
          {"real_time_factor", r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0}};
}

constexpr const char* kCheckpointFormat = "tactus.learn-checkpoint";
constexpr const char* kCheckpointName = "learn.checkpoint.json";

// What a checkpoint must agree with to be continued: everything that changes a result.
Json learn_settings(const std::string& skill_bytes, const std::vector<std::string>& scenes, const tasks::LearnOptions& o,
                    std::uint64_t seed) {
  return {{"skill_content_hash", tasks::content_hash(skill_bytes)}, {"scenes", scenes}, {"updates", o.updates},
          {"episodes", o.episodes}, {"runs", o.runs}, {"sigma", tasks::exact_number(o.initial_sigma)},
          {"epsilon", tasks::exact_number(o.epsilon)}, {"seed", seed}};
}

// The checkpoint of DIR, checked against this command's settings; InputError naming what differs.
Json load_checkpoint(const std::filesystem::path& dir, const Json& settings) {
  const auto path = dir / kCheckpointName;
  if (!std::filesystem::exists(path)) {
    throw InputError("tactus-headless learn: --resume " + dir.string() + ": no checkpoint " + path.string() +
                     " (the run finished, or never wrote one); run without --resume to start afresh");
  }
  const Json c = io::json_fields::parse(io::read_file(path), path.string());
  io::json_fields::require_format(c, kCheckpointFormat, 1, path.string());
  const Json& had = io::json_fields::member(c, "settings", path.string());
  for (const auto& [key, value] : settings.items()) {
    if (!had.contains(key) || had[key] != value) {
      throw InputError("tactus-headless learn: --resume " + dir.string() + ": the checkpoint was made with " + key + " " +
                       (had.contains(key) ? had[key].dump() : "unset") + ", this command has " + value.dump() +
                       (key == "skill_content_hash" ? " (the skill file changed)" : "") +
                       "; give the killed run's options again");
    }
  }
  return c;
}

}  // namespace

Command learn_command() {
  CommandSpec spec{
      "learn",
      "learn a skill's tactile feedback weights with episodic REPS in an altered scene",
      "Each run starts from zero feedback with an isotropic Gaussian policy (standard deviation --sigma),\n"
      "draws --episodes episodes, updates the policy with REPS (KL bound --epsilon), and repeats --updates\n"
      "times; a last set of episodes evaluates the final policy. Per set it reports the mean reward and\n"
      "its standard error over runs, beside the zero-feedback baseline. Reward: minus the mean squared\n"
      "deviation of the sensed components from the desired ones per unit time (docs/scraping.md).\n"
      "With --out: DIR/learning_<scene>.json, rewards_<scene>.csv, the skill with the learned weights\n"
      "(skill_<scene>.json) and DIR/fig4_4.png (one panel per --scene); the wall clock goes to DIR/timing.json.\n"
      "After every set it checkpoints to DIR/learn.checkpoint.json (atomically; removed at the end): a killed\n"
      "run continues with --resume DIR and the same options, and ends with the same files (docs/hardening.md).",
      {{"--skill", "SKILL", "skill file (tactus-headless skill build)"},
       {"--scene", "NAME|PATH", "scrape-elevated, scrape-ramp, scrape, or a scene file"},
       {"--updates", "N", "policy updates, 1 .. 100 (default 6)"},
       {"--episodes", "N", "episodes per update, 2 .. 1000 (default 20)"},
       {"--runs", "N", "independent learning runs, 1 .. 100 (default 3)"},
       {"--sigma", "S", "initial exploration, 0.01 .. 100 (default 1.5)"},
       {"--epsilon", "E", "REPS KL bound, 0.01 .. 10 (default 0.5)"},
       {"--threads", "T", "worker threads, 1 .. 256 (default: the machine's cores)"},
       {"--out", "DIR", "folder for results and figures (created if missing)"},
       {"--resume", "DIR", "continue the killed run whose --out was DIR, from its last checkpoint (same options)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  spec.options[1].repeatable = true;
  return {spec, [](const Args& args) {
            const std::filesystem::path skill_path = args.text("--skill");
            tasks::Skill skill = io::load_skill(skill_path);
            const std::string skill_bytes = io::read_file(skill_path);
            tasks::LearnOptions o;
            o.updates = static_cast<int>(args.integer_or("--updates", 6, 1, 100));
            o.episodes = static_cast<int>(args.integer_or("--episodes", 20, 2, 1000));
            o.runs = static_cast<int>(args.integer_or("--runs", 3, 1, 100));
            o.initial_sigma = args.number_or("--sigma", o.initial_sigma, 0.01, 100.0);
            o.epsilon = args.number_or("--epsilon", 0.5, 0.01, 10.0);
            const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            o.threads = static_cast<int>(args.integer_or("--threads", cores, 1, 256));
            std::string out = args.text_or("--out", "");
            const std::string resume_dir = args.text_or("--resume", "");
            if (!resume_dir.empty()) {
              if (!out.empty() && std::filesystem::path(out).lexically_normal() != std::filesystem::path(resume_dir).lexically_normal()) {
                throw InputError("tactus-headless learn: --resume " + resume_dir + " continues the run whose --out was " + resume_dir +
                                 "; --out " + out + " names another folder");
              }
              out = resume_dir;
            }
            if (!out.empty()) {
              std::error_code ec;
              std::filesystem::create_directories(out, ec);
              if (!std::filesystem::is_directory(out)) throw InputError("tactus-headless learn: --out: cannot create directory '" + out + "'");
            }
            std::vector<std::string> scenes = args.texts("--scene");
            if (scenes.empty()) throw InputError("tactus-headless learn: missing required option --scene NAME|PATH");
            const Json settings = learn_settings(skill_bytes, scenes, o, args.seed());
            // Scenes learnt so far (their results) and the state of the one in progress: what
            // the checkpoint holds, rewritten after every set.
            Json done = Json::array();
            std::optional<tasks::LearnState> resume_state;
            if (!resume_dir.empty()) {
              const Json c = load_checkpoint(out, settings);
              done = io::json_fields::member(c, "done", kCheckpointName);
              if (!done.is_array()) throw InputError(std::string(kCheckpointName) + ": done: expected a list");
              if (c.contains("current")) resume_state = tasks::learn_state_from_json(c.at("current"), std::string(kCheckpointName) + ": current");
              progress("learn: resuming " + out + " after " + std::to_string(done.size()) + " finished scene(s)" +
                       (resume_state ? ", run " + std::to_string(resume_state->run + 1) + " set " + std::to_string(resume_state->set) : ""));
            }
            const auto checkpoint_path = std::filesystem::path(out) / kCheckpointName;
            const auto write_checkpoint = [&](const tasks::LearnState* current) {
              if (out.empty()) return;
              Json c;
              c["format"] = kCheckpointFormat;
              c["version"] = 1;
              c["settings"] = settings;
              c["done"] = done;
              if (current != nullptr) c["current"] = tasks::learn_state_to_json(*current);
              io::write_file_atomic(checkpoint_path, c.dump() + "\n");
              tasks::checkpoint_written();
            };
            const std::size_t finished_before = done.size();  // scenes the checkpoint had finished
            std::vector<LearningCurve> curves;
            Json results = Json::array();
            Json timing = Json::array();
            for (std::size_t si = 0; si < scenes.size(); ++si) {
              const auto& name = scenes[si];
              const auto scene = scene::load_scene(name);
              const auto total_sets = o.updates + 1;
              tasks::LearnOptions so = o;
              so.on_checkpoint = [&](const tasks::LearnState& st) { write_checkpoint(&st); };
              if (si == finished_before && resume_state) so.resume = &*resume_state;
              tasks::LearnResult r;
              if (si < finished_before) {
                // Finished before the kill: its result is in the checkpoint, and its files are
                // written again from it (the same bytes).
                r = tasks::learn_result_from_json(done[si], std::string(kCheckpointName) + ": done[" + std::to_string(si) + "]");
              } else {
                r = tasks::learn_feedback(skill, scene, so, args.seed(), [&](int run, int set, const tasks::SetStats& s) {
                progress("learn " + scene.name + ": run " + std::to_string(run + 1) + "/" + std::to_string(o.runs) + ", set " +
                         std::to_string(set) + "/" + std::to_string(total_sets - 1) + ": mean reward " +
                         io::format_number(s.run_mean.back()).substr(0, 8) + (s.failed ? ", failed episodes so far " + std::to_string(s.failed) : ""));
                });
                done.push_back(tasks::learn_result_to_json(r));
                write_checkpoint(nullptr);
              }
              Json j = learn_json(scene.name, skill, r);
              timing.push_back(timing_json(scene.name, r));
              if (!out.empty()) {
                const std::filesystem::path dir = out;
                io::write_file_atomic(dir / ("learning_" + scene.name + ".json"), j.dump(1) + "\n");
                Eigen::MatrixXd table(static_cast<Eigen::Index>(r.sets.size()), 3 + o.runs);
                std::vector<std::string> header = {"set", "mean_reward", "standard_error"};
                for (int k = 0; k < o.runs; ++k) header.push_back("run_" + std::to_string(k));
                for (std::size_t s = 0; s < r.sets.size(); ++s) {
                  table(static_cast<Eigen::Index>(s), 0) = r.sets[s].set;
                  table(static_cast<Eigen::Index>(s), 1) = r.sets[s].mean;
                  table(static_cast<Eigen::Index>(s), 2) = r.sets[s].standard_error;
                  for (int k = 0; k < o.runs; ++k) table(static_cast<Eigen::Index>(s), 3 + k) = r.sets[s].run_mean[static_cast<std::size_t>(k)];
                }
                io::write_csv_atomic(dir / ("rewards_" + scene.name + ".csv"), header, table);
                tasks::Skill learned = skill;
                learned.feedback_theta = r.final_mean_over_runs;
                io::save_skill(dir / ("skill_" + scene.name + ".json"), learned);
              }
              results.push_back(j);
              curves.push_back({scene.name, std::move(r)});
            }
            Json j;
            j["skill"] = skill_path.string();
            j["updates"] = o.updates;
            j["episodes"] = o.episodes;
            j["runs"] = o.runs;
            j["threads"] = o.threads;
            j["tasks"] = results;
            j["timing"] = timing;
            if (!out.empty()) {
              const auto fig = (std::filesystem::path(out) / "fig4_4.png").string();
              write_reward_figure(fig, curves);
              j["figure"] = fig;
              io::write_file_atomic(std::filesystem::path(out) / "timing.json", Json{{"tasks", timing}}.dump(1) + "\n");
              std::error_code ec;
              std::filesystem::remove(checkpoint_path, ec);  // finished: nothing to resume
            }
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
