#include <cmath>
#include <filesystem>
#include <thread>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/scene/scene_spec.hpp"
#include "headless/commands.hpp"
#include "headless/json_util.hpp"
#include "engine/report/learning_report.hpp"
#include "engine/report/skill_figures.hpp"

namespace tactus::cli {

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
      "(skill_<scene>.json) and DIR/fig4_4.png (one panel per --scene).",
      {{"--skill", "SKILL", "skill file (tactus-headless skill build)"},
       {"--scene", "NAME|PATH", "scrape-elevated, scrape-ramp, scrape, or a scene file"},
       {"--updates", "N", "policy updates, 1 .. 100 (default 6)"},
       {"--episodes", "N", "episodes per update, 2 .. 1000 (default 20)"},
       {"--runs", "N", "independent learning runs, 1 .. 100 (default 3)"},
       {"--sigma", "S", "initial exploration, 0.01 .. 100 (default 1.5)"},
       {"--epsilon", "E", "REPS KL bound, 0.01 .. 10 (default 0.5)"},
       {"--threads", "T", "worker threads, 1 .. 256 (default: the machine's cores)"},
       {"--out", "DIR", "folder for results and figures (created if missing)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  spec.options[1].repeatable = true;
  return {spec, [](const Args& args) {
            const std::filesystem::path skill_path = args.text("--skill");
            tasks::Skill skill = io::load_skill(skill_path);
            tasks::LearnOptions o;
            o.updates = static_cast<int>(args.integer_or("--updates", 6, 1, 100));
            o.episodes = static_cast<int>(args.integer_or("--episodes", 20, 2, 1000));
            o.runs = static_cast<int>(args.integer_or("--runs", 3, 1, 100));
            o.initial_sigma = args.number_or("--sigma", o.initial_sigma, 0.01, 100.0);
            o.epsilon = args.number_or("--epsilon", 0.5, 0.01, 10.0);
            const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            o.threads = static_cast<int>(args.integer_or("--threads", cores, 1, 256));
            const std::string out = args.text_or("--out", "");
            if (!out.empty()) {
              std::error_code ec;
              std::filesystem::create_directories(out, ec);
              if (!std::filesystem::is_directory(out)) throw InputError("tactus-headless learn: --out: cannot create directory '" + out + "'");
            }
            std::vector<std::string> scenes = args.texts("--scene");
            if (scenes.empty()) throw InputError("tactus-headless learn: missing required option --scene NAME|PATH");
            std::vector<report::LearningCurve> curves;
            Json results = Json::array();
            for (const auto& name : scenes) {
              const auto scene = scene::load_scene(name);
              const auto total_sets = o.updates + 1;
              auto r = tasks::learn_feedback(skill, scene, o, args.seed(), [&](int run, int set, const tasks::SetStats& s) {
                progress("learn " + scene.name + ": run " + std::to_string(run + 1) + "/" + std::to_string(o.runs) + ", set " +
                         std::to_string(set) + "/" + std::to_string(total_sets - 1) + ": mean reward " +
                         io::format_number(s.run_mean.back()).substr(0, 8) + (s.failed ? ", failed episodes so far " + std::to_string(s.failed) : ""));
              });
              Json j = report::learn_json(scene.name, skill, r);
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
            if (!out.empty()) {
              const auto fig = (std::filesystem::path(out) / "fig4_4.png").string();
              report::write_reward_figure(fig, curves);
              j["figure"] = fig;
            }
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
