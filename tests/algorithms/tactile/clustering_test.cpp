// k-means, Shi-Malik spectral clustering and the contiguous normalized cut.
#include <gtest/gtest.h>

#include <limits>

#include "algorithms/common/rng.hpp"
#include "algorithms/tactile/affinity.hpp"
#include "algorithms/tactile/contiguous_segmentation.hpp"
#include "algorithms/tactile/evaluation.hpp"
#include "algorithms/tactile/kmeans.hpp"
#include "algorithms/tactile/spectral_clustering.hpp"

namespace tactus {
namespace {

TEST(KMeans, SeparatesThreeBlobs) {
  Rng noise(1);
  Eigen::MatrixXd pts(60, 2);
  std::vector<int> truth;
  const double cx[3] = {0, 10, 0}, cy[3] = {0, 0, 10};
  for (int i = 0; i < 60; ++i) {
    const int c = (i * 7) % 3;
    pts.row(i) << cx[c] + noise.normal(0, 0.5), cy[c] + noise.normal(0, 0.5);
    truth.push_back(c);
  }
  Rng rng(42);
  const KMeansResult r = kmeans(pts, 3, rng);
  EXPECT_DOUBLE_EQ(adjusted_rand_index(r.labels, truth), 1.0);
  EXPECT_EQ(r.labels[0], 0);  // numbered by first appearance
  // Centres near the blob centres, in label order.
  for (int i = 0; i < 60; ++i) {
    EXPECT_LT((r.centers.row(r.labels[i]) - Eigen::RowVector2d(cx[truth[i]], cy[truth[i]])).norm(), 0.5);
  }
  // Inertia is the sum of squared distances to the centres.
  double inertia = 0.0;
  for (int i = 0; i < 60; ++i) inertia += (pts.row(i) - r.centers.row(r.labels[i])).squaredNorm();
  EXPECT_NEAR(r.inertia, inertia, 1e-9);
}

TEST(KMeans, SameSeedSameResultAndDuplicatesAreFine) {
  Eigen::MatrixXd pts(8, 1);
  pts << 0, 0, 0, 0, 5, 5, 5, 5;
  Rng a(3), b(3);
  const KMeansResult ra = kmeans(pts, 2, a), rb = kmeans(pts, 2, b);
  EXPECT_EQ(ra.labels, rb.labels);
  EXPECT_EQ(ra.labels, (std::vector<int>{0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_NEAR(ra.inertia, 0.0, 1e-15);
  Rng c(4);
  EXPECT_NO_THROW(kmeans(pts, 3, c));  // more clusters than distinct points
  Rng d(5);
  EXPECT_THROW(kmeans(pts, 9, d), std::invalid_argument);
}

TEST(KMeans, CanonicalLabels) {
  EXPECT_EQ(canonical_labels({2, 2, 0, 1, 0}), (std::vector<int>{0, 0, 1, 2, 1}));
}

// Three groups with strong links inside and weak links across.
Eigen::MatrixXd block_affinity(const std::vector<int>& group, double inside, double across) {
  const auto n = static_cast<Eigen::Index>(group.size());
  Eigen::MatrixXd w(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) w(i, j) = group[i] == group[j] ? inside : across;
  }
  w.diagonal().setZero();
  return w;
}

TEST(ShiMalik, EmbeddingSolvesTheGeneralizedProblem) {
  Rng noise(8);
  std::vector<int> group;
  for (int i = 0; i < 30; ++i) group.push_back(i % 3);
  Eigen::MatrixXd w = block_affinity(group, 1.0, 0.05);
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < i; ++j) w(i, j) = w(j, i) = w(i, j) * (1.0 + 0.2 * noise.uniform());
  }
  const SpectralEmbedding e = shi_malik_embedding(w, 3);
  const Eigen::VectorXd degree = w.rowwise().sum();
  const Eigen::MatrixXd laplacian = Eigen::MatrixXd(degree.asDiagonal()) - w;
  for (int c = 0; c < 3; ++c) {
    const Eigen::VectorXd u = e.u.col(c);
    const Eigen::VectorXd residual = laplacian * u - e.eigenvalues[c] * (degree.asDiagonal() * u);
    EXPECT_LT(residual.norm(), 1e-10 * (laplacian * u).norm() + 1e-12) << "eigenvector " << c;
    EXPECT_NEAR(u.dot(degree.asDiagonal() * u), 1.0, 1e-10);  // D-normalized
  }
  EXPECT_NEAR(e.eigenvalues[0], 0.0, 1e-12);  // constant vector, connected graph
  EXPECT_LE(e.eigenvalues[0], e.eigenvalues[1]);
  EXPECT_LE(e.eigenvalues[1], e.eigenvalues[2]);
  Rng rng(0);
  const SpectralClustering sc = shi_malik_clustering(w, 3, rng);
  EXPECT_DOUBLE_EQ(adjusted_rand_index(sc.labels, group), 1.0);
}

TEST(ShiMalik, ZeroDegreeImagesDoNotBreakIt) {
  std::vector<int> group{0, 0, 0, 1, 1, 1, 2};
  Eigen::MatrixXd w = block_affinity(group, 1.0, 0.0);
  w.row(6).setZero();
  w.col(6).setZero();  // image 6 is similar to nothing
  const SpectralEmbedding e = shi_malik_embedding(w, 2);
  EXPECT_TRUE(e.u.allFinite());
  EXPECT_EQ(e.u.row(6).norm(), 0.0);
  Rng rng(1);
  const SpectralClustering sc = shi_malik_clustering(w, 2, rng);
  EXPECT_EQ(sc.labels.size(), 7u);
  EXPECT_EQ(sc.labels[0], sc.labels[2]);
  EXPECT_NE(sc.labels[0], sc.labels[3]);
}

TEST(ShiMalik, RejectsBadAffinities) {
  EXPECT_THROW(shi_malik_embedding(Eigen::MatrixXd::Ones(3, 2), 1), std::invalid_argument);
  Eigen::MatrixXd asym = Eigen::MatrixXd::Ones(3, 3);
  asym(0, 1) = 2.0;
  EXPECT_THROW(shi_malik_embedding(asym, 2), std::invalid_argument);
  EXPECT_THROW(shi_malik_embedding(-Eigen::MatrixXd::Ones(3, 3), 2), std::invalid_argument);
  EXPECT_THROW(shi_malik_embedding(Eigen::MatrixXd::Ones(3, 3), 4), std::invalid_argument);
}

TEST(Affinity, KernelDistanceAndLocalScalingByHand) {
  // S of three images; d^2 = S_ii + S_jj - 2 S_ij.
  Eigen::Matrix3d s;
  s << 10, 9, 4,
       9, 10, 5,
       4, 5, 12;
  const Eigen::MatrixXd d2 = kernel_distance_squared(s);
  EXPECT_DOUBLE_EQ(d2(0, 1), 2.0);
  EXPECT_DOUBLE_EQ(d2(0, 2), 14.0);
  EXPECT_DOUBLE_EQ(d2(1, 2), 12.0);
  EXPECT_DOUBLE_EQ(d2(1, 1), 0.0);
  // With the 1st neighbour: sigma = (sqrt2, sqrt2, sqrt12); W_01 = exp(-2 / 2) = e^-1,
  // W_02 = exp(-14 / sqrt24), W_12 = exp(-12 / sqrt24).
  const Eigen::MatrixXd w = affinity_from_similarity(s, {AffinityKind::kLocalScaling, 1});
  EXPECT_NEAR(w(0, 1), std::exp(-1.0), 1e-15);
  EXPECT_NEAR(w(0, 2), std::exp(-14.0 / std::sqrt(24.0)), 1e-15);
  EXPECT_NEAR(w(2, 1), std::exp(-12.0 / std::sqrt(24.0)), 1e-15);
  EXPECT_EQ(w(2, 2), 0.0);
  EXPECT_EQ(affinity_from_similarity(s, {AffinityKind::kRawKernel, 7}), Eigen::MatrixXd(s));
}

TEST(Affinity, LocalScalingIgnoresTheScaleOfTheSimilarity) {
  Eigen::Matrix3d s;
  s << 10, 9, 4,
       9, 10, 5,
       4, 5, 12;
  const Eigen::MatrixXd a = affinity_from_similarity(s), b = affinity_from_similarity(1000.0 * s);
  EXPECT_TRUE(a.isApprox(b, 1e-12));
}

TEST(Affinity, IdenticalImages) {
  const Eigen::MatrixXd w = affinity_from_similarity(Eigen::MatrixXd::Constant(4, 4, 3.0));
  EXPECT_TRUE(w.allFinite());
  EXPECT_EQ(w(0, 1), 1.0);
  EXPECT_THROW(affinity_kind_from_name("gaussian"), std::invalid_argument);
  EXPECT_EQ(affinity_kind_from_name(affinity_kind_name(AffinityKind::kRawKernel)), AffinityKind::kRawKernel);
}

// Exhaustive search over all boundaries (b1, b2) of three contiguous segments.
double best_three_segments(const Eigen::MatrixXd& w) {
  const auto n = static_cast<int>(w.rows());
  double best = std::numeric_limits<double>::infinity();
  for (int b1 = 1; b1 < n - 1; ++b1) {
    for (int b2 = b1 + 1; b2 < n; ++b2) best = std::min(best, contiguous_ncut_value(w, {0, b1, b2, n}));
  }
  return best;
}

TEST(ContiguousNcut, FirstAndLastAlikeStillGiveThreeSegments) {
  // Frames 0-4 and 10-14 look alike (in the air), 5-9 differ (contact): three segments in order.
  std::vector<int> group;
  for (int i = 0; i < 15; ++i) group.push_back(i >= 5 && i < 10 ? 1 : 0);
  const Eigen::MatrixXd w = block_affinity(group, 1.0, 0.02);
  const std::vector<int> b = contiguous_ncut_segments(w, 3);
  EXPECT_EQ(b, (std::vector<int>{0, 5, 10, 15}));
  // Hand value: segments A, C of the air clique (5 frames each) and B: cut(A) / vol(A) =
  // (5*5*1 + 5*5*0.02) / (5*4 + 5*5 + 5*5*0.02) = 25.5 / 45.5, the same for C, and for B
  // (10*5*0.02) / (5*4 + 10*5*0.02) = 1 / 21.
  EXPECT_NEAR(contiguous_ncut_value(w, b), 2.0 * 25.5 / 45.5 + 1.0 / 21.0, 1e-12);
}

TEST(ContiguousNcut, EqualsExhaustiveSearch) {
  Rng rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6 + trial % 5;
    Eigen::MatrixXd w(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) w(i, j) = w(j, i) = rng.uniform();
    }
    w.diagonal().setZero();
    const std::vector<int> b = contiguous_ncut_segments(w, 3);
    EXPECT_NEAR(contiguous_ncut_value(w, b), best_three_segments(w), 1e-12) << "trial " << trial;
  }
}

TEST(ContiguousNcut, EdgeCases) {
  const Eigen::MatrixXd w = Eigen::MatrixXd::Ones(4, 4);
  EXPECT_EQ(contiguous_ncut_segments(w, 1), (std::vector<int>{0, 4}));
  EXPECT_EQ(contiguous_ncut_segments(w, 4), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_THROW(contiguous_ncut_segments(w, 5), std::invalid_argument);
  EXPECT_THROW(contiguous_ncut_segments(w, 0), std::invalid_argument);
  EXPECT_THROW(contiguous_ncut_value(w, {0, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace tactus
