#pragma once
// Command line of the desktop studio `tactus`. No GUI code.
#include <cstdint>
#include <string>
#include <vector>

namespace tactus::app {

struct AppOptions {
  std::string scene = "scrape";
  std::uint64_t seed = 0;
  int width = 1280;
  int height = 800;
  long long max_frames = -1;   // quit after this many frames (< 0: never)
  double max_seconds = -1.0;   // quit after this much wall time since the first frame (< 0: never)
  std::string screenshot;      // save the window here when quitting
  std::string screenshot_dir = ".";  // where F12 / Ctrl+P screenshots go
  std::string input_script;
  std::string summary;         // JSON summary written on exit
  std::string record_dir = "tactus-recordings";  // takes, demonstrations and skills of the recording panel
  std::string status;          // JSON status written after the first frames (window, gripper pixel)
  double max_fps = 60.0;       // frame limiter (0: none)
  bool vsync = false;
  int msaa = 0;
  bool paused = false;         // start with the simulation paused
  bool help = false;
};

// Throws InputError with a message naming the option and what is allowed.
AppOptions parse_app_options(const std::vector<std::string>& args);
std::string app_usage();

}  // namespace tactus::app
