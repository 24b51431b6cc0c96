// The [robot] table of scene files: the shipped arm scenes name the arm and a reachable base pose;
// a wrong URDF, flange link or rest posture is the scene's error, naming the field.
#include <gtest/gtest.h>

#include <string>

#include "algorithms/common/error.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/world.hpp"

namespace tactus::robot {
namespace {

std::string error_of(const std::string& robot_table) {
  try {
    (void)scene::parse_scene("[robot]\n" + robot_table, "arm.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << robot_table;
  return "";
}

TEST(SceneRobot, ShippedArmScenesCarryTheGripper) {
  for (const char* name : {"scrape-arm", "scrape-arm-elevated", "scrape-arm-ramp"}) {
    const scene::SceneSpec spec = scene::load_scene(name);
    ASSERT_TRUE(spec.robot.has_value()) << name;
    EXPECT_EQ(spec.robot->rest_deg.size(), 7u);
    world::World world(spec, 3);
    const auto arm = attach_scene_robot(world);
    ASSERT_NE(arm, nullptr);
    // The hand stays where the floating gripper's scene put it once the arm holds it.
    const Eigen::Vector3d start = world.gripper().hand_pose().translation();
    world.step_seconds(0.5);
    EXPECT_LT((world.gripper().hand_pose().translation() - start).norm(), 0.003) << name;
  }
  // Scenes without [robot]: nothing attached, the gripper floats.
  world::World floating(scene::load_scene("scrape"), 3);
  EXPECT_EQ(attach_scene_robot(floating), nullptr);
}

TEST(SceneRobot, ErrorsNameTheField) {
  std::string e = error_of("urdf = \"no_such_robot\"\n");
  EXPECT_NE(e.find("robot.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("no_such_robot.urdf: cannot read"), std::string::npos) << e;
  e = error_of("urdf = \"lwr4_arm\"\nflange = \"hand\"\n");
  EXPECT_NE(e.find("robot.flange"), std::string::npos) << e;
  EXPECT_NE(e.find("'hand' is not a link"), std::string::npos) << e;
  e = error_of("urdf = \"lwr4_arm\"\nrest_deg = [0, 0, 0]\n");
  EXPECT_NE(e.find("robot.rest_deg"), std::string::npos) << e;
  e = error_of("urdf = \"lwr4_arm\"\nrest_deg = [0, 0, 0, 150, 0, 0, 0]\n");
  EXPECT_NE(e.find("value 4 (a4) 150"), std::string::npos) << e;
  e = error_of("urdf = \"lwr4_arm\"\nelbow = 1\n");
  EXPECT_NE(e.find("elbow"), std::string::npos) << e;
}

}  // namespace
}  // namespace tactus::robot
