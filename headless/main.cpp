#include <string>
#include <vector>

#include "headless/cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return tactus::cli::run_cli(args);
}
