#include "algorithms/tactile/normalization.hpp"

#include <gtest/gtest.h>

namespace tactus {
namespace {

TEST(Normalization, StandardizesEachCellByHand) {
  // Cell 0: 1 2 3 4 -> mean 2.5, population std sqrt(1.25) = 1.11803399
  // Cell 1: constant 5 -> 0 everywhere.  Cell 2: 0 0 0 8 -> mean 2, std sqrt(12) = 3.46410162.
  Eigen::MatrixXd f(3, 4);
  f << 1, 2, 3, 4,
       5, 5, 5, 5,
       0, 0, 0, 8;
  const CellStatistics st = cell_statistics(f);
  EXPECT_NEAR(st.mean[0], 2.5, 1e-15);
  EXPECT_NEAR(st.std[0], 1.11803399, 1e-8);
  EXPECT_EQ(st.std[1], 0.0);
  EXPECT_NEAR(st.std[2], 3.46410162, 1e-8);
  standardize_cells(f);
  EXPECT_NEAR(f(0, 0), -1.34164079, 1e-8);
  EXPECT_NEAR(f(0, 1), -0.44721360, 1e-8);
  EXPECT_NEAR(f(0, 3), 1.34164079, 1e-8);
  EXPECT_EQ(f.row(1), Eigen::RowVector4d::Zero());
  EXPECT_NEAR(f(2, 0), -0.57735027, 1e-8);
  EXPECT_NEAR(f(2, 3), 1.73205081, 1e-8);
  // Mean 0 and standard deviation 1 per varying cell.
  const CellStatistics after = cell_statistics(f);
  EXPECT_NEAR(after.mean[0], 0.0, 1e-15);
  EXPECT_NEAR(after.std[0], 1.0, 1e-15);
  EXPECT_NEAR(after.std[2], 1.0, 1e-15);
}

TEST(Normalization, NearlyConstantCellsBecomeZero) {
  Eigen::MatrixXd f(1, 3);
  f << 7.0, 7.0 + 1e-12, 7.0;
  standardize_cells(f);
  EXPECT_EQ(f, Eigen::MatrixXd::Zero(1, 3));
}

TEST(Normalization, RemovesOffsetAndScale) {
  // The same series with an offset and a gain standardizes to the same numbers.
  Eigen::MatrixXd a(2, 5);
  a << 0, 1, 4, 2, 3,
       9, 7, 5, 5, 1;
  Eigen::MatrixXd b = (3.0 * a.array() + 10.0).matrix();
  standardize_cells(a);
  standardize_cells(b);
  EXPECT_TRUE(a.isApprox(b, 1e-14));
}

TEST(Normalization, SubtractFirstFrame) {
  Eigen::MatrixXd f(2, 3);
  f << 1, 4, 6,
       2, 2, 0;
  subtract_first_frame(f);
  Eigen::MatrixXd expected(2, 3);
  expected << 0, 3, 5,
              0, 0, -2;
  EXPECT_EQ(f, expected);
}

TEST(Normalization, StatisticsMustFit) {
  Eigen::MatrixXd f = Eigen::MatrixXd::Ones(3, 2);
  CellStatistics st{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2)};
  EXPECT_THROW(standardize_cells(f, st), std::invalid_argument);
  Eigen::MatrixXd empty(3, 0);
  EXPECT_THROW(standardize_cells(empty), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
