// Grasp datasets with more than the thesis's one frame: several frames at rest and exploratory
// frames of a re-grasp (hand_pose, true_pose); their file form and what localization makes of them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "dataset_fixture.hpp"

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
