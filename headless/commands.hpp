#pragma once
// One factory per subcommand; each lives in its own cmd_*.cpp file.
#include "headless/cli.hpp"

namespace tactus::cli {

Command simulate_command();
Command grasp_command();
Command bench_command();

}  // namespace tactus::cli
