#include "engine/io/csv.hpp"
#include "engine/io/frame_json.hpp"
#include "engine/io/heatmap_png.hpp"
#include "engine/tasks/grasp.hpp"
#include "headless/commands.hpp"
#include "headless/json_util.hpp"

namespace tactus::cli {

Command grasp_command() {
  CommandSpec spec{
      "grasp",
      "grip an object at a chosen in-hand pose and report its true pose after settling",
      "The object's reference frame is put at (x, y) cm in the hand plane (origin midway between the\n"
      "two pad centres; x along the pad columns, y along the rows towards the fingertips) with its\n"
      "handle axis at ANGLE degrees from the x axis; then the jaws close and the object settles.",
      {{"--object", "NAME|PATH", "hammer, screwdriver, tape, saw, spatula, probe, or an object file"},
       {"--scene", "NAME|PATH", "scene whose gripper, table and sensor grip it (default grasp; e.g. grasp-narrow)"},
       {"--x", "CM", "x of the object frame in the hand plane, -30 .. 30 (it may lie off the pads)"},
       {"--y", "CM", "y of the object frame in the hand plane, -30 .. 30"},
       {"--angle", "DEG", "handle angle from the hand x axis, -360 .. 360"},
       {"--force", "N", "grip force, 0.5 .. 200 (default 15)"},
       {"--settle", "S", "settling time under gravity after closing, 0 .. 10 (default 0.5)"},
       {"--png", "FILE", "write both pads' heat maps side by side as a PNG"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            tasks::GraspRequest req;
            req.object = scene::load_object(args.text("--object"));
            req.pose.x_cm = args.number("--x", -30.0, 30.0);
            req.pose.y_cm = args.number("--y", -30.0, 30.0);
            req.pose.angle_deg = args.number("--angle", -360.0, 360.0);
            req.grip_force_n = args.number_or("--force", 15.0, 0.5, 200.0);
            req.settle_s = args.number_or("--settle", 0.5, 0.0, 10.0);
            const std::string png = args.text_or("--png", "");
            auto session = tasks::perform_grasp(scene::load_scene(args.text_or("--scene", "grasp")), req, args.seed());
            const tasks::GraspOutcome& outcome = session.outcome;
            Json out;
            out["object"] = req.object.name;
            out["scene"] = session.world->spec().name;
            out["requested_pose"] = in_hand_json(req.pose);
            out["true_pose"] = in_hand_json(outcome.true_pose);
            out["opening_m"] = outcome.opening_m;
            out["grip_force_n"] = outcome.grip_force_n;
            out["contact_count"] = outcome.contact_count;
            out["frame"] = io::frame_to_json(session.frame);
            if (!png.empty()) {
              io::HeatmapStyle style;
              style.title = req.object.name + " at x " + io::format_number(outcome.true_pose.x_cm).substr(0, 5) +
                            " cm, y " + io::format_number(outcome.true_pose.y_cm).substr(0, 5) + " cm, " +
                            io::format_number(outcome.true_pose.angle_deg).substr(0, 5) + " deg";
              io::write_heatmap_png(png, session.frame.pressure, style);
              out["png"] = png;
            }
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
