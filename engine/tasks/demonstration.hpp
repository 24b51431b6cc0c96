#pragma once
// Recording a demonstration: a world of the scene, its sensors, a script that moves the impedance
// target, and a recording streamed to disk frame by frame.
#include <cstdint>
#include <filesystem>
#include <functional>

#include "engine/io/recording.hpp"
#include "engine/robot/arm_sim.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/scrape_demo.hpp"

namespace tactus::tasks {

struct DemonstrationSummary {
  int frames = 0;
  double duration_s = 0.0;
  double approach_end_s = 0.0, scrape_end_s = 0.0, retreat_end_s = 0.0;  // as scripted
  double max_normal_force_n = 0.0;
};

// Performs one scripted scraping demonstration in `scene` (seed fixes its variations and the
// sensor noise) and streams it to `path`. A scene with [robot] has its arm carry the gripper
// (the script moves the arm's Cartesian impedance target) and its joint angles recorded.
DemonstrationSummary record_scrape_demonstration(const scene::SceneSpec& scene, const ScrapeScript& script,
                                                 std::uint64_t seed, const std::filesystem::path& path);

// The frame to record from a world's current state and its sensor's latest frame; with the arm
// of a scene with [robot] (robot::attach_scene_robot), also its joint angles.
io::RecordedFrame recorded_frame(const world::World& world, const sensors::TactileFrame& frame,
                                 const robot::ArmSim* arm = nullptr);
// With `arm`, the header names the robot (its URDF file's name, not its path, so that the bytes
// do not depend on where the checkout is) and its joints in the order of the frames' angles.
io::RecordingHeader recording_header(const scene::SceneSpec& scene, const std::string& task, const std::string& source,
                                     std::optional<std::uint64_t> seed, const SensorLayout& layout,
                                     const robot::ArmSim* arm = nullptr);

}  // namespace tactus::tasks
