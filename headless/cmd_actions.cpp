#include <algorithm>
#include <filesystem>
#include <thread>

#include "algorithms/common/error.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/inhand_actions.hpp"
#include "headless/commands.hpp"
#include "headless/json_util.hpp"

namespace tactus::cli {

Json action_summary_json(const tasks::ActionSummary& s) {
  Json j;
  j["file"] = s.file.string();
  j["task"] = tasks::action_name(s.params.action);
  j["seed"] = s.seed;
  j["frames"] = s.frames;
  j["duration_s"] = s.duration_s;
  j["start_pose"] = in_hand_json(s.params.start_pose);
  j["push_direction_deg"] = s.params.push_direction_deg;
  j["distance_cm"] = 100.0 * s.params.distance_m;
  j["speed_cm_s"] = 100.0 * s.params.speed_mps;
  j["first_pose"] = in_hand_json(s.first_pose);
  j["last_pose"] = in_hand_json(s.last_pose);
  j["travel_cm"] = s.travel_cm;
  j["turn_deg"] = s.turn_deg;
  j["max_image_change_kpa"] = s.max_image_change_kpa;
  return j;
}

Command actions_command() {
  CommandSpec spec{
      "actions",
      "record in-hand push and pull actions (thesis 4.3): a pusher slides the held tool through the grip",
      "The gripper holds the tool by its handle; a kinematic pusher presses on the handle's end and drives\n"
      "the tool along its axis through the closed jaws (push), or presses on the far end and drives it back\n"
      "(pull, i.e. pushed from the other side). The handle angle, start position, push direction, distance\n"
      "and speed vary per action (seeded). Each action is a recording DIR/push_NN.jsonl or DIR/pull_NN.jsonl\n"
      "(task \"push\" / \"pull\"; docs/timeseries.md has the protocol), streamed while it is made.",
      {{"--object", "NAME|PATH", "the held tool (default screwdriver)"},
       {"--count", "N", "actions of each kind, 1 .. 500 (default 30: 60 in all)"},
       {"--out", "DIR", "folder for the recordings (created if missing)"},
       {"--scene", "NAME|PATH", "scene giving gripper, table and [tactile] settings (default: grasp)"},
       {"--threads", "T", "worker threads, 1 .. 256 (default: the machine's cores)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const auto object = scene::load_object(args.text_or("--object", "screwdriver"));
            tasks::ActionSetOptions o;
            o.count = static_cast<int>(args.integer_or("--count", 30, 1, 500));
            const std::filesystem::path dir = args.text("--out");
            const auto base = scene::load_scene(args.text_or("--scene", "grasp"));
            const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
            o.threads = static_cast<int>(args.integer_or("--threads", cores, 1, 256));
            const auto actions = tasks::record_inhand_actions(base, object, o, args.seed(), dir, [](int done, int total) {
              if (done % 10 == 0 || done == total) progress("actions: " + std::to_string(done) + "/" + std::to_string(total));
            });
            Json list = Json::array();
            double travel[2] = {0, 0}, change[2] = {0, 0};
            for (const auto& a : actions) {
              list.push_back(action_summary_json(a));
              const int k = a.params.action == tasks::InHandAction::kPush ? 0 : 1;
              travel[k] += a.travel_cm / o.count;
              change[k] += a.max_image_change_kpa / o.count;
            }
            Json j;
            j["object"] = object.name;
            j["scene"] = base.name;
            j["out"] = dir.string();
            j["count_per_action"] = o.count;
            j["mean_travel_cm"] = {{"push", travel[0]}, {"pull", travel[1]}};
            j["mean_max_image_change_kpa"] = {{"push", change[0]}, {"pull", change[1]}};
            j["actions"] = list;
            print_result(j, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
