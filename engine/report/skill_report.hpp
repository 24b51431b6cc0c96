#pragma once
// What `tactus-headless skill build` prints about a built skill, built here (below the front ends)
// so the CLI and the Python package (tactus.skill.build) report the same JSON.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/io/recording.hpp"
#include "engine/tasks/skill.hpp"

namespace tactus::report {

struct Demonstrations {
  std::vector<io::Recording> recordings;
  std::vector<std::string> names;  // the files' paths, as read
};
// The recordings (*.jsonl) of `dir` a skill is built from, as `skill build` picks them: a recording
// that says it did not run to its end (format version 2 and later) is refused, naming each, unless
// `allow_incomplete`; a version 1 file cannot say and is used. Messages start with `who`.
Demonstrations read_demonstrations(const std::filesystem::path& dir, bool allow_incomplete, const std::string& who);

// skill (the file written), demonstrations, demonstrations_used (file, completeness), frames, components, explained variance, phase
// boundaries, feedback weights, alignment and, for voting alignment, each demonstration's
// first-image localization error. `names` are the recordings' paths as read.
nlohmann::ordered_json skill_build_json(const std::filesystem::path& out, const std::vector<std::string>& names,
                                        const std::vector<io::Recording>& demos, const tasks::Skill& skill,
                                        const tasks::SkillBuildReport& build);

}  // namespace tactus::report
