#include "algorithms/tactile/similarity.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/rng.hpp"

namespace tactus {
namespace {

std::shared_ptr<const SensorLayout> one_pad(int rows, int cols) {
  auto layout = std::make_shared<SensorLayout>();
  layout->pads.push_back(PadLayout::grid(rows, cols, 0.02, 0.02, 0.0, 0.0));
  return layout;
}

std::shared_ptr<const SensorLayout> pads_1x1(int count) {
  auto layout = std::make_shared<SensorLayout>();
  for (int p = 0; p < count; ++p) layout->pads.push_back(PadLayout::grid(1, 1, 0.02, 0.02, 0.01 * p, 0.0));
  return layout;
}

// The definition, summed literally over all cell pairs of each pad with std::exp.
double brute_force_k(const SensorLayout& layout, const Eigen::VectorXd& p, const Eigen::VectorXd& q,
                     double gc, double gp) {
  double sum = 0.0;
  for (int pad = 0; pad < layout.pad_count(); ++pad) {
    const PadLayout& pl = layout.pads[pad];
    const int off = layout.pad_offset(pad);
    for (int a = 0; a < pl.cells(); ++a) {
      for (int b = 0; b < pl.cells(); ++b) {
        const double dr = a / pl.cols - b / pl.cols, dc = a % pl.cols - b % pl.cols;
        const double dv = p[off + a] - q[off + b];
        sum += std::exp(-gc * dv * dv) * std::exp(-gp * (dr * dr + dc * dc));
      }
    }
  }
  return sum;
}

Eigen::MatrixXd random_frames(int cells, int n, double zero_fraction, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd f(cells, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < cells; ++i) f(i, j) = rng.uniform() < zero_fraction ? 0.0 : rng.uniform(0.0, 6.0);
  }
  return f;
}

TEST(KernelSimilarity, TwoCellPadByHand) {
  // One pad of 1 x 2 cells, P = (1, 0), Q = (0, 2), gamma_c = 1, gamma_p = 2:
  //   (P0,Q0): e^-1 * 1      (P0,Q1): e^-1 * e^-2
  //   (P1,Q0): e^0  * e^-2   (P1,Q1): e^-4 * 1
  // K = e^-1 + e^-3 + e^-2 + e^-4 = 0.36787944 + 0.04978707 + 0.13533528 + 0.01831564.
  const auto layout = one_pad(1, 2);
  const KernelSimilarity k(*layout);
  const Eigen::Vector2d p(1.0, 0.0), q(0.0, 2.0);
  EXPECT_NEAR(k(p, q), 0.57131743, 1e-8);
  // K(P, P) = 1 + 1 + 2 e^-1 e^-2 = 2.09957414.
  EXPECT_NEAR(k(p, p), 2.09957414, 1e-8);
}

TEST(KernelSimilarity, PairsOnlyWithinAPad) {
  // Two 1 x 1 pads: P = (1, 3), Q = (2, 3) -> e^-1 + e^0; a cross-pad pair would add e^-1 + e^-4.
  const auto layout = pads_1x1(2);
  const KernelSimilarity k(*layout);
  EXPECT_NEAR(k(Eigen::Vector2d(1, 3), Eigen::Vector2d(2, 3)), 1.36787944, 1e-8);
}

TEST(KernelSimilarity, GammasScaleTheKernels) {
  // Same two cells with gamma_c = 0.5, gamma_p = 1: e^-0.5 + e^-1.5 + e^-1 + e^-2.
  const auto layout = one_pad(1, 2);
  const KernelSimilarity k(*layout, {0.5, 1.0, 0.0});
  EXPECT_NEAR(k(Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 2)),
              0.60653066 + 0.22313016 + 0.36787944 + 0.13533528, 1e-8);
}

TEST(KernelSimilarity, MatchesTheDefinitionOnThesisLayout) {
  const auto layout = SensorLayout::thesis_default();
  const Eigen::MatrixXd f = random_frames(128, 6, 0.5, 1);
  const KernelSimilarity exact(*layout, {1.0, 2.0, 0.0});
  const KernelSimilarity fast(*layout);  // default cutoff
  EXPECT_EQ(exact.pair_count(), 2 * 64 * 64);
  EXPECT_LT(fast.pair_count(), exact.pair_count());
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double ref = brute_force_k(*layout, f.col(i), f.col(j), 1.0, 2.0);
      EXPECT_NEAR(exact(f.col(i), f.col(j)), ref, 1e-13 * ref);
      EXPECT_NEAR(fast(f.col(i), f.col(j)), ref, 1e-13 * ref);
    }
  }
}

TEST(KernelSimilarity, MatrixEqualsPairwiseAndIsSymmetric) {
  const auto layout = SensorLayout::thesis_default();
  const KernelSimilarity k(*layout);
  for (double zeros : {0.0, 0.7, 1.0}) {
    const Eigen::MatrixXd f = random_frames(128, 23, zeros, 7);
    const Eigen::MatrixXd s = k.matrix(f);
    ASSERT_EQ(s.rows(), 23);
    EXPECT_EQ(s, s.transpose());
    for (int i = 0; i < 23; ++i) {
      for (int j = 0; j < 23; ++j) {
        const double ref = brute_force_k(*layout, f.col(i), f.col(j), 1.0, 2.0);
        EXPECT_NEAR(s(i, j), ref, 1e-12 * ref) << "zeros " << zeros << " (" << i << "," << j << ")";
      }
    }
  }
}

TEST(KernelSimilarity, CauchySchwarzHolds) {
  // K is a positive definite match kernel, so K(P,Q)^2 <= K(P,P) K(Q,Q), with equality for P = Q.
  const auto layout = SensorLayout::thesis_default();
  const KernelSimilarity k(*layout);
  const Eigen::MatrixXd f = random_frames(128, 40, 0.4, 11);
  const Eigen::MatrixXd s = k.matrix(f);
  for (int i = 0; i < 40; ++i) {
    for (int j = 0; j < 40; ++j) {
      EXPECT_LE(s(i, j) * s(i, j), s(i, i) * s(j, j) * (1.0 + 1e-12)) << i << "," << j;
    }
  }
}

TEST(KernelSimilarity, ToleratesASmallShiftBetterThanPixelwise) {
  // A blob shifted by one cell stays more similar than an unrelated blob of the same mass.
  const auto layout = one_pad(8, 8);
  const KernelSimilarity k(*layout);
  Eigen::VectorXd a = Eigen::VectorXd::Zero(64), shifted = a, other = a;
  a(3 * 8 + 3) = a(3 * 8 + 4) = 5.0;
  shifted(3 * 8 + 4) = shifted(3 * 8 + 5) = 5.0;
  other(6 * 8 + 0) = other(7 * 8 + 0) = 5.0;
  EXPECT_GT(k(a, shifted), k(a, other));
}

TEST(KernelSimilarity, CrossWithBandLeavesOutsideZero) {
  const auto layout = SensorLayout::thesis_default();
  const KernelSimilarity k(*layout);
  const Eigen::MatrixXd a = random_frames(128, 7, 0.5, 3), b = random_frames(128, 9, 0.5, 4);
  const Eigen::MatrixXd full = k.cross(a, b);
  const Eigen::MatrixXd band = k.cross(a, b, 2);
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 9; ++j) {
      const double ref = k(a.col(i), b.col(j));
      EXPECT_NEAR(full(i, j), ref, 1e-12 * ref);
      if (std::abs(i - j) <= 2) {
        EXPECT_NEAR(band(i, j), ref, 1e-12 * ref);
      } else {
        EXPECT_EQ(band(i, j), 0.0);
      }
    }
  }
}

TEST(KernelSimilarity, LargeDifferencesUnderflowToZeroTerms) {
  // exp(-10^6) underflows; terms must stay (near) 0, never blow up.
  const auto layout = one_pad(1, 2);
  const KernelSimilarity k(*layout);
  const double v = k(Eigen::Vector2d(0, 0), Eigen::Vector2d(1000, 1000));
  EXPECT_GE(v, 0.0);
  EXPECT_LT(v, 1e-300);
}

TEST(KernelSimilarity, RejectsBadParametersAndShapes) {
  const auto layout = one_pad(2, 2);
  EXPECT_THROW(KernelSimilarity(*layout, {-1.0, 2.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(KernelSimilarity(*layout, {1.0, NAN, 0.0}), std::invalid_argument);
  EXPECT_THROW(KernelSimilarity(*layout, {1.0, 2.0, 1.0}), std::invalid_argument);
  const KernelSimilarity k(*layout);
  EXPECT_THROW((void)k(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW((void)k.matrix(Eigen::MatrixXd::Zero(5, 2)), std::invalid_argument);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(4, 2);
  bad(1, 1) = INFINITY;
  EXPECT_THROW((void)k.matrix(bad), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
