#include "headless/commands.hpp"

namespace tactus::cli {

const std::vector<Command>& all_commands() {
  static const std::vector<Command> commands = {
      simulate_command(),
      grasp_command(),
      bench_command(),
  };
  return commands;
}

}  // namespace tactus::cli
