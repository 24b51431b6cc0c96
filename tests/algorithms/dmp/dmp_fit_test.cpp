#include "algorithms/dmp/dmp_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/dmp_rollout.hpp"
#include "demo_signals.hpp"

namespace tactus::dmp {
namespace {

using test::interpolate;
using test::sample_movement;
using test::uniform_times;

// RMS over the demonstration's samples of (rollout - demo) per dimension, rollout sampled by
// linear interpolation of a fine fixed-step run.
Eigen::VectorXd reproduction_rms(const Dmp& dmp, const Demonstration& demo, const DmpExecution& exec,
                                 double dt) {
  const Trajectory tr = rollout(dmp, exec, dt, demo.duration_s());
  Eigen::VectorXd rms = Eigen::VectorXd::Zero(demo.dims());
  for (Eigen::Index d = 0; d < demo.dims(); ++d) {
    for (Eigen::Index i = 0; i < demo.samples(); ++i) {
      const double t = demo.times_s[i] - demo.times_s[0];
      const double e = interpolate(tr.times_s, tr.positions.col(d), t) - demo.positions(i, d);
      rms[d] += e * e;
    }
    rms[d] = std::sqrt(rms[d] / static_cast<double>(demo.samples()));
  }
  return rms;
}

Eigen::VectorXd extent(const Demonstration& d) {
  return (d.positions.colwise().maxCoeff() - d.positions.colwise().minCoeff()).transpose();
}

TEST(DmpFit, ReproducesTheDemonstrationWithin1PercentOfItsAmplitude) {
  const auto demo = sample_movement(uniform_times(0.0, 2.0, 500.0), 2.0);
  DmpFitReport report;
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{}, &report);
  EXPECT_EQ(dmp.kernels(), 50);
  EXPECT_EQ(dmp.dims(), 3);
  EXPECT_NEAR(dmp.demo_duration_s(), 2.0, 1e-12);
  const Eigen::VectorXd rms = reproduction_rms(dmp, demo, dmp.execution(), 0.001);
  const Eigen::VectorXd amp = extent(demo);
  for (int d = 0; d < 3; ++d) EXPECT_LT(rms[d], 0.01 * amp[d]) << "dimension " << d;
  // The regression itself fits the target forces closely.
  for (int d = 0; d < 3; ++d) EXPECT_LT(report.residual_rms[d], 0.01 * report.target_forcing_rms[d]);
}

TEST(DmpFit, FitsFromJittered50HzTactileFrameTimes) {
  // Time stamps of a 50 Hz tactile recorder that do not start at 0 and are not evenly spaced.
  const Eigen::VectorXd times = test::jittered_frame_times(12.34, 3.0, 7);
  const auto demo = sample_movement(times, 3.0);
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{});
  const Eigen::VectorXd rms = reproduction_rms(dmp, demo, dmp.execution(), 0.002);
  const Eigen::VectorXd amp = extent(demo);
  for (int d = 0; d < 3; ++d) EXPECT_LT(rms[d], 0.01 * amp[d]) << "dimension " << d;
}

TEST(DmpFit, ReachesItsGoal) {
  const auto demo = sample_movement(uniform_times(0.0, 1.0, 200.0), 1.0);
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{});
  // The forcing fades with z (z = 1e-6 at three durations), leaving the spring at the goal.
  const Trajectory tr = rollout(dmp, dmp.execution(), 0.001, 3.0);
  const Eigen::VectorXd end = tr.positions.bottomRows(1).transpose();
  const Eigen::VectorXd goal = demo.positions.bottomRows(1).transpose();
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(end[d], goal[d], 1e-3 * extent(demo)[d]);
  EXPECT_LT(tr.velocities.bottomRows(1).norm(), 1e-4);
}

TEST(DmpFit, ScalesLinearlyWithANewGoal) {
  const auto demo = sample_movement(uniform_times(0.0, 1.0, 200.0), 1.0);
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{});
  ASSERT_TRUE(dmp.goal_scaling()[0]);
  ASSERT_TRUE(dmp.goal_scaling()[1]);
  ASSERT_FALSE(dmp.goal_scaling()[2]);  // z returns near its start: a return movement
  const Eigen::VectorXd start = dmp.demo_start();
  Eigen::VectorXd goal = dmp.demo_goal();
  goal[0] = start[0] + 2.0 * (goal[0] - start[0]);   // twice as far
  goal[1] = start[1] - 0.5 * (goal[1] - start[1]);   // half as far, mirrored
  goal[2] += 0.03;                                    // return movement: shifted end
  const DmpExecution scaled = dmp.execution(start, goal, dmp.demo_tau());
  EXPECT_DOUBLE_EQ(scaled.amplitude[0], 2.0);
  EXPECT_DOUBLE_EQ(scaled.amplitude[1], -0.5);
  EXPECT_DOUBLE_EQ(scaled.amplitude[2], 1.0);
  const Trajectory base = rollout(dmp, dmp.execution(), 0.001, 3.0);
  const Trajectory tr = rollout(dmp, scaled, 0.001, 3.0);
  // x - start is linear in (goal - start) and a: the scaled movement is exactly stretched.
  for (Eigen::Index k = 0; k < tr.times_s.size(); ++k) {
    EXPECT_NEAR(tr.positions(k, 0) - start[0], 2.0 * (base.positions(k, 0) - start[0]), 1e-12);
    EXPECT_NEAR(tr.positions(k, 1) - start[1], -0.5 * (base.positions(k, 1) - start[1]), 1e-12);
  }
  const Eigen::Index last = tr.times_s.size() - 1;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(tr.positions(last, d), goal[d], 1e-4);
  // The return dimension keeps its forcing (a = 1): the difference to the demonstrated movement is
  // the critically damped spring's response to the goal step, 0.03 (1 - (1 + w t) e^{-w t}) with
  // w = tau sqrt(alpha_x beta_x) = 12.5 / s (tau = 1).
  for (Eigen::Index k = 0; k < tr.times_s.size(); ++k) {
    const double wt = 12.5 * tr.times_s[k];
    const double step = 0.03 * (1.0 - (1.0 + wt) * std::exp(-wt));
    EXPECT_NEAR(tr.positions(k, 2) - base.positions(k, 2), step, 0.01 * 0.03);
  }
}

TEST(DmpFit, ScalesInTimeWithTau) {
  const auto demo = sample_movement(uniform_times(0.0, 1.0, 200.0), 1.0);
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{});
  const DmpExecution normal = dmp.execution();
  DmpExecution fast = normal;
  fast.tau = 2.0 * normal.tau;
  // Twice tau with half the step is the same discrete system: identical samples, at half the times.
  const Trajectory a = rollout(dmp, normal, 0.002, 1.0);
  const Trajectory b = rollout(dmp, fast, 0.001, 0.5);
  ASSERT_EQ(a.times_s.size(), b.times_s.size());
  for (Eigen::Index k = 0; k < a.times_s.size(); ++k) {
    EXPECT_NEAR(b.times_s[k], 0.5 * a.times_s[k], 1e-15);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(b.positions(k, d), a.positions(k, d), 1e-12);
    EXPECT_NEAR(b.velocities(k, 0), 2.0 * a.velocities(k, 0), 1e-10);
  }
  // With the same step the fast movement still follows x(2 t) closely.
  const Trajectory c = rollout(dmp, fast, 0.002, 0.5);
  for (Eigen::Index k = 0; k < c.times_s.size(); ++k) {
    EXPECT_NEAR(c.positions(k, 0), interpolate(a.times_s, a.positions.col(0), 2.0 * c.times_s[k]), 2e-3);
  }
}

TEST(DmpFit, SeveralDemonstrationsAtDifferentSpeedsAndRates) {
  // The same movement shown in 1 s at 100 Hz and in 2 s at 37 Hz: after time normalization both
  // describe one DMP, which reproduces each at its own tau.
  const auto fast = sample_movement(uniform_times(0.0, 1.0, 100.0), 1.0);
  const auto slow = sample_movement(uniform_times(5.0, 2.0, 37.0), 2.0);
  const Dmp dmp = fit_dmp({fast, slow}, DmpFitOptions{});
  EXPECT_NEAR(dmp.demo_duration_s(), 1.5, 1e-12);
  for (const auto* demo : {&fast, &slow}) {
    DmpExecution e = dmp.execution();
    e.tau = 1.0 / demo->duration_s();
    const Eigen::VectorXd rms = reproduction_rms(dmp, *demo, e, 0.001);
    for (int d = 0; d < 3; ++d) EXPECT_LT(rms[d], 0.01 * extent(*demo)[d]);
  }
}

TEST(DmpFit, StartEqualToGoalGivesAPlainSpringWithoutNaN) {
  const auto demo = sample_movement(uniform_times(0.0, 1.0, 100.0), 1.0);
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{});
  const Eigen::VectorXd p = Eigen::Vector3d(0.1, 0.1, 0.1);
  const DmpExecution e = dmp.execution(p, p, 1.0);
  EXPECT_DOUBLE_EQ(e.amplitude[0], 0.0);
  const Trajectory tr = rollout(dmp, e, 0.001, 1.0);
  ASSERT_TRUE(tr.positions.allFinite());
  EXPECT_NEAR(tr.positions(tr.times_s.size() - 1, 0), 0.1, 1e-12);  // no forcing: stays put
}

TEST(DmpFit, ConstantDimensionAndDemoWhoseStartEqualsGoal) {
  Demonstration d;
  d.name = "still";
  d.times_s = uniform_times(0.0, 1.0, 50.0);
  d.positions.resize(d.times_s.size(), 2);
  for (Eigen::Index i = 0; i < d.times_s.size(); ++i) {
    d.positions(i, 0) = 0.7;                                       // never moves
    d.positions(i, 1) = std::sin(std::numbers::pi * d.times_s[i]);  // returns exactly to its start
  }
  const Dmp dmp = fit_dmp({d}, DmpFitOptions{});
  EXPECT_FALSE(dmp.goal_scaling()[0]);
  EXPECT_FALSE(dmp.goal_scaling()[1]);
  EXPECT_TRUE(dmp.weights().allFinite());
  EXPECT_NEAR(dmp.weights().col(0).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  const Trajectory tr = rollout(dmp, dmp.execution(), 0.001, 1.0);
  EXPECT_TRUE(tr.positions.allFinite());
  EXPECT_NEAR(tr.positions.col(1).maxCoeff(), 1.0, 0.02);
}

TEST(DmpFit, RejectsBadDemonstrationsWithClearErrors) {
  const auto expect_error = [](const std::vector<Demonstration>& demos, const std::string& needle) {
    try {
      (void)fit_dmp(demos, DmpFitOptions{});
      ADD_FAILURE() << "no error, expected: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  Demonstration empty;
  empty.name = "empty.csv";
  empty.positions.resize(0, 3);
  expect_error({empty}, "empty.csv: no samples");
  Demonstration one;
  one.name = "one.csv";
  one.times_s = Eigen::VectorXd::Zero(1);
  one.positions = Eigen::MatrixXd::Zero(1, 3);
  expect_error({one}, "one.csv: only one sample");
  auto back = sample_movement(uniform_times(0.0, 1.0, 10.0), 1.0);
  back.name = "back.csv";
  back.times_s[4] = back.times_s[3];
  expect_error({back}, "back.csv: sample 5");
  auto nan = sample_movement(uniform_times(0.0, 1.0, 10.0), 1.0);
  nan.name = "nan.csv";
  nan.positions(2, 1) = NAN;
  expect_error({nan}, "nan.csv: sample 3, dimension 2");
  auto two_d = sample_movement(uniform_times(0.0, 1.0, 10.0), 1.0);
  two_d.name = "b.csv";
  two_d.positions.conservativeResize(Eigen::NoChange, 2);
  auto three_d = sample_movement(uniform_times(0.0, 1.0, 10.0), 1.0);
  three_d.name = "a.csv";
  expect_error({three_d, two_d}, "b.csv has 2 dimensions");
  expect_error({}, "no demonstrations");
  DmpFitOptions bad;
  bad.kernels = 0;
  EXPECT_THROW((void)fit_dmp({three_d}, bad), InputError);
}

TEST(DmpFit, TwoSampleDemonstrationIsAccepted) {
  Demonstration d;
  d.name = "line";
  d.times_s = Eigen::Vector2d(0.0, 1.0);
  d.positions = Eigen::Vector2d(0.0, 1.0);
  const Dmp dmp = fit_dmp({d}, DmpFitOptions{});
  const Trajectory tr = rollout(dmp, dmp.execution(), 0.001, 3.0);
  EXPECT_TRUE(tr.positions.allFinite());
  EXPECT_NEAR(tr.positions(tr.times_s.size() - 1, 0), 1.0, 1e-2);
}

TEST(DmpRollout, RejectsUnstableSteps) {
  const auto demo = sample_movement(uniform_times(0.0, 1.0, 100.0), 1.0);
  const Dmp dmp = fit_dmp({demo}, DmpFitOptions{});
  EXPECT_THROW((void)rollout(dmp, dmp.execution(), 0.05, 1.0), InputError);  // tau dt alpha_x = 1.25
  EXPECT_THROW((void)rollout(dmp, dmp.execution(), 0.0, 1.0), InputError);
  EXPECT_THROW((void)rollout(dmp, dmp.execution(), 0.001, -1.0), InputError);
  EXPECT_NO_THROW((void)rollout(dmp, dmp.execution(), 0.04, 1.0));
}

}  // namespace
}  // namespace tactus::dmp
