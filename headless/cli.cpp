#include <algorithm>
#include "headless/cli.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"

namespace tactus::cli {

namespace {

const OptionSpec* find_option(const CommandSpec& spec, std::string_view flag) {
  for (const auto& o : spec.options) {
    if (o.flag == flag) return &o;
  }
  return nullptr;
}

std::string allowed_flags(const CommandSpec& spec) {
  std::string s;
  for (const auto& o : spec.options) s += (s.empty() ? "" : ", ") + o.flag;
  return s.empty() ? "(none)" : s;
}

std::string fmt(double v) { return io::format_number(v); }

}  // namespace

Args::Args(const CommandSpec& spec, const std::vector<std::string>& argv) : spec_(spec) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      help_ = true;
      continue;
    }
    std::string value;
    bool inline_value = false;
    if (auto eq = flag.find('='); flag.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
      inline_value = true;
    }
    const OptionSpec* opt = find_option(spec, flag);
    if (opt == nullptr) {
      if (flag.rfind("-", 0) != 0) {
        throw InputError(prefix() + ": unexpected argument '" + flag +
                         "'; options are given as --name VALUE (allowed: " + allowed_flags(spec) + ")");
      }
      throw InputError(prefix() + ": unknown option '" + flag + "' (allowed: " + allowed_flags(spec) +
                       ")");
    }
    if (opt->value.empty()) {
      if (inline_value) throw InputError(prefix() + ": " + flag + " is a switch and takes no value");
    } else if (!inline_value) {
      if (i + 1 >= argv.size()) {
        throw InputError(prefix() + ": " + flag + " needs a value (" + opt->value + ")");
      }
      value = argv[++i];
    }
    if (!opt->repeatable) {
      for (const auto& [f, v] : given_) {
        if (f == flag) throw InputError(prefix() + ": " + flag + " given more than once");
      }
    }
    given_.emplace_back(flag, value);
  }
}

void Args::fail(std::string_view flag, const std::string& what) const {
  throw InputError(prefix() + ": " + std::string(flag) + ": " + what);
}

bool Args::has(std::string_view flag) const {
  for (const auto& [f, v] : given_) {
    if (f == flag) return true;
  }
  return false;
}

const std::string& Args::single(std::string_view flag) const {
  for (const auto& [f, v] : given_) {
    if (f == flag) return v;
  }
  const OptionSpec* opt = find_option(spec_, flag);
  throw InputError(prefix() + ": missing required option " + std::string(flag) +
                   (opt ? " " + opt->value + " (" + opt->help + ")" : std::string()));
}

std::string Args::text(std::string_view flag) const {
  const std::string& v = single(flag);
  if (v.empty()) fail(flag, "empty value");
  return v;
}

std::string Args::text_or(std::string_view flag, std::string fallback) const {
  return has(flag) ? text(flag) : fallback;
}

std::vector<std::string> Args::texts(std::string_view flag) const {
  std::vector<std::string> out;
  for (const auto& [f, v] : given_) {
    if (f == flag) {
      if (v.empty()) fail(flag, "empty value");
      out.push_back(v);
    }
  }
  return out;
}

std::string Args::choice(std::string_view flag, const std::vector<std::string>& allowed) const {
  const std::string v = text(flag);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
  fail(flag, "'" + v + "' is not allowed; choose one of " + list);
}

std::string Args::choice_or(std::string_view flag, const std::vector<std::string>& allowed,
                            std::string fallback) const {
  return has(flag) ? choice(flag, allowed) : fallback;
}

double Args::number(std::string_view flag, double lo, double hi) const {
  const std::string& s = single(flag);
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (s.empty() || ec != std::errc() || ptr != e || !std::isfinite(v)) {
    fail(flag, "'" + s + "' is not a number; allowed: " + fmt(lo) + " .. " + fmt(hi));
  }
  if (v < lo || v > hi) fail(flag, "'" + s + "' is out of range; allowed: " + fmt(lo) + " .. " + fmt(hi));
  return v;
}

double Args::number_or(std::string_view flag, double fallback, double lo, double hi) const {
  return has(flag) ? number(flag, lo, hi) : fallback;
}

long long Args::integer(std::string_view flag, long long lo, long long hi) const {
  const std::string& s = single(flag);
  long long v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (s.empty() || ec != std::errc() || ptr != e) {
    fail(flag, "'" + s + "' is not an integer; allowed: " + std::to_string(lo) + " .. " +
                   std::to_string(hi));
  }
  if (v < lo || v > hi) {
    fail(flag, "'" + s + "' is out of range; allowed: " + std::to_string(lo) + " .. " +
                   std::to_string(hi));
  }
  return v;
}

long long Args::integer_or(std::string_view flag, long long fallback, long long lo, long long hi) const {
  return has(flag) ? integer(flag, lo, hi) : fallback;
}

std::vector<double> Args::numbers(std::string_view flag) const {
  const std::string s = text(flag);
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t end = s.find(',', start);
    if (end == std::string::npos) end = s.size();
    const std::string item = s.substr(start, end - start);
    double v = 0;
    auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) {
      fail(flag, "'" + item + "' in '" + s + "' is not a number; expected a comma-separated list");
    }
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

std::uint64_t Args::seed() const {
  return static_cast<std::uint64_t>(integer_or("--seed", 0, 0, 9223372036854775807LL));
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream out;
  out << "usage: tactus-headless " << spec.name << " [options]\n\n" << spec.summary << "\n";
  if (!spec.details.empty()) out << "\n" << spec.details << "\n";
  out << "\noptions:\n";
  for (const auto& o : spec.options) {
    std::string left = "  " + o.flag + (o.value.empty() ? "" : " " + o.value);
    if (left.size() < 26) left.resize(26, ' ');
    else left += "  ";
    out << left << o.help << (o.repeatable ? " (repeatable)" : "") << "\n";
  }
  out << "  --help                  this text\n";
  return out.str();
}

namespace {

// File names and CSV column names need not be UTF-8; JSON must be, and nlohmann throws on
// anything else: such bytes are printed as U+FFFD instead.
std::string dump(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

bool is_scalar_list(const Json& j) {
  if (!j.is_array()) return false;
  for (const auto& e : j) {
    if (e.is_object() || e.is_array()) return false;
  }
  return true;
}

bool is_matrix(const Json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const auto& e : j) {
    if (!is_scalar_list(e)) return false;
  }
  return true;
}

void render_text(const Json& j, int indent, std::ostream& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) {
      if (v.is_object() || (v.is_array() && !is_scalar_list(v) && !is_matrix(v))) {
        out << pad << k << ":\n";
        render_text(v, indent + 2, out);
      } else if (is_matrix(v)) {
        out << pad << k << ":\n";
        for (const auto& row : v) out << pad << "  " << dump(row) << "\n";
      } else {
        out << pad << k << ": " << (v.is_string() ? v.get<std::string>() : dump(v)) << "\n";
      }
    }
  } else if (j.is_array()) {
    for (const auto& e : j) {
      if (e.is_object()) {
        out << pad << "-\n";
        render_text(e, indent + 2, out);
      } else {
        out << pad << "- " << (e.is_string() ? e.get<std::string>() : dump(e)) << "\n";
      }
    }
  } else {
    out << pad << (j.is_string() ? j.get<std::string>() : dump(j)) << "\n";
  }
}

}  // namespace

void print_result(const Json& result, bool as_json) {
  if (as_json) {
    std::cout << dump(result) << "\n";
  } else {
    render_text(result, 0, std::cout);
  }
  std::cout.flush();
}

void progress(const std::string& line) {
  std::cerr << line << "\n";
  std::cerr.flush();
}

int run_cli(const std::vector<std::string>& argv) {
  const auto& commands = all_commands();
  auto usage = [&]() {
    std::ostringstream out;
    out << "usage: tactus-headless COMMAND [options]   (tactus-headless COMMAND --help for details)\n\n"
           "commands:\n";
    // The name column fits the longest name, with two spaces before the summary.
    std::size_t width = 0;
    for (const auto& c : commands) width = std::max(width, c.spec.name.size());
    for (const auto& c : commands) {
      std::string left = "  " + c.spec.name;
      left.resize(width + 4, ' ');
      out << left << c.spec.summary << "\n";
    }
    return out.str();
  };
  if (argv.empty()) {
    std::cerr << usage();
    return 2;
  }
  if (argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
    std::cout << usage();
    return 0;
  }
  const Command* cmd = nullptr;
  std::size_t consumed = 0;
  if (argv.size() >= 2) {
    const std::string two = argv[0] + " " + argv[1];
    for (const auto& c : commands) {
      if (c.spec.name == two) {
        cmd = &c;
        consumed = 2;
      }
    }
  }
  if (cmd == nullptr) {
    for (const auto& c : commands) {
      if (c.spec.name == argv[0]) {
        cmd = &c;
        consumed = 1;
      }
    }
  }
  if (cmd == nullptr) {
    std::cerr << "tactus-headless: unknown command '" << argv[0] << "'\n\n" << usage();
    return 2;
  }
  try {
    const std::vector<std::string> rest(argv.begin() + static_cast<std::ptrdiff_t>(consumed), argv.end());
    Args args(cmd->spec, rest);
    if (args.help_requested()) {
      std::cout << help_text(cmd->spec);
      return 0;
    }
    return cmd->run(args);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: tactus-headless " << cmd->spec.name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: tactus-headless " << cmd->spec.name << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace tactus::cli
