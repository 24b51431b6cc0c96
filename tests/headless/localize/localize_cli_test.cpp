#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace tactus {
namespace {

using Json = nlohmann::json;

struct CliRun {
  int status = -1;
  std::string out, err;
};

// A scratch directory in which tactus-headless runs.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("tactus_localize_cli_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~Scratch() { std::filesystem::remove_all(dir_); }
  [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }
  [[nodiscard]] bool exists(const std::string& name) const { return std::filesystem::exists(dir_ / name); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  [[nodiscard]] std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  [[nodiscard]] CliRun run(const std::string& args) const {
    const std::string out = path(".out"), err = path(".err");
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(TACTUS_HEADLESS_BIN) + "' " + args + " > '" +
                            out + "' 2> '" + err + "'";
    const int raw = std::system(cmd.c_str());
    CliRun r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read(".out");
    r.err = read(".err");
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
  }

 private:
  std::filesystem::path dir_;
};

// A small synthetic dataset written by the CLI itself.
void make_data(const Scratch& s, const std::string& tool = "tapered-handle", int count = 16) {
  const CliRun r = s.run("localize synth --tool " + tool + " --count " + std::to_string(count) + " --seed 3 --out data.jsonl");
  ASSERT_EQ(r.status, 0) << r.err;
}

TEST(LocalizeCli, SynthWritesADocumentedDataset) {
  Scratch s;
  const CliRun r = s.run("localize synth --tool tape --count 4 --seed 1 --out tape.jsonl --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["grasps"], 4);
  EXPECT_EQ(j["symmetry_deg"], 180.0);
  std::istringstream lines(s.read("tape.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const Json l = Json::parse(line);
    if (n == 0) {
      EXPECT_EQ(l["format"], "tactus.grasp-dataset");
      EXPECT_EQ(l["source"], "synthetic");
      EXPECT_EQ(l["object"], "tape");
    } else {
      EXPECT_EQ(l["index"], n - 1);
    }
    ++n;
  }
  EXPECT_EQ(n, 5);
}

TEST(LocalizeCli, LeaveOneOutPrintsMeansAndPerGraspErrors) {
  Scratch s;
  make_data(s);
  const CliRun r = s.run("localize --data data.jsonl --method voting --cv loo --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["method"], "voting");
  EXPECT_EQ(j["cv"], "loo");
  EXPECT_EQ(j["grasps"], 16);
  EXPECT_EQ(j["trials"], 16);
  EXPECT_EQ(j["failed"], 0);
  ASSERT_EQ(j["per_trial"].size(), 16u);
  double sum_p = 0, sum_a = 0;
  for (const auto& t : j["per_trial"]) {
    ASSERT_EQ(t["grasps"].size(), 1u);
    for (const char* k : {"true_pose", "estimate", "position_error_cm", "angle_error_deg", "modes", "observations"}) {
      EXPECT_TRUE(t.contains(k)) << k;
    }
    EXPECT_TRUE(t["estimate"].contains("angle_deg"));
    EXPECT_LE(t["modes"].size(), 3u);
    EXPECT_TRUE(t["modes"][0].contains("density"));
    // The error is the distance between the printed estimate and truth.
    const double dx = t["estimate"]["x_cm"].get<double>() - t["true_pose"]["x_cm"].get<double>();
    const double dy = t["estimate"]["y_cm"].get<double>() - t["true_pose"]["y_cm"].get<double>();
    EXPECT_NEAR(t["position_error_cm"].get<double>(), std::hypot(dx, dy), 1e-9);
    sum_p += t["position_error_cm"].get<double>();
    sum_a += t["angle_error_deg"].get<double>();
  }
  EXPECT_NEAR(j["mean_position_error_cm"].get<double>(), sum_p / 16, 1e-9);
  EXPECT_NEAR(j["mean_angle_error_deg"].get<double>(), sum_a / 16, 1e-9);
  EXPECT_LT(j["mean_position_error_cm"].get<double>(), 2.0);
  EXPECT_EQ(j["setup"]["params"]["grid_rotations"], 4);
}

TEST(LocalizeCli, LeaveTenOutGroupsAndTextOutput) {
  Scratch s;
  make_data(s);
  const CliRun r = s.run("localize --data data.jsonl --method icp --cv l10o --group-size 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["group_size"], 5);
  ASSERT_EQ(j["trials"], 4);  // 16 grasps: 5 + 5 + 5 + 1
  EXPECT_EQ(j["per_trial"][3]["grasps"].size(), 1u);
  EXPECT_TRUE(j["per_trial"][0]["modes"][0].contains("mean_residual_cm"));
  EXPECT_EQ(j["setup"]["params"]["init"], "multistart");
  const CliRun text = s.run("localize --data data.jsonl --method icp --cv l10o --group-size 5");
  ASSERT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("mean_position_error_cm: "), std::string::npos);
}

TEST(LocalizeCli, SameSeedSameBytes) {
  Scratch s;
  make_data(s, "knob-handle", 8);
  const std::string cmd = "localize --data data.jsonl --method phor --cv loo --particles 50 --codebook 6 --seed 4 --json";
  const CliRun a = s.run(cmd), b = s.run(cmd);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const CliRun c = s.run("localize --data data.jsonl --method phor --cv loo --particles 50 --codebook 6 --seed 5 --json");
  EXPECT_NE(a.out, c.out);
}

TEST(LocalizeCli, FitThenInferReusesTheModel) {
  Scratch s;
  make_data(s);
  const CliRun fit = s.run("localize fit --data data.jsonl --method voting --out model.json --json");
  ASSERT_EQ(fit.status, 0) << fit.err;
  const Json f = Json::parse(fit.out);
  EXPECT_EQ(f["grasps"], 16);
  // Every patch in 4 grid turns: the 16 training angles round the circle leave no gap wider than
  // 53 degrees, so the reachable-angle prior keeps every copy. Without filling gaps (margin 20
  // degrees only) the copies standing for angles far from every training angle are left out.
  EXPECT_EQ(f["model_entries"].get<int>(), 4 * f["observations"].get<int>());
  const CliRun tight = s.run("localize fit --data data.jsonl --method voting --angle-gap-deg 0 --out tight.json --json");
  ASSERT_EQ(tight.status, 0) << tight.err;
  EXPECT_LT(Json::parse(tight.out)["model_entries"].get<int>(), 4 * f["observations"].get<int>());
  EXPECT_GT(Json::parse(tight.out)["model_entries"].get<int>(), f["observations"].get<int>());
  EXPECT_EQ(Json::parse(s.read("model.json"))["format"], "tactus.localization-model");

  // New grasps of the same tool, with and without true poses.
  ASSERT_EQ(s.run("localize synth --tool tapered-handle --count 5 --seed 99 --out new.jsonl").status, 0);
  const CliRun inf = s.run("localize infer --model model.json --data new.jsonl --modes 2 --json");
  ASSERT_EQ(inf.status, 0) << inf.err;
  const Json j = Json::parse(inf.out);
  EXPECT_EQ(j["method"], "voting");
  ASSERT_EQ(j["estimates"].size(), 5u);
  EXPECT_EQ(j["with_true_pose"], 5);
  EXPECT_LT(j["mean_position_error_cm"].get<double>(), 2.0);
  for (const auto& e : j["estimates"]) {
    EXPECT_LE(e["modes"].size(), 2u);
    EXPECT_TRUE(e.contains("position_error_cm"));
  }
  // Strip the true poses: estimates only.
  std::string stripped;
  std::istringstream lines(s.read("new.jsonl"));
  std::string line;
  bool header = true;
  while (std::getline(lines, line)) {
    Json l = Json::parse(line);
    if (!header) l["true_pose"] = nullptr;
    header = false;
    stripped += l.dump() + "\n";
  }
  s.write("blind.jsonl", stripped);
  const CliRun blind = s.run("localize infer --model model.json --data blind.jsonl --json");
  ASSERT_EQ(blind.status, 0) << blind.err;
  const Json b = Json::parse(blind.out);
  EXPECT_EQ(b["with_true_pose"], 0);
  EXPECT_FALSE(b.contains("mean_position_error_cm"));
  EXPECT_FALSE(b["estimates"][0].contains("position_error_cm"));
  EXPECT_EQ(b["estimates"][0]["estimate"], j["estimates"][0]["estimate"]);
}

TEST(LocalizeCli, BadArgumentsExitWith2AndSayWhatIsAllowed) {
  Scratch s;
  make_data(s, "tape", 6);
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"localize --data data.jsonl --method hough --cv loo", "--method: 'hough' is not allowed; choose one of voting|icp|phor"},
      {"localize --data data.jsonl --method voting --cv l5o", "--cv: 'l5o' is not allowed; choose one of loo|l10o"},
      {"localize --method voting --cv loo", "missing required option --data"},
      {"localize --data nothere.jsonl --method voting --cv loo", "cannot read 'nothere.jsonl': no such file"},
      {"localize --data data.jsonl --method voting --cv l10o", "the group size must be 1 .. 5"},
      {"localize --data data.jsonl --method voting --cv loo --grid-rotations 3", "--grid-rotations: '3' is not allowed"},
      {"localize --data data.jsonl --method voting --cv loo --relative-pose hand --grid-rotations 4", "needs --relative-pose patch"},
      {"localize --data data.jsonl --method voting --cv loo --neighbors 0", "--neighbors: '0' is out of range; allowed: 1 .. 1000"},
      {"localize --data data.jsonl --method icp --cv loo --icp-init random", "choose one of identity|centroid|multistart"},
      {"localize fit --data data.jsonl --method voting", "missing required option --out"},
      {"localize fit --data data.jsonl --method voting --out nodir/m.json", "directory 'nodir' does not exist"},
      {"localize infer --model none.json --data data.jsonl", "cannot read 'none.json'"},
      {"localize synth --tool teapot --count 3 --out x.jsonl", "--tool: 'teapot' is not allowed"},
      {"localize synth --tool tape --count 0 --out x.jsonl", "--count: '0' is out of range"},
      {"localize --data data.jsonl --method voting --cv loo --frames fuse --fuse-phases rest,squeeze", "--fuse-phases: unknown frame phase 'squeeze'; choose closing|settling|rest|lift"},
      {"localize --data data.jsonl --method voting --cv loo --fuse-phases rest", "--fuse-phases needs --frames fuse"},
      {"localize --data data.jsonl --method voting --cv loo --calibration-folds 101", "--calibration-folds: '101' is out of range; allowed: 0 .. 100"},
  };
  for (const auto& c : cases) {
    const CliRun r = s.run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
  EXPECT_FALSE(s.exists("x.jsonl"));
}

TEST(LocalizeCli, MalformedDataAndMismatchedModelsExitWith2) {
  Scratch s;
  make_data(s, "tape", 6);
  std::string text = s.read("data.jsonl");
  const std::size_t second = text.find('\n') + 1;
  s.write("broken.jsonl", text.substr(0, second) + "{\"index\": 0, \"frames\": 3}\n");
  const CliRun r = s.run("localize --data broken.jsonl --method voting --cv loo");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("broken.jsonl:2: missing field 'true_pose'"), std::string::npos) << r.err;

  ASSERT_EQ(s.run("localize fit --data data.jsonl --method icp --out tape.json").status, 0);
  ASSERT_EQ(s.run("localize synth --tool handle --count 3 --out other.jsonl").status, 0);
  const CliRun m = s.run("localize infer --model tape.json --data other.jsonl");
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("the grasps are of 'handle' but tape.json was fit on 'tape'"), std::string::npos) << m.err;
}

TEST(LocalizeCli, HelpListsTheCommands) {
  Scratch s;
  const CliRun r = s.run("--help");
  ASSERT_EQ(r.status, 0);
  for (const char* c : {"localize fit", "localize infer", "localize synth", "localize "}) {
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
  }
  const CliRun h = s.run("localize --help");
  ASSERT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--icp-init identity|centroid|multistart"), std::string::npos);
}


// ------------------------------------------------------------------ reproduce localization
// Small runs (2 tools x 6 grasps, groups of 3) of the Tables 4.1 / 4.2 reproduction.
const char* kSmallReproduction = "reproduce localization --objects tape,screwdriver --grasps 6 --group-size 3 --methods voting,icp";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(ReproduceLocalizationCli, WritesBothTablesBesideTheThesisAndTheRawGrasps) {
  Scratch s;
  const CliRun r = s.run(std::string(kSmallReproduction) + " --seed 5 --threads 2 --out out --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 4u);  // 2 objects x 2 methods, object-major
  EXPECT_EQ(j["rows"][0]["object"], "tape");
  EXPECT_EQ(j["rows"][1]["method"], "icp");
  for (const char* f : {"out/table_4_1.md", "out/table_4_1.csv", "out/table_4_2.md", "out/table_4_2.csv",
                        "out/fig_2_3_aligned_clouds.png", "out/grasps_tape.jsonl", "out/grasps_screwdriver.jsonl"}) {
    EXPECT_TRUE(s.exists(f)) << f;
  }
  // CSV: header, one line per object and method, one average per method; the thesis's Table 4.1
  // voting figures for the screwdriver (1.56 cm, 10.27 deg) beside ours.
  const auto csv = lines_of(s.read("out/table_4_1.csv"));
  ASSERT_EQ(csv.size(), 1u + 4u + 2u);
  EXPECT_EQ(csv[0], "object,method,cv,position_cm,angle_deg,failed,trials,thesis_position_cm,thesis_angle_deg");
  EXPECT_EQ(csv[3].rfind("screwdriver,voting,loo,", 0), 0u) << csv[3];
  EXPECT_NE(csv[3].find(",6,1.5600,10.2700"), std::string::npos) << csv[3];
  EXPECT_EQ(csv[5].rfind("average,voting,loo,", 0), 0u) << csv[5];
  const auto l10o = lines_of(s.read("out/table_4_2.csv"));
  ASSERT_EQ(l10o.size(), 7u);
  EXPECT_NE(l10o[3].find("screwdriver,voting,l10o,"), std::string::npos);
  EXPECT_NE(l10o[3].find(",2,0.5500,10.2000"), std::string::npos) << l10o[3];  // 6 grasps: 2 groups of 3
  // The average of ours is the mean of the objects' rows.
  const double tape = j["rows"][0]["loo_position_cm"], screwdriver = j["rows"][2]["loo_position_cm"];
  char avg[64];
  std::snprintf(avg, sizeof avg, "average,voting,loo,%.4f,", 0.5 * (tape + screwdriver));
  EXPECT_EQ(csv[5].rfind(avg, 0), 0u) << csv[5] << " vs " << avg;
  const std::string md = s.read("out/table_4_1.md");
  EXPECT_NE(md.find("| Voting pos. | Voting angle | ICP pos. | ICP angle |"), std::string::npos) << md;
  EXPECT_NE(md.find("(1.56)"), std::string::npos);
  EXPECT_NE(md.find("reproduce localization --seed 5 --objects tape,screwdriver --methods voting,icp --grasps 6 --group-size 3"),
            std::string::npos) << md;
}

TEST(ReproduceLocalizationCli, TablesAreTheLocalizeCommandsNumbers) {
  // One implementation: the table cells equal `localize` on the dataset the run wrote (same seed).
  Scratch s;
  const CliRun r = s.run(std::string(kSmallReproduction) + " --seed 5 --out out --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Json j = Json::parse(r.out);
  for (const char* cv : {"loo", "l10o"}) {
    const CliRun l = s.run(std::string("localize --data out/grasps_screwdriver.jsonl --method voting --cv ") + cv +
                           (std::string(cv) == "l10o" ? " --group-size 3" : "") + " --seed 5 --json");
    ASSERT_EQ(l.status, 0) << l.err;
    const Json e = Json::parse(l.out);
    const std::string key = std::string(cv) + "_position_cm", akey = std::string(cv) + "_angle_deg";
    // Equal but for the file's cell centres, which are rounded to 1e-9 cm.
    EXPECT_NEAR(e["mean_position_error_cm"].get<double>(), j["rows"][2][key].get<double>(), 1e-7) << cv;
    EXPECT_NEAR(e["mean_angle_error_deg"].get<double>(), j["rows"][2][akey].get<double>(), 1e-7) << cv;
  }
}

TEST(ReproduceLocalizationCli, SameSeedSameFilesOnOneAndTwoThreads) {
  Scratch s;
  ASSERT_EQ(s.run(std::string(kSmallReproduction) + " --seed 2 --threads 1 --out a").status, 0);
  ASSERT_EQ(s.run(std::string(kSmallReproduction) + " --seed 2 --threads 2 --out b").status, 0);
  for (const char* f : {"table_4_1.md", "table_4_1.csv", "table_4_2.csv", "grasps_tape.jsonl", "fig_2_3_aligned_clouds.png"}) {
    EXPECT_EQ(s.read(std::string("a/") + f), s.read(std::string("b/") + f)) << f;
  }
  ASSERT_EQ(s.run(std::string(kSmallReproduction) + " --seed 3 --threads 1 --out c").status, 0);
  EXPECT_NE(s.read("a/grasps_tape.jsonl"), s.read("c/grasps_tape.jsonl"));
}

TEST(ReproduceLocalizationCli, BadArgumentsExitWith2BeforeAnySimulation) {
  Scratch s;
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"reproduce localization", "missing required option --out"},
      {"reproduce localization --out o --methods voting,hough", "--methods: 'hough' is not a method"},
      {"reproduce localization --out o --methods voting,voting", "--methods: 'voting' is listed twice"},
      {"reproduce localization --out o --objects hammer,,saw", "--objects: empty name"},
      {"reproduce localization --out o --objects hammer,hammer", "object 'hammer' is listed twice"},
      {"reproduce localization --out o --objects teapot", "teapot"},
      {"reproduce localization --out o --grasps 2", "--grasps: '2' is out of range"},
      {"reproduce localization --out o --grasps 10 --group-size 10", "--group-size: 10 must be below --grasps (10)"},
      {"reproduce localization --out o --angle-prior maybe", "--angle-prior: 'maybe' is not allowed"},
      {"reproduce localization --out o --threads 0", "--threads: '0' is out of range"},
  };
  for (const auto& c : cases) {
    const CliRun r = s.run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(s.exists("o/table_4_1.md")) << c.args;
  }
}

TEST(LocalizeCli, EveryModeCarriesItsWeightAndCovarianceInCentimetresAndDegrees) {
  Scratch s;
  ASSERT_EQ(s.run("localize synth --tool tapered-handle --count 12 --seed 4 --out data.jsonl").status, 0);
  ASSERT_EQ(s.run("localize fit --data data.jsonl --method voting --out model.json").status, 0);
  const CliRun inf = s.run("localize infer --model model.json --data data.jsonl --modes 2 --json");
  ASSERT_EQ(inf.status, 0) << inf.err;
  const Json result = Json::parse(inf.out);  // kept: a range-for over a temporary's member dangles
  for (const auto& e : result["estimates"]) {
    ASSERT_GE(e["modes"].size(), 1u);
    double weights = 0.0;
    for (const auto& m : e["modes"]) {
      for (const char* k : {"x_cm", "y_cm", "angle_deg", "weight", "cov"}) EXPECT_TRUE(m.contains(k)) << k;
      ASSERT_EQ(m["cov"].size(), 3u);
      for (int r = 0; r < 3; ++r) {
        ASSERT_EQ(m["cov"][r].size(), 3u);
        EXPECT_GT(m["cov"][r][r].get<double>(), 0.0);
        for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(m["cov"][r][c].get<double>(), m["cov"][c][r].get<double>());
      }
      // A standard error of votes over cell positions: well below the 2 cm / 20 degree kernel.
      EXPECT_LT(m["cov"][0][0].get<double>(), 4.0);
      weights += m["weight"].get<double>();
    }
    EXPECT_GT(weights, 0.0);
    EXPECT_LE(weights, 1.0 + 1e-12);
  }
  // Cross-validation reports how often the spread covered the error.
  const CliRun cv = s.run("localize --data data.jsonl --method voting --cv loo --frames fuse --json");
  ASSERT_EQ(cv.status, 0) << cv.err;
  const Json c = Json::parse(cv.out)["calibration"];
  EXPECT_EQ(c["trials"], 12);
  EXPECT_GE(c["position_within_2sd"].get<double>(), c["position_within_1sd"].get<double>());
  EXPECT_EQ(Json::parse(cv.out)["setup"]["frames"], "fuse");
  const CliRun bad = s.run("localize --data data.jsonl --method voting --cv loo --frames first");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("last|mean|fuse"), std::string::npos) << bad.err;
}

TEST(LocalizeCli, FitStoresTheSpreadScaleInferAppliesItAndAMalformedOneExitsWith2) {
  Scratch s;
  make_data(s);
  const CliRun fit = s.run("localize fit --data data.jsonl --method voting --out model.json --json");
  ASSERT_EQ(fit.status, 0) << fit.err;
  const Json printed = Json::parse(fit.out)["spread_scale"];
  EXPECT_EQ(printed["folds"], 5);
  EXPECT_EQ(printed["trials"], 15);  // 16 grasps: up to 20 held out, one always trains
  const Json model = Json::parse(s.read("model.json"));
  EXPECT_EQ(model["spread_scale"], printed);
  const CliRun inf = s.run("localize infer --model model.json --data data.jsonl --json");
  ASSERT_EQ(inf.status, 0) << inf.err;
  const Json applied = Json::parse(inf.out)["spread_scale"];
  EXPECT_EQ(applied["source"], "model file");
  EXPECT_EQ(applied["position"], printed["position"]);
  EXPECT_EQ(applied["angle"], printed["angle"]);
  // A model file without the scale (written before it was stored): factor 1, and it says so.
  Json old = model;
  old.erase("spread_scale");
  s.write("old.json", old.dump());
  const CliRun raw = s.run("localize infer --model old.json --data data.jsonl --json");
  ASSERT_EQ(raw.status, 0) << raw.err;
  const Json r = Json::parse(raw.out);
  EXPECT_EQ(r["spread_scale"]["source"], "none");
  EXPECT_EQ(r["spread_scale"]["position"], 1.0);
  const double p = printed["position"].get<double>();
  const Json scaled = Json::parse(inf.out);
  EXPECT_NEAR(scaled["estimates"][0]["modes"][0]["cov"][1][1].get<double>(),
              r["estimates"][0]["modes"][0]["cov"][1][1].get<double>() * p * p, 1e-9);
  // Malformed scales: exit 2 naming the field and what is allowed.
  const struct {
    const char* value;
    const char* expected;
  } bad[] = {{"\"wide\"", "model.json: spread_scale.position: expected a number, got string"},
             {"-2", "model.json: spread_scale.position: must be > 0"}};
  for (const auto& b : bad) {
    Json m = model;
    m["spread_scale"]["position"] = Json::parse(b.value);
    s.write("model.json", m.dump());
    const CliRun e = s.run("localize infer --model model.json --data data.jsonl");
    EXPECT_EQ(e.status, 2) << b.value;
    EXPECT_NE(e.err.find(b.expected), std::string::npos) << e.err;
  }
  // --calibration-folds 0: factor 1 stored, not fitted.
  ASSERT_EQ(s.run("localize fit --data data.jsonl --method voting --calibration-folds 0 --out plain.json").status, 0);
  EXPECT_EQ(Json::parse(s.read("plain.json"))["spread_scale"]["folds"], 0);
  EXPECT_EQ(Json::parse(s.read("plain.json"))["spread_scale"]["position"], 1.0);
}

}  // namespace
}  // namespace tactus
