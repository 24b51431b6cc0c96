#include <filesystem>

#include "algorithms/common/error.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/demonstration.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

Command teach_command() {
  CommandSpec spec{
      "teach",
      "record scripted demonstrations of a task (what a person would teach), one file each",
      "The scripted demonstrator drives the impedance target of the gripper holding the spatula the way\n"
      "a hand would: down to the table, along it with gentle pressure, up and back. Timing, path and\n"
      "pressure vary between demonstrations (seeded). Each demonstration is a recording\n"
      "DIR/demo_NN.jsonl (JSON Lines, streamed while recorded; format in docs/recordings.md).",
      {{"--task", "scrape", "the task to demonstrate (scrape)"},
       {"--demos", "N", "number of demonstrations, 1 .. 100"},
       {"--out", "DIR", "folder for the recordings (created if missing)"},
       {"--scene", "NAME|PATH", "scene to demonstrate in (default: scrape)"},
       {"--seed", "N", "seed of every random choice (default 0)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            (void)args.choice("--task", {"scrape"});  // the only task so far: checked, not used
            const int n = static_cast<int>(args.integer("--demos", 1, 100));
            const std::filesystem::path dir = args.text("--out");
            const auto scene = scene::load_scene(args.text_or("--scene", "scrape"));
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            if (!std::filesystem::is_directory(dir)) {
              throw InputError("tactus-headless teach: --out: cannot create directory '" + dir.string() + "'");
            }
            const Rng master(args.seed());
            Json demos = Json::array();
            for (int i = 0; i < n; ++i) {
              char name[32];
              std::snprintf(name, sizeof name, "demo_%02d.jsonl", i);
              const auto path = dir / name;
              const std::uint64_t seed = master.split(static_cast<std::uint64_t>(i)).next_u64() >> 1;
              const auto s = tasks::record_scrape_demonstration(scene, tasks::ScrapeScript{}, seed, path);
              progress("teach: " + std::to_string(i + 1) + "/" + std::to_string(n) + " " + path.string() + " (" +
                       std::to_string(s.frames) + " frames)");
              demos.push_back({{"file", path.string()},
                               {"seed", seed},
                               {"frames", s.frames},
                               {"duration_s", s.duration_s},
                               {"phase_ends_s", {s.approach_end_s, s.scrape_end_s, s.retreat_end_s}},
                               {"max_normal_force_n", s.max_normal_force_n}});
            }
            Json out;
            out["task"] = "scrape";
            out["scene"] = scene.name;
            out["out"] = dir.string();
            out["demonstrations"] = demos;
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
