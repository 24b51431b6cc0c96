#include <gtest/gtest.h>

#include "algorithms/tactile/kernel_segmentation.hpp"

namespace tactus {
namespace {

// Linear kernel of points on a line: K_ij = x_i x_j.
Eigen::MatrixXd linear_kernel(const std::vector<double>& x) {
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) k(i, j) = x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(j)];
  return k;
}

TEST(KernelSegmentation, ScatterIsTheSumOfSquaredDistancesToTheMean) {
  // Points 1, 2, 6: mean 3, squared distances 4 + 1 + 9 = 14.
  EXPECT_NEAR(segment_scatter(linear_kernel({1, 2, 6}), 0, 3), 14.0, 1e-12);
  EXPECT_NEAR(segment_scatter(linear_kernel({1, 2, 6}), 1, 2), 0.0, 1e-12);
}

TEST(KernelSegmentation, SplitsAirContactAirEvenWhenTheEndsLookAlike) {
  // In the air (0), in contact (5), in the air again (0), with a little noise.
  std::vector<double> x;
  for (int i = 0; i < 10; ++i) x.push_back(0.01 * (i % 3));
  for (int i = 0; i < 14; ++i) x.push_back(5.0 + 0.02 * (i % 2));
  for (int i = 0; i < 8; ++i) x.push_back(0.01 * (i % 2));
  const auto b = kernel_k_segments(linear_kernel(x), 3);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[0], 0);
  EXPECT_EQ(b[1], 10);
  EXPECT_EQ(b[2], 24);
  EXPECT_EQ(b[3], 32);
}

TEST(KernelSegmentation, HonoursTheMinimumLengthAndRejectsImpossibleRequests) {
  // A one-frame spike: with a minimum of 3 frames it cannot be a segment of its own.
  std::vector<double> x(20, 0.0);
  x[7] = 10.0;
  for (int i = 12; i < 20; ++i) x[static_cast<std::size_t>(i)] = 4.0;
  const auto b = kernel_k_segments(linear_kernel(x), 2, 3);
  EXPECT_EQ(b[1], 12);
  EXPECT_THROW(kernel_k_segments(linear_kernel(x), 7, 3), std::invalid_argument);
  EXPECT_THROW(kernel_k_segments(Eigen::MatrixXd::Zero(3, 4), 1), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
