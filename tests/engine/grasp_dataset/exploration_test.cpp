// Grasp datasets with more than the thesis's one frame: several frames at rest and exploratory
// frames of a re-grasp (hand_pose, true_pose); their file form and what localization makes of them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "dataset_fixture.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp_collection.hpp"

namespace tactus {
namespace {

using test::synthetic_dataset;
using test::TempDir;

namespace loc = localization;

// A uniform 20 cm handle: gripped at its middle neither end is on the pads; gripped 7 cm further
// towards its +x end, that end is.
loc::SyntheticTool long_handle() {
  loc::SyntheticTool t;
  t.name = "long-handle";
  t.capsules.push_back({{-0.20, 0.0}, {0.0, 0.0}, 0.012, 0.012, 20.0, 20.0});
  t.grip_point_m = {-0.10, 0.0};
  t.angle_min_deg = -60.0;
  t.angle_max_deg = 60.0;
  return t;
}

// `count` grasps of the long handle, each with a re-grasp `shift_cm` along its axis: the hand
// moves by M = shift (cos a, sin a), so the object's pose in the new hand plane is M^-1 * pose.
io::GraspDataset regrasp_dataset(int count, double shift_cm, std::uint64_t seed) {
  const auto tool = long_handle();
  io::GraspDataset d;
  d.object = tool.name;
  d.layout = SensorLayout::thesis_default();
  d.seed = seed;
  d.source = "synthetic";
  loc::SyntheticNoise noise;
  noise.pressure_sd_kpa = 0.5;
  Rng root(seed);
  for (int i = 0; i < count; ++i) {
    Rng rng = root.split(static_cast<std::uint64_t>(i));
    const Se2 pose = loc::random_grasp_pose(tool, rng);
    io::GraspRecord g;
    g.index = i;
    g.true_pose = tasks::in_hand_from_pose(pose);
    g.frames.push_back({0.5, loc::synthetic_image(tool, pose, d.layout, noise, rng), std::nullopt, std::nullopt});
    const Se2 hand{0.01 * shift_cm * std::cos(pose.theta), 0.01 * shift_cm * std::sin(pose.theta), 0.0};
    const Se2 moved = hand.inverse() * pose;
    io::GraspFrame f{1.5, loc::synthetic_image(tool, moved, d.layout, noise, rng), std::nullopt, std::nullopt};
    f.hand_pose = tasks::in_hand_from_pose(hand);
    f.true_pose = tasks::in_hand_from_pose(moved);
    g.frames.push_back(std::move(f));
    d.grasps.push_back(std::move(g));
  }
  return d;
}

TEST(GraspDatasetExploration, HandAndTruePosesOfFramesSurviveTheFile) {
  TempDir dir;
  const io::GraspDataset d = regrasp_dataset(2, 7.0, 3);
  io::write_grasp_dataset(dir.file("g.jsonl"), d);
  const io::GraspDataset back = io::read_grasp_dataset(dir.file("g.jsonl"));
  ASSERT_EQ(back.grasps.size(), 2u);
  const auto& f = back.grasps[1].frames[1];
  ASSERT_TRUE(f.hand_pose && f.true_pose);
  EXPECT_EQ(f.hand_pose->x_cm, d.grasps[1].frames[1].hand_pose->x_cm);
  EXPECT_EQ(f.true_pose->angle_deg, d.grasps[1].frames[1].true_pose->angle_deg);
  EXPECT_FALSE(back.grasps[1].frames[0].hand_pose.has_value());
}

TEST(GraspDatasetExploration, FramePosesInTheWrongPlaceAreNamedErrors) {
  TempDir dir;
  io::GraspDataset d = regrasp_dataset(1, 7.0, 3);
  io::write_grasp_dataset(dir.file("g.jsonl"), d);
  std::string text;
  {
    std::ifstream in(dir.file("g.jsonl"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Frame 0 defines the hand plane: a hand_pose there is an error, and so is a true_pose
  // without a hand_pose.
  const std::string first = "\"frames\":[{";
  const auto at = text.find(first);
  ASSERT_NE(at, std::string::npos);
  std::string bad = text;
  bad.insert(at + first.size(), R"("hand_pose":{"x_cm":1,"y_cm":0,"angle_deg":0},)");
  try {
    io::parse_grasp_dataset(bad, "bad.jsonl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2: frames[0].hand_pose"), std::string::npos) << e.what();
  }
  bad = text;
  bad.insert(at + first.size(), R"("true_pose":{"x_cm":1,"y_cm":0,"angle_deg":0},)");
  try {
    io::parse_grasp_dataset(bad, "bad.jsonl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frames[0].true_pose: only with a hand_pose"), std::string::npos) << e.what();
  }
  d.grasps[0].frames[0].hand_pose = scene::InHandPose{1.0, 0.0, 0.0};
  EXPECT_THROW(io::write_grasp_dataset(dir.file("h.jsonl"), d), InputError);
}

TEST(GraspDatasetExploration, StagesGroupFramesAndTheThesisImageIgnoresExploration) {
  io::GraspDataset d = regrasp_dataset(1, 7.0, 3);
  auto& g = d.grasps[0];
  g.frames.insert(g.frames.begin() + 1, io::GraspFrame{0.52, g.frames[0].pressure, std::nullopt, std::nullopt});
  g.frames[1].pressure.pressure_kpa *= 3.0;  // a second frame at rest
  g.frames.push_back(g.frames.back());        // a second frame of the re-grasp
  const auto stages = io::grasp_stages(g);
  ASSERT_EQ(stages.size(), 2u);
  EXPECT_EQ(stages[0].frames, (std::vector<int>{0, 1}));
  EXPECT_EQ(stages[1].frames, (std::vector<int>{2, 3}));
  EXPECT_EQ(stages[1].hand_pose.x_cm, g.frames[2].hand_pose->x_cm);
  // last / mean: the frames at rest only, never the re-grasp's.
  EXPECT_EQ(io::grasp_image(g, io::FrameChoice::kLast).pressure_kpa, g.frames[1].pressure.pressure_kpa);
  EXPECT_LT((io::grasp_image(g, io::FrameChoice::kMean).pressure_kpa - 2.0 * g.frames[0].pressure.pressure_kpa)
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  // Fused: every frame its own observed part; with exploration the re-grasp's parts are mapped
  // by the commanded hand motion.
  tasks::LocalizationSetup setup;
  setup.frames = io::FrameChoice::kFuse;
  EXPECT_EQ(tasks::grasp_observed_parts(g, setup).size(), 2u);
  setup.explore = true;
  const auto parts = tasks::grasp_observed_parts(g, setup);
  ASSERT_EQ(parts.size(), 4u);
  EXPECT_NEAR(parts[3].to_common.x, 0.01 * g.frames[3].hand_pose->x_cm, 1e-15);
  EXPECT_EQ(tasks::grasp_training_parts(g, setup).size(), 2u);  // the grasp and its re-grasp
}

TEST(GraspDatasetExploration, ARegraspThatShowsTheHandlesEndResolvesWhereAlongItTheHandHolds) {
  // Gripped at its middle the uniform handle's image is the same wherever along the axis it is
  // held; the re-grasp 7 cm further shows the end. Leave-one-out voting with the re-grasp must
  // be clearly better in position (measured: 1.76 cm alone, 1.12 cm with the re-grasp; what is
  // left is mostly the angle error swinging the frame origin, 10 cm out at the handle's end).
  const io::GraspDataset d = regrasp_dataset(30, 7.0, 5);
  tasks::LocalizationSetup thesis;
  const auto single = tasks::evaluate_localization(d, thesis, tasks::CrossValidation::kLeaveOneOut);
  tasks::LocalizationSetup explore;
  explore.explore = true;
  const auto both = tasks::evaluate_localization(d, explore, tasks::CrossValidation::kLeaveOneOut);
  EXPECT_LT(both.mean_position_error_cm, 0.75 * single.mean_position_error_cm)
      << "single " << single.mean_position_error_cm << " cm, with the re-grasp " << both.mean_position_error_cm << " cm";
  EXPECT_LT(both.mean_position_error_cm, 1.5);
}

}  // namespace
}  // namespace tactus

namespace tactus {
namespace {

TEST(GraspDatasetPhases, PhasesSurviveTheFileAndTheThesisImageIsTheLastRestFrame) {
  io::GraspDataset d = test::synthetic_dataset("tapered-handle", 1, 2);
  io::GraspRecord& g = d.grasps[0];
  const TactileImage rest = g.frames[0].pressure;
  TactileImage weak = rest;
  weak.pressure_kpa *= 0.25;
  io::GraspFrame closing{0.1, weak, std::nullopt, scene::InHandPose{1.0, 2.0, 3.0}};
  closing.phase = io::FramePhase::kClosing;
  io::GraspFrame lift{0.9, weak, std::nullopt, std::nullopt};
  lift.phase = io::FramePhase::kLift;
  g.frames.insert(g.frames.begin(), closing);
  g.frames.push_back(lift);
  const io::GraspDataset back = io::parse_grasp_dataset(io::format_grasp_dataset(d), "mem");
  const auto& b = back.grasps[0];
  ASSERT_EQ(b.frames.size(), 3u);
  EXPECT_EQ(b.frames[0].phase, io::FramePhase::kClosing);
  EXPECT_EQ(b.frames[1].phase, io::FramePhase::kRest);
  EXPECT_EQ(b.frames[2].phase, io::FramePhase::kLift);
  ASSERT_TRUE(b.frames[0].true_pose.has_value());
  EXPECT_EQ(b.frames[0].true_pose->y_cm, 2.0);
  // The thesis's image (last, mean) is the rest frame, not the weak lift frame after it.
  EXPECT_TRUE(io::grasp_image(b, io::FrameChoice::kLast).pressure_kpa.isApprox(rest.pressure_kpa));
  EXPECT_TRUE(io::grasp_image(b, io::FrameChoice::kMean).pressure_kpa.isApprox(rest.pressure_kpa));
  // Fused with every phase: the closing and the lift frame vote at a quarter of the rest frame's
  // weight. By default only the rest frame votes (fuse_phases {rest}, the more accurate choice).
  tasks::LocalizationSetup fuse;
  fuse.frames = io::FrameChoice::kFuse;
  const auto rest_only = tasks::grasp_observed_parts(b, fuse);
  ASSERT_EQ(rest_only.size(), 1u);
  EXPECT_EQ(rest_only[0].weight, 1.0);
  fuse.fuse_phases = {io::FramePhase::kClosing, io::FramePhase::kSettling, io::FramePhase::kRest, io::FramePhase::kLift};
  const auto parts = tasks::grasp_observed_parts(b, fuse);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_NEAR(parts[0].weight, 0.25, 1e-9);
  EXPECT_EQ(parts[1].weight, 1.0);
  EXPECT_NEAR(parts[2].weight, 0.25, 1e-9);
}

TEST(GraspDatasetPhases, BadPhasesAreNamedErrors) {
  const io::GraspDataset d = test::synthetic_dataset("tapered-handle", 1, 2);
  const std::string text = io::format_grasp_dataset(d);
  const auto expect_error = [&](const std::string& from, const std::string& to, const std::string& what) {
    std::string bad = text;
    const auto at = bad.find(from);
    ASSERT_NE(at, std::string::npos);
    bad.replace(at, from.size(), to);
    try {
      io::parse_grasp_dataset(bad, "g.jsonl");
      ADD_FAILURE() << "accepted " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error("\"pressure_kpa\"", "\"phase\":\"squeeze\",\"pressure_kpa\"", "frames[0].phase: unknown frame phase 'squeeze'; choose closing|settling|rest|lift");
  expect_error("\"pressure_kpa\"", "\"phase\":3,\"pressure_kpa\"", "frames[0].phase: expected one of");
  expect_error("\"pressure_kpa\"", "\"true_pose\":{\"x_cm\":0,\"y_cm\":0,\"angle_deg\":0},\"pressure_kpa\"", "frames[0].true_pose: only with a hand_pose or on a closing");
}

TEST(GraspDatasetPhases, CollectionRecordsClosingSettlingRestAndLiftInOrder) {
  tasks::GraspCollectionOptions o;
  o.count = 1;
  o.frames = 2;
  const auto object = scene::load_object("screwdriver");
  const io::GraspDataset plain = tasks::collect_grasps(scene::load_scene("grasp"), object, o, 5);
  o.phases = true;
  const io::GraspDataset phased = tasks::collect_grasps(scene::load_scene("grasp"), object, o, 5);
  const auto& g = phased.grasps[0];
  // 0.25 s of closing and 0.5 s of settling at 50 frames per second, 2 rest frames, 0.3 s of lift.
  int count[4] = {0, 0, 0, 0};
  int last_phase = 0;
  for (const auto& f : g.frames) {
    const int p = static_cast<int>(f.phase);
    EXPECT_GE(p, last_phase) << "phases out of order";
    last_phase = p;
    ++count[p];
    EXPECT_EQ(f.true_pose.has_value(), f.phase != io::FramePhase::kRest);
  }
  EXPECT_GE(count[0], 11);
  EXPECT_LE(count[0], 13);
  EXPECT_GE(count[1], 24);
  EXPECT_LE(count[1], 26);
  EXPECT_EQ(count[2], 2);
  EXPECT_GE(count[3], 14);
  // The physics up to the rest frames is the grasp without phases: the same settled pose (the
  // rest frames come at most one frame period apart, with the object at rest).
  ASSERT_TRUE(g.true_pose && plain.grasps[0].true_pose);
  EXPECT_NEAR(g.true_pose->x_cm, plain.grasps[0].true_pose->x_cm, 0.01);
  EXPECT_NEAR(g.true_pose->y_cm, plain.grasps[0].true_pose->y_cm, 0.01);
  EXPECT_NEAR(g.true_pose->angle_deg, plain.grasps[0].true_pose->angle_deg, 0.05);
  // The jaws squeeze while closing: the first closing frame presses less than the rest frames.
  const double first = g.frames.front().pressure.pressure_kpa.sum();
  const double rest = io::grasp_image(g, io::FrameChoice::kMean).pressure_kpa.sum();
  EXPECT_LT(first, 0.5 * rest);
  // The file keeps the phases.
  const auto back = io::parse_grasp_dataset(io::format_grasp_dataset(phased), "mem");
  EXPECT_EQ(back.grasps[0].frames.back().phase, io::FramePhase::kLift);
}

}  // namespace
}  // namespace tactus
