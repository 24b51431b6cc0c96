#pragma once
// CSV files of the `dmp` commands: a header, first column `t` (seconds, strictly increasing, any
// rate), then one column per dimension; rows are samples. Rollouts are written in the same layout.
#include <filesystem>
#include <string>
#include <vector>

#include "algorithms/dmp/demonstration.hpp"
#include "algorithms/dmp/dmp_rollout.hpp"

namespace tactus::io {

struct DemoCsv {
  std::vector<std::string> columns;  // dimension names (the header without `t`)
  dmp::Demonstration demo;           // demo.name is the file name
};

// Throws InputError naming the file (and line) when the header does not start with `t`, has no
// dimension column or repeats a name, the file has fewer than 2 samples, or time does not
// strictly increase.
DemoCsv parse_demo_csv(const std::string& text, const std::string& source);
DemoCsv read_demo_csv(const std::filesystem::path& path);

// Writes t, then the positions (header `columns`); with derivatives also d_<name> (velocity) and
// dd_<name> (acceleration) columns. Atomic.
void write_trajectory_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                          const dmp::Trajectory& trajectory, bool with_derivatives);

// Line numbers (1-based) of the data rows of CSV text, by the rules of parse_csv (blank lines and
// '#' comments skipped, the first remaining line is the header).
std::vector<int> csv_data_lines(const std::string& text);

}  // namespace tactus::io
