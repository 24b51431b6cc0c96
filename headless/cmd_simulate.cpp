#include <chrono>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/world.hpp"
#include "headless/commands.hpp"
#include "headless/json_util.hpp"

namespace tactus::cli {

Command simulate_command() {
  CommandSpec spec{
      "simulate",
      "run a scene for some simulated seconds and report speed and final body poses",
      "Scenes are the files in assets/scenes (by name) or any scene file (by path); see docs/scenes.md.",
      {{"--scene", "NAME|PATH", "scene to run (e.g. scrape, grasp, calibration)"},
       {"--seconds", "S", "simulated seconds, 0 .. 3600"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const auto scene = scene::load_scene(args.text("--scene"));
            const double seconds = args.number("--seconds", 0.0, 3600.0);
            world::World world(scene, args.seed());
            const auto arm = robot::attach_scene_robot(world);  // scenes with [robot]
            const auto t0 = std::chrono::steady_clock::now();
            world.step_seconds(seconds);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            Json out;
            out["scene"] = scene.name;
            out["simulated_s"] = world.time_s();
            out["wall_s"] = wall;
            out["steps"] = world.steps();
            out["physics_rate_hz"] = scene.physics.rate_hz;
            out["real_time_factor"] = wall > 0 ? world.time_s() / wall : 0.0;
            out["bodies"] = body_poses_json(world);
            if (arm) {
              Json q = Json::array();
              for (double v : arm->q()) q.push_back(v);
              out["robot"] = {{"urdf", scene.robot->urdf}, {"q_rad", q}};
            }
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
