#include "engine/tasks/demonstration.hpp"

#include <algorithm>

#include "engine/robot/scene_robot.hpp"
#include "engine/sensors/tactile_sensor.hpp"

namespace tactus::tasks {

io::RecordedFrame recorded_frame(const world::World& world, const sensors::TactileFrame& frame, const robot::ArmSim* arm) {
  io::RecordedFrame r;
  if (arm != nullptr) r.joint_q_rad = arm->q();
  r.sensors = frame;
  r.hand = world.gripper().hand_pose();
  r.target = world.gripper().target();
  if (world.held_object() != nullptr) r.object_in_hand = world.in_hand_pose(*world.held_object());
  return r;
}

io::RecordingHeader recording_header(const scene::SceneSpec& scene, const std::string& task, const std::string& source,
                                     std::optional<std::uint64_t> seed, const SensorLayout& layout,
                                     const robot::ArmSim* arm) {
  io::RecordingHeader h;
  if (arm != nullptr) {
    const robot::RobotModel& model = arm->model();
    h.robot_urdf = scene.robot ? std::filesystem::path(scene.robot->urdf).filename().string() : model.name;
    for (int j : model.movable) h.joint_names.push_back(model.joints[static_cast<std::size_t>(j)].name);
  }
  h.task = task;
  h.scene = scene.name;
  h.source = source;
  h.object = scene.objects.empty() ? "" : scene.objects.front().model.name;
  h.seed = seed;
  h.physics_rate_hz = scene.physics.rate_hz;
  h.sensor_rate_hz = scene.sensor_rate_hz;
  h.layout = std::make_shared<SensorLayout>(layout);
  h.info["grip_force_n"] = scene.gripper.grip_force_n;
  return h;
}

DemonstrationSummary record_scrape_demonstration(const scene::SceneSpec& scene, const ScrapeScript& script,
                                                 std::uint64_t seed, const std::filesystem::path& path) {
  Rng rng(seed);
  world::World world(scene, rng.next_u64());
  const auto arm = robot::attach_scene_robot(world);  // scenes with [robot]: the arm carries the gripper
  sensors::TactileSensor sensor(world, scene.tactile);
  Rng script_rng = rng.split(1);
  const ScrapeDemonstration demo(world, script, script_rng);
  io::RecordingHeader header = recording_header(scene, "scrape", "scripted", seed, *sensor.layout(), arm.get());
  header.info["approach_end_s"] = demo.approach_end_s();
  header.info["scrape_end_s"] = demo.scrape_end_s();
  header.info["retreat_end_s"] = demo.retreat_end_s();
  io::RecordingWriter writer(path, header);
  DemonstrationSummary summary;
  sensor.add_listener([&](const sensors::TactileFrame& f) {
    writer.append(recorded_frame(world, f, arm.get()));
    summary.max_normal_force_n = std::max({summary.max_normal_force_n, f.normal_force_n[0], f.normal_force_n[1]});
  });
  while (world.time_s() < demo.duration_s()) {
    world.gripper().set_target(demo.target_at(world.time_s()));
    world.step();
  }
  writer.close();
  summary.frames = static_cast<int>(writer.frames_written());
  summary.duration_s = world.time_s();
  summary.approach_end_s = demo.approach_end_s();
  summary.scrape_end_s = demo.scrape_end_s();
  summary.retreat_end_s = demo.retreat_end_s();
  return summary;
}

}  // namespace tactus::tasks
