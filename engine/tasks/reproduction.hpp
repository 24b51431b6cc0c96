#pragma once
// Pieces of the full reproduction of the thesis (`tactus-headless reproduce all`, docs/reproduction.md):
// the localization tables (Tables 4.1 and 4.2) on simulated grasp datasets, the thesis's published
// numbers to put beside ours, the machine the run took place on, timing, and Markdown helpers for
// the report. The time-series experiment is in timeseries_experiment.hpp; the scraping skill and
// its learning (which need the CLI's figure writers) are put together by headless/cmd_reproduce.cpp.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/localization/localizer.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/localization_eval.hpp"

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

// ------------------------------------------------------------------ the thesis's numbers
// One object's row of Table 4.1 (leave-one-out) or 4.2 (leave-ten-out): mean absolute position
// (cm) and angle (degrees) errors of PHOR, the voting scheme and ICP on 40 real grasps.
struct ThesisLocalizationRow {
  std::string object;  // our object name (hammer, screwdriver, tape, saw, spatula)
  double phor_cm, phor_deg, voting_cm, voting_deg, icp_cm, icp_deg;
  [[nodiscard]] double position_cm(localization::Method m) const;
  [[nodiscard]] double angle_deg(localization::Method m) const;
};
const std::vector<ThesisLocalizationRow>& thesis_table_4_1();
const std::vector<ThesisLocalizationRow>& thesis_table_4_2();
// The row for `object`, if the thesis has one.
std::optional<ThesisLocalizationRow> thesis_row(const std::vector<ThesisLocalizationRow>& table, const std::string& object);

// ------------------------------------------------------------------ Tables 4.1 and 4.2
struct LocalizationTablesOptions {
  std::string scene = "grasp";
  std::vector<std::string> objects = {"hammer", "screwdriver", "tape", "saw", "spatula"};
  std::vector<localization::Method> methods = {localization::Method::kPhor, localization::Method::kVoting,
                                               localization::Method::kIcp};
  GraspCollectionOptions grasps;  // 40 grasps per object at the object file's ranges, 15 N
  int group_size = 10;            // leave-ten-out
  int threads = 1;                // objects and (object, method) evaluations run in parallel
};

struct LocalizationTables {
  std::vector<LocalizationTableRow> rows;         // object-major, methods in option order
  std::vector<std::filesystem::path> datasets;    // one per object
  std::vector<double> mean_active_cells;          // per object: cells above 0 kPa per grasp
  double grasps_s = 0.0, evaluation_s = 0.0;      // wall time of the two steps
};

// Collects one dataset per object (DIR/grasps_<object>.jsonl, seeds from `seed`) and evaluates
// every method on it leave-one-out and leave-ten-out (localization_table_row with the default
// LocalizationSetup). Same seed, same numbers, whatever the thread count.
LocalizationTables reproduce_localization_tables(const LocalizationTablesOptions& options, std::uint64_t seed,
                                                 const std::filesystem::path& dir,
                                                 const std::function<void(const std::string&)>& progress = {});

// ------------------------------------------------------------------ Markdown
// Columns after the first are right-aligned when `numeric`, left-aligned otherwise.
std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                           bool numeric = true);
std::string fixed(double v, int digits);  // "1.37"; "n/a" for NaN

}  // namespace tactus::tasks
