#include "algorithms/tactile/pca.hpp"

#include <gtest/gtest.h>

#include "algorithms/common/rng.hpp"

namespace tactus {
namespace {

// x_i = mu + a_i v + b_i w with orthonormal v, w and zero-mean, mutually orthogonal a, b, so the
// covariance is exactly var(a) v v^T + var(b) w w^T.
struct KnownData {
  Eigen::MatrixXd frames;
  Eigen::VectorXd mu, v, w;
};

KnownData known_data() {
  const int d = 6;
  KnownData k;
  k.mu = Eigen::VectorXd::LinSpaced(d, 1.0, 6.0);
  k.v = Eigen::VectorXd::Zero(d);
  k.w = Eigen::VectorXd::Zero(d);
  k.v << 1, 3, 0, -2, 0, 0;  // largest entry positive, as fit_pca orients its directions
  k.v.normalize();
  k.w << 0, 0, 2, 0, -1, 0;
  k.w.normalize();
  const double a[4] = {-3, -1, 1, 3};  // sum 0, sum of squares 20 -> variance 20 / 3
  const double b[4] = {1, -1, -1, 1};  // sum 0, orthogonal to a, variance 4 / 3
  k.frames.resize(d, 4);
  for (int i = 0; i < 4; ++i) k.frames.col(i) = k.mu + a[i] * k.v + b[i] * k.w;
  return k;
}

TEST(Pca, FindsTheKnownDirections) {
  const KnownData k = known_data();
  const PcaModel m = fit_pca(k.frames, 2);
  EXPECT_TRUE(m.mean.isApprox(k.mu, 1e-14));
  EXPECT_NEAR(m.explained_variance[0], 20.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.explained_variance[1], 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.total_variance, 24.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.explained_variance_ratio()[0], 20.0 / 24.0, 1e-12);
  // Signs fixed by the largest entry (3 of v, 2 of w), so the directions come out as v and w.
  EXPECT_TRUE(m.components.col(0).isApprox(k.v, 1e-12)) << m.components.col(0).transpose();
  EXPECT_TRUE(m.components.col(1).isApprox(k.w, 1e-12)) << m.components.col(1).transpose();
  EXPECT_EQ(m.sample_count, 4);
}

TEST(Pca, ProjectScoresAndReconstructs) {
  const KnownData k = known_data();
  const PcaModel m = fit_pca(k.frames, 2);
  const Eigen::VectorXd x = k.mu + 2.5 * k.v - 0.5 * k.w;
  Eigen::Vector2d scores;
  m.project(x, scores);
  EXPECT_NEAR(scores[0], 2.5, 1e-12);
  EXPECT_NEAR(scores[1], -0.5, 1e-12);
  EXPECT_NEAR(m.score(x, 1), -0.5, 1e-12);
  Eigen::VectorXd one(1);
  m.project(x, one);  // fewer components than the model has
  EXPECT_NEAR(one[0], 2.5, 1e-12);
  EXPECT_TRUE(m.reconstruct(scores).isApprox(x, 1e-12));
  const Eigen::MatrixXd all = m.project_frames(k.frames, 2);
  EXPECT_NEAR(all(0, 0), -3.0, 1e-12);
  EXPECT_NEAR(all(1, 1), -1.0, 1e-12);
}

TEST(Pca, ComponentsAreOrthonormalOnRandomData) {
  Rng rng(5);
  Eigen::MatrixXd f(128, 300);
  for (int j = 0; j < 300; ++j) {
    const double s = rng.normal();
    for (int i = 0; i < 128; ++i) f(i, j) = rng.normal() * 0.1 + s * (i % 7);
  }
  const PcaModel m = fit_pca(f, 5);
  EXPECT_TRUE((m.components.transpose() * m.components).isApprox(Eigen::MatrixXd::Identity(5, 5), 1e-12));
  for (int c = 1; c < 5; ++c) EXPECT_GE(m.explained_variance[c - 1], m.explained_variance[c]);
  // The variance along a direction is the variance of the scores.
  const Eigen::MatrixXd s = m.project_frames(f, 5);
  for (int c = 0; c < 5; ++c) {
    EXPECT_NEAR(s.row(c).squaredNorm() / 299.0, m.explained_variance[c], 1e-9 * m.explained_variance[c]);
  }
}

TEST(Pca, RejectsBadInput) {
  EXPECT_THROW(fit_pca(Eigen::MatrixXd::Ones(3, 1), 1), std::invalid_argument);
  EXPECT_THROW(fit_pca(Eigen::MatrixXd::Ones(3, 5), 4), std::invalid_argument);
  EXPECT_THROW(fit_pca(Eigen::MatrixXd::Ones(3, 5), 0), std::invalid_argument);
  const PcaModel m = fit_pca(known_data().frames, 2);
  Eigen::VectorXd three(3);
  EXPECT_THROW(m.project(Eigen::VectorXd::Zero(6), three), std::invalid_argument);
  Eigen::VectorXd two(2);
  EXPECT_THROW(m.project(Eigen::VectorXd::Zero(5), two), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
