// Determinism of learning as a user sees it (issue 10, docs/hardening.md "Determinism"): the files
// `tactus-headless learn --out DIR` writes (all but timing.json, the wall clock) are the same bytes
// when the same learning run is made twice, and on 1 or 2 threads; another seed gives other bytes (so the comparison can fail).
// The in-memory counterpart on 1 and 2 threads is Scraping.LearningGivesTheSameBytesOnOneOrTwoThreads
// (tests/engine/scraping).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../bad_input/cli_process.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  static const fs::path d = fs::temp_directory_path() / ("tactus_learn_determinism_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

test::CliResult run(const std::vector<std::string>& args) { return test::run_headless(args, scratch()); }

// A line that measures the wall clock (docs/scraping.md): such lines belong in timing.json only.
bool is_wall_clock_line(const std::string& line) {
  for (const char* key : {"\"wall_s\":", "\"episodes_per_s\":", "\"real_time_factor\":"}) {
    if (line.find(key) != std::string::npos) return true;
  }
  return false;
}

// Every file of a learn --out folder but timing.json (the wall clock, the only file that may differ
// between identical runs), by name; wall-clock lines found in the others are counted in `wall_clock_lines`.
std::map<std::string, std::string> outputs(const fs::path& dir, int* wall_clock_lines = nullptr) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename() == "timing.json") continue;
    const std::string bytes = test::read_all(e.path());
    if (e.path().extension() == ".json" && wall_clock_lines != nullptr) {
      std::istringstream in(bytes);
      std::string line;
      while (std::getline(in, line)) *wall_clock_lines += is_wall_clock_line(line) ? 1 : 0;
    }
    files[e.path().filename().string()] = bytes;
  }
  return files;
}

fs::path learn(const fs::path& skill, const std::string& name, int threads, int seed) {
  const fs::path out = scratch() / name;
  const auto r = run({"learn", "--skill", skill.string(), "--scene", "scrape-ramp", "--updates", "1", "--episodes", "2",
                      "--runs", "1", "--threads", std::to_string(threads), "--seed", std::to_string(seed), "--out", out.string()});
  EXPECT_EQ(r.status, 0) << name << ": " << r.err;
  return out;
}

TEST(LearnDeterminism, SameRunTwiceAndOnOneOrTwoThreadsWritesTheSameBytesAnotherSeedOthers) {
  const fs::path demos = scratch() / "demos", skill = scratch() / "skill.json";
  ASSERT_EQ(run({"teach", "--task", "scrape", "--demos", "3", "--seed", "5", "--out", demos.string()}).status, 0);
  ASSERT_EQ(run({"skill", "build", "--demos", demos.string(), "--out", skill.string()}).status, 0);

  int wall_clock_lines = 0;
  const auto first = outputs(learn(skill, "first", 1, 4), &wall_clock_lines);
  const auto again = outputs(learn(skill, "again", 1, 4));
  const auto two_threads = outputs(learn(skill, "two_threads", 2, 4));
  const auto other_seed = outputs(learn(skill, "other_seed", 1, 1));

  // What is compared: the report, the rewards, the learned skill and the figure.
  for (const char* name : {"learning_scrape-ramp.json", "rewards_scrape-ramp.csv", "skill_scrape-ramp.json", "fig4_4.png"}) {
    ASSERT_EQ(first.count(name), 1u) << name;
    EXPECT_GT(first.at(name).size(), 100u) << name;
  }
  EXPECT_EQ(wall_clock_lines, 0) << "wall-clock fields outside timing.json";
  const std::string timing = test::read_all(scratch() / "first" / "timing.json");
  for (const char* key : {"\"wall_s\":", "\"episodes_per_s\":", "\"real_time_factor\":"}) {
    EXPECT_NE(timing.find(key), std::string::npos) << key << " missing from timing.json:\n" << timing;
  }
  ASSERT_EQ(first.size(), again.size());
  ASSERT_EQ(first.size(), two_threads.size());
  for (const auto& [name, bytes] : first) {
    ASSERT_EQ(again.count(name), 1u) << name;
    ASSERT_EQ(two_threads.count(name), 1u) << name;
    EXPECT_TRUE(bytes == again.at(name)) << name << " differs between two identical runs";
    EXPECT_TRUE(bytes == two_threads.at(name)) << name << " differs between 1 and 2 threads";
  }
  // Another seed explores other weights: other rewards, another learned skill.
  for (const char* name : {"learning_scrape-ramp.json", "rewards_scrape-ramp.csv", "skill_scrape-ramp.json"}) {
    ASSERT_EQ(other_seed.count(name), 1u) << name;
    EXPECT_FALSE(first.at(name) == other_seed.at(name)) << name << " is the same for seeds 4 and 1";
  }
  fs::remove_all(scratch());
}

}  // namespace
}  // namespace tactus
