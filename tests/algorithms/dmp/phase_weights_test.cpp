#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/common/error.hpp"
#include "algorithms/dmp/feedback_weights.hpp"
#include "algorithms/dmp/phase_map.hpp"

namespace tactus::dmp {
namespace {

TEST(PhaseMap, FromKernelRanges) {
  const PhaseMap map = PhaseMap::from_kernel_ranges(6, {{0, 1}, {2, 4}});
  EXPECT_EQ(map.phases(), 2);
  EXPECT_EQ(map.phase_of_kernel(), (std::vector<int>{0, 0, 1, 1, 1, PhaseMap::kNoPhase}));
  EXPECT_THROW(PhaseMap::from_kernel_ranges(6, {{0, 3}, {3, 5}}), InputError);  // overlap
  EXPECT_THROW(PhaseMap::from_kernel_ranges(6, {{0, 6}}), InputError);          // out of range
  EXPECT_THROW(PhaseMap::from_kernel_ranges(6, {{2, 1}}), InputError);
}

TEST(PhaseMap, FromLabelsOverTime) {
  // 3 kernels (alpha_z = ln 100) are centred at normalized times 0, 0.5 and 1; a 4 s demonstration
  // starting at t = 10 s reaches them at 10, 12 and 14 s.
  const CanonicalSystem cs;
  const auto basis = KernelBasis::evenly_in_time(3, cs);
  Eigen::VectorXd t(9);
  t << 10.0, 10.5, 11.0, 11.5, 11.9, 12.6, 13.0, 13.5, 14.0;
  const std::vector<int> labels{0, 0, 0, 0, 2, 1, 1, 1, 1};
  const PhaseMap map = PhaseMap::from_labels(t, labels, basis, cs);
  EXPECT_EQ(map.phases(), 3);
  // Kernel 1 (t = 12) is nearest to the sample at 11.9 (label 2).
  EXPECT_EQ(map.phase_of_kernel(), (std::vector<int>{0, 2, 1}));
  EXPECT_THROW(PhaseMap::from_labels(t, {0, 1}, basis, cs), InputError);
  EXPECT_THROW(PhaseMap::from_labels(t, {0, 0, 0, -1, 0, 0, 0, 0, 0}, basis, cs), InputError);
}

TEST(FeedbackWeights, PhaseWeightsAreDividedByTheKernelCentre) {
  const auto basis = KernelBasis::evenly_in_time(5, CanonicalSystem{});
  const PhaseMap map = PhaseMap::from_kernel_ranges(5, {{0, 1}, {2, 3}});  // kernel 4: no phase
  // 2 motion dims x 2 sensed x 2 phases = 8 weights, index (d * 2 + j) * 2 + s.
  Eigen::VectorXd theta(8);
  theta << 1, 2, 3, 4, 5, 6, 7, 8;
  const auto w = FeedbackWeights::from_phase_weights(theta, map, basis, 2, 2);
  const auto& c = basis.centres();
  EXPECT_DOUBLE_EQ(w.at(0, 0, 0), 1.0 / c[0]);
  EXPECT_DOUBLE_EQ(w.at(1, 0, 0), 1.0 / c[1]);
  EXPECT_DOUBLE_EQ(w.at(2, 0, 0), 2.0 / c[2]);
  EXPECT_DOUBLE_EQ(w.at(3, 1, 0), 4.0 / c[3]);
  EXPECT_DOUBLE_EQ(w.at(0, 0, 1), 5.0 / c[0]);
  EXPECT_DOUBLE_EQ(w.at(3, 1, 1), 8.0 / c[3]);
  for (int j = 0; j < 2; ++j) {
    for (int d = 0; d < 2; ++d) EXPECT_EQ(w.at(4, j, d), 0.0);
  }
  EXPECT_EQ(FeedbackWeights::phase_weight_count(2, 3, 3), 18);
  FeedbackWeights bad(5, 2, 2);
  EXPECT_THROW(bad.set_phase_weights(Eigen::VectorXd::Zero(7), map, basis), InputError);
}

}  // namespace
}  // namespace tactus::dmp
