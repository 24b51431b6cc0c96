#pragma once
// Pieces of the full reproduction of the thesis (`tactus-headless reproduce all`, docs/reproduction.md):
// the localization tables (Tables 4.1 and 4.2, computed by localization_reproduction.hpp), the
// machine the run took place on, timing, and Markdown helpers for the report. The time-series experiment is in timeseries_experiment.hpp; the scraping skill and
// its learning (which need the CLI's figure writers) are put together by headless/cmd_reproduce.cpp.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/tasks/localization_reproduction.hpp"

namespace tactus::tasks {

// ------------------------------------------------------------------ the machine and the clock
struct MachineInfo {
  std::string cpu_model;     // /proc/cpuinfo "model name" (or "unknown")
  int cores = 1;             // std::thread::hardware_concurrency
  std::string load_average;  // /proc/loadavg's first three numbers when asked (other work on the machine)
  std::string system;        // uname: sysname release machine
};
MachineInfo machine_info();

// CPU time of the whole process (all threads), seconds.
double process_cpu_seconds();

// Wall and CPU time of one part of the reproduction.
struct PartTiming {
  std::string part;
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

class PartClock {
 public:
  explicit PartClock(std::string part);
  [[nodiscard]] PartTiming stop() const;

 private:
  std::string part_;
  double wall0_, cpu0_;
};

// ------------------------------------------------------------------ Tables 4.1 and 4.2
// The localization part is `reproduce localization` itself (localization_reproduction.hpp, which
// also holds the thesis's numbers): same options, same tables and files.
struct LocalizationTables {
  LocalizationReproduction result;
  std::vector<std::filesystem::path> files;   // write_localization_reproduction's, in its order
  std::vector<double> mean_active_cells;      // per object: cells above 0 kPa per grasp (last frame)
};

// reproduce_localization(options), then write_localization_reproduction into `dir`.
LocalizationTables reproduce_localization_tables(const LocalizationReproductionOptions& options,
                                                 const std::filesystem::path& dir);

// ------------------------------------------------------------------ Markdown
// Columns after the first are right-aligned when `numeric`, left-aligned otherwise.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                           bool numeric = true);
std::string fixed(double v, int digits);  // "1.37"; "n/a" for NaN

}  // namespace tactus::tasks
