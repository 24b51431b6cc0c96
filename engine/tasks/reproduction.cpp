#include "engine/tasks/reproduction.hpp"

#include <sys/resource.h>
#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>

#include "algorithms/common/error.hpp"

namespace tactus::tasks {

namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

MachineInfo machine_info() {
  MachineInfo m;
  m.cpu_model = "unknown";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) m.cpu_model = trim(line.substr(colon + 1));
      break;
    }
  }
  m.cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::ifstream load("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (load >> a >> b >> c) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", a, b, c);
    m.load_average = buf;
  }
  utsname u{};
  if (uname(&u) == 0) m.system = std::string(u.sysname) + " " + u.release + " " + u.machine;
  return m;
}

double process_cpu_seconds() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

PartClock::PartClock(std::string part) : part_(std::move(part)), wall0_(wall_seconds()), cpu0_(process_cpu_seconds()) {}

PartTiming PartClock::stop() const { return {part_, wall_seconds() - wall0_, process_cpu_seconds() - cpu0_}; }

// ------------------------------------------------------------------ Tables 4.1 and 4.2

LocalizationTables reproduce_localization_tables(const LocalizationReproductionOptions& options,
                                                 const std::filesystem::path& dir) {
  LocalizationTables out;
  out.result = reproduce_localization(options);
  out.files = write_localization_reproduction(out.result, dir);
  for (const auto& o : out.result.objects) {
    double active = 0;
    for (const auto& g : o.data.grasps) active += static_cast<double>((g.frames.back().pressure.pressure_kpa.array() > 0).count());
    out.mean_active_cells.push_back(active / static_cast<double>(std::max<std::size_t>(1, o.data.grasps.size())));
  }
  return out;
}

// ------------------------------------------------------------------ Markdown

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                           bool numeric) {
  std::string s = "|";
  for (const auto& h : header) s += " " + h + " |";
  s += "\n|";
  for (std::size_t k = 0; k < header.size(); ++k) s += k == 0 || !numeric ? "---|" : "---:|";
  s += "\n";
  for (const auto& r : rows) {
    s += "|";
    for (const auto& c : r) s += " " + c + " |";
    s += "\n";
  }
  return s;
}

}  // namespace tactus::tasks
