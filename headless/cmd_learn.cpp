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
#include "engine/report/skill_figures.hpp"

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
  j["wall_s"] = r.wall_s;
  j["episodes_per_s"] = r.wall_s > 0 ? static_cast<double>(r.episodes_run) / r.wall_s : 0.0;
  j["real_time_factor"] = r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0;
  return j;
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
              Json j = learn_json(scene.name, skill, r);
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
