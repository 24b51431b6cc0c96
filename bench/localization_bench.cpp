// In-hand localization: the voting scheme must localize one grasp well inside a 50 Hz control
// period (target under 5 ms); the others are measured for comparison.
#include <benchmark/benchmark.h>

#include "algorithms/localization/localizer.hpp"
#include "algorithms/localization/synthetic.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/localization_reproduction.hpp"

namespace {

using namespace tactus;
using namespace tactus::localization;

// 40 grasps of the tapered handle with sensor noise, as in the thesis's data sets.
const std::vector<TrainingGrasp>& grasps() {
  static const std::vector<TrainingGrasp> g = [] {
    const SyntheticTool tool = synthetic_tool("tapered-handle");
    const auto layout = SensorLayout::thesis_default();
    std::vector<TrainingGrasp> out;
    Rng root(1);
    for (int i = 0; i < 40; ++i) {
      Rng rng = root.split(static_cast<std::uint64_t>(i));
      const Se2 pose = random_grasp_pose(tool, rng);
      out.push_back({extract_observations(synthetic_image(tool, pose, layout, {0.5, 0.05}, rng), {}), pose});
    }
    return out;
  }();
  return g;
}

const LocalizationModel& model_from_39(Method m) {
  static LocalizationModel models[3] = {
      fit_model(Method::kVoting, {grasps().begin() + 1, grasps().end()}, {}, 1),
      fit_model(Method::kIcp, {grasps().begin() + 1, grasps().end()}, {}, 1),
      fit_model(Method::kPhor, {grasps().begin() + 1, grasps().end()}, {}, 1),
  };
  return models[static_cast<int>(m)];
}

void infer_one(benchmark::State& state, Method m) {
  const LocalizationModel& model = model_from_39(m);
  const std::vector<ObservedGrasp> one = {{grasps()[0].observations, Se2::identity()}};
  for (auto _ : state) {
    PoseEstimate e = infer_pose(model, one, 7);
    benchmark::DoNotOptimize(e);
  }
  state.counters["observations"] = static_cast<double>(grasps()[0].observations.size());
}

void BM_VotingInferOneGrasp(benchmark::State& state) { infer_one(state, Method::kVoting); }
void BM_IcpInferOneGrasp(benchmark::State& state) { infer_one(state, Method::kIcp); }
void BM_PhorInferOneGrasp(benchmark::State& state) { infer_one(state, Method::kPhor); }

// Features of one tactile frame plus the voting inference: the whole per-grasp cost.
void BM_VotingFeaturesAndInfer(benchmark::State& state) {
  const SyntheticTool tool = synthetic_tool("tapered-handle");
  Rng rng(5);
  const TactileImage img = synthetic_image(tool, grasps()[0].object_pose, SensorLayout::thesis_default(), {0.5, 0.05}, rng);
  const LocalizationModel& model = model_from_39(Method::kVoting);
  for (auto _ : state) {
    PoseEstimate e = infer_pose(model, {{extract_observations(img, {}), Se2::identity()}}, 7);
    benchmark::DoNotOptimize(e);
  }
}

void BM_VotingFit39(benchmark::State& state) {
  const std::vector<TrainingGrasp> train(grasps().begin() + 1, grasps().end());
  for (auto _ : state) {
    VotingModel m = fit_voting(train, {});
    benchmark::DoNotOptimize(m);
  }
}

// The case of Table 4.1: 40 simulated grasps of the hammer (physics, default sensor noise, as
// `reproduce localization` collects them; a few seconds before the first iteration), a voting
// model from 39 with the default reachable-angle prior, inference of the 40th.
struct HammerCase {
  LocalizationModel model;
  std::vector<ObservedGrasp> held_out;
};
const HammerCase& hammer() {
  static const HammerCase c = [] {
    const io::GraspDataset d = tasks::collect_grasps(scene::load_scene("grasp"), scene::load_object("hammer"),
                                                     tasks::GraspCollectionOptions{}, tasks::reproduction_object_seed(1, 0));
    const tasks::LocalizationSetup setup;
    std::vector<int> train;
    for (int i = 1; i < static_cast<int>(d.grasps.size()); ++i) train.push_back(i);
    HammerCase h{fit_model(Method::kVoting, tasks::training_grasps(d, train, setup), setup.params, 1), {}};
    h.held_out = {{tasks::grasp_observations(d.grasps[0], setup), Se2::identity()}};
    return h;
  }();
  return c;
}

void BM_VotingInferOneHammerGrasp(benchmark::State& state) {
  const HammerCase& h = hammer();
  for (auto _ : state) {
    PoseEstimate e = infer_pose(h.model, h.held_out, 7);
    benchmark::DoNotOptimize(e);
  }
  state.counters["observations"] = static_cast<double>(h.held_out.front().observations.size());
  state.counters["model_entries"] = static_cast<double>(std::get<VotingModel>(h.model).size());
}

// New evidence (docs/localization.md): 40 hammer grasps with 5 frames at rest and a re-grasp 7 cm
// further along the handle (5 more frames), as `reproduce localization --frames 5 --regrasp-cm 7`
// collects them; a model from 39 grasps and their re-grasps. Per iteration the whole per-grasp
// cost of the fused protocol: the features of all 10 frames, then voting with every frame's
// votes mapped into the first hand plane, the modes and their uncertainty (weight, covariance).
struct FusedHammerCase {
  LocalizationModel model;
  io::GraspRecord held_out;
  tasks::LocalizationSetup setup;
};
const FusedHammerCase& fused_hammer() {
  static const FusedHammerCase c = [] {
    tasks::GraspCollectionOptions o;
    o.frames = 5;
    o.regrasp_cm = 7.0;
    const io::GraspDataset d = tasks::collect_grasps(scene::load_scene("grasp"), scene::load_object("hammer"), o,
                                                     tasks::reproduction_object_seed(1, 0));
    tasks::LocalizationSetup setup;
    setup.frames = io::FrameChoice::kFuse;
    setup.explore = true;
    std::vector<int> train;
    for (int i = 1; i < static_cast<int>(d.grasps.size()); ++i) train.push_back(i);
    return FusedHammerCase{fit_model(Method::kVoting, tasks::training_grasps(d, train, setup), setup.params, 1),
                           d.grasps[0], setup};
  }();
  return c;
}

void BM_VotingFusedFramesAndRegraspHammer(benchmark::State& state) {
  const FusedHammerCase& h = fused_hammer();
  std::size_t parts = 0;
  for (auto _ : state) {
    const auto observed = tasks::grasp_observed_parts(h.held_out, h.setup);
    PoseEstimate e = infer_pose(h.model, observed, 7);
    parts = observed.size();
    benchmark::DoNotOptimize(e);
  }
  state.counters["frames_fused"] = static_cast<double>(parts);
  state.counters["model_entries"] = static_cast<double>(std::get<VotingModel>(h.model).size());
}

// The same as BM_VotingFusedFramesAndRegraspHammer with every mean-shift start run to
// convergence (join_distance 0): the reference the fast path is checked against
// (FastInference.JoiningFoundEndsGivesTheModesOfFullRuns), for the speed-up.
void BM_VotingFusedFramesAndRegraspHammerFullRuns(benchmark::State& state) {
  const FusedHammerCase& h = fused_hammer();
  LocalizationModel model = h.model;
  std::get<VotingModel>(model).params.mean_shift.join_distance = 0.0;
  for (auto _ : state) {
    const auto observed = tasks::grasp_observed_parts(h.held_out, h.setup);
    PoseEstimate e = infer_pose(model, observed, 7);
    benchmark::DoNotOptimize(e);
  }
}

// The same grasps with each stage's frames averaged first (`--frames mean --explore`): one image
// at rest and one of the re-grasp vote.
void BM_VotingMeanFrameAndRegraspHammer(benchmark::State& state) {
  const FusedHammerCase& h = fused_hammer();
  tasks::LocalizationSetup setup = h.setup;
  setup.frames = io::FrameChoice::kMean;
  std::size_t parts = 0;
  for (auto _ : state) {
    const auto observed = tasks::grasp_observed_parts(h.held_out, setup);
    PoseEstimate e = infer_pose(h.model, observed, 7);
    parts = observed.size();
    benchmark::DoNotOptimize(e);
  }
  state.counters["images"] = static_cast<double>(parts);
}

BENCHMARK(BM_VotingInferOneGrasp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VotingFusedFramesAndRegraspHammer)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VotingFusedFramesAndRegraspHammerFullRuns)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VotingMeanFrameAndRegraspHammer)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VotingInferOneHammerGrasp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VotingFeaturesAndInfer)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VotingFit39)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IcpInferOneGrasp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PhorInferOneGrasp)->Unit(benchmark::kMillisecond);

}  // namespace
