#include "app/input_script.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::app {

namespace {

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError("input script '" + file + "', line " + std::to_string(line) + ": " + what);
}

std::optional<double> to_number(const std::string& s) {
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (s.empty() || ec != std::errc() || p != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<Modifiers> parse_mods(const std::string& s) {
  Modifiers m;
  if (s == "none") return m;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, '+')) {
    if (part == "shift") {
      m.shift = true;
    } else if (part == "ctrl") {
      m.ctrl = true;
    } else if (part == "alt") {
      m.alt = true;
    } else {
      return std::nullopt;
    }
  }
  return m;
}

int parse_button(const std::vector<std::string>& w, std::size_t i, const std::string& file, int line) {
  if (w.size() <= i) return 0;
  if (w.size() > i + 1) fail(file, line, "too many words after '" + w[i - 1] + "'");
  if (w[i] == "left") return 0;
  if (w[i] == "right") return 1;
  if (w[i] == "middle") return 2;
  fail(file, line, "unknown button '" + w[i] + "'; use left, right or middle");
}

}  // namespace

const std::vector<std::string>& InputScript::anchor_names() {
  static const std::vector<std::string> names = {"gripper", "hand", "table"};
  return names;
}

InputScript InputScript::parse(const std::string& text, const std::string& file) {
  InputScript script;
  std::stringstream in(text);
  std::string raw;
  int line = 0;
  double last_t = 0.0;
  while (std::getline(in, raw)) {
    ++line;
    if (auto hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
    std::stringstream words_in(raw);
    std::vector<std::string> w;
    for (std::string s; words_in >> s;) w.push_back(s);
    if (w.empty()) continue;
    Event ev;
    ev.line = line;
    ev.file = file;
    const auto t = to_number(w[0]);
    if (!t || *t < 0) fail(file, line, "'" + w[0] + "' is not a time in seconds (a number >= 0)");
    if (*t < last_t) fail(file, line, "time " + w[0] + " is earlier than the line before; times must not decrease");
    ev.t = last_t = *t;
    if (w.size() < 2) fail(file, line, "a command must follow the time");
    const std::string& cmd = w[1];
    // Optional trailing "over D".
    auto take_over = [&](std::size_t& n) {
      if (n >= 2 && w[n - 2] == "over") {
        const auto d = to_number(w[n - 1]);
        if (!d || *d < 0) fail(file, line, "'over' needs a duration in seconds >= 0");
        ev.over_s = *d;
        n -= 2;
      }
    };
    if (cmd == "move") {
      std::size_t n = w.size();
      take_over(n);
      auto num = [&](std::size_t i) {
        const auto v = to_number(w[i]);
        if (!v) fail(file, line, "'" + w[i] + "' is not a number");
        return *v;
      };
      if (n == 5 && w[2] == "by") {
        ev.kind = Kind::kMoveBy;
        ev.xy = {num(3), num(4)};
      } else if (n >= 3 && std::find(anchor_names().begin(), anchor_names().end(), w[2]) != anchor_names().end()) {
        ev.kind = Kind::kMoveAnchor;
        ev.text = w[2];
        if (n == 5) {
          ev.xy = {num(3), num(4)};
        } else if (n != 3) {
          fail(file, line, "use: move " + w[2] + " [DX DY] [over D]");
        }
      } else if (n == 4) {
        ev.kind = Kind::kMove;
        ev.xy = {num(2), num(3)};
      } else {
        fail(file, line, "use: move X Y | move by DX DY | move gripper|hand|table [DX DY], each optionally + over D");
      }
    } else if (cmd == "down" || cmd == "up") {
      ev.kind = cmd == "down" ? Kind::kDown : Kind::kUp;
      ev.button = parse_button(w, 2, file, line);
    } else if (cmd == "hold") {
      if (w.size() != 3) fail(file, line, "use: hold none|shift|ctrl|alt (combine with +)");
      const auto m = parse_mods(w[2]);
      if (!m) fail(file, line, "unknown modifiers '" + w[2] + "'; use none, shift, ctrl, alt, e.g. shift+ctrl");
      ev.kind = Kind::kHold;
      ev.mods = *m;
    } else if (cmd == "wheel") {
      const auto v = w.size() == 3 ? to_number(w[2]) : std::nullopt;
      if (!v) fail(file, line, "use: wheel N (a number of steps)");
      ev.kind = Kind::kWheel;
      ev.wheel = *v;
    } else if (cmd == "key") {
      if (w.size() != 3) fail(file, line, "use: key [MODS+]NAME, e.g. key space or key ctrl+r");
      std::string name = w[2];
      Modifiers mods;
      if (auto plus = name.rfind('+'); plus != std::string::npos && plus > 0) {
        const auto m = parse_mods(name.substr(0, plus));
        if (!m) fail(file, line, "unknown modifiers in '" + name + "'");
        mods = *m;
        name = name.substr(plus + 1);
      }
      const Key k = key_from_name(name);
      if (k == Key::kUnknown) fail(file, line, "unknown key '" + name + "' (see docs/studio.md for key names)");
      ev.kind = Kind::kKey;
      ev.key = {k, mods};
    } else if (cmd == "screenshot") {
      if (w.size() != 3) fail(file, line, "use: screenshot PATH.png");
      ev.kind = Kind::kScreenshot;
      ev.text = w[2];
    } else if (cmd == "quit") {
      if (w.size() != 2) fail(file, line, "'quit' takes no arguments");
      ev.kind = Kind::kQuit;
    } else {
      fail(file, line, "unknown command '" + cmd + "'; use move, down, up, hold, wheel, key, screenshot or quit");
    }
    script.events_.push_back(std::move(ev));
  }
  return script;
}

InputScript InputScript::load(const std::filesystem::path& path) { return parse(io::read_file(path), path.string()); }

void InputScript::apply(double t_s, PointerState& pointer, ScriptOutput& out, const AnchorResolver& anchors) {
  pointer.wheel = 0.0;
  while (next_ < events_.size() && events_[next_].t <= t_s) {
    const Event& ev = events_[next_++];
    auto start_move = [&](const Eigen::Vector2d& to) {
      if (ev.over_s > 0) {
        glide_ = Glide{ev.t, ev.t + ev.over_s, pointer.position_px, to};
      } else {
        glide_.reset();
        pointer.position_px = to;
      }
    };
    switch (ev.kind) {
      case Kind::kMove:
        start_move(ev.xy);
        break;
      case Kind::kMoveBy:
        start_move((glide_ ? glide_->to : pointer.position_px) + ev.xy);
        break;
      case Kind::kMoveAnchor: {
        const auto p = anchors ? anchors(ev.text) : std::nullopt;
        if (!p) {
          throw InputError("input script '" + ev.file + "', line " + std::to_string(ev.line) + ": the " + ev.text +
                           " is not on screen");
        }
        start_move(*p + ev.xy);
        break;
      }
      case Kind::kDown:
      case Kind::kUp: {
        bool& b = ev.button == 0 ? pointer.left : ev.button == 1 ? pointer.right : pointer.middle;
        b = ev.kind == Kind::kDown;
        break;
      }
      case Kind::kHold:
        pointer.mods = ev.mods;
        break;
      case Kind::kWheel:
        pointer.wheel += ev.wheel;
        break;
      case Kind::kKey:
        out.keys.push_back(ev.key);
        break;
      case Kind::kScreenshot:
        out.screenshots.push_back(ev.text);
        break;
      case Kind::kQuit:
        out.quit = true;
        break;
    }
  }
  if (glide_) {
    const double span = glide_->t1 - glide_->t0;
    const double a = span > 0 ? std::clamp((t_s - glide_->t0) / span, 0.0, 1.0) : 1.0;
    pointer.position_px = glide_->from + a * (glide_->to - glide_->from);
    if (a >= 1.0) glide_.reset();
  }
}

}  // namespace tactus::app
