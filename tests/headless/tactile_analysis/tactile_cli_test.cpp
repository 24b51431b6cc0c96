// The tactile analysis commands end to end: similarity, pca, phases, dtw.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "../../algorithms/tactile/synthetic_tactile.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/pca_json.hpp"
#include "engine/io/tactile_csv.hpp"
#include "run_cli.hpp"

namespace tactus {
namespace {

using ::testing::HasSubstr;
using test_cli::Scratch;

TEST(SimilarityCli, TwoCellFramesByHand) {
  // One 1 x 2 pad, frames P = (1, 0) and Q = (0, 2): K(P,Q) = e^-1 + e^-3 + e^-2 + e^-4 =
  // 0.57131743, K(P,P) = 2 + 2 e^-1 e^-2 = 2.09957414, K(Q,Q) = 2 + 2 e^-4 e^-2 = 2.00495750.
  Scratch dir;
  dir.write("f.csv", "t,p0_r0_c0,p0_r0_c1\n0,1,0\n0.02,0,2\n");
  const auto r = dir.run("similarity --frames f.csv --out s.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["cell_pairs"], 4);
  const auto s = io::parse_csv(dir.read("s.csv"), "s.csv");
  EXPECT_EQ(s.header, (std::vector<std::string>{"frame_0", "frame_1"}));
  EXPECT_NEAR(s.values(0, 1), 0.57131743, 1e-8);
  EXPECT_NEAR(s.values(1, 0), 0.57131743, 1e-8);
  EXPECT_NEAR(s.values(0, 0), 2.09957414, 1e-8);
  EXPECT_NEAR(s.values(1, 1), 2.00495750, 1e-8);
  // Other gammas: gamma_c = 0 makes every intensity pair 1, K = 2 (1 + e^-gamma_p) with gamma_p = 1.
  const auto g = dir.run("similarity --frames f.csv --gamma-c 0 --gamma-p 1 --out g.csv");
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_NEAR(io::parse_csv(dir.read("g.csv"), "g.csv").values(0, 1), 2.0 * (1.0 + 0.36787944), 1e-8);
}

TEST(SimilarityCli, BadInputExitsWithStatusTwo) {
  Scratch dir;
  dir.write("bad.csv", "t,p0_r0_c0,p0_q0_c1\n0,1,0\n");
  auto r = dir.run("similarity --frames bad.csv --out s.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.csv:1:3"));
  EXPECT_THAT(r.err, HasSubstr("p{pad}_r{row}_c{col}"));
  EXPECT_FALSE(dir.exists("s.csv"));
  dir.write("f.csv", "t,p0_r0_c0\n0,1\n");
  r = dir.run("similarity --frames f.csv --gamma-c -1 --out s.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--gamma-c"));
  EXPECT_THAT(r.err, HasSubstr("allowed: 0 .. 1e+06"));
  r = dir.run("similarity --frames missing.csv --out s.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.csv"));
}

TEST(PcaCli, KnownDirectionAndSavedModel) {
  // Two cells that move together: x = (1 + a, 2 + a), a in {-1, 0, 1}: mean (1, 2), direction
  // (1, 1)/sqrt2, variance of the scores (sqrt2 a): 2 * 2 / 2 = 2, all of the variance.
  Scratch dir;
  dir.write("f.csv", "t,p0_r0_c0,p0_r0_c1\n0,0,1\n1,1,2\n2,2,3\n");
  const auto r = dir.run("pca --frames f.csv --components 1 --out pca.json --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["mean"][0].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(j["mean"][1].get<double>(), 2.0, 1e-15);
  EXPECT_NEAR(j["components"][0][0].get<double>(), 0.70710678, 1e-8);
  EXPECT_NEAR(j["components"][0][1].get<double>(), 0.70710678, 1e-8);
  EXPECT_NEAR(j["explained_variance"][0].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(j["explained_variance_ratio"][0].get<double>(), 1.0, 1e-12);
  const PcaModel m = io::load_pca_model(dir.path("pca.json"));
  EXPECT_NEAR(m.score(Eigen::Vector2d(2, 3), 0), std::sqrt(2.0), 1e-12);
  // Out of range: 3 components of 2 cells.
  const auto bad = dir.run("pca --frames f.csv --components 3");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("--components"));
  EXPECT_THAT(bad.err, HasSubstr("1 .. 2"));
}

std::string scrape_csv(double air_tilt, std::uint64_t seed) {
  testing::ScrapeDemoSpec spec;
  spec.air_tilt = air_tilt;
  spec.approach_frames = 50;
  spec.scrape_frames = 80;
  spec.retreat_frames = 60;
  Rng rng(seed);
  return io::format_tactile_csv(testing::make_scrape_demo(spec, rng).series);
}

TEST(PhasesCli, ThreePhasesOfASyntheticScrape) {
  Scratch dir;
  dir.write("demo.csv", scrape_csv(0.0, 3));
  const auto r = dir.run("phases --frames demo.csv --k 3 --seed 5 --out labels.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["affinity"], "local-scaling");
  const auto& s = j["series"][0];
  ASSERT_EQ(s["phases"].size(), 3u);
  EXPECT_NEAR(s["phases"][1]["first_row"].get<int>(), 50, 2);
  EXPECT_NEAR(s["phases"][2]["first_row"].get<int>(), 130, 2);
  EXPECT_EQ(s["phases"][2]["last_row"], 189);
  EXPECT_NEAR(s["boundaries_s"][1].get<double>(), 1.0, 0.041);
  EXPECT_NEAR(s["boundaries_s"][3].get<double>(), 190 / 50.0, 1e-12);
  EXPECT_EQ(s["clusters"].size(), 190u);
  EXPECT_EQ(s["phase_of_row"][0], 0);
  EXPECT_EQ(s["phase_of_row"][189], 2);
  const auto labels = io::parse_csv(dir.read("labels.csv"), "labels.csv");
  EXPECT_EQ(labels.header, (std::vector<std::string>{"series", "row", "t", "cluster", "phase"}));
  EXPECT_EQ(labels.values.rows(), 190);
  EXPECT_EQ(labels.values(189, 4), 2.0);
  // Same seed, same bytes; the text form comes from the same result.
  const auto again = dir.run("phases --frames demo.csv --k 3 --seed 5 --out labels.csv --json");
  EXPECT_EQ(again.out, r.out);
  const auto text = dir.run("phases --frames demo.csv --k 3 --seed 5");
  EXPECT_THAT(text.out, HasSubstr("boundaries_s:"));
}

TEST(PhasesCli, SeveralDemonstrationsAndTheRawOption) {
  Scratch dir;
  dir.write("a.csv", scrape_csv(0.15, 1));
  dir.write("b.csv", scrape_csv(0.15, 2));
  const auto r = dir.run("phases --frames a.csv --frames b.csv --k 3 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["series"].size(), 2u);
  for (const auto& s : j["series"]) EXPECT_NEAR(s["phases"][1]["first_row"].get<int>(), 50, 2);
  const auto raw = dir.run("phases --frames a.csv --k 3 --affinity kernel --json");
  ASSERT_EQ(raw.status, 0) << raw.err;
  EXPECT_EQ(nlohmann::json::parse(raw.out)["affinity"], "kernel");
  const auto bad = dir.run("phases --frames a.csv --k 3 --affinity gauss");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.err, HasSubstr("local-scaling|kernel"));
  const auto too_many = dir.run("phases --frames a.csv --k 500");
  EXPECT_EQ(too_many.status, 2);
  EXPECT_THAT(too_many.err, HasSubstr("1 .. 190"));
}

TEST(DtwCli, TwoShortSeriesByHand) {
  // One-cell series A = (0, 1), B = (0, 0, 1): DTW = 3 + e^-1 = 3.36787944 (worked in
  // tests/algorithms/tactile/dtw_test.cpp).
  Scratch dir;
  dir.write("a.csv", "t,p0_r0_c0\n0,0\n1,1\n");
  dir.write("b.csv", "t,p0_r0_c0\n0,0\n1,0\n2,1\n");
  const auto r = dir.run("dtw --series a.csv --series b.csv --out m.csv --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = io::parse_csv(dir.read("m.csv"), "m.csv");
  EXPECT_EQ(m.header, (std::vector<std::string>{"series_0", "series_1"}));
  EXPECT_NEAR(m.values(0, 1), 3.36787944, 1e-8);
  EXPECT_NEAR(m.values(1, 0), 3.36787944, 1e-8);
  // A against itself: s = [1 e^-1; e^-1 1]; D(0,0) = 1 + max(e^-1 + 1, e^-1 + 1, 1) = 2 + e^-1.
  EXPECT_NEAR(m.values(0, 0), 2.36787944, 1e-8);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["window"].is_null());
  EXPECT_NEAR(j["similarity"][0][1].get<double>(), 3.36787944, 1e-8);
}

TEST(DtwCli, PreprocessingAndWindow) {
  // --subtract-first makes A = (0, 1) and C = (5, 6) the same series.
  Scratch dir;
  dir.write("a.csv", "t,p0_r0_c0\n0,0\n1,1\n");
  dir.write("c.csv", "t,p0_r0_c0\n0,5\n1,6\n");
  auto r = dir.run("dtw --series a.csv --series c.csv --subtract-first --window 0 --out m.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  auto m = io::parse_csv(dir.read("m.csv"), "m.csv");
  EXPECT_NEAR(m.values(0, 1), m.values(0, 0), 1e-12);
  EXPECT_NEAR(m.values(0, 1), 2.0, 1e-12);  // window 0: the diagonal, 1 + 1
  // --normalize: both become (-1, 1): diagonal 1 + 1 again.
  r = dir.run("dtw --series a.csv --series c.csv --normalize --window 0 --out n.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  m = io::parse_csv(dir.read("n.csv"), "n.csv");
  EXPECT_NEAR(m.values(0, 1), 2.0, 1e-12);
  // Errors.
  r = dir.run("dtw --series a.csv --out m.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("at least two"));
  dir.write("two.csv", "t,p0_r0_c0,p0_r0_c1\n0,0,0\n");
  r = dir.run("dtw --series a.csv --series two.csv --out m.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("two.csv: 2 cells"));
}

}  // namespace
}  // namespace tactus
