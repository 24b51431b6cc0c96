#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_runner.hpp"
#include "engine/io/csv.hpp"

namespace tactus {
namespace {

using test::ScratchDir;

// A 3-D movement sampled at jittered 50 Hz frame times starting at t = 5 s.
std::string demo_csv(double duration = 2.0, double x_goal = 0.3) {
  std::string s = "# a demonstration\nt,x,y,z\n";
  const int n = static_cast<int>(duration * 50.0) + 1;
  for (int i = 0; i < n; ++i) {
    double t = duration * i / (n - 1);
    if (i > 0 && i + 1 < n) t += 0.003 * std::sin(17.0 * i);
    const double u = t / duration;
    const double mj = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    s += io::format_number(5.0 + t) + "," + io::format_number(x_goal * mj) + "," +
         io::format_number(0.2 - 0.1 * mj + 0.03 * std::pow(std::sin(std::numbers::pi * u), 4)) + "," +
         io::format_number(0.5 - 0.08 * std::pow(std::sin(std::numbers::pi * u), 2)) + "\n";
  }
  return s;
}

TEST(DmpCli, FitThenRolloutReproducesTheDemonstration) {
  ScratchDir dir;
  dir.write("demo.csv", demo_csv());
  const auto fit = dir.run("dmp fit --demo demo.csv --kernels 50 --out skill.json --json");
  ASSERT_EQ(fit.status, 0) << fit.err;
  const auto j = nlohmann::json::parse(fit.out);
  EXPECT_EQ(j["columns"], nlohmann::json({"x", "y", "z"}));
  EXPECT_EQ(j["kernels"], 50);
  EXPECT_EQ(j["samples"], 101);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 2.0);
  EXPECT_EQ(j["goal_scaling"]["z"], false);
  for (const auto& p : j["reproduction"][0]["rms_error_percent_of_extent"]) EXPECT_LT(p.get<double>(), 1.0);

  const auto roll = dir.run("dmp rollout --model skill.json --dt 0.01 --out roll.csv --json");
  ASSERT_EQ(roll.status, 0) << roll.err;
  const auto table = io::parse_csv(dir.read("roll.csv"), "roll.csv");
  EXPECT_EQ(table.header, (std::vector<std::string>{"t", "x", "y", "z"}));
  ASSERT_EQ(table.values.rows(), 201);
  const auto demo = io::parse_csv(demo_csv(), "demo");
  // Compare at every 10th rollout sample (every 0.1 s) with the analytic demonstration.
  for (Eigen::Index k = 0; k < 201; k += 10) {
    const double u = table.values(k, 0) / 2.0;
    const double mj = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    EXPECT_NEAR(table.values(k, 1), 0.3 * mj, 0.01 * 0.3) << "t=" << table.values(k, 0);
  }
  (void)demo;
}

TEST(DmpCli, RolloutToANewGoalAndTau) {
  ScratchDir dir;
  dir.write("demo.csv", demo_csv());
  ASSERT_EQ(dir.run("dmp fit --demo demo.csv --kernels 30 --out m.json").status, 0);
  const auto r = dir.run("dmp rollout --model m.json --goal 0.6,0.0,0.55 --tau 1 --duration 3 --derivatives "
                         "--out fast.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["final"]["x"].get<double>(), 0.6, 1e-3);
  EXPECT_NEAR(j["final"]["y"].get<double>(), 0.0, 1e-3);
  EXPECT_NEAR(j["final"]["z"].get<double>(), 0.55, 1e-3);
  const auto t = io::parse_csv(dir.read("fast.csv"), "fast.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"t", "x", "y", "z", "d_x", "d_y", "d_z", "dd_x", "dd_y", "dd_z"}));
  EXPECT_EQ(t.values.rows(), 1501);  // 3 s at the default 2 ms
  // tau = 1 runs the 2 s demonstration in about 1 s: x is (nearly) at its goal after 1.2 s, and
  // twice the demonstrated distance is covered (goal scaling).
  EXPECT_NEAR(t.values(600, 1), 0.6, 0.02);
  EXPECT_GT(t.values.col(4).maxCoeff(), 0.6 * 1.875 * 0.9);  // peak speed of 0.6 m min-jerk in 1 s
}

TEST(DmpCli, SameInputSameBytes) {
  ScratchDir dir;
  dir.write("demo.csv", demo_csv());
  ASSERT_EQ(dir.run("dmp fit --demo demo.csv --kernels 50 --out a.json").status, 0);
  ASSERT_EQ(dir.run("dmp fit --demo demo.csv --kernels 50 --out b.json").status, 0);
  EXPECT_EQ(dir.read("a.json"), dir.read("b.json"));
  ASSERT_EQ(dir.run("dmp rollout --model a.json --out a.csv").status, 0);
  ASSERT_EQ(dir.run("dmp rollout --model b.json --out b.csv").status, 0);
  EXPECT_EQ(dir.read("a.csv"), dir.read("b.csv"));
}

TEST(DmpCli, SeveralDemonstrations) {
  ScratchDir dir;
  dir.write("a.csv", demo_csv(2.0, 0.3));
  dir.write("b.csv", demo_csv(3.0, 0.35));
  const auto fit = dir.run("dmp fit --demo a.csv --demo b.csv --kernels 40 --out m.json --json");
  ASSERT_EQ(fit.status, 0) << fit.err;
  const auto j = nlohmann::json::parse(fit.out);
  EXPECT_EQ(j["demos"], 2);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 2.5);
  EXPECT_NEAR(j["goal"]["x"].get<double>(), 0.325, 1e-12);
  for (const auto& rep : j["reproduction"]) {
    for (const auto& p : rep["rms_error_percent_of_extent"]) EXPECT_LT(p.get<double>(), 1.0);
  }
}

void expect_input_error(const test::CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(DmpCli, BadInputGivesClearErrorsAndNoFile) {
  ScratchDir dir;
  dir.write("notime.csv", "time,x\n0,1\n1,2\n");
  expect_input_error(dir.run("dmp fit --demo notime.csv --kernels 5 --out m.json"),
                     "notime.csv: the first column must be 't'");
  dir.write("back.csv", "t,x\n# comment\n0,1\n0.5,2\n0.5,3\n");
  expect_input_error(dir.run("dmp fit --demo back.csv --kernels 5 --out m.json"), "back.csv:5: t = 0.5");
  dir.write("one.csv", "t,x\n0,1\n");
  expect_input_error(dir.run("dmp fit --demo one.csv --kernels 5 --out m.json"), "one.csv: 1 sample");
  dir.write("empty.csv", "t,x\n");
  expect_input_error(dir.run("dmp fit --demo empty.csv --kernels 5 --out m.json"), "empty.csv: 0 samples");
  dir.write("text.csv", "t,x\n0,1\n1,abc\n");
  expect_input_error(dir.run("dmp fit --demo text.csv --kernels 5 --out m.json"), "text.csv:3: column 'x'");
  dir.write("demo.csv", demo_csv());
  dir.write("xy.csv", "t,x,y\n0,0,0\n1,1,1\n");
  expect_input_error(dir.run("dmp fit --demo demo.csv --demo xy.csv --kernels 5 --out m.json"),
                     "xy.csv: columns t,x,y differ");
  expect_input_error(dir.run("dmp fit --demo demo.csv --kernels 0 --out m.json"), "--kernels: '0' is out of range");
  expect_input_error(dir.run("dmp fit --demo missing.csv --kernels 5 --out m.json"), "missing.csv");
  expect_input_error(dir.run("dmp fit --kernels 5 --out m.json"), "--demo");
  EXPECT_FALSE(dir.exists("m.json"));

  ASSERT_EQ(dir.run("dmp fit --demo demo.csv --kernels 5 --out m.json").status, 0);
  expect_input_error(dir.run("dmp rollout --model m.json --goal 1,2 --out r.csv"),
                     "--goal: 2 values; the model has 3 dimensions (x,y,z)");
  expect_input_error(dir.run("dmp rollout --model m.json --dt 0.5 --out r.csv"), "at most 0.08 s");
  expect_input_error(dir.run("dmp rollout --model m.json --tau -1 --out r.csv"), "--tau");
  expect_input_error(dir.run("dmp rollout --model m.json --out nodir/r.csv"), "nodir");
  EXPECT_FALSE(dir.exists("r.csv"));

  // A damaged model names the field.
  auto model = nlohmann::json::parse(dir.read("m.json"));
  model["dmp"]["weights"][1][2] = "oops";
  dir.write("bad.json", model.dump());
  expect_input_error(dir.run("dmp rollout --model bad.json --out r.csv"), "bad.json: dmp.weights[1][2]: expected a number");
  model = nlohmann::json::parse(dir.read("m.json"));
  model["dmp"]["kernel_widths"] = {1.0};
  dir.write("bad.json", model.dump());
  expect_input_error(dir.run("dmp rollout --model bad.json --out r.csv"), "bad.json: dmp.kernel_widths: 1 values; expected 5");
  model = nlohmann::json::parse(dir.read("m.json"));
  model["format"] = "something";
  dir.write("bad.json", model.dump());
  expect_input_error(dir.run("dmp rollout --model bad.json --out r.csv"), "format is 'something'");
  dir.write("bad.json", "{\"format\": ");
  expect_input_error(dir.run("dmp rollout --model bad.json --out r.csv"), "bad.json: not valid JSON");
  EXPECT_FALSE(dir.exists("r.csv"));
}

TEST(DmpCli, FailedSaveLeavesTheOldFileIntact) {
  ScratchDir dir;
  dir.write("demo.csv", demo_csv());
  ASSERT_EQ(dir.run("dmp fit --demo demo.csv --kernels 5 --out m.json").status, 0);
  const std::string before = dir.read("m.json");
  dir.write("bad.csv", "t,x,y,z\n0,0,0,0\n");
  EXPECT_EQ(dir.run("dmp fit --demo bad.csv --kernels 5 --out m.json").status, 2);
  EXPECT_EQ(dir.read("m.json"), before);
  EXPECT_EQ(dir.count_files(), 3);  // demo.csv, bad.csv, m.json: no temporary left behind
}

}  // namespace
}  // namespace tactus
