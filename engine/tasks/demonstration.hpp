#pragma once
// Recording a demonstration: a world of the scene, its sensors, a script that moves the impedance
// target, and a recording streamed to disk frame by frame.
#include <cstdint>
#include <filesystem>
#include <functional>

#include "engine/io/recording.hpp"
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
// sensor noise) and streams it to `path`.
DemonstrationSummary record_scrape_demonstration(const scene::SceneSpec& scene, const ScrapeScript& script,
                                                 std::uint64_t seed, const std::filesystem::path& path);

// The frame to record from a world's current state and its sensor's latest frame.
io::RecordedFrame recorded_frame(const world::World& world, const sensors::TactileFrame& frame);
io::RecordingHeader recording_header(const scene::SceneSpec& scene, const std::string& task, const std::string& source,
                                     std::optional<std::uint64_t> seed, const SensorLayout& layout);

}  // namespace tactus::tasks
