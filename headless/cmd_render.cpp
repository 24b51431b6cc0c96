// tactus-headless render: the studio's view of a scene drawn without any display, through an EGL
// surfaceless context and the same renderer the desktop app uses.
#ifdef TACTUS_HAVE_RENDER

#include <chrono>
#include <cmath>
#include <filesystem>

#include "engine/render/default_view.hpp"
#include "engine/render/image_file.hpp"
#include "engine/render/offscreen_renderer.hpp"
#include "algorithms/common/error.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command render_command() {
  CommandSpec spec{
      "render",
      "draw a scene as the studio shows it, into a PNG file, without a display (EGL)",
      "The scene is built with --seed, optionally simulated for --seconds, and drawn from the studio's\n"
      "default view (or the orbit camera given by --yaw/--pitch/--distance) with lighting, the floor\n"
      "and table grids, the gripper's shadow, the arm of a scene with [robot] (its URDF visuals) and\n"
      "the pads' cells coloured by the tactile sensor's pressure (viridis, 0 .. --tint-max kPa; the\n"
      "cells also show on the back of each jaw).\n"
      "The same scene, seed and options give the same pixels.\n"
      "The image is written atomically (temporary file, then rename).",
      {{"--scene", "NAME|PATH", "scene to draw (e.g. scrape, grasp, calibration)"},
       {"--out", "FILE.png", "output image (PNG)"},
       {"--width", "W", "image width in pixels, 16 .. 8192 (default 1280)"},
       {"--height", "H", "image height in pixels, 16 .. 8192 (default 800)"},
       {"--seconds", "S", "simulate this long before drawing, 0 .. 60 (default 0)"},
       {"--yaw", "DEG", "camera yaw about the vertical, -360 .. 360 (default: studio view)"},
       {"--pitch", "DEG", "camera elevation, -89 .. 89 (default: studio view)"},
       {"--distance", "M", "camera distance from its target, 0.08 .. 15 (default: studio view)"},
       {"--samples", "N", "multisampling, 0 (off) .. 16 (default 4)"},
       {"--no-shadows", "", "do not draw shadows"},
       {"--no-tint", "", "do not colour the pads' cells by the tactile sensor's pressure"},
       {"--tint-max", "KPA", "pressure at the top of the pad colour scale, 1 .. 1000 (default 60)"},
       {"--no-grid", "", "do not draw the floor and table grids"},
       {"--repeat", "N", "draw N times and report the mean draw time (for measuring), 1 .. 10000 (default 1)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const std::string out_path = args.text("--out");
            const auto width = static_cast<int>(args.integer_or("--width", 1280, 16, 8192));
            const auto height = static_cast<int>(args.integer_or("--height", 800, 16, 8192));
            const double seconds = args.number_or("--seconds", 0.0, 0.0, 60.0);
            const auto samples = static_cast<int>(args.integer_or("--samples", 4, 0, 16));
            {
              std::string ext = std::filesystem::path(out_path).extension().string();
              for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
              if (ext != ".png") throw InputError(args.prefix() + ": --out: '" + out_path + "' must end in .png");
            }
            const auto scene = scene::load_scene(args.text("--scene"));
            const double tint_max = args.number_or("--tint-max", 60.0, 1.0, 1000.0);
            world::World world(scene, args.seed());
            const auto arm = robot::attach_scene_robot(world);  // scenes with [robot], as `simulate` runs them
            sensors::TactileSensor sensor(world);
            world.step_seconds(seconds);
            const sensors::TactileFrame& frame = sensor.read_now();
            render::OrbitCamera camera = render::default_view(world, arm.get());
            camera.yaw_deg = args.number_or("--yaw", camera.yaw_deg, -360.0, 360.0);
            camera.pitch_deg = args.number_or("--pitch", camera.pitch_deg, -89.0, 89.0);
            camera.distance_m = args.number_or("--distance", camera.distance_m, 0.08, 15.0);
            render::RenderOptions options;
            options.shadows = !args.has("--no-shadows");
            options.grid = !args.has("--no-grid");
            options.tint_pads = !args.has("--no-tint");
            options.tint_max_kpa = tint_max;
            const auto t0 = std::chrono::steady_clock::now();
            render::OffscreenRenderer renderer;
            const auto t1 = std::chrono::steady_clock::now();
            const auto repeat = args.integer_or("--repeat", 1, 1, 10000);
            cv::Mat image = renderer.render(world, camera, width, height, options, &frame, samples, arm.get());
            const auto t2 = std::chrono::steady_clock::now();
            for (long long i = 1; i < repeat; ++i) image = renderer.render(world, camera, width, height, options, &frame, samples, arm.get());
            const auto t3 = std::chrono::steady_clock::now();
            render::write_png(out_path, image);
            Json out;
            out["out"] = out_path;
            out["scene"] = scene.name;
            out["width"] = width;
            out["height"] = height;
            out["simulated_s"] = world.time_s();
            out["arm"] = arm ? Json(arm->model().name) : Json(nullptr);
            out["max_pressure_kpa"] = frame.pressure.pressure_kpa.size() ? frame.pressure.pressure_kpa.maxCoeff() : 0.0;
            out["renderer"] = renderer.gl_renderer();
            out["context_s"] = std::chrono::duration<double>(t1 - t0).count();
            out["first_draw_s"] = std::chrono::duration<double>(t2 - t1).count();
            if (repeat > 1) out["mean_draw_s"] = std::chrono::duration<double>(t3 - t2).count() / static_cast<double>(repeat - 1);
            out["camera"] = {{"target_m", {camera.target.x(), camera.target.y(), camera.target.z()}},
                             {"yaw_deg", camera.yaw_deg},
                             {"pitch_deg", camera.pitch_deg},
                             {"distance_m", camera.distance_m}};
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli

#endif  // TACTUS_HAVE_RENDER
