#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "algorithms/common/rng.hpp"
#include "algorithms/learning/reps.hpp"
#include "cli_runner.hpp"
#include "engine/io/csv.hpp"

namespace tactus {
namespace {

using test::ScratchDir;

// 20 episodes of 4 parameters with a quadratic reward, as CSV and as matrices.
struct Episodes {
  Eigen::MatrixXd theta;
  Eigen::VectorXd reward;
  std::string csv;
};

Episodes episodes() {
  Episodes e;
  Rng rng(77);
  e.theta.resize(20, 4);
  e.reward.resize(20);
  e.csv = "reward,theta_1,theta_2,theta_3,theta_4\n";
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 4; ++j) e.theta(i, j) = rng.normal(0.0, 0.5);
    e.reward[i] = -(e.theta.row(i) - Eigen::RowVector4d(1, -1, 0.5, 0)).squaredNorm();
    e.csv += io::format_number(e.reward[i]);
    for (int j = 0; j < 4; ++j) {
      e.csv += ',';
      e.csv += io::format_number(e.theta(i, j));
    }
    e.csv += "\n";
  }
  return e;
}

TEST(RepsCli, UpdatePrintsTheLibraryResult) {
  ScratchDir dir;
  const Episodes e = episodes();
  dir.write("ep.csv", e.csv);
  const auto r = dir.run("reps update --samples ep.csv --epsilon 0.5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto u = learning::reps_update(e.theta, e.reward, learning::RepsOptions{0.5});
  // Same doubles: the CSV carries round-trip precision and JSON prints shortest round-trip text.
  EXPECT_EQ(j["eta"].get<double>(), u.eta);
  EXPECT_NEAR(j["kl"].get<double>(), 0.5, 1e-9);
  ASSERT_EQ(j["mean"].size(), 4u);
  ASSERT_EQ(j["cov"].size(), 4u);
  for (int a = 0; a < 4; ++a) {
    EXPECT_EQ(j["mean"][a].get<double>(), u.mean[a]);
    for (int b = 0; b < 4; ++b) EXPECT_EQ(j["cov"][a][b].get<double>(), u.cov(a, b));
  }
  // The covariance is the normalized-weight formula of section 3.5, recomputed here.
  const Eigen::VectorXd d = (e.reward.array() / u.eta).exp();
  const Eigen::VectorXd p = d / d.sum();
  const Eigen::VectorXd mean = e.theta.transpose() * p;
  Eigen::Matrix4d cov = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 20; ++i) cov += p[i] * (e.theta.row(i).transpose() - mean) * (e.theta.row(i) - mean.transpose());
  for (int a = 0; a < 4; ++a) {
    EXPECT_NEAR(j["mean"][a].get<double>(), mean[a], 1e-12);
    for (int b = 0; b < 4; ++b) EXPECT_NEAR(j["cov"][a][b].get<double>(), cov(a, b), 1e-12);
  }
  EXPECT_EQ(j["bound_active"], true);
  EXPECT_EQ(j["samples"], 20);

  const auto text = dir.run("reps update --samples ep.csv --epsilon 0.5");
  ASSERT_EQ(text.status, 0);
  EXPECT_EQ(text.out.rfind("eta: ", 0), 0u);
  EXPECT_NE(text.out.find("\nkl: "), std::string::npos);
  EXPECT_NE(text.out.find("\nmean: ["), std::string::npos);
  EXPECT_NE(text.out.find("\ncov:\n  ["), std::string::npos);
}

TEST(RepsCli, HelpStatesTheCovarianceConvention) {
  ScratchDir dir;
  const auto r = dir.run("reps update --help");
  ASSERT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("no bias correction"), std::string::npos);
  EXPECT_NE(r.out.find("normalized weights"), std::string::npos);
}

TEST(RepsCli, SampleUpdateLoopIsSeededAndDeterministic) {
  ScratchDir dir;
  ASSERT_EQ(dir.run("reps sample --mean 0,0 --sigma 0.5 --count 20 --seed 4 --out a.csv").status, 0);
  ASSERT_EQ(dir.run("reps sample --mean 0,0 --sigma 0.5 --count 20 --seed 4 --out b.csv").status, 0);
  ASSERT_EQ(dir.run("reps sample --mean 0,0 --sigma 0.5 --count 20 --seed 5 --out c.csv").status, 0);
  EXPECT_EQ(dir.read("a.csv"), dir.read("b.csv"));
  EXPECT_NE(dir.read("a.csv"), dir.read("c.csv"));
  const auto t = io::parse_csv(dir.read("a.csv"), "a.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"theta_1", "theta_2"}));
  // Rewards for the drawn episodes, then an update that writes a policy for the next draw.
  std::string ep = "reward,theta_1,theta_2\n";
  for (Eigen::Index i = 0; i < t.values.rows(); ++i) {
    const double r = -std::pow(t.values(i, 0) - 1.0, 2) - std::pow(t.values(i, 1) + 1.0, 2);
    ep += io::format_number(r) + "," + io::format_number(t.values(i, 0)) + "," + io::format_number(t.values(i, 1)) + "\n";
  }
  dir.write("ep.csv", ep);
  const auto u = dir.run("reps update --samples ep.csv --epsilon 1 --policy-out p.json --json");
  ASSERT_EQ(u.status, 0) << u.err;
  const auto j = nlohmann::json::parse(u.out);
  EXPECT_GT(j["mean"][0].get<double>(), 0.0);  // moved toward (1, -1)
  EXPECT_LT(j["mean"][1].get<double>(), 0.0);
  ASSERT_EQ(dir.run("reps sample --policy p.json --count 5 --seed 1 --out next.csv").status, 0);
  EXPECT_EQ(io::parse_csv(dir.read("next.csv"), "next.csv").values.rows(), 5);
}

TEST(RepsCli, EdgeCasesAndBadInput) {
  ScratchDir dir;
  dir.write("equal.csv", "reward,theta_1\n3,0\n3,1\n3,2\n3,3\n");
  const auto eq = dir.run("reps update --samples equal.csv --epsilon 0.5 --json");
  ASSERT_EQ(eq.status, 0) << eq.err;
  const auto j = nlohmann::json::parse(eq.out);
  EXPECT_EQ(j["eta"].get<double>(), 0.0);
  EXPECT_EQ(j["kl"].get<double>(), 0.0);
  EXPECT_EQ(j["bound_active"], false);
  EXPECT_DOUBLE_EQ(j["mean"][0].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["cov"][0][0].get<double>(), 1.25);

  const auto fail = [&](const std::string& args, const std::string& needle) {
    const auto r = dir.run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\nstderr: " << r.err;
  };
  dir.write("one.csv", "reward,theta_1\n1,2\n");
  fail("reps update --samples one.csv --epsilon 0.5", "one.csv: REPS: 1 sample; an update needs at least 2");
  dir.write("nan.csv", "reward,theta_1\n1,2\nnan,3\n");
  fail("reps update --samples nan.csv --epsilon 0.5", "nan.csv:3: column 'reward'");
  dir.write("inf.csv", "reward,theta_1\n1,2\n2,inf\n");
  fail("reps update --samples inf.csv --epsilon 0.5", "inf.csv:3: column 'theta_1'");
  dir.write("head.csv", "theta_1,reward\n1,2\n2,3\n");
  fail("reps update --samples head.csv --epsilon 0.5", "head.csv: the first column must be 'reward'");
  dir.write("ok.csv", "reward,theta_1\n1,2\n2,3\n");
  fail("reps update --samples ok.csv --epsilon 0", "--epsilon: '0' is out of range");
  fail("reps update --samples ok.csv", "missing required option --epsilon");
  fail("reps sample --count 3 --out x.csv", "--policy");
  EXPECT_FALSE(dir.exists("x.csv"));
}

}  // namespace
}  // namespace tactus
