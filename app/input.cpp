#include "app/input.hpp"

#include <array>
#include <utility>

namespace tactus::app {

namespace {
constexpr std::array<std::pair<Key, const char*>, 22> kNames = {{
    {Key::kSpace, "space"}, {Key::kPeriod, "period"}, {Key::kR, "r"}, {Key::kV, "v"}, {Key::kHome, "home"},
    {Key::kO, "o"}, {Key::kC, "c"}, {Key::kG, "g"}, {Key::kEqual, "equal"}, {Key::kMinus, "minus"},
    {Key::kLeftBracket, "leftbracket"}, {Key::kRightBracket, "rightbracket"}, {Key::k1, "1"}, {Key::kT, "t"},
    {Key::kF1, "f1"}, {Key::kF12, "f12"}, {Key::kP, "p"}, {Key::kEscape, "escape"}, {Key::kQ, "q"},
    {Key::kF5, "f5"}, {Key::kS, "s"}, {Key::kDelete, "delete"},
}};
}  // namespace

const char* key_name(Key key) {
  for (const auto& [k, n] : kNames) {
    if (k == key) return n;
  }
  return "?";
}

Key key_from_name(const std::string& name) {
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
  }
  return Key::kUnknown;
}

}  // namespace tactus::app
