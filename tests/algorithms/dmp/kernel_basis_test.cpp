#include "algorithms/dmp/kernel_basis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/error.hpp"

namespace tactus::dmp {
namespace {

TEST(CanonicalSystem, StartsAtOneAndDecaysExponentially) {
  const CanonicalSystem cs;
  EXPECT_DOUBLE_EQ(cs.phase_at(0.0, 2.0), 1.0);
  // Default alpha_z puts z = 0.01 at t = 1/tau.
  EXPECT_NEAR(cs.phase_at(0.5, 2.0), 0.01, 1e-15);
  EXPECT_NEAR(cs.phase_at(0.25, 2.0), 0.1, 1e-15);
  EXPECT_NEAR(cs.time_of_phase(0.1, 2.0), 0.25, 1e-15);
  // 100 exact steps of 5 ms equal the closed form at 0.5 s.
  double z = 1.0;
  for (int k = 0; k < 100; ++k) z *= cs.decay_per_step(2.0, 0.005);
  EXPECT_NEAR(z, 0.01, 1e-15);
}

TEST(KernelBasis, CentresAreEvenlySpacedInTimeAndWidthsGiveHalfHeightAtMidpoints) {
  const CanonicalSystem cs{3.0};
  const auto b = KernelBasis::evenly_in_time(3, cs);
  ASSERT_EQ(b.size(), 3);
  EXPECT_DOUBLE_EQ(b.centres()[0], 1.0);
  EXPECT_NEAR(b.centres()[1], std::exp(-1.5), 1e-15);
  EXPECT_NEAR(b.centres()[2], std::exp(-3.0), 1e-15);
  const double d0 = 1.0 - std::exp(-1.5);
  const double d1 = std::exp(-1.5) - std::exp(-3.0);
  EXPECT_NEAR(b.widths()[0], 4.0 * std::log(2.0) / (d0 * d0), 1e-12);
  EXPECT_NEAR(b.widths()[1], 4.0 * std::log(2.0) / (d1 * d1), 1e-12);
  EXPECT_DOUBLE_EQ(b.widths()[2], b.widths()[1]);

  const auto b50 = KernelBasis::evenly_in_time(50, CanonicalSystem{});
  for (Eigen::Index i = 0; i + 1 < 50; ++i) {
    // Centre times -ln(c)/alpha_z (tau = 1) are i/49.
    EXPECT_NEAR(-std::log(b50.centres()[i]) / CanonicalSystem{}.alpha_z, static_cast<double>(i) / 49.0, 1e-12);
    const double mid = 0.5 * (b50.centres()[i] + b50.centres()[i + 1]);
    EXPECT_NEAR(std::exp(-b50.widths()[i] * std::pow(mid - b50.centres()[i], 2)), 0.5, 1e-12);
  }
}

TEST(KernelBasis, NormalizedActivationsMatchTheDirectRatio) {
  const auto b = KernelBasis::evenly_in_time(10, CanonicalSystem{});
  Eigen::VectorXd phi(10);
  for (double z : {1.0, 0.73, 0.31, 0.05, 0.0101}) {
    b.normalized_activations(z, phi);
    double sum = 0.0;
    Eigen::VectorXd psi(10);
    for (int i = 0; i < 10; ++i) {
      psi[i] = std::exp(-b.widths()[i] * std::pow(z - b.centres()[i], 2));
      sum += psi[i];
    }
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(phi[i], psi[i] / sum, 1e-14) << "z=" << z << " i=" << i;
    EXPECT_NEAR(phi.sum(), 1.0, 1e-14);
  }
}

TEST(KernelBasis, ActivationsStayFiniteWhereEveryKernelUnderflows) {
  // Far outside the centres each psi_i underflows to 0 and the direct ratio would be 0/0.
  const auto b = KernelBasis::evenly_in_time(50, CanonicalSystem{});
  Eigen::VectorXd phi(50);
  for (double z : {1e-12, 0.0, 3.0, -2.0}) {
    b.normalized_activations(z, phi);
    EXPECT_TRUE(phi.allFinite()) << z;
    EXPECT_NEAR(phi.sum(), 1.0, 1e-14) << z;
  }
  // Below the last centre the last kernel dominates.
  b.normalized_activations(0.0, phi);
  EXPECT_GT(phi[49], 0.5);
}

TEST(KernelBasis, ActiveRangeCoversEveryNonZeroActivation) {
  const auto b = KernelBasis::evenly_in_time(50, CanonicalSystem{});
  Eigen::VectorXd phi(50);
  for (double z : {1.0, 0.5, 0.2, 0.03, 0.01, 1e-5}) {
    const ActiveKernels a = b.normalized_activations(z, phi);
    ASSERT_GE(a.count, 1);
    EXPECT_LT(a.count, 20) << "only kernels near z contribute, z=" << z;
    EXPECT_GT(phi[a.first], 0.0);
    EXPECT_GT(phi[a.first + a.count - 1], 0.0);
    for (Eigen::Index i = 0; i < 50; ++i) {
      if (i < a.first || i >= a.first + a.count) {
        EXPECT_EQ(phi[i], 0.0) << "z=" << z << " i=" << i;
      }
    }
  }
}

TEST(KernelBasis, RejectsBadParameters) {
  EXPECT_THROW(KernelBasis::evenly_in_time(0, CanonicalSystem{}), InputError);
  EXPECT_THROW(KernelBasis::evenly_in_time(5, CanonicalSystem{-1.0}), InputError);
  EXPECT_THROW(KernelBasis(Eigen::VectorXd::Constant(2, 0.5), Eigen::VectorXd::Constant(3, 1.0)), InputError);
  EXPECT_THROW(KernelBasis(Eigen::VectorXd::Constant(2, 1.5), Eigen::VectorXd::Constant(2, 1.0)), InputError);
  EXPECT_THROW(KernelBasis(Eigen::VectorXd::Constant(2, 0.5), Eigen::VectorXd::Constant(2, 0.0)), InputError);
  const auto one = KernelBasis::evenly_in_time(1, CanonicalSystem{});
  EXPECT_DOUBLE_EQ(one.centres()[0], 1.0);
}

}  // namespace
}  // namespace tactus::dmp
