#pragma once
// What `tactus-headless learn` prints and writes, built here (below the front ends) so the CLI,
// `reproduce all` and the Python package (tactus.learn) give the same JSON and the same files.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/tasks/learning.hpp"
#include "engine/tasks/skill.hpp"

namespace tactus::report {

// The part of a learning result that `learn` and `reproduce all` write alike: scene, the evaluation
// sets, the zero-feedback baseline and the improvement (docs/scraping.md, docs/reproduction.md).
nlohmann::ordered_json learning_sets_json(const std::string& scene, const tasks::LearnResult& r);
// One task of `learn --json` (its "tasks" entries): the sets, the final weights by phase with their
// standard errors, the weights of every run and the episode count and simulated time (no wall
// clock: the result files are the same bytes for the same seed, resumed or not).
nlohmann::ordered_json learn_json(const std::string& scene, const tasks::Skill& skill, const tasks::LearnResult& r);
// The wall clock of one scene's learning (`learn`'s "timing" entries and DIR/timing.json).
nlohmann::ordered_json learning_timing_json(const std::string& scene, const tasks::LearnResult& r);
// `learn --out DIR` for one scene: DIR/learning_<scene>.json (`task`), rewards_<scene>.csv and the
// skill with the learned weights, skill_<scene>.json; each written atomically.
void write_learning_files(const std::filesystem::path& dir, const std::string& scene, const tasks::Skill& skill,
                          const tasks::LearnResult& r, int runs, const nlohmann::ordered_json& task);

}  // namespace tactus::report
