// Physical behaviour of the simulated world: determinism, holding tools, impedance tracking and
// the surfaces of the scene files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "algorithms/common/angles.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/world/world.hpp"

namespace tactus {
namespace {

scene::SceneSpec jittered_scene() {
  scene::SceneSpec s = scene::load_scene("scrape");
  scene::ObjectPlacement free_tool;
  free_tool.model = scene::load_object("screwdriver");
  free_tool.position_m = {0.2, 0.1, 0.80};
  free_tool.jitter_m = 0.02;
  free_tool.jitter_deg = 20.0;
  s.objects.push_back(free_tool);
  return s;
}

TEST(World, SameSeedGivesIdenticalStateAfterFiveSeconds) {
  const auto spec = jittered_scene();
  world::World a(spec, 7), b(spec, 7);
  a.step_seconds(5.0);
  b.step_seconds(5.0);
  const auto sa = a.state_vector(), sb = b.state_vector();
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) EXPECT_EQ(sa[i], sb[i]) << "state element " << i;
}

TEST(World, DifferentSeedMovesTheJitteredObject) {
  const auto spec = jittered_scene();
  world::World a(spec, 1), b(spec, 2);
  // Copies: translation() of the returned pose is a view into a temporary.
  const Eigen::Vector3d pa = a.find("screwdriver")->frame_pose().translation();
  const Eigen::Vector3d pb = b.find("screwdriver")->frame_pose().translation();
  EXPECT_GT((pa - pb).norm(), 1e-4);
  // The held spatula has no jitter: its grip is the same whatever the seed (to rounding: Bullet
  // batches the islands into one solve, so the other object's contacts change the summation order).
  EXPECT_LT((a.held_object()->frame_pose().translation() - b.held_object()->frame_pose().translation()).norm(), 1e-4);
}

class HoldTool : public ::testing::TestWithParam<std::string> {};

// The held tool's pose in the hand frame.
Eigen::Isometry3d in_hand(const world::World& w) { return w.gripper().hand_pose().inverse() * w.held_object()->frame_pose(); }

double turn_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return rad_to_deg(Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
}

// Each tool gripped from the table at its default grip point (grasp scene, 15 N) and held still.
// The tools the shipped scenes hold move far less (HoldSceneTool); README, Physics, has the figures.
TEST_P(HoldTool, SlipsLessThanTwoMillimetresInTenSeconds) {
  tasks::GraspRequest req;
  req.object = scene::load_object(GetParam());
  // The default in-hand pose: grip point at the pad centre, handle along the hand's x axis.
  req.pose = {-100.0 * req.object.grasp.grip_point_m.x(), -100.0 * req.object.grasp.grip_point_m.y(), 0.0};
  auto s = tasks::perform_grasp(req, 0);
  world::World& w = *s.world;
  const Eigen::Isometry3d before = in_hand(w);
  w.step_seconds(10.0);
  const Eigen::Isometry3d after = in_hand(w);
  const double moved_m = (after.translation() - before.translation()).norm();
  std::printf("%s: moved %.3f mm, turned %.3f deg in 10 s\n", GetParam().c_str(), 1000 * moved_m, turn_deg(before, after));
  EXPECT_LT(moved_m, 0.002) << GetParam() << " slipped " << 1000 * moved_m << " mm";
  // The hammer's head hangs 10 cm beside the grip: 0.58 N m about the closing axis, about what the
  // pads' friction carries at 15 N, so it turns a few degrees. A ball's turning shows nowhere.
  if (GetParam() != "probe") EXPECT_LT(turn_deg(before, after), 5.0) << GetParam();
  EXPECT_GT(s.outcome.contact_count, 0);
}

// The same for the tools the shipped scenes start with in the hand.
class HoldSceneTool : public ::testing::TestWithParam<std::string> {};

TEST_P(HoldSceneTool, HeldStillMovesLessThanATenthOfAMillimetrePerMinute) {
  world::World w(scene::load_scene(GetParam()), 0);
  ASSERT_NE(w.held_object(), nullptr);
  w.step_seconds(1.0);
  const Eigen::Isometry3d before = in_hand(w);
  w.step_seconds(60.0);
  const Eigen::Isometry3d after = in_hand(w);
  const double moved_m = (after.translation() - before.translation()).norm();
  EXPECT_LT(moved_m, 1e-4) << GetParam() << ": " << w.held_object()->name << " moved " << 1000 * moved_m << " mm in a minute";
  EXPECT_LT(turn_deg(before, after), 0.5) << GetParam();
}

// Issue 19: less than 0.1 mm per minute (Bullet's per-point rolling friction made the spatula creep
// 4 mm per minute). scrape-elevated and scrape-ramp hold the spatula as scrape does.
INSTANTIATE_TEST_SUITE_P(Scenes, HoldSceneTool, ::testing::Values("grasp", "grasp-narrow", "scrape"));

// A round handle held off its centre of mass does not turn about the closing axis while the hand
// is dragged slowly back and forth: the pads' torsional friction (PadTorsion) carries the torque
// that the few contact points of a cone bunched together cannot.
TEST(HoldTool, RoundHandleDoesNotTurnInTheGripDuringASlowDrag) {
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver");
  req.pose = {6.9, 0.0, -7.0};  // the soak test's grasp that once swung 84 degrees
  auto s = tasks::perform_grasp(req, 0);
  world::World& w = *s.world;
  w.step_seconds(0.5);
  const Eigen::Isometry3d before = in_hand(w);
  const Eigen::Isometry3d start = w.gripper().target();
  double max_turn_deg = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 4 s: 5 cm sideways and back, at most 8 cm/s, turning 20 degrees
    const double phase = 2.0 * kPi * k / 4000.0;
    Eigen::Isometry3d t = start;
    t.translation() += Eigen::Vector3d(0.05 * 0.5 * (1.0 - std::cos(phase)), 0.0, 0.0);
    t.linear() = Eigen::AngleAxisd(0.35 * std::sin(phase), Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.linear();
    w.gripper().set_target(t);
    w.step();
    max_turn_deg = std::max(max_turn_deg, turn_deg(before, in_hand(w)));
  }
  EXPECT_LT(max_turn_deg, 2.0);
  EXPECT_LT((in_hand(w).translation() - before.translation()).norm(), 0.001);
}

INSTANTIATE_TEST_SUITE_P(Tools, HoldTool, ::testing::Values("hammer", "screwdriver", "tape", "saw", "spatula", "probe"));

TEST(Gripper, ImpedanceBringsTheHandWithinTwoMillimetresOfAStillTarget) {
  scene::SceneSpec spec = scene::load_scene("scrape");
  spec.objects.clear();  // free space
  world::World w(spec, 0);
  Eigen::Isometry3d target = w.gripper().hand_pose();
  target.translation() += Eigen::Vector3d(0.10, -0.05, 0.08);
  target.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix() * target.linear();
  w.gripper().set_target(target);
  w.step_seconds(3.0);
  const Eigen::Isometry3d hand = w.gripper().hand_pose();
  EXPECT_LT((hand.translation() - target.translation()).norm(), 0.002);
  EXPECT_LT(Eigen::AngleAxisd(hand.linear().transpose() * target.linear()).angle(), 0.01);
}

TEST(Gripper, ClosesToTheObjectAndOpensAgain) {
  tasks::GraspRequest req;
  req.object = scene::load_object("screwdriver");
  req.pose = {5.0, 0.0, 0.0};
  auto s = tasks::perform_grasp(req, 0);
  // Handle 32 mm: the pads sink a few millimetres into their foam.
  EXPECT_GT(s.outcome.opening_m, 0.032 - 2 * 0.005);
  EXPECT_LT(s.outcome.opening_m, 0.032 - 0.0005);
  s.world->gripper().open(0.08);
  s.world->step_seconds(1.0);
  EXPECT_NEAR(s.world->gripper().opening_m(), 0.08, 0.002);
}

TEST(Scenes, ElevationPutsTheSurfaceFiveCentimetresHigher) {
  const auto plain = scene::load_scene("scrape");
  const auto elevated = scene::load_scene("scrape-elevated");
  world::World a(plain, 0), b(elevated, 0);
  EXPECT_NEAR(a.surface_height_m(0.0, 0.0), plain.table.height_m, 1e-6);
  ASSERT_TRUE(elevated.elevation.has_value());
  EXPECT_NEAR(b.surface_height_m(elevated.elevation->center_m.x(), elevated.elevation->center_m.y()),
              elevated.table.height_m + elevated.elevation->height_m, 1e-6);
  EXPECT_NEAR(elevated.elevation->height_m, 0.05, 1e-12);
}

TEST(Scenes, RampRisesAtTheAngleTheFileGives) {
  const auto spec = scene::load_scene("scrape-ramp");
  ASSERT_TRUE(spec.ramp.has_value());
  const auto& r = *spec.ramp;
  world::World w(spec, 0);
  const double yaw = r.yaw_deg * M_PI / 180.0;
  for (double s : {0.05, 0.15, 0.25}) {
    const double x = r.start_m.x() + s * std::cos(yaw), y = r.start_m.y() + s * std::sin(yaw);
    EXPECT_NEAR(w.surface_height_m(x, y), spec.table.height_m + s * std::tan(r.angle_deg * M_PI / 180.0), 1e-4)
        << "at " << s << " m along the ramp";
  }
}

}  // namespace
}  // namespace tactus
