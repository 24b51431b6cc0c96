// Figures of merit of the tactile analysis: the similarity matrix of a demonstration's frames,
// DTW of two series, and the per-step PCA projection of the control loop.
#include <benchmark/benchmark.h>

#include <cmath>

#include "algorithms/common/rng.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "algorithms/tactile/dtw.hpp"
#include "algorithms/tactile/pca.hpp"
#include "algorithms/tactile/similarity.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/tasks/grasp.hpp"

namespace {

using namespace tactus;

// n frames of 2 x 8 x 8 cells. `contact` is the fraction of cells pressed (the rest read exactly 0,
// as a real sensor below its smallest detectable pressure does); 1.0 is the worst case (also what
// standardized series look like).
Eigen::MatrixXd frames(int n, double contact, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd f(128, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < 128; ++i) f(i, j) = rng.uniform() < contact ? rng.uniform(2.0, 40.0) : 0.0;
  }
  return f;
}

void BM_SimilarityMatrix(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double contact = static_cast<double>(state.range(1)) / 100.0;
  const KernelSimilarity kernel(*SensorLayout::thesis_default());
  const Eigen::MatrixXd f = frames(n, contact, 1);
  for (auto _ : state) benchmark::DoNotOptimize(kernel.matrix(f));
  state.SetLabel("2x8x8 frames, " + std::to_string(state.range(1)) + "% cells pressed");
}
BENCHMARK(BM_SimilarityMatrix)->Args({500, 100})->Args({500, 25})->Unit(benchmark::kMillisecond);

void BM_SimilarityPair(benchmark::State& state) {
  const KernelSimilarity kernel(*SensorLayout::thesis_default());
  const Eigen::MatrixXd f = frames(2, 1.0, 2);
  for (auto _ : state) benchmark::DoNotOptimize(kernel(f.col(0), f.col(1)));
}
BENCHMARK(BM_SimilarityPair)->Unit(benchmark::kMicrosecond);

void BM_Dtw200(benchmark::State& state) {
  const int window = static_cast<int>(state.range(0));
  const KernelSimilarity kernel(*SensorLayout::thesis_default());
  const Eigen::MatrixXd a = frames(200, 1.0, 3), b = frames(200, 1.0, 4);
  for (auto _ : state) benchmark::DoNotOptimize(dtw_similarity(kernel, a, b, window));
  state.SetLabel(window < 0 ? "two 200-frame series, no window" : "two 200-frame series, window " + std::to_string(window));
}
BENCHMARK(BM_Dtw200)->Arg(-1)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_PcaProject(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0));
  const PcaModel model = fit_pca(frames(300, 0.5, 5), 8);
  const Eigen::MatrixXd live = frames(64, 0.5, 6);
  Eigen::VectorXd scores(k);
  long i = 0;
  for (auto _ : state) {
    model.project(live.col(i++ & 63), scores);
    benchmark::DoNotOptimize(scores.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("128 cells, " + std::to_string(k) + " components");
}
BENCHMARK(BM_PcaProject)->Arg(1)->Arg(2)->Unit(benchmark::kNanosecond);

void BM_Warp(benchmark::State& state) {
  const ImageWarper warper(SensorLayout::thesis_default());
  const Eigen::MatrixXd live = frames(64, 0.5, 7);
  Eigen::VectorXd out(128);
  long i = 0;
  for (auto _ : state) {
    warper.warp(live.col(i & 63), {0.003, -0.002, 0.01 * static_cast<double>(i & 7)}, out);
    ++i;
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel("2x8x8 image by an SE(2) pose");
}
BENCHMARK(BM_Warp)->Unit(benchmark::kNanosecond);

// One tactile frame (pressure model: ray casts, spreading, cell means; then the read-out) of a
// settled grasp of the spatula (a convex compound), per sensor file: the cost of a denser array
// (issue 18's target: a 16 x 16 frame at most 4x an 8 x 8 one; docs/sensors.md has the figures).
void BM_SensorFrame(benchmark::State& state) {
  // Arg 3: fine-16x16 sampled 4 x 4 per taxel (2.5 mm, twice as fine as the thesis's field).
  static const char* names[] = {"thesis-8x8", "fine-16x16", "triaxial-4x4", "fine-16x16"};
  const std::string name = names[state.range(0)];
  scene::SceneSpec base = scene::load_scene("grasp");
  sensors::apply_sensor(sensors::load_sensor(name), base.tactile);
  if (state.range(0) == 3) base.tactile.samples_per_cell = 4;
  tasks::GraspRequest req;
  req.object = scene::load_object("spatula");
  req.pose = {2.0, 0.0, 20.0};
  tasks::GraspSession s = tasks::perform_grasp(base, req, 1);
  for (auto _ : state) benchmark::DoNotOptimize(s.sensor->read_now().pressure.pressure_kpa.data());
  state.SetLabel(name + (state.range(0) == 3 ? " (4 x 4 samples per taxel)" : "") + " on the spatula");
}
BENCHMARK(BM_SensorFrame)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace
