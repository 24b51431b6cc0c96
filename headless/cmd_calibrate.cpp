#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/calibration.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command calibrate_command() {
  CommandSpec spec{
      "calibrate",
      "ball calibration of the cell positions (thesis 4.2.1): fitted spacing and offset per pad",
      "A 2 cm ball is pressed between the pads near every cell of a pad (placed within +-20% of a\n"
      "pitch of the cell centre); the activated cell and the ball's true hand-plane position give\n"
      "x = m1 col + b1 and y = m2 row + b2 by linear regression. Compare with the scene's [tactile]\n"
      "pitch (e.g. a scene file with [tactile.pad0] pitch_mm = [21.2, 20.0]).",
      {{"--pad", "0|1", "calibrate one pad (default: both)"},
       {"--scene", "NAME|PATH", "scene with the probe (default: calibration)"},
       {"--force", "N", "press force, 0.5 .. 50 (default 5)"},
       {"--seed", "N", "seed of the ball placements and sensor noise (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            tasks::CalibrationOptions options;
            if (args.has("--pad")) options.pad = args.choice("--pad", {"0", "1"}) == "0" ? 0 : 1;
            options.grip_force_n = args.number_or("--force", 5.0, 0.5, 50.0);
            const auto scene = scene::load_scene(args.text_or("--scene", "calibration"));
            const bool json = args.has("--json");
            const auto result = tasks::calibrate_pads(scene, options, args.seed(), [&](int done, int total) {
              if (done % 16 == 0 || done == total) progress("calibrate: " + std::to_string(done) + "/" + std::to_string(total) + " presses");
            });
            Json out;
            out["scene"] = scene.name;
            out["pads"] = Json::array();
            for (int p = 0; p < 2; ++p) {
              if (options.pad != -1 && options.pad != p) continue;
              const auto& c = result[static_cast<std::size_t>(p)];
              const auto& g = scene.tactile.pads[static_cast<std::size_t>(p)];
              out["pads"].push_back({{"pad", p},
                                     {"presses", c.presses},
                                     {"spacing_x_mm", 1000.0 * c.m1_m},
                                     {"spacing_y_mm", 1000.0 * c.m2_m},
                                     {"offset_x_mm", 1000.0 * c.b1_m},
                                     {"offset_y_mm", 1000.0 * c.b2_m},
                                     {"rms_x_mm", 1000.0 * c.rms_x_m},
                                     {"rms_y_mm", 1000.0 * c.rms_y_m},
                                     {"configured_pitch_mm", {1000.0 * g.pitch_x_m, 1000.0 * g.pitch_y_m}}});
            }
            print_result(out, json);
            return 0;
          }};
}

}  // namespace tactus::cli
