#include "algorithms/dmp/coupled_dmp.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/dmp_fit.hpp"
#include "algorithms/dmp/dmp_rollout.hpp"
#include "allocation_counter.hpp"
#include "demo_signals.hpp"

namespace tactus::dmp {
namespace {

using test::sample_movement;
using test::uniform_times;

// A skill: the 3-D movement and a 2-D "tactile" trajectory recorded at the same frames.
struct Skill {
  Demonstration motion_demo;
  Demonstration sensory_demo;
  Dmp motion;
  Dmp sensory;
};

Skill make_skill() {
  const Eigen::VectorXd t = test::jittered_frame_times(0.0, 2.0, 3);
  Demonstration m = sample_movement(t, 2.0);
  Demonstration s;
  s.name = "tactile";
  s.times_s = t;
  s.positions.resize(t.size(), 2);
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    const double u = t[i] / 2.0;
    s.positions(i, 0) = 4.0 * std::pow(std::sin(std::numbers::pi * u), 2);
    s.positions(i, 1) = 0.5 * std::sin(2.0 * std::numbers::pi * u);
  }
  Dmp motion = fit_dmp({m}, DmpFitOptions{});
  Dmp sensory = fit_dmp({s}, DmpFitOptions{});
  return {m, s, motion, sensory};
}

TEST(CoupledDmp, ZeroFeedbackWeightsMoveExactlyLikeTheUncoupledDmp) {
  const Skill sk = make_skill();
  CoupledDmp coupled(sk.motion, sk.sensory, FeedbackWeights(50, 2, 3));
  auto cs = coupled.start(sk.motion.execution(), 0.002);
  DmpStepper plain(sk.motion, sk.motion.execution(), 0.002);
  auto ps = plain.initial_state();
  const Eigen::Vector2d sensed(3.0, -7.0);  // far from the desired signal: must not matter
  for (int k = 0; k < 1500; ++k) {
    coupled.step(sensed, cs);
    plain.step(ps);
    ASSERT_EQ(cs.position, ps.position) << "step " << k;
    ASSERT_EQ(cs.velocity, ps.velocity);
    ASSERT_EQ(cs.z, ps.z);
  }
  EXPECT_EQ(cs.feedback_forcing, Eigen::Vector3d::Zero());
}

TEST(CoupledDmp, OneStepMatchesTheFeedbackFormulaOfSection32) {
  const Skill sk = make_skill();
  FeedbackWeights w(50, 2, 3);
  for (Eigen::Index i = 0; i < 50; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int d = 0; d < 3; ++d) w.at(i, j, d) = std::sin(0.3 * static_cast<double>(i) + j - 2.0 * d);
    }
  }
  CoupledDmp coupled(sk.motion, sk.sensory, w);
  auto s = coupled.start(sk.motion.execution(), 0.001);
  for (int k = 0; k < 400; ++k) coupled.step(Eigen::Vector2d(1.0, 0.0), s);  // somewhere mid-movement
  const Eigen::Vector2d y(1.7, -0.2);
  const double z = s.z;
  const Eigen::VectorXd ybar = s.desired_sensation;
  const Eigen::VectorXd x = s.position, v = s.velocity;
  coupled.step(y, s);

  const auto& b = sk.motion.basis();
  double sum = 0.0;
  Eigen::VectorXd psi(50);
  for (int i = 0; i < 50; ++i) {
    psi[i] = std::exp(-b.widths()[i] * (z - b.centres()[i]) * (z - b.centres()[i]));
    sum += psi[i];
  }
  const double tau = sk.motion.demo_tau();
  const DmpGains g;
  for (int d = 0; d < 3; ++d) {
    double f = 0.0, fb = 0.0;
    for (int i = 0; i < 50; ++i) f += psi[i] * sk.motion.weights()(i, d) * z / sum;
    for (int j = 0; j < 2; ++j) {
      double gain = 0.0;
      for (int i = 0; i < 50; ++i) gain += psi[i] * w.at(i, j, d) * z / sum;
      fb += gain * (ybar[j] - y[j]);
    }
    const double acc = tau * tau * g.alpha_x * g.beta_x * (sk.motion.demo_goal()[d] - x[d]) -
                       tau * g.alpha_x * v[d] + tau * tau * (f + fb);
    EXPECT_NEAR(s.feedback_forcing[d], fb, 1e-9 * (1.0 + std::abs(fb)));
    EXPECT_NEAR(s.acceleration[d], acc, 1e-9 * (1.0 + std::abs(acc)));
    EXPECT_NEAR(s.velocity[d], v[d] + 0.001 * acc, 1e-9);
  }
}

// A closed loop where the sensed signal grows with the motion's first coordinate, with an offset
// the demonstration did not have (an unexpected obstacle): y = ybar_demo(x) + bias.
double integrated_error(const Skill& sk, double theta) {
  const PhaseMap phases = PhaseMap::from_kernel_ranges(50, {{0, 49}});
  CoupledDmp coupled(sk.motion, sk.sensory, FeedbackWeights(50, 2, 3));
  Eigen::VectorXd th = Eigen::VectorXd::Zero(6);
  th[FeedbackWeights::phase_weight_index(0, 0, 0, 2, 1)] = theta;  // x reacts to component 1
  coupled.set_phase_weights(th, phases);
  auto s = coupled.start(sk.motion.execution(), 0.002);
  DmpStepper reference(sk.motion, sk.motion.execution(), 0.002);  // the demonstrated movement
  auto r = reference.initial_state();
  double err = 0.0;
  for (int k = 0; k < 1000; ++k) {
    // Sensation: the desired signal as demonstrated plus 10 per metre of deviation in x, plus a bias.
    const Eigen::Vector2d y(s.desired_sensation[0] + 10.0 * (s.position[0] - r.position[0]) + 0.5,
                            s.desired_sensation[1]);
    err += std::abs(s.desired_sensation[0] - y[0]) * 0.002;
    coupled.step(y, s);
    reference.step(r);
  }
  return err;
}

TEST(CoupledDmp, PositiveWeightMovesTheTrajectoryToReduceTheSensedError) {
  const Skill sk = make_skill();
  const double e0 = integrated_error(sk, 0.0);
  const double e1 = integrated_error(sk, 20.0);
  const double e2 = integrated_error(sk, 80.0);
  EXPECT_NEAR(e0, 0.5 * 2.0, 1e-9);  // no feedback: the bias persists for the whole 2 s
  EXPECT_LT(e1, 0.8 * e0);
  EXPECT_LT(e2, e1);
}

TEST(CoupledDmp, SensoryTrajectoryStaysInStepWithTheMotionWhateverTau) {
  const Skill sk = make_skill();
  CoupledDmp coupled(sk.motion, sk.sensory, FeedbackWeights(50, 2, 3));
  DmpExecution slow = sk.motion.execution();
  DmpExecution fast = slow;
  fast.tau *= 2.5;
  auto a = coupled.start(slow, 0.0025);
  std::vector<Eigen::VectorXd> slow_sensation, slow_position;
  for (int k = 0; k < 800; ++k) {
    slow_sensation.push_back(a.desired_sensation);
    slow_position.push_back(a.position);
    coupled.step(a.desired_sensation, a);
  }
  // 2.5 tau with a step of 1 ms: the same phase at every step, the same sensation and position.
  auto b = coupled.start(fast, 0.001);
  for (int k = 0; k < 800; ++k) {
    EXPECT_NEAR(b.z, slow.tau > 0 ? std::exp(-CanonicalSystem{}.alpha_z * slow.tau * 0.0025 * k) : 0, 1e-12);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(b.desired_sensation[j], slow_sensation[k][j], 1e-9);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(b.position[d], slow_position[k][d], 1e-9);
    coupled.step(b.desired_sensation, b);
  }
  // And the desired sensation reproduces the recorded one at the matching time.
  auto c = coupled.start(slow, 0.002);
  double worst = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = c.t_s;
    worst = std::max(worst, std::abs(c.desired_sensation[0] -
                                     test::interpolate(sk.sensory_demo.times_s, sk.sensory_demo.positions.col(0), t)));
    coupled.step(c.desired_sensation, c);
  }
  EXPECT_LT(worst, 0.05 * 4.0);
}

TEST(CoupledDmp, StepAllocatesNothing) {
  if (!test::AllocationCounter::available()) GTEST_SKIP() << "allocation counting off under sanitizers";
  const Skill sk = make_skill();
  CoupledDmp coupled(sk.motion, sk.sensory, FeedbackWeights(50, 2, 3));
  const PhaseMap phases = PhaseMap::from_kernel_ranges(50, {{0, 15}, {16, 33}, {34, 49}});
  Eigen::VectorXd theta = Eigen::VectorXd::LinSpaced(18, -1.0, 1.0);
  auto s = coupled.start(sk.motion.execution(), 0.001);
  Eigen::Vector2d y(0.3, 0.1);
  test::AllocationCounter counter;
  counter.start();
  coupled.set_phase_weights(theta, phases);
  for (int k = 0; k < 2000; ++k) {
    y[0] = 0.001 * k;
    coupled.step(y, s);
  }
  const std::size_t allocations = counter.stop();
  EXPECT_EQ(allocations, 0u);
  // The counter does see allocations (the test can fail).
  counter.start();
  Eigen::VectorXd probe(1000);
  probe.setZero();
  EXPECT_GT(counter.stop(), 0u);
}

TEST(CoupledDmp, RejectsMismatchedPartsAndBadSensedVectors) {
  const Skill sk = make_skill();
  DmpFitOptions other;
  other.kernels = 20;
  const Dmp sensory20 = fit_dmp({sk.sensory_demo}, other);
  EXPECT_THROW(CoupledDmp(sk.motion, sensory20, FeedbackWeights(50, 2, 3)), InputError);
  EXPECT_THROW(CoupledDmp(sk.motion, sk.sensory, FeedbackWeights(50, 3, 3)), InputError);
  CoupledDmp coupled(sk.motion, sk.sensory, FeedbackWeights(50, 2, 3));
  auto s = coupled.start(sk.motion.execution(), 0.001);
  const auto before = s.position;
  EXPECT_THROW(coupled.step(Eigen::Vector3d(0, 0, 0), s), InputError);
  EXPECT_THROW(coupled.step(Eigen::Vector2d(NAN, 0), s), InputError);
  EXPECT_EQ(s.position, before);
  EXPECT_THROW((void)coupled.start(sk.motion.execution(), 1.0), InputError);  // unstable step
}

}  // namespace
}  // namespace tactus::dmp
