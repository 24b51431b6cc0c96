#pragma once
// The figures of the scraping skill (PNG): Fig. 3.1 (first component's trajectory and its
// coefficients on both pads), Fig. 3.2 (similarity matrix and phases of a demonstration) and
// Fig. 4.4 (mean reward with standard-error bars per policy update, one panel per task).
#include <filesystem>
#include <string>
#include <vector>

#include "engine/tasks/learning.hpp"
#include "engine/tasks/skill.hpp"

namespace tactus::report {

void write_component_figure(const std::filesystem::path& path, const tasks::Skill& skill,
                            const tasks::SkillBuildReport& report);
void write_phase_figure(const std::filesystem::path& path, const tasks::Skill& skill,
                        const tasks::SkillBuildReport& report);
struct LearningCurve {
  std::string scene;
  tasks::LearnResult result;
};
void write_reward_figure(const std::filesystem::path& path, const std::vector<LearningCurve>& curves);

}  // namespace tactus::report
