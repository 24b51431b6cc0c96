#pragma once
// What the scraping tests with and without the arm (tests/engine/scraping, tests/engine/arm_tasks)
// start from and check alike: scripted demonstrations recorded in a scene and the skill built from
// them; the skill's phases against the script; learned weights against no feedback.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/io/recording.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/episode.hpp"
#include "engine/tasks/skill.hpp"

namespace tactus::testing {

struct TaughtSkill {
  std::vector<tasks::DemonstrationSummary> summaries;
  std::vector<io::Recording> demos;
  std::vector<std::string> names;  // the recordings' paths
  tasks::SkillBuildReport report;
  std::unique_ptr<tasks::Skill> skill;
};

// `count` scripted demonstrations (seeds 100, 101, ...) in `scene`, recorded into `dir`, read back,
// and the skill built from them with the default options.
inline std::unique_ptr<TaughtSkill> teach_scrape_skill(const scene::SceneSpec& scene, const std::filesystem::path& dir,
                                                       int count = 4) {
  auto t = std::make_unique<TaughtSkill>();
  std::filesystem::create_directories(dir);
  for (int i = 0; i < count; ++i) {
    const auto path = dir / ("demo_" + std::to_string(i) + ".jsonl");
    t->summaries.push_back(tasks::record_scrape_demonstration(scene, tasks::ScrapeScript{}, 100 + i, path));
    t->demos.push_back(io::read_recording(path));
    t->names.push_back(path.string());
  }
  t->skill = std::make_unique<tasks::Skill>(tasks::build_skill(t->demos, t->names, {}, &t->report));
  return t;
}

// Demonstrations whose found contact begins and ends within 0.7 s of the script's end of the
// approach and of the stroke (contact begins a little before the approach's end, as the target
// goes below the touching height, and ends shortly after the stroke's).
inline int demos_whose_phases_match_the_script(const tasks::Skill& s, const std::vector<tasks::DemonstrationSummary>& summaries) {
  int matched = 0;
  for (std::size_t d = 0; d < summaries.size(); ++d) {
    const auto& b = s.phase_summary.demo_boundaries_s[d];
    EXPECT_EQ(b.size(), 4u);
    if (b.size() != 4u) continue;
    EXPECT_LT(b[1], b[2]);
    const bool down = std::abs(b[1] - summaries[d].approach_end_s) < 0.7;
    const bool back = std::abs(b[2] - summaries[d].scrape_end_s) < 0.7;
    matched += (down && back) ? 1 : 0;
  }
  return matched;
}

struct LearnedAndZero {
  double learned = 0.0, zero = 0.0;  // rewards summed over the same three worlds
};

// The learned weights (the policy's mean) against no feedback, on the same worlds.
inline LearnedAndZero learned_and_zero_rewards(const tasks::Skill& skill, const scene::SceneSpec& scene,
                                               const Eigen::VectorXd& theta) {
  const tasks::EpisodeRunner runner(skill, scene);
  LearnedAndZero r;
  for (std::uint64_t seed : {901, 902, 903}) {
    r.learned += runner.run(theta, seed).reward;
    r.zero += runner.run(Eigen::VectorXd::Zero(skill.feedback_size()), seed).reward;
  }
  return r;
}

}  // namespace tactus::testing
