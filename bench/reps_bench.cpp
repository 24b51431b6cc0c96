// Cost of one REPS update in the thesis's setting: 20 episodes of 18 feedback weights.
#include <benchmark/benchmark.h>

#include "algorithms/common/rng.hpp"
#include "algorithms/learning/reps.hpp"

namespace {

using namespace tactus;

void BM_RepsUpdate_20x18(benchmark::State& state) {
  const learning::GaussianPolicy policy = learning::GaussianPolicy::isotropic(Eigen::VectorXd::Zero(18), 0.5);
  Rng rng(1);
  const Eigen::MatrixXd theta = policy.sample(20, rng);
  Eigen::VectorXd rewards(20);
  const Eigen::VectorXd optimum = Eigen::VectorXd::LinSpaced(18, -1.0, 1.0);
  for (int i = 0; i < 20; ++i) rewards[i] = -(theta.row(i).transpose() - optimum).squaredNorm();
  const learning::RepsOptions options{0.5};
  for (auto _ : state) {
    auto u = learning::reps_update(theta, rewards, options);
    benchmark::DoNotOptimize(u.cov.data());
  }
}
BENCHMARK(BM_RepsUpdate_20x18)->Unit(benchmark::kMicrosecond);

}  // namespace
