#include "algorithms/tactile/evaluation.hpp"

#include <gtest/gtest.h>

namespace tactus {
namespace {

TEST(AdjustedRandIndex, ByHand) {
  // a = {0,0,1,1}, b = {0,0,1,2}: sum C(n_ij, 2) = 1, sum C(a_i, 2) = 2, sum C(b_j, 2) = 1,
  // C(4, 2) = 6, expected = 2 * 1 / 6 = 1/3, max = 1.5 -> (1 - 1/3) / (1.5 - 1/3) = 4/7.
  EXPECT_NEAR(adjusted_rand_index({0, 0, 1, 1}, {0, 0, 1, 2}), 4.0 / 7.0, 1e-15);
  EXPECT_DOUBLE_EQ(adjusted_rand_index({0, 0, 1, 1, 2}, {5, 5, 3, 3, 0}), 1.0);
  // Split into pairs against crossing pairs: index 0, expected 2*2/6, max 2 -> -1/2.
  EXPECT_NEAR(adjusted_rand_index({0, 0, 1, 1}, {0, 1, 0, 1}), -0.5, 1e-15);
  EXPECT_DOUBLE_EQ(adjusted_rand_index({0, 0, 0}, {1, 1, 1}), 1.0);
  EXPECT_THROW(adjusted_rand_index({0, 1}, {0}), std::invalid_argument);
}

TEST(LeaveOneOut, NearestNeighbourByHand) {
  Eigen::Matrix4d s;
  s << 9, 5, 1, 2,
       5, 9, 6, 1,
       1, 6, 9, 4,
       2, 1, 4, 9;
  // Nearest: 0 -> 1, 1 -> 2, 2 -> 1, 3 -> 2. Classes {0,0,1,1}: right for 0 and 3 only.
  EXPECT_DOUBLE_EQ(leave_one_out_1nn_accuracy(s, {0, 0, 1, 1}), 0.5);
  EXPECT_DOUBLE_EQ(leave_one_out_1nn_accuracy(s, {0, 1, 1, 1}), 0.75);
}

TEST(CosineNormalized, UnitDiagonal) {
  Eigen::Matrix2d s;
  s << 4, 3,
       3, 9;
  const Eigen::MatrixXd c = cosine_normalized(s);
  EXPECT_DOUBLE_EQ(c(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(c(0, 1), 0.5);
  EXPECT_THROW(cosine_normalized(Eigen::Matrix2d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
