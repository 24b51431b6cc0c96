// Cost of one control step of the coupled DMP: the scraping skill's shape (3 motion dimensions,
// 50 kernels, 2 PCA components of feedback), as the episode runner calls it at 0.5 .. 1 kHz.
#include <benchmark/benchmark.h>

#include <cmath>

#include "algorithms/dmp/coupled_dmp.hpp"
#include "algorithms/dmp/dmp_fit.hpp"

namespace {

using namespace tactus::dmp;

Demonstration recorded(int dims, double phase_shift) {
  Demonstration d;
  d.name = "bench";
  d.times_s = Eigen::VectorXd::LinSpaced(151, 0.0, 3.0);  // 50 Hz for 3 s
  d.positions.resize(151, dims);
  for (Eigen::Index i = 0; i < 151; ++i) {
    for (int k = 0; k < dims; ++k) {
      const double u = d.times_s[i] / 3.0;
      d.positions(i, k) = 0.1 * (k + 1) * u * u * (3 - 2 * u) + 0.02 * std::sin(6.0 * u + k + phase_shift);
    }
  }
  return d;
}

void BM_CoupledDmpStep_3d_50k_2fb(benchmark::State& state) {
  const Dmp motion = fit_dmp({recorded(3, 0.0)}, DmpFitOptions{});
  const Dmp sensory = fit_dmp({recorded(2, 1.0)}, DmpFitOptions{});
  CoupledDmp skill(motion, sensory, FeedbackWeights(50, 2, 3));
  const PhaseMap phases = PhaseMap::from_kernel_ranges(50, {{0, 15}, {16, 33}, {34, 49}});
  skill.set_phase_weights(Eigen::VectorXd::LinSpaced(18, -2.0, 2.0), phases);
  const DmpExecution exec = motion.execution();
  CoupledDmpState s = skill.start(exec, 0.001);
  Eigen::Vector2d y(0.1, -0.2);
  long steps = 0;
  for (auto _ : state) {
    if (++steps == 3000) {  // restart the episode every 3 s of control time, outside the timing
      state.PauseTiming();
      s = skill.start(exec, 0.001);
      steps = 0;
      state.ResumeTiming();
    }
    y[0] += 1e-4;
    skill.step(y, s);
    benchmark::DoNotOptimize(s.position.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CoupledDmpStep_3d_50k_2fb);

}  // namespace
