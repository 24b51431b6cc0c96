// The press model against hand-computed cases, and the fit recovering known parameters from
// synthetic presses (tolerances stated with each check; docs/sensors.md repeats them).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "algorithms/common/rng.hpp"
#include "algorithms/sensor_fit/press_protocol.hpp"
#include "algorithms/sensor_fit/sensor_fit.hpp"

namespace tactus::sensor_fit {
namespace {

TaxelArray grid(int rows, int cols, double pitch_m) {
  TaxelArray t;
  t.size_m = Eigen::Vector2d(pitch_m, pitch_m);
  t.centers_m.resize(2, rows * cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      t.centers_m.col(r * cols + c) = Eigen::Vector2d((c - 0.5 * (cols - 1)) * pitch_m, (r - 0.5 * (rows - 1)) * pitch_m);
    }
  }
  return t;
}

SensorParams nominal(int n) {
  SensorParams p;
  p.gain = Eigen::VectorXd::Ones(n);
  p.offset_counts = Eigen::VectorXd::Zero(n);
  return p;
}

TEST(PressModel, BallDepthFollowsTheSphericalCapVolume) {
  // Elastic foundation: F = k V with the cap volume V = pi d^2 (R - d / 3).
  const PressModel m(grid(8, 8, 0.02), {});
  Press p;
  p.radius_m = 0.01;
  p.force_n = 5.0;
  const double k = 20.0;  // kPa/mm = 2e7 Pa/m
  const double d = m.depth_for_force(p, k);
  const double f = k * 1e6 * std::numbers::pi * d * d * (p.radius_m - d / 3.0);
  EXPECT_NEAR(f, 5.0, 0.01 * 5.0);  // 1 %: the footprint is sampled at 1 mm
  // A flat punch: F = k pi R^2 d.
  p.shape = IndenterShape::kFlat;
  const double d_flat = m.depth_for_force(p, k);
  EXPECT_NEAR(d_flat, 5.0 / (k * 1e6 * std::numbers::pi * 0.01 * 0.01), 0.03 * d_flat);
}

TEST(PressModel, TaxelPressuresCarryTheForceAndCentreOnTheBall) {
  const PressModel m(grid(8, 8, 0.02), {});
  Press p;
  p.radius_m = 0.01;
  p.force_n = 8.0;
  p.position_m = Eigen::Vector2d(0.03, -0.01);  // the centre of taxel (row 3, col 5)
  Eigen::VectorXd kpa;
  m.taxel_pressure(p, m.depth_for_force(p, 20.0), 20.0, 0.005, kpa);
  EXPECT_NEAR(kpa.sum() * 1000.0 * 0.02 * 0.02, 8.0, 0.01 * 8.0);  // spreading conserves the load
  Eigen::Index peak = 0;
  kpa.maxCoeff(&peak);
  EXPECT_EQ(peak, 3 * 8 + 5);
}

TEST(PressModel, PiezoChainInvertsTheLaw) {
  // P(R) = a R^-b + c with the thesis's law: 1.8 kPa is 50 kOhm, so V/Vcc = 10k / 60k = 1/6.
  const PressModel m(grid(1, 1, 0.02), {});
  const SensorParams p = nominal(1);
  EXPECT_NEAR(m.base_counts(1.8, p), 1023.0 / 6.0, 0.01 * 1023.0 / 6.0);  // the law's own 1 % rounding
  EXPECT_EQ(m.base_counts(0.0, p), 0.0);
}

struct Truth {
  SensorParams params;
  std::vector<Press> presses;
};

Truth synthetic(const PressModel& m, Protocol protocol, int presses, std::uint64_t seed) {
  Truth t;
  const int n = m.taxels().taxels();
  t.params = nominal(n);
  t.params.stiffness_kpa_per_mm = 14.0;
  t.params.spread_m = 0.0035;
  t.params.a = 26000.0;
  t.params.b = 0.95;
  t.params.c_kpa = 0.4;
  t.params.noise_counts = 1.0;
  Rng rng(seed + 100);
  for (int k = 0; k < n; ++k) {
    t.params.gain[k] = rng.uniform(0.85, 1.15);
    t.params.offset_counts[k] = rng.uniform(2.0, 8.0);
  }
  t.params.gain /= t.params.gain.mean();  // the fit's gauge: mean gain 1
  ProtocolOptions o;
  o.protocol = protocol;
  o.presses = presses;
  t.presses = synthesize_presses(m, t.params, o, seed);
  return t;
}

TEST(SensorFit, RecoversKnownParametersFromBallPresses) {
  // 4 x 4 taxels of 20 mm, 6 ball presses per taxel (the thesis's protocol), 1 count of noise.
  const PressModel m(grid(4, 4, 0.02), {});
  const Truth t = synthetic(m, Protocol::kBall, 96, 7);
  const FitResult fit = fit_sensor(m, t.presses, nominal(16));
  const SensorParams& f = fit.params;
  EXPECT_LT(fit.rms_after_counts, 0.5 * fit.rms_before_counts);
  // Tolerances: stiffness, spread 3 %; a 10 %, b 0.03; c 0.3 kPa; gains 0.03; offsets 1.5 counts; noise 25 %.
  EXPECT_NEAR(f.stiffness_kpa_per_mm, 14.0, 0.03 * 14.0);
  EXPECT_NEAR(f.spread_m, 0.0035, 0.03 * 0.0035);
  EXPECT_NEAR(f.a, 26000.0, 0.10 * 26000.0);
  EXPECT_NEAR(f.b, 0.95, 0.03);
  EXPECT_NEAR(f.c_kpa, 0.4, 0.3);
  EXPECT_LT((f.gain - t.params.gain).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_LT((f.offset_counts - t.params.offset_counts).cwiseAbs().maxCoeff(), 1.5);
  EXPECT_NEAR(f.noise_counts, 1.0, 0.25);
  for (const auto& p : fit.parameters) EXPECT_TRUE(p.determined) << p.name << ": " << p.why;
}

TEST(SensorFit, ReportsWhatTheDataCannotDetermine) {
  // Presses only ever on the left half: the right half's gains are never excited.
  const PressModel m(grid(2, 4, 0.02), {});
  Truth t = synthetic(m, Protocol::kBall, 40, 3);
  std::vector<Press> left;
  for (auto& p : t.presses) {
    if (p.position_m.x() < -0.025) left.push_back(p);
  }
  ASSERT_GE(left.size(), 8u);
  const FitResult fit = fit_sensor(m, left, nominal(8));
  auto find = [&](const std::string& name) {
    for (const auto& p : fit.parameters) {
      if (p.name == name) return p;
    }
    ADD_FAILURE() << name;
    return ParameterReport{};
  };
  EXPECT_TRUE(find("gain[0]").determined) << find("gain[0]").why;  // column 0: pressed
  EXPECT_FALSE(find("gain[3]").determined);                        // column 3: never pressed
  EXPECT_FALSE(find("gain[7]").determined);
  // Without measured depths the stiffness shows only through the width of the footprint: its
  // standard error grows.
  const double with_depth = find("stiffness_kpa_per_mm").std_error;
  for (auto& p : left) p.depth_m = -1.0;
  const FitResult no_depth = fit_sensor(m, left, nominal(8));
  double without_depth = 0;
  for (const auto& p : no_depth.parameters) {
    if (p.name == "stiffness_kpa_per_mm") without_depth = p.std_error;
  }
  std::printf("stiffness std error: %.4g with depths, %.4g without\n", with_depth, without_depth);
  EXPECT_GT(without_depth, 3.0 * with_depth);
}

TEST(SensorFit, ForceChainFitsGainsAndOffsets) {
  ReadoutConstants c;
  c.chain = Chain::kForce;
  c.adc_bits = 12;
  c.force_gain_counts_per_n = 100.0;
  const PressModel m(grid(4, 4, 0.04), c);
  const Truth t = synthetic(m, Protocol::kMixed, 80, 11);
  const FitResult fit = fit_sensor(m, t.presses, nominal(16));
  EXPECT_NEAR(fit.params.stiffness_kpa_per_mm, 14.0, 0.03 * 14.0);
  EXPECT_LT((fit.params.gain - t.params.gain).cwiseAbs().maxCoeff(), 0.03);
  EXPECT_LT((fit.params.offset_counts - t.params.offset_counts).cwiseAbs().maxCoeff(), 1.5);
  EXPECT_EQ(fit.parameters.size(), 2u + 32u);  // no law parameters in a force chain
}

TEST(SensorFit, SameSeedSameLog) {
  const PressModel m(grid(2, 2, 0.02), {});
  const Truth a = synthetic(m, Protocol::kMixed, 10, 5), b = synthetic(m, Protocol::kMixed, 10, 5);
  for (std::size_t i = 0; i < a.presses.size(); ++i) EXPECT_TRUE(a.presses[i].counts == b.presses[i].counts);
}

}  // namespace
}  // namespace tactus::sensor_fit
