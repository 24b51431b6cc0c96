#pragma once
// The command-line framework of tactus-headless: each subcommand declares its options once, and
// gets parsing, --help text and uniform error messages (exit status 2) from here.
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace tactus::cli {

// JSON that keeps keys in insertion order, so printed results read in a sensible order.
using Json = nlohmann::ordered_json;

struct OptionSpec {
  std::string flag;         // "--seconds"
  std::string value;        // placeholder shown in help ("S"); empty for a switch
  std::string help;         // one line, with the default and allowed range
  bool repeatable = false;  // may be given several times (e.g. --demo A --demo B)
};

struct CommandSpec {
  std::string name;     // "simulate", or two words for a sub-subcommand ("dmp fit")
  std::string summary;  // one line for the command list
  std::string details;  // more text for --help (formats, notes); may be empty
  std::vector<OptionSpec> options;
};

// Parsed arguments of one command. Every accessor that fails throws InputError with a message
// that names the command, the option, what was given and what is allowed.
class Args {
 public:
  Args(const CommandSpec& spec, const std::vector<std::string>& argv);

  [[nodiscard]] bool help_requested() const { return help_; }
  [[nodiscard]] bool has(std::string_view flag) const;
  [[nodiscard]] bool is_set(std::string_view flag) const { return has(flag); }

  [[nodiscard]] std::string text(std::string_view flag) const;
  [[nodiscard]] std::string text_or(std::string_view flag, std::string fallback) const;
  [[nodiscard]] std::vector<std::string> texts(std::string_view flag) const;
  [[nodiscard]] std::string choice(std::string_view flag, const std::vector<std::string>& allowed) const;
  [[nodiscard]] std::string choice_or(std::string_view flag, const std::vector<std::string>& allowed,
                                      std::string fallback) const;

  // Numbers within [lo, hi] (both inclusive).
  [[nodiscard]] double number(std::string_view flag, double lo, double hi) const;
  [[nodiscard]] double number_or(std::string_view flag, double fallback, double lo, double hi) const;
  [[nodiscard]] long long integer(std::string_view flag, long long lo, long long hi) const;
  [[nodiscard]] long long integer_or(std::string_view flag, long long fallback, long long lo,
                                     long long hi) const;
  // A comma-separated list of numbers, e.g. --goal 0.1,0.2,0.3
  [[nodiscard]] std::vector<double> numbers(std::string_view flag) const;
  // --seed N (0 .. 2^63-1), default 0 when the command declares --seed and it is not given.
  [[nodiscard]] std::uint64_t seed() const;

  [[nodiscard]] const CommandSpec& spec() const { return spec_; }
  [[nodiscard]] std::string prefix() const { return "tactus-headless " + spec_.name; }

 private:
  [[nodiscard]] const std::string& single(std::string_view flag) const;
  [[noreturn]] void fail(std::string_view flag, const std::string& what) const;

  const CommandSpec& spec_;
  std::vector<std::pair<std::string, std::string>> given_;  // flag, value ("" for switches)
  bool help_ = false;
};

std::string help_text(const CommandSpec& spec);

// Results go to stdout either as one JSON object (--json) or as readable "key: value" lines
// rendered from the same object, so the two never disagree. Progress goes to stderr.
void print_result(const Json& result, bool as_json);
void progress(const std::string& line);

struct Command {
  CommandSpec spec;
  std::function<int(const Args&)> run;  // returns the exit status
};

// The commands of tactus-headless, in the order --help lists them.
const std::vector<Command>& all_commands();

// Runs the CLI on argv (without the program name). Returns the exit status; never throws.
int run_cli(const std::vector<std::string>& argv);

}  // namespace tactus::cli
