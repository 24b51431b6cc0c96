// End to end: `reproduce all --quick` writes the report with every section, its figures and raw
// files; `reproduce timeseries` re-analyses recorded actions; `actions` records the same bytes on
// any number of threads; bad arguments exit 2 naming the option.
// tactus-test-labels: slow
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

namespace tactus {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CliRun {
  int status = -1;
  std::string out, err;
};

fs::path scratch_root() {
  static const fs::path d = fs::temp_directory_path() / ("tactus_reproduce_cli_" + std::to_string(::getpid()));
  return d;
}

// `env`: NAME=VALUE settings for the command (test hooks).
CliRun run(const std::string& args, const std::string& env = "") {
  const fs::path dir = scratch_root();
  fs::create_directories(dir);
  const fs::path out = dir / ".out", err = dir / ".err";
  const std::string cmd = "cd '" + dir.string() + "' && " + env + " '" + std::string(TACTUS_HEADLESS_BIN) + "' " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_all(out);
  r.err = read_all(err);
  return r;
}

bool is_png(const fs::path& p) { return read_all(p).substr(0, 8) == "\x89PNG\r\n\x1a\n"; }

// One quick full reproduction. ctest runs every test in a process of its own, so the whole run and
// everything checked on it are one test.
fs::path full_dir() { return scratch_root() / "full"; }

void check_report(const CliRun& result) {
  const Json j = Json::parse(result.out);
  EXPECT_EQ(j["report"], "full/report.md");
  EXPECT_TRUE(j["quick"].get<bool>());
  ASSERT_EQ(j["parts"].size(), 4u);
  for (const auto& p : j["parts"]) {
    EXPECT_GT(p["wall_s"].get<double>(), 0.0);
    EXPECT_GE(p["cpu_s"].get<double>(), 0.0);
  }
  const std::string md = read_all(full_dir() / "report.md");
  for (const std::string section :
       {"# Tactus: reproduction of the thesis", "## Machine and time", "## 1. In-hand localization",
        "Table 4.1 analogue: leave-one-out", "Table 4.2 analogue", "## 2. Tactile time series",
        "1-NN accuracy", "mean similarity within an action", "mean similarity between actions",
        "## 3. Skill from demonstrations", "## 4. Learning tactile feedback", "zero feedback", "## Files", "--quick"}) {
    EXPECT_NE(md.find(section), std::string::npos) << "report.md lacks '" << section << "'";
  }
  // The machine and a time for every part.
  EXPECT_NE(md.find("| CPU | "), std::string::npos);
  EXPECT_NE(md.find("cores"), std::string::npos);
  EXPECT_NE(md.find("**total**"), std::string::npos);
  // The thesis's numbers beside ours: the screwdriver's voting loo error of Table 4.1 (1.56 cm, 10.27 deg).
  EXPECT_NE(md.find("(1.56)"), std::string::npos);
  EXPECT_NE(md.find("(10.27)"), std::string::npos);
  // Every figure the report shows exists and is a PNG.
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+)\))");
  int images = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator(); ++it) {
    const fs::path f = full_dir() / (*it)[1].str();
    EXPECT_TRUE(fs::exists(f)) << f;
    EXPECT_TRUE(is_png(f)) << f;
    ++images;
  }
  EXPECT_EQ(images, 4);  // Fig. 4.3, 3.1, 3.2, 4.4
}

void check_raw_results() {
  const Json results = Json::parse(read_all(full_dir() / "results.json"));
  EXPECT_EQ(results["seed"], 3);
  EXPECT_EQ(results["localization"]["rows"].size(), 2u * 3u);  // 2 tools x 3 methods in --quick
  const auto& ts = results["timeseries"];
  EXPECT_EQ(ts["series"], 6);
  EXPECT_GE(ts["loo_1nn_accuracy"].get<double>(), 0.0);
  EXPECT_LE(ts["loo_1nn_accuracy"].get<double>(), 1.0);
  EXPECT_EQ(results["learning"]["tasks"].size(), 2u);
  EXPECT_EQ(results["skill"]["feedback_weights"], 18);
  const Json timing = Json::parse(read_all(full_dir() / "timing.json"));
  EXPECT_FALSE(timing["machine"]["cpu_model"].get<std::string>().empty());
  EXPECT_GE(timing["machine"]["cores"].get<int>(), 1);
  EXPECT_EQ(timing["parts"].size(), 4u);
  for (const char* f : {"localization/tables.csv", "localization/tables.json", "localization/grasps_screwdriver.jsonl",
                        "timeseries/similarity.csv", "timeseries/dtw_raw.csv", "timeseries/series.csv",
                        "timeseries/summary.json", "timeseries/actions/push_00.jsonl", "timeseries/actions/pull_02.jsonl",
                        "skill/skill.json", "skill/demos/demo_01.jsonl", "learning/learning_scrape-elevated.json",
                        "learning/rewards_scrape-ramp.csv", "learning/skill_scrape-ramp.json"}) {
    EXPECT_TRUE(fs::exists(full_dir() / f)) << f;
  }
  // The similarity matrix is 6 x 6 with a header line.
  std::istringstream sim(read_all(full_dir() / "timeseries" / "similarity.csv"));
  int lines = 0;
  for (std::string line; std::getline(sim, line);) ++lines;
  EXPECT_EQ(lines, 7);
}

void check_timeseries_reanalysis() {
  const CliRun r = run("reproduce timeseries --actions full/timeseries/actions --localization true-pose --out again --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["series"], 6);
  EXPECT_EQ(j["localization"], "true-pose");
  EXPECT_EQ(j["classes"], Json::array({"push", "pull"}));  // pushes first, whatever the file order
  EXPECT_GT(j["within_action_mean_similarity"].get<double>(), j["between_action_mean_similarity"].get<double>());
  EXPECT_TRUE(is_png(scratch_root() / "again" / "fig4_3.png"));
  // The same analysis of the same recordings: the same matrix.
  const CliRun twice = run("reproduce timeseries --actions full/timeseries/actions --localization true-pose --out again2");
  ASSERT_EQ(twice.status, 0) << twice.err;
  EXPECT_EQ(read_all(scratch_root() / "again" / "similarity.csv"), read_all(scratch_root() / "again2" / "similarity.csv"));
}

// Section 1 is `reproduce localization` itself: the command results.json names rebuilds the same
// tables and grasps byte for byte.
void check_localization_is_reproduce_localization() {
  const Json results = Json::parse(read_all(full_dir() / "results.json"));
  std::string same_as = results["localization"]["same_as"];
  const std::string prefix = "tactus-headless ";
  ASSERT_EQ(same_as.rfind(prefix, 0), 0u) << same_as;
  EXPECT_NE(same_as.find("--objects screwdriver,tape --grasps 8 --group-size 4"), std::string::npos) << same_as;
  EXPECT_NE(same_as.find("--calibration-folds 2"), std::string::npos) << same_as;
  const CliRun r = run(same_as.substr(prefix.size()) + " --out loc_alone");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"table_4_1.csv", "table_4_2.csv", "table_4_1.md", "grasps_screwdriver.jsonl"}) {
    EXPECT_EQ(read_all(scratch_root() / "loc_alone" / f), read_all(full_dir() / "localization" / f)) << f;
  }
}

// Every file under `dir` by relative path, but the wall clock's: timing.json and report.md (its
// "Machine and time" table and start date; compared from section 1 on).
std::map<std::string, std::string> result_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = e.path().lexically_relative(dir).generic_string();
    if (rel == "timing.json") continue;
    std::string bytes = read_all(e.path());
    if (rel == "report.md") bytes = bytes.substr(bytes.find("## 1. "));
    files[rel] = bytes;
  }
  return files;
}

// `reproduce all` SIGKILLed inside its learning part (TACTUS_KILL_AFTER_CHECKPOINT=5: after the
// three parts before it and the first scene's two sets) continues with --resume to the same files
// as the run never interrupted (docs/hardening.md "Resume").
void check_resume_after_kill() {
  const CliRun killed = run("reproduce all --quick --out resumed --seed 3", "TACTUS_KILL_AFTER_CHECKPOINT=5");
  ASSERT_TRUE(killed.status == 128 + 9 || killed.status == -1) << "not killed (" << killed.status << "): " << killed.err;  // sh reports a SIGKILL as 137
  const fs::path dir = scratch_root() / "resumed";
  ASSERT_TRUE(fs::exists(dir / "reproduce.checkpoint.json"));
  EXPECT_FALSE(fs::exists(dir / "results.json"));
  const CliRun resumed = run("reproduce all --quick --resume resumed --seed 3");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("reproduce: resuming"), std::string::npos) << resumed.err;
  EXPECT_EQ(resumed.err.find("1/4 localization"), std::string::npos) << "a finished part ran again:\n" << resumed.err;
  EXPECT_FALSE(fs::exists(dir / "reproduce.checkpoint.json"));
  const auto want = result_files(full_dir());
  const auto got = result_files(dir);
  EXPECT_GT(want.size(), 20u);
  ASSERT_EQ(got.size(), want.size());
  for (const auto& [name, bytes] : want) {
    ASSERT_EQ(got.count(name), 1u) << name;
    EXPECT_TRUE(got.at(name) == bytes) << name << " differs from the uninterrupted run's";
  }
  const Json timing = Json::parse(read_all(dir / "timing.json"));
  EXPECT_TRUE(timing["resumed"].get<bool>());
}

TEST(ReproduceAll, QuickRunWritesTheReportFiguresAndRawResults) {
  fs::remove_all(scratch_root());
  const CliRun result = run("reproduce all --quick --out full --seed 3 --json");
  ASSERT_EQ(result.status, 0) << result.err;
  {
    SCOPED_TRACE("report");
    check_report(result);
  }
  {
    SCOPED_TRACE("raw results");
    check_raw_results();
  }
  {
    SCOPED_TRACE("reproduce timeseries --actions");
    check_timeseries_reanalysis();
  }
  {
    SCOPED_TRACE("section 1 = reproduce localization");
    check_localization_is_reproduce_localization();
  }
  {
    SCOPED_TRACE("killed and resumed");
    check_resume_after_kill();
  }
  fs::remove_all(scratch_root());
}

TEST(ActionsCli, SameBytesOnOneAndTwoThreads) {
  const CliRun a = run("actions --count 1 --seed 5 --threads 1 --out t1 --json");
  const CliRun b = run("actions --count 1 --seed 5 --threads 2 --out t2");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const Json j = Json::parse(a.out);
  ASSERT_EQ(j["actions"].size(), 2u);
  EXPECT_EQ(j["actions"][0]["task"], "push");
  EXPECT_EQ(j["actions"][1]["task"], "pull");
  EXPECT_GT(j["mean_travel_cm"]["push"].get<double>(), 2.0);
  EXPECT_GT(j["mean_travel_cm"]["pull"].get<double>(), 2.0);
  for (const char* f : {"push_00.jsonl", "pull_00.jsonl"}) {
    EXPECT_EQ(read_all(scratch_root() / "t1" / f), read_all(scratch_root() / "t2" / f)) << f;
  }
  fs::remove_all(scratch_root());
}

TEST(ReproduceCli, BadArgumentsExit2NamingTheOption) {
  const struct {
    std::string args, expect;
  } cases[] = {
      {"reproduce all", "--out"},
      {"reproduce all --out x --threads 0", "--threads"},
      {"reproduce all --out x --quick=yes", "--quick"},
      {"reproduce all --resume nosuch", "no checkpoint nosuch/reproduce.checkpoint.json"},
      {"reproduce all --out x --resume y", "--out x names another folder"},
      {"reproduce timeseries --out x --localization gps", "voting"},
      {"reproduce timeseries --out x --count 1", "--count"},
      {"reproduce timeseries --out x --window -3", "--window"},
      {"reproduce timeseries --out x --actions nowhere", "nowhere"},
      {"reproduce timeseries --out x --actions nowhere --count 4", "exclude each other"},
      {"reproduce timeseries --out x --localization true-pose --grasps 10", "--grasps"},
      {"actions --out x --count 0", "--count"},
      {"actions --out x --object teapot", "teapot"},
      {"actions --count 2", "--out"},
  };
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << ": expected '" << c.expect << "' in\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(scratch_root() / "x")) << "a failed command left its output folder behind";
  fs::remove_all(scratch_root());
}

}  // namespace
}  // namespace tactus
