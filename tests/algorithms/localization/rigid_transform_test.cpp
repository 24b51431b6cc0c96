#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "algorithms/common/angles.hpp"
#include "algorithms/localization/rigid_transform.hpp"

namespace tactus::localization {
namespace {

Eigen::Matrix2Xd apply(const Se2& t, const Eigen::Matrix2Xd& a) {
  Eigen::Matrix2Xd b(2, a.cols());
  for (Eigen::Index i = 0; i < a.cols(); ++i) b.col(i) = t.apply(a.col(i));
  return b;
}

TEST(RigidTransform, RecoversAKnownMotionOfAnLShape) {
  Eigen::Matrix2Xd a(2, 4);
  a << 0, 1, 2, 0,
       0, 0, 0, 1;
  const Se2 t{0.3, -0.2, deg_to_rad(30.0)};
  const Se2 r = rigid_transform_2d(a, apply(t, a));
  EXPECT_NEAR(r.x, 0.3, 1e-12);
  EXPECT_NEAR(r.y, -0.2, 1e-12);
  EXPECT_NEAR(r.theta, deg_to_rad(30.0), 1e-12);
}

TEST(RigidTransform, HalfTurnAndBeyondWrap) {
  Eigen::Matrix2Xd a(2, 3);
  a << 0, 2, 0,
       0, 0, 1;
  const Se2 t{-1.0, 2.0, deg_to_rad(-170.0)};
  const Se2 r = rigid_transform_2d(a, apply(t, a));
  EXPECT_NEAR(angle_diff(r.theta, t.theta), 0.0, 1e-12);
  EXPECT_NEAR(r.x, -1.0, 1e-12);
  EXPECT_NEAR(r.y, 2.0, 1e-12);
}

TEST(RigidTransform, NeverReturnsAReflection) {
  // b is a mirrored (x -> -x) copy of a: the best proper rotation of this symmetric-in-y set
  // is a half turn, never the reflection the plain U V^T would give.
  Eigen::Matrix2Xd a(2, 4);
  a << 1, 2, 3, 1,
       0, 0, 0, 2;
  Eigen::Matrix2Xd b = a;
  b.row(0) *= -1.0;
  const Se2 r = rigid_transform_2d(a, b);
  const Eigen::Matrix2d rot = r.rotation();
  EXPECT_NEAR(rot.determinant(), 1.0, 1e-12);
  // The least-squares rotation about the centroids, checked against an exhaustive search.
  const Eigen::Vector2d ca = a.rowwise().mean(), cb = b.rowwise().mean();
  double best = 1e300, best_theta = 0;
  for (int k = 0; k < 36000; ++k) {
    const Se2 q{0, 0, 2.0 * kPi * k / 36000};
    double e = 0;
    for (int i = 0; i < 4; ++i) e += (q.apply(a.col(i) - ca) - (b.col(i) - cb)).squaredNorm();
    if (e < best) {
      best = e;
      best_theta = q.theta;
    }
  }
  EXPECT_NEAR(std::abs(angle_diff(r.theta, best_theta)), 0.0, 2.0 * kPi / 36000);
}

TEST(RigidTransform, SinglePointIsAPureTranslation) {
  Eigen::Matrix2Xd a(2, 1), b(2, 1);
  a << 1, 2;
  b << 4, -1;
  const Se2 r = rigid_transform_2d(a, b);
  EXPECT_EQ(r.theta, 0.0);
  EXPECT_NEAR(r.x, 3.0, 1e-15);
  EXPECT_NEAR(r.y, -3.0, 1e-15);
}

TEST(RigidTransform, RejectsMismatchedSets) {
  EXPECT_THROW(rigid_transform_2d(Eigen::Matrix2Xd(2, 2), Eigen::Matrix2Xd(2, 3)), std::invalid_argument);
  EXPECT_THROW(rigid_transform_2d(Eigen::Matrix2Xd(2, 0), Eigen::Matrix2Xd(2, 0)), std::invalid_argument);
}

}  // namespace
}  // namespace tactus::localization
