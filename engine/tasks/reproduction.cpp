#include "engine/tasks/reproduction.hpp"

#include <sys/resource.h>
#include <sys/utsname.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus::tasks {

namespace loc = localization;

namespace {

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Runs job(0 .. n-1) on `threads` threads.
void parallel_for(int n, int threads, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::vector<std::string> errors(static_cast<std::size_t>(n));
  auto worker = [&]() {
    for (int i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(i)] = e.what();
      }
    }
  };
  const int t = std::max(1, std::min(threads, n));
  std::vector<std::thread> pool;
  for (int k = 1; k < t; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(e);
  }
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

// ------------------------------------------------------------------ thesis numbers

double ThesisLocalizationRow::position_cm(loc::Method m) const {
  return m == loc::Method::kPhor ? phor_cm : m == loc::Method::kVoting ? voting_cm : icp_cm;
}
double ThesisLocalizationRow::angle_deg(loc::Method m) const {
  return m == loc::Method::kPhor ? phor_deg : m == loc::Method::kVoting ? voting_deg : icp_deg;
}

const std::vector<ThesisLocalizationRow>& thesis_table_4_1() {
  static const std::vector<ThesisLocalizationRow> t = {
      {"hammer", 4.09, 22.54, 1.37, 11.83, 2.19, 21.89},
      {"screwdriver", 4.55, 23.13, 1.56, 10.27, 3.21, 30.76},
      {"tape", 3.52, 16.79, 2.12, 12.91, 2.25, 26.27},
      {"saw", 3.94, 22.44, 2.19, 6.65, 2.99, 26.81},
      {"spatula", 4.74, 29.96, 2.96, 22.67, 3.11, 28.51},
  };
  return t;
}

const std::vector<ThesisLocalizationRow>& thesis_table_4_2() {
  static const std::vector<ThesisLocalizationRow> t = {
      {"hammer", 1.55, 9.24, 0.66, 9.15, 1.80, 9.89},
      {"screwdriver", 1.54, 9.63, 0.55, 10.20, 2.44, 14.25},
      {"tape", 1.49, 6.97, 0.60, 8.71, 1.49, 10.08},
      {"saw", 1.91, 16.78, 1.55, 2.94, 1.51, 12.89},
      {"spatula", 2.09, 17.61, 1.80, 21.69, 2.35, 16.64},
  };
  return t;
}

std::optional<ThesisLocalizationRow> thesis_row(const std::vector<ThesisLocalizationRow>& table, const std::string& object) {
  for (const auto& r : table) {
    if (r.object == object) return r;
  }
  return std::nullopt;
}

// ------------------------------------------------------------------ Tables 4.1 and 4.2

LocalizationTables reproduce_localization_tables(const LocalizationTablesOptions& o, std::uint64_t seed,
                                                 const std::filesystem::path& dir,
                                                 const std::function<void(const std::string&)>& progress) {
  if (o.objects.empty() || o.methods.empty()) throw InputError("localization tables: no objects or no methods");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError("cannot create directory '" + dir.string() + "'");
  const scene::SceneSpec base = scene::load_scene(o.scene);
  std::vector<scene::ObjectModel> objects;
  for (const auto& name : o.objects) objects.push_back(scene::load_object(name));
  const int n_obj = static_cast<int>(objects.size());
  const int n_met = static_cast<int>(o.methods.size());
  const Rng master(seed);
  std::mutex say_mutex;
  const auto say = [&](const std::string& s) {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(say_mutex);
    progress(s);
  };

  LocalizationTables out;
  std::vector<io::GraspDataset> data(static_cast<std::size_t>(n_obj));
  out.datasets.resize(static_cast<std::size_t>(n_obj));
  out.mean_active_cells.resize(static_cast<std::size_t>(n_obj));
  double t0 = wall_seconds();
  parallel_for(n_obj, o.threads, [&](int i) {
    const auto& obj = objects[static_cast<std::size_t>(i)];
    auto& d = data[static_cast<std::size_t>(i)];
    d = collect_grasps(base, obj, o.grasps, master.split(100 + static_cast<std::uint64_t>(i)).next_u64() >> 1);
    out.datasets[static_cast<std::size_t>(i)] = dir / ("grasps_" + obj.name + ".jsonl");
    io::write_grasp_dataset(out.datasets[static_cast<std::size_t>(i)], d);
    double active = 0;
    for (const auto& g : d.grasps) active += static_cast<double>((g.frames.back().pressure.pressure_kpa.array() > 0).count());
    out.mean_active_cells[static_cast<std::size_t>(i)] = active / static_cast<double>(d.grasps.size());
    say("localization: " + std::to_string(d.grasps.size()) + " grasps of " + obj.name);
  });
  out.grasps_s = wall_seconds() - t0;

  t0 = wall_seconds();
  out.rows.resize(static_cast<std::size_t>(n_obj * n_met));
  // PHOR is by far the slowest: start those jobs first so the threads finish together.
  std::vector<int> order(static_cast<std::size_t>(n_obj * n_met));
  for (int k = 0; k < n_obj * n_met; ++k) order[static_cast<std::size_t>(k)] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return (o.methods[static_cast<std::size_t>(a % n_met)] == loc::Method::kPhor) >
           (o.methods[static_cast<std::size_t>(b % n_met)] == loc::Method::kPhor);
  });
  parallel_for(n_obj * n_met, o.threads, [&](int job) {
    const int k = order[static_cast<std::size_t>(job)];
    const int i = k / n_met, m = k % n_met;
    LocalizationSetup setup;
    setup.method = o.methods[static_cast<std::size_t>(m)];
    setup.seed = master.split(200 + static_cast<std::uint64_t>(i)).next_u64() >> 1;
    out.rows[static_cast<std::size_t>(k)] = localization_table_row(data[static_cast<std::size_t>(i)], setup, o.group_size);
    say("localization: " + loc::method_name(setup.method) + " on " + objects[static_cast<std::size_t>(i)].name);
  });
  out.evaluation_s = wall_seconds() - t0;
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
