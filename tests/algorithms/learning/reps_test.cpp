#include "algorithms/learning/reps.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"

namespace tactus::learning {
namespace {

TEST(Reps, TwoSamplesMatchTheHandSolution) {
  // Rewards 0 and 1: p = weight of the better sample. KL(p || uniform) = log 2 - H(p) = epsilon
  // is solved here by plain bisection on p, independently of the library's solver.
  const double eps = 0.1;
  const auto kl_of = [](double p) { return std::log(2.0) + p * std::log(p) + (1 - p) * std::log(1 - p); };
  double lo = 0.5, hi = 1.0 - 1e-15;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (kl_of(mid) < eps ? lo : hi) = mid;
  }
  const double p = 0.5 * (lo + hi);
  const double eta = 1.0 / std::log(p / (1.0 - p));  // p / (1 - p) = exp(1 / eta)

  Eigen::MatrixXd theta(2, 2);
  theta << 1.0, -2.0,  //
      3.0, 4.0;
  const Eigen::Vector2d rewards(0.0, 1.0);
  const RepsUpdate u = reps_update(theta, rewards, RepsOptions{eps});
  EXPECT_TRUE(u.bound_active);
  EXPECT_NEAR(u.eta, eta, 1e-9 * eta);
  EXPECT_NEAR(u.kl, eps, 1e-9);
  EXPECT_NEAR(u.weights[1], p, 1e-10);
  const Eigen::Vector2d diff(2.0, 6.0);
  const Eigen::Vector2d mean = Eigen::Vector2d(1.0, -2.0) + p * diff;
  EXPECT_NEAR((u.mean - mean).norm(), 0.0, 1e-9);
  // Weighted ML covariance of two points: p (1 - p) diff diff^T (singular, so the floor lifts the
  // zero eigenvalue to 1e-9 of the largest).
  const Eigen::Matrix2d cov = p * (1 - p) * diff * diff.transpose();
  EXPECT_EQ(u.floored_eigenvalues, 1);
  EXPECT_NEAR((u.cov - cov).cwiseAbs().maxCoeff(), 0.0, 1e-8 * cov.norm());
  EXPECT_NO_THROW((void)u.policy());
}

TEST(Reps, DualIsMinimizedAtTheReturnedTemperature) {
  Rng rng(5);
  Eigen::VectorXd rewards(20);
  for (int i = 0; i < 20; ++i) rewards[i] = -50.0 + 10.0 * rng.normal();
  Eigen::MatrixXd theta = Eigen::MatrixXd::Zero(20, 3);
  for (int i = 0; i < 20; ++i) theta.row(i) << rng.normal(), rng.normal(), rng.normal();
  for (double eps : {0.05, 0.5, 1.5}) {
    const RepsUpdate u = reps_update(theta, rewards, RepsOptions{eps});
    ASSERT_TRUE(u.bound_active);
    EXPECT_NEAR(u.kl, eps, 1e-8 * eps);
    // Convexity: the dual is higher on both sides, and its numerical slope vanishes.
    const double g = reps_dual(u.eta, rewards, eps);
    EXPECT_DOUBLE_EQ(g, u.dual);
    EXPECT_LT(g, reps_dual(u.eta * 1.01, rewards, eps));
    EXPECT_LT(g, reps_dual(u.eta / 1.01, rewards, eps));
    const double h = 1e-5 * u.eta;
    const double slope = (reps_dual(u.eta + h, rewards, eps) - reps_dual(u.eta - h, rewards, eps)) / (2 * h);
    EXPECT_NEAR(slope, 0.0, 1e-5);
    // The dual's definition without the max shift agrees where it does not overflow.
    const double direct = u.eta * eps + u.eta * std::log((rewards.array() / u.eta).exp().mean());
    EXPECT_NEAR(direct, g, 1e-9 * std::abs(g));
    // Weights are exp(R / eta) normalized.
    const Eigen::VectorXd d = (rewards.array() / u.eta).exp();
    EXPECT_NEAR((u.weights - d / d.sum()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  }
}

TEST(Reps, InvariantToRewardOffsetAndScaleOfEta) {
  Rng rng(9);
  Eigen::VectorXd r(15);
  for (int i = 0; i < 15; ++i) r[i] = rng.normal();
  const Eigen::MatrixXd theta = Eigen::MatrixXd::Random(15, 2);
  const RepsUpdate a = reps_update(theta, r, RepsOptions{0.7});
  const Eigen::VectorXd shifted = (r.array() * 1e6 + 1e9).matrix();  // would overflow exp(R / eta) unshifted
  const RepsUpdate b = reps_update(theta, shifted, RepsOptions{0.7});
  EXPECT_NEAR(b.eta, 1e6 * a.eta, 1e-6 * b.eta);
  EXPECT_NEAR((a.weights - b.weights).cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_TRUE(b.mean.allFinite());
}

// Expected reward of N(mean, cov) under R(theta) = -|theta - optimum|^2: -(|mean - optimum|^2 + tr cov).
double expected_reward(const GaussianPolicy& p, const Eigen::VectorXd& optimum) {
  return -((p.mean() - optimum).squaredNorm() + p.cov().trace());
}

struct Climb {
  std::vector<double> expected;  // per policy, starting with the initial one
  double final_distance = 0.0;
};

Climb climb(Eigen::Index n, int updates, double epsilon, std::uint64_t seed) {
  const Eigen::VectorXd optimum = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  GaussianPolicy policy = GaussianPolicy::isotropic(Eigen::VectorXd::Zero(n), 0.5);
  Rng rng(seed);
  Climb c;
  c.expected.push_back(expected_reward(policy, optimum));
  for (int update = 0; update < updates; ++update) {
    const Eigen::MatrixXd theta = policy.sample(20, rng);
    Eigen::VectorXd rewards(20);
    for (int i = 0; i < 20; ++i) rewards[i] = -(theta.row(i).transpose() - optimum).squaredNorm();
    const RepsUpdate u = reps_update(theta, rewards, RepsOptions{epsilon});
    EXPECT_TRUE(u.bound_active);
    EXPECT_LE(u.kl, epsilon * (1 + 1e-8));  // the information loss per update is bounded ...
    EXPECT_NEAR(u.kl, epsilon, 1e-8);       // ... and the bound is used in full
    policy = u.policy();
    c.expected.push_back(expected_reward(policy, optimum));
  }
  c.final_distance = (policy.mean() - optimum).norm();
  return c;
}

TEST(Reps, ClimbsAQuadraticRewardToItsOptimum) {
  // 2 parameters, 20 episodes per update: the mean converges to the optimum (start distance 1.41).
  const Climb c = climb(2, 20, 0.5, 2024);
  EXPECT_LT(c.final_distance, 0.1);
  EXPECT_GT(c.expected.back(), 0.01 * c.expected.front());  // from -2.5 to above -0.025
}

TEST(Reps, ClimbsInTheThesisSetting) {
  // 18 feedback weights, 6 updates of 20 episodes (section 4.4): every update raises the policy's
  // expected reward, while exploration shrinks (the covariance is fitted from ~9 effective samples).
  for (std::uint64_t seed : {1, 2, 3}) {
    const Climb c = climb(18, 6, 0.5, seed);
    for (std::size_t k = 1; k < c.expected.size(); ++k) {
      EXPECT_GT(c.expected[k], c.expected[k - 1]) << "seed " << seed << " update " << k;
    }
    EXPECT_GT(c.expected.back(), 0.6 * c.expected.front()) << "seed " << seed;
  }
}

TEST(Reps, AllRewardsEqualGiveUniformWeightsAndAnInactiveBound) {
  Eigen::MatrixXd theta(4, 1);
  theta << 0.0, 1.0, 2.0, 3.0;
  const RepsUpdate u = reps_update(theta, Eigen::VectorXd::Constant(4, 7.0), RepsOptions{0.5});
  EXPECT_FALSE(u.bound_active);
  EXPECT_EQ(u.eta, 0.0);
  EXPECT_EQ(u.kl, 0.0);
  EXPECT_DOUBLE_EQ(u.dual, 7.0);
  EXPECT_EQ(u.weights, Eigen::VectorXd::Constant(4, 0.25));
  EXPECT_DOUBLE_EQ(u.mean[0], 1.5);
  EXPECT_DOUBLE_EQ(u.cov(0, 0), 1.25);  // normalized weights, no bias correction: sum p (x - m)^2
  EXPECT_EQ(u.floored_eigenvalues, 0);
}

TEST(Reps, EpsilonBeyondTheReachableKlIsGreedy) {
  // 3 samples, one best: no weighting exceeds KL = log 3, so epsilon = 2 cannot bind.
  Eigen::MatrixXd theta(3, 1);
  theta << 0.0, 1.0, 5.0;
  const RepsUpdate u = reps_update(theta, Eigen::Vector3d(0.0, 1.0, 3.0), RepsOptions{2.0});
  EXPECT_FALSE(u.bound_active);
  EXPECT_EQ(u.eta, 0.0);
  EXPECT_NEAR(u.kl, std::log(3.0), 1e-15);
  EXPECT_EQ(u.weights, Eigen::Vector3d(0, 0, 1));
  EXPECT_DOUBLE_EQ(u.mean[0], 5.0);
  EXPECT_EQ(u.floored_eigenvalues, 1);
  EXPECT_DOUBLE_EQ(u.cov(0, 0), RepsOptions{}.cov_floor_absolute);
}

TEST(Reps, RejectsBadInputWithClearErrors) {
  const auto expect_error = [](const Eigen::MatrixXd& th, const Eigen::VectorXd& r, double eps,
                               const std::string& needle) {
    try {
      (void)reps_update(th, r, RepsOptions{eps});
      ADD_FAILURE() << "no error, expected " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error(Eigen::MatrixXd::Zero(1, 2), Eigen::VectorXd::Zero(1), 0.5, "at least 2");
  expect_error(Eigen::MatrixXd::Zero(3, 2), Eigen::Vector3d(0, NAN, 1), 0.5, "sample 2: reward is not finite");
  expect_error(Eigen::MatrixXd::Zero(3, 2), Eigen::Vector3d(0, INFINITY, 1), 0.5, "sample 2");
  expect_error(Eigen::MatrixXd::Zero(2, 2), Eigen::Vector3d(0, 0, 1), 0.5, "2 parameter rows for 3 rewards");
  expect_error(Eigen::MatrixXd::Zero(3, 2), Eigen::Vector3d(0, 0, 1), 0.0, "epsilon");
  Eigen::MatrixXd th = Eigen::MatrixXd::Zero(3, 2);
  th(2, 1) = NAN;
  expect_error(th, Eigen::Vector3d(0, 0, 1), 0.5, "sample 3: theta_2");
}

TEST(GaussianPolicy, SamplesAreSeededAndHaveTheRightMoments) {
  Eigen::Matrix2d cov;
  cov << 2.0, 0.6,  //
      0.6, 0.5;
  const GaussianPolicy p(Eigen::Vector2d(1.0, -3.0), cov);
  Rng a(11), b(11);
  EXPECT_EQ(p.sample(5, a), p.sample(5, b));
  Rng rng(12);
  const Eigen::MatrixXd s = p.sample(200000, rng);
  const Eigen::RowVectorXd mean = s.colwise().mean();
  const Eigen::MatrixXd c = s.rowwise() - mean;
  const Eigen::MatrixXd emp = c.transpose() * c / static_cast<double>(s.rows());
  EXPECT_NEAR(mean[0], 1.0, 0.02);
  EXPECT_NEAR(mean[1], -3.0, 0.01);
  EXPECT_NEAR((emp - cov).cwiseAbs().maxCoeff(), 0.0, 0.03);
  EXPECT_THROW(GaussianPolicy(Eigen::Vector2d(0, 0), Eigen::Matrix2d::Zero()), InputError);
  Eigen::Matrix2d asym;
  asym << 1, 0.5, 0, 1;
  EXPECT_THROW(GaussianPolicy(Eigen::Vector2d(0, 0), asym), InputError);
}

TEST(GaussianPolicy, KlDivergenceMatchesTheUnivariateFormula) {
  const GaussianPolicy p = GaussianPolicy::isotropic(Eigen::VectorXd::Constant(1, 1.0), 2.0);
  const GaussianPolicy q = GaussianPolicy::isotropic(Eigen::VectorXd::Constant(1, -1.0), 1.0);
  // KL = log(s_q / s_p) + (s_p^2 + (m_p - m_q)^2) / (2 s_q^2) - 1/2
  EXPECT_NEAR(kl_divergence(p, q), std::log(0.5) + (4.0 + 4.0) / 2.0 - 0.5, 1e-12);
  EXPECT_NEAR(kl_divergence(p, p), 0.0, 1e-12);
}

TEST(FloorCovariance, RaisesOnlyTheSmallEigenvalues) {
  Eigen::MatrixXd c(2, 2);
  c << 1.0, 1.0, 1.0, 1.0;  // eigenvalues 2 and 0
  EXPECT_EQ(floor_covariance(c, 0.01, 1e-12), 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e(c);
  EXPECT_NEAR(e.eigenvalues()[0], 0.02, 1e-12);
  EXPECT_NEAR(e.eigenvalues()[1], 2.0, 1e-12);
  Eigen::MatrixXd fine(2, 2);
  fine << 2.0, 0.1, 0.1, 1.0;
  const Eigen::MatrixXd copy = fine;
  EXPECT_EQ(floor_covariance(fine, 0.01, 1e-12), 0);
  EXPECT_EQ(fine, copy);
}

}  // namespace
}  // namespace tactus::learning
