#include "engine/report/learning_report.hpp"

#include "engine/io/atomic_file.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/skill_json.hpp"

namespace tactus::report {

using Json = nlohmann::ordered_json;

Json learning_sets_json(const std::string& scene, const tasks::LearnResult& r) {
  Json j;
  j["scene"] = scene;
  Json sets = Json::array();
  for (const auto& s : r.sets) {
    sets.push_back({{"set", s.set}, {"mean_reward", s.mean}, {"standard_error", s.standard_error},
                    {"run_mean_reward", s.run_mean}, {"failed_episodes", s.failed}, {"kl", s.kl}});
  }
  j["sets"] = sets;
  j["zero_feedback"] = {{"mean_reward", r.zero_feedback_mean}, {"standard_error", r.zero_feedback_standard_error}};
  j["improvement"] = r.sets.back().mean - r.sets.front().mean;
  return j;
}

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

Json learning_timing_json(const std::string& scene, const tasks::LearnResult& r) {
  return {{"scene", scene},
          {"wall_s", r.wall_s},
          {"episodes_per_s", r.wall_s > 0 ? static_cast<double>(r.episodes_run) / r.wall_s : 0.0},
          {"real_time_factor", r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0}};
}

void write_learning_files(const std::filesystem::path& dir, const std::string& scene, const tasks::Skill& skill,
                          const tasks::LearnResult& r, int runs, const Json& task) {
  io::write_file_atomic(dir / ("learning_" + scene + ".json"), task.dump(1) + "\n");
  Eigen::MatrixXd table(static_cast<Eigen::Index>(r.sets.size()), 3 + runs);
  std::vector<std::string> header = {"set", "mean_reward", "standard_error"};
  for (int k = 0; k < runs; ++k) header.push_back("run_" + std::to_string(k));
  for (std::size_t s = 0; s < r.sets.size(); ++s) {
    table(static_cast<Eigen::Index>(s), 0) = r.sets[s].set;
    table(static_cast<Eigen::Index>(s), 1) = r.sets[s].mean;
    table(static_cast<Eigen::Index>(s), 2) = r.sets[s].standard_error;
    for (int k = 0; k < runs; ++k) table(static_cast<Eigen::Index>(s), 3 + k) = r.sets[s].run_mean[static_cast<std::size_t>(k)];
  }
  io::write_csv_atomic(dir / ("rewards_" + scene + ".csv"), header, table);
  tasks::Skill learned = skill;
  learned.feedback_theta = r.final_mean_over_runs;
  io::save_skill(dir / ("skill_" + scene + ".json"), learned);
}

}  // namespace tactus::report
