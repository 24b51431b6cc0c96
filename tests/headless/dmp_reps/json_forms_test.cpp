// JSON forms of the learning core's objects (engine/io/dmp_json, policy_json): exact round trips
// and located errors.
#include <gtest/gtest.h>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/dmp_fit.hpp"
#include "engine/io/dmp_json.hpp"
#include "engine/io/policy_json.hpp"

namespace tactus {
namespace {

dmp::Dmp small_dmp() {
  dmp::Demonstration d;
  d.name = "d";
  d.times_s = Eigen::VectorXd::LinSpaced(30, 0.0, 1.3);
  d.positions.resize(30, 2);
  for (int i = 0; i < 30; ++i) {
    d.positions(i, 0) = std::sin(d.times_s[i]);
    d.positions(i, 1) = 0.1 * d.times_s[i] * d.times_s[i];
  }
  dmp::DmpFitOptions o;
  o.kernels = 7;
  return dmp::fit_dmp({d}, o);
}

TEST(DmpJson, RoundTripIsExact) {
  const dmp::Dmp a = small_dmp();
  const auto j = io::dmp_to_json(a);
  // Through text, as a file would carry it.
  const dmp::Dmp b = io::dmp_from_json(nlohmann::ordered_json::parse(j.dump()), "test");
  EXPECT_EQ(a.weights(), b.weights());
  EXPECT_EQ(a.basis(), b.basis());
  EXPECT_EQ(a.demo_start(), b.demo_start());
  EXPECT_EQ(a.demo_goal(), b.demo_goal());
  EXPECT_EQ(a.goal_scaling(), b.goal_scaling());
  EXPECT_EQ(a.demo_duration_s(), b.demo_duration_s());
  EXPECT_EQ(a.canonical().alpha_z, b.canonical().alpha_z);
  EXPECT_EQ(a.gains().alpha_x, b.gains().alpha_x);
  EXPECT_EQ(io::dmp_to_json(b).dump(), j.dump());
  // A plain nlohmann::json converts too.
  const nlohmann::json plain = nlohmann::json::parse(j.dump());
  EXPECT_EQ(io::dmp_from_json(nlohmann::ordered_json(plain), "plain").weights(), a.weights());
}

TEST(DmpJson, ErrorsNameTheField) {
  auto j = io::dmp_to_json(small_dmp());
  const auto expect = [](const nlohmann::ordered_json& doc, const std::string& needle) {
    try {
      (void)io::dmp_from_json(doc, "skill.json: motion");
      ADD_FAILURE() << "no error, expected " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto bad = j;
  bad.erase("goal");
  expect(bad, "skill.json: motion: missing field 'goal'");
  bad = j;
  bad["start"] = {1.0};
  expect(bad, "skill.json: motion.start: 1 values; expected 2");
  bad = j;
  bad["weights"][0][3] = nullptr;
  expect(bad, "skill.json: motion.weights[0][3]: expected a number");
  bad = j;
  bad["kernel_widths"][2] = -1.0;
  expect(bad, "skill.json: motion: DMP kernels: width 2");
  bad = j;
  bad["goal_scaling"][0] = 1;
  expect(bad, "motion.goal_scaling[0]: expected true or false");
  bad = j;
  bad["demo_duration_s"] = 0.0;
  expect(bad, "demo duration");
}

TEST(DmpJson, FeedbackWeightsAndPhaseMapRoundTrip) {
  dmp::FeedbackWeights w(4, 2, 3);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j)
      for (int d = 0; d < 3; ++d) w.at(i, j, d) = 0.1 * i - j + 10.0 * d + 1.0 / 3.0;
  const auto wj = io::feedback_to_json(w);
  EXPECT_EQ(wj["w_hat"][2][1][3].get<double>(), w.at(3, 1, 2));  // w_hat[d][j][i]
  const auto w2 = io::feedback_from_json(nlohmann::ordered_json::parse(wj.dump()), "fb");
  EXPECT_EQ(w2.matrix(), w.matrix());
  EXPECT_EQ(w2.sensed_dims(), 2);

  const auto map = dmp::PhaseMap::from_kernel_ranges(6, {{0, 1}, {2, 3}, {4, 4}});
  const auto m2 = io::phase_map_from_json(nlohmann::ordered_json::parse(io::phase_map_to_json(map).dump()), "pm");
  EXPECT_EQ(m2, map);
  auto bad = io::phase_map_to_json(map);
  bad["phase_of_kernel"][1] = 3;
  EXPECT_THROW((void)io::phase_map_from_json(bad, "pm"), InputError);
}

TEST(PolicyJson, RoundTripIsExact) {
  Eigen::Matrix2d cov;
  cov << 0.3, 0.1, 0.1, 0.2 / 3.0;
  const learning::GaussianPolicy p(Eigen::Vector2d(1.0 / 7.0, -2.0), cov);
  const auto q = io::policy_from_json(nlohmann::ordered_json::parse(io::policy_to_json(p).dump()), "p");
  EXPECT_EQ(q.mean(), p.mean());
  EXPECT_EQ(q.cov(), p.cov());
  auto bad = io::policy_to_json(p);
  bad["cov"][0][0] = -1.0;
  try {
    (void)io::policy_from_json(bad, "policy.json: policy");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("policy.json: policy: Gaussian policy: the covariance is not positive definite"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tactus
