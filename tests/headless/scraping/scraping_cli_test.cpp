// The scraping pipeline as a user runs it: teach -> skill build -> learn, checked on the files
// each step writes (formats of docs/scraping.md), and the learn report checked against an
// independent computation from its own per-run data.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../bad_input/cli_process.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

using test::read_all;

fs::path scratch() {
  static const fs::path d = fs::temp_directory_path() / ("tactus_scraping_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

test::CliResult run(const std::vector<std::string>& args) { return test::run_headless(args, scratch()); }

// One pipeline run, shared by the checks below (ctest runs each test in its own process, so the
// checks are one test).
TEST(ScrapingCli, TeachBuildLearnWritesConsistentFiles) {
  const fs::path demos = scratch() / "demos", skill = scratch() / "skill.json", out = scratch() / "learn";
  ASSERT_EQ(run({"teach", "--task", "scrape", "--demos", "3", "--seed", "5", "--out", demos.string()}).status, 0);
  int recordings = 0;
  for (const auto& e : fs::directory_iterator(demos)) recordings += e.path().extension() == ".jsonl";
  EXPECT_EQ(recordings, 3);

  // Voting alignment needs a voting model; a stray model option is an error too.
  const auto no_model = run({"skill", "build", "--demos", demos.string(), "--out", skill.string(), "--align", "voting"});
  EXPECT_EQ(no_model.status, 2);
  EXPECT_NE(no_model.err.find("--localization-model"), std::string::npos) << no_model.err;
  const auto stray = run({"skill", "build", "--demos", demos.string(), "--out", skill.string(), "--localization-model", "m.json"});
  EXPECT_EQ(stray.status, 2);
  EXPECT_NE(stray.err.find("--align voting only"), std::string::npos) << stray.err;
  EXPECT_FALSE(fs::exists(skill));

  ASSERT_EQ(run({"skill", "build", "--demos", demos.string(), "--out", skill.string()}).status, 0);
  const Json s = Json::parse(read_all(skill));
  EXPECT_EQ(s["phases"]["phases"].get<int>(), 3) << "three phases: moving down, scraping, moving back";
  const auto& bounds = s["phase_summary"]["boundaries_normalized"];
  ASSERT_EQ(bounds.size(), 4u);
  // The scraping phase is the long middle one (scripted: 1.6 s down, 3 s along, 1.6 s back).
  EXPECT_GT(bounds[2].get<double>() - bounds[1].get<double>(), bounds[1].get<double>() - bounds[0].get<double>());

  const auto learned_run = run({"learn", "--skill", skill.string(), "--scene", "scrape-elevated", "--updates", "1", "--episodes", "4",
                                 "--runs", "2", "--threads", "2", "--seed", "3", "--json", "--out", out.string()});
  ASSERT_EQ(learned_run.status, 0) << learned_run.err;
  const Json printed = Json::parse(learned_run.out);
  const Json j = Json::parse(read_all(out / "learning_scrape-elevated.json"));
  EXPECT_EQ(printed["tasks"][0], j) << "the saved report is the printed one";
  ASSERT_EQ(j["sets"].size(), 2u);  // before learning, after one update

  // Means and standard errors over runs, recomputed from the per-run values.
  for (const auto& set : j["sets"]) {
    const double a = set["run_mean_reward"][0], b = set["run_mean_reward"][1];
    EXPECT_NEAR(set["mean_reward"].get<double>(), (a + b) / 2, 1e-9);
    EXPECT_NEAR(set["standard_error"].get<double>(), std::abs(a - b) / 2, 1e-9);  // sd/sqrt(2) of 2 values
  }
  // Weights by phase: the run average of the per-run vectors (index (motion * components +
  // component) * phases + phase), and its standard error over runs.
  const auto& per_run = j["final_weights_per_run"];
  ASSERT_EQ(per_run.size(), 2u);
  ASSERT_EQ(per_run[0].size(), 18u);
  const char* axis[] = {"x", "y", "z"};
  for (int ph = 0; ph < 3; ++ph) {
    for (int m = 0; m < 3; ++m) {
      for (int c = 0; c < 2; ++c) {
        const int i = (m * 2 + c) * 3 + ph;
        const double a = per_run[0][i], b = per_run[1][i];
        EXPECT_NEAR(j["final_weights_by_phase"][ph][axis[m]][c].get<double>(), (a + b) / 2, 1e-9);
        EXPECT_NEAR(j["final_weights_by_phase_standard_error"][ph][axis[m]][c].get<double>(), std::abs(a - b) / 2, 1e-9);
      }
    }
  }
  // The rewards CSV holds the same numbers, one row per set.
  std::istringstream csv(read_all(out / "rewards_scrape-elevated.csv"));
  std::string header, row0;
  std::getline(csv, header);
  std::getline(csv, row0);
  EXPECT_EQ(header, "set,mean_reward,standard_error,run_0,run_1");
  EXPECT_NEAR(std::stod(row0.substr(row0.find(',') + 1)), j["sets"][0]["mean_reward"].get<double>(), 1e-9);
  // The learned skill carries the run-averaged weights.
  const Json learned = Json::parse(read_all(out / "skill_scrape-elevated.json"));
  ASSERT_EQ(learned["feedback"]["theta"].size(), 18u);
  for (int i = 0; i < 18; ++i) {
    const double mean = (per_run[0][i].get<double>() + per_run[1][i].get<double>()) / 2;
    EXPECT_NEAR(learned["feedback"]["theta"][i].get<double>(), mean, 1e-9) << i;
  }
  EXPECT_EQ(read_all(out / "fig4_4.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
  fs::remove_all(scratch());
}

}  // namespace
}  // namespace tactus
