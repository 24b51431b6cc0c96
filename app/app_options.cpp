#include "app/app_options.hpp"

#include <charconv>
#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"

namespace tactus::app {

namespace {

double number(const std::string& flag, const std::string& v, double lo, double hi) {
  double x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || p != v.data() + v.size() || !std::isfinite(x)) {
    throw InputError("tactus: " + flag + ": '" + v + "' is not a number; allowed: " + io::format_number(lo) + " .. " +
                     io::format_number(hi));
  }
  if (x < lo || x > hi) {
    throw InputError("tactus: " + flag + ": '" + v + "' is out of range; allowed: " + io::format_number(lo) + " .. " +
                     io::format_number(hi));
  }
  return x;
}

long long integer(const std::string& flag, const std::string& v, long long lo, long long hi) {
  long long x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || p != v.data() + v.size()) {
    throw InputError("tactus: " + flag + ": '" + v + "' is not an integer; allowed: " + std::to_string(lo) + " .. " +
                     std::to_string(hi));
  }
  if (x < lo || x > hi) {
    throw InputError("tactus: " + flag + ": '" + v + "' is out of range; allowed: " + std::to_string(lo) + " .. " +
                     std::to_string(hi));
  }
  return x;
}

}  // namespace

std::string app_usage() {
  return "usage: tactus [options]\n\n"
         "The Tactus teaching studio: drag the simulated gripper, watch both tactile arrays live.\n"
         "Press F1 in the app for the controls. See docs/studio.md.\n\n"
         "options:\n"
         "  --scene NAME|PATH     scene to open (default scrape; see assets/scenes)\n"
         "  --seed N              seed of every random choice (default 0)\n"
         "  --width W --height H  window size, 320 .. 8192 x 240 .. 8192 (default 1280 x 800)\n"
         "  --paused              start with the simulation paused\n"
         "  --frames N            quit after N frames (1 .. 10^9)\n"
         "  --seconds S           quit after S seconds of wall time since the first frame (0.01 .. 86400)\n"
         "  --screenshot PATH     save the window to PATH (PNG) when quitting\n"
         "  --screenshot-dir DIR  where F12 screenshots go (default: the current directory)\n"
         "  --input-script FILE   play scripted mouse and key input (format: docs/studio.md)\n"
         "  --summary FILE        write a JSON summary on exit (frame rate, launch time, tactile maxima)\n"
         "  --record-dir DIR      where recordings, demonstrations and skills go (default tactus-recordings)\n"
         "  --status FILE         write a JSON status after the first frames (window, gripper pixel)\n"
         "  --max-fps F           frame limiter, 0 (off) .. 1000 (default 60)\n"
         "  --vsync               wait for the display's vertical sync\n"
         "  --msaa N              multisampling of the window, 0 .. 16 (default 0: llvmpipe pays 2-3x per sample)\n"
         "  --help                this text\n";
}

AppOptions parse_app_options(const std::vector<std::string>& args) {
  AppOptions o;
  const std::vector<std::string> valued = {"--scene",      "--seed",           "--width",   "--height",
                                           "--frames",     "--seconds",        "--screenshot", "--screenshot-dir",
                                           "--input-script", "--summary",      "--status",  "--max-fps",
                                           "--msaa",       "--record-dir"};
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      o.help = true;
      continue;
    }
    if (a == "--vsync") {
      o.vsync = true;
      continue;
    }
    if (a == "--paused") {
      o.paused = true;
      continue;
    }
    bool known = false;
    for (const auto& v : valued) known = known || v == a;
    if (!known) {
      throw InputError("tactus: unknown option '" + a +
                       "' (allowed: --scene, --seed, --width, --height, --paused, --frames, --seconds, --screenshot, "
                       "--screenshot-dir, --input-script, --record-dir, --summary, --status, --max-fps, --vsync, --msaa, --help)");
    }
    if (i + 1 >= args.size()) throw InputError("tactus: " + a + " needs a value");
    const std::string& v = args[++i];
    if (v.empty()) throw InputError("tactus: " + a + ": empty value");
    if (a == "--scene") o.scene = v;
    if (a == "--seed") o.seed = static_cast<std::uint64_t>(integer(a, v, 0, 9223372036854775807LL));
    if (a == "--width") o.width = static_cast<int>(integer(a, v, 320, 8192));
    if (a == "--height") o.height = static_cast<int>(integer(a, v, 240, 8192));
    if (a == "--frames") o.max_frames = integer(a, v, 1, 1000000000LL);
    if (a == "--seconds") o.max_seconds = number(a, v, 0.01, 86400.0);
    if (a == "--screenshot") o.screenshot = v;
    if (a == "--screenshot-dir") o.screenshot_dir = v;
    if (a == "--input-script") o.input_script = v;
    if (a == "--summary") o.summary = v;
    if (a == "--status") o.status = v;
    if (a == "--record-dir") o.record_dir = v;
    if (a == "--max-fps") o.max_fps = number(a, v, 0.0, 1000.0);
    if (a == "--msaa") o.msaa = static_cast<int>(integer(a, v, 0, 16));
  }
  if (!o.screenshot.empty()) {
    std::string ext = o.screenshot.size() >= 4 ? o.screenshot.substr(o.screenshot.size() - 4) : "";
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".png") throw InputError("tactus: --screenshot: '" + o.screenshot + "' must end in .png");
  }
  return o;
}

}  // namespace tactus::app
