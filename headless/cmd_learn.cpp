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
#include "engine/report/learning_report.hpp"
#include "engine/report/skill_figures.hpp"

namespace tactus::cli {

namespace {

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
            std::vector<report::LearningCurve> curves;
            Json results = Json::array();
            Json timing = Json::array();
            for (std::size_t si = 0; si < scenes.size(); ++si) {
              const auto& name = scenes[si];
              const auto scene = scene::load_scene(name);
              const auto total_sets = o.updates + 1;
              tasks::LearnOptions so = o;
              so.on_checkpoint = [&](const tasks::LearnState& st) { write_checkpoint(&st); };
              if (si == done.size() && resume_state) so.resume = &*resume_state;
              tasks::LearnResult r;
              if (si < done.size()) {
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
              Json j = report::learn_json(scene.name, skill, r);
              timing.push_back(report::learning_timing_json(scene.name, r));
              if (!out.empty()) report::write_learning_files(out, scene.name, skill, r, o.runs, j);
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
              report::write_reward_figure(fig, curves);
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
