#include "algorithms/common/error.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command grasps_command() {
  CommandSpec spec{
      "grasps",
      "collect a grasp dataset: N grasps at random reachable in-hand poses, frames and true poses",
      "Each grasp puts the object's grip point (its file's [grasp] grip_point_m) within +-OFFSET cm\n"
      "of the pad centre with the handle at a random angle, closes the jaws with one grip force and\n"
      "records the frame(s) after settling with the true pose. Poses that would put the object into\n"
      "the palm or jaws are redrawn. Output: JSON Lines (docs/localization.md).",
      {{"--object", "NAME|PATH", "hammer, screwdriver, tape, saw, spatula, or an object file"},
       {"--count", "N", "number of grasps, 1 .. 10000 (thesis: 40)"},
       {"--out", "FILE", "dataset file to write (atomically)"},
       {"--force", "N", "grip force for every grasp, 0.5 .. 200 (default 15)"},
       {"--offset-cm", "D", "grip point offset range, 0 .. 8 (default: the object's, 2 for most tools)"},
       {"--angle-min", "DEG", "smallest handle angle, -360 .. 360 (default: the object's)"},
       {"--angle-max", "DEG", "largest handle angle, -360 .. 360 (default: the object's)"},
       {"--frames", "K", "frames recorded per grasp after settling, 1 .. 100 (default 1)"},
       {"--regrasp-cm", "D", "exploration: re-grasp D cm further along the handle after the frames and record as many again, -10 .. 10 (default: none)"},
       {"--phases", "", "also record every frame while the jaws close and the object settles, and while the hand lifts and holds (frames tagged closing|settling|lift; docs/localization.md)"},
       {"--lift-mm", "H", "with --phases: lift height, 0 .. 50 mm (default 5)"},
       {"--scene", "NAME|PATH", "scene giving gripper, table and [tactile] settings (default: grasp)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const auto object = scene::load_object(args.text("--object"));
            tasks::GraspCollectionOptions o;
            o.count = static_cast<int>(args.integer("--count", 1, 10000));
            const std::string out = args.text("--out");
            o.grip_force_n = args.number_or("--force", 15.0, 0.5, 200.0);
            if (args.has("--offset-cm")) o.offset_cm = args.number("--offset-cm", 0.0, 8.0);
            if (args.has("--angle-min")) o.angle_min_deg = args.number("--angle-min", -360.0, 360.0);
            if (args.has("--angle-max")) o.angle_max_deg = args.number("--angle-max", -360.0, 360.0);
            o.frames = static_cast<int>(args.integer_or("--frames", 1, 1, 100));
            if (args.has("--regrasp-cm")) o.regrasp_cm = args.number("--regrasp-cm", -10.0, 10.0);
            o.phases = args.has("--phases");
            if (args.has("--lift-mm") && !o.phases) throw InputError(args.prefix() + ": --lift-mm needs --phases");
            o.lift_mm = args.number_or("--lift-mm", 5.0, 0.0, 50.0);
            const auto base = scene::load_scene(args.text_or("--scene", "grasp"));
            const auto dataset = tasks::collect_grasps(base, object, o, args.seed(), [](int done, int total) {
              if (done % 10 == 0 || done == total) progress("grasps: " + std::to_string(done) + "/" + std::to_string(total));
            });
            io::write_grasp_dataset(out, dataset);
            Json j;
            j["object"] = object.name;
            j["grasps"] = dataset.grasps.size();
            j["out"] = out;
            j["grip_force_n"] = o.grip_force_n;
            double observations = 0;
            for (const auto& g : dataset.grasps) {
              observations += static_cast<double>((io::grasp_image(g, io::FrameChoice::kLast).pressure_kpa.array() > 0).count());
            }
            j["mean_active_cells"] = observations / static_cast<double>(dataset.grasps.size());
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
