// The control loop calls PCA projection and image warping at every step: they must not allocate.
// This program counts every heap allocation through a replaced global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "algorithms/tactile/alignment.hpp"
#include "algorithms/tactile/pca.hpp"
#include "algorithms/tactile/similarity.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace tactus {
namespace {

TEST(RealTime, PcaProjectionAllocatesNothing) {
  Eigen::MatrixXd f = Eigen::MatrixXd::Random(128, 50);
  const PcaModel m = fit_pca(f, 2);
  const Eigen::VectorXd x = Eigen::VectorXd::Random(128);
  Eigen::Vector2d scores;
  const long before = g_allocations.load();
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    m.project(x, scores);
    sum += scores[0] + m.score(x, 1);
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(RealTime, WarpAllocatesNothing) {
  const auto layout = SensorLayout::thesis_default();
  const ImageWarper w(layout);
  const Eigen::VectorXd in = Eigen::VectorXd::Random(128);
  Eigen::VectorXd out(128);
  const long before = g_allocations.load();
  for (int i = 0; i < 100; ++i) w.warp(in, {0.001 * i, -0.002, 0.01 * i}, out);
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_TRUE(out.allFinite());
}

TEST(RealTime, SinglePairSimilarityAllocatesNothing) {
  const auto layout = SensorLayout::thesis_default();
  const KernelSimilarity k(*layout);
  const Eigen::VectorXd p = Eigen::VectorXd::Random(128), q = Eigen::VectorXd::Random(128);
  const long before = g_allocations.load();
  double sum = 0.0;
  for (int i = 0; i < 10; ++i) sum += k(p, q);
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_GT(sum, 0.0);
}

TEST(RealTime, TheCounterCounts) {
  // Guards the guard: an allocation is seen.
  const long before = g_allocations.load();
  auto* v = new Eigen::VectorXd(1000);
  EXPECT_GT(g_allocations.load(), before);
  delete v;
}

}  // namespace
}  // namespace tactus
