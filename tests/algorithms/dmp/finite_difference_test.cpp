#include "algorithms/dmp/finite_difference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tactus::dmp {
namespace {

TEST(FiniteDifference, ExactForQuadraticsOnAnUnevenGrid) {
  Eigen::VectorXd t(6);
  t << 0.0, 0.013, 0.05, 0.051, 0.2, 0.31;
  Eigen::MatrixXd x(6, 2);
  for (int i = 0; i < 6; ++i) {
    x(i, 0) = 3.0 - 2.0 * t[i] + 7.0 * t[i] * t[i];
    x(i, 1) = -1.5 * t[i] * t[i];
  }
  Eigen::MatrixXd v, a;
  differentiate(t, x, v, a);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(v(i, 0), -2.0 + 14.0 * t[i], 1e-9);
    EXPECT_NEAR(a(i, 0), 14.0, 1e-7);
    EXPECT_NEAR(v(i, 1), -3.0 * t[i], 1e-9);
    EXPECT_NEAR(a(i, 1), -3.0, 1e-7);
  }
}

TEST(FiniteDifference, SecondOrderOnASmoothSignal) {
  // Halving the step divides the interior velocity error by about 4.
  const auto max_error = [](int n) {
    Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(n, 0.0, 1.0);
    Eigen::MatrixXd x = t.array().sin().matrix();
    Eigen::MatrixXd v, a;
    differentiate(t, x, v, a);
    double e = 0.0;
    for (int i = 1; i + 1 < n; ++i) e = std::max(e, std::abs(v(i, 0) - std::cos(t[i])));
    return e;
  };
  const double ratio = max_error(41) / max_error(81);
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.5);
}

TEST(FiniteDifference, TwoSamplesGiveTheSlopeAndNoAcceleration) {
  Eigen::VectorXd t(2);
  t << 1.0, 1.5;
  Eigen::MatrixXd x(2, 1);
  x << 2.0, 3.0;
  Eigen::MatrixXd v, a;
  differentiate(t, x, v, a);
  EXPECT_DOUBLE_EQ(v(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(v(1, 0), 2.0);
  EXPECT_DOUBLE_EQ(a(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(a(1, 0), 0.0);
}

}  // namespace
}  // namespace tactus::dmp
