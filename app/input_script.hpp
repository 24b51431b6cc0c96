#pragma once
// Scripted mouse and keyboard input for the studio (`tactus --input-script FILE`), so that tests
// and demos drive the real app through the same path as a person's mouse. One event per line:
//
//   TIME COMMAND [ARGS]        TIME: seconds since the first frame, never decreasing
//   move X Y [over D]          cursor to window pixel (X, Y), gliding over D seconds
//   move ANCHOR [DX DY] [over D]   cursor to a scene point: gripper (palm centre), hand (grasp
//                              centre) or table (a table point in front of the hand), + offset
//   move by DX DY [over D]     relative to where the cursor is
//   down [left|right|middle]   press a button (default left)
//   up [left|right|middle]     release it
//   hold MODS                  keep modifiers held: none, shift, ctrl, alt, or e.g. shift+ctrl
//   wheel N                    N wheel steps (positive zooms in)
//   key [MODS+]NAME            a key press, e.g. key space, key ctrl+r, key f1 (names: app/input.cpp)
//   screenshot PATH            save the window to PATH (PNG)
//   quit                       end the app
//
// '#' starts a comment. While a script runs it owns the mouse; real keys still work. No GUI code.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/input.hpp"

namespace tactus::app {

struct ScriptOutput {
  std::vector<KeyPress> keys;
  std::vector<std::string> screenshots;
  bool quit = false;
};

// Window pixel of a named scene point, or nullopt if the name is unknown or off screen.
using AnchorResolver = std::function<std::optional<Eigen::Vector2d>(const std::string& name)>;

class InputScript {
 public:
  // Throws InputError naming `file`, the line and what is wrong.
  static InputScript parse(const std::string& text, const std::string& file);
  static InputScript load(const std::filesystem::path& path);

  // Plays the events up to time `t_s` into `pointer` (persistent state) and `out`.
  void apply(double t_s, PointerState& pointer, ScriptOutput& out, const AnchorResolver& anchors);
  [[nodiscard]] bool finished() const { return next_ >= events_.size() && !glide_; }
  [[nodiscard]] double duration_s() const { return events_.empty() ? 0.0 : events_.back().t; }
  [[nodiscard]] std::size_t size() const { return events_.size(); }

  static const std::vector<std::string>& anchor_names();

 private:
  enum class Kind { kMove, kMoveAnchor, kMoveBy, kDown, kUp, kHold, kWheel, kKey, kScreenshot, kQuit };
  struct Event {
    double t = 0.0;
    Kind kind = Kind::kMove;
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // target, offset or delta
    std::string text;                              // anchor name or path
    double over_s = 0.0;
    int button = 0;  // 0 left, 1 right, 2 middle
    Modifiers mods;
    double wheel = 0.0;
    KeyPress key;
    int line = 0;
    std::string file;
  };
  struct Glide {
    double t0, t1;
    Eigen::Vector2d from, to;
  };

  std::vector<Event> events_;
  std::size_t next_ = 0;
  std::optional<Glide> glide_;
};

}  // namespace tactus::app
