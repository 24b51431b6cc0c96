// Scene and object files: what they contain, and the messages for broken ones.
#include <gtest/gtest.h>

#include <string>

#include "algorithms/common/error.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus {
namespace {

std::string error_of(const std::string& text) {
  try {
    scene::parse_scene(text, "test.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneFiles, EveryShippedSceneLoads) {
  for (const auto& name : {"grasp", "scrape", "scrape-elevated", "scrape-ramp", "calibration"}) {
    EXPECT_NO_THROW(scene::load_scene(name)) << name;
  }
}

TEST(SceneFiles, ScrapeHoldsTheSpatulaInHand) {
  const auto s = scene::load_scene("scrape");
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].model.name, "spatula");
  ASSERT_TRUE(s.objects[0].in_hand.has_value());
  EXPECT_DOUBLE_EQ(s.physics.rate_hz, 1000.0);
  EXPECT_DOUBLE_EQ(s.sensor_rate_hz, 50.0);
}

TEST(SceneFiles, SyntaxErrorNamesTheLine) {
  const std::string e = error_of("name = \"x\"\n[table]\nheight_m = = 3\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax"), std::string::npos) << e;
}

TEST(SceneFiles, UnknownFieldIsRejectedWithTheAllowedOnes) {
  const std::string e = error_of("[table]\nheigth_m = 0.8\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("table.heigth_m"), std::string::npos) << e;
  EXPECT_NE(e.find("height_m"), std::string::npos) << e;
}

TEST(SceneFiles, OutOfRangeValueNamesFieldAndRange) {
  const std::string e = error_of("[table]\nheight_m = -2\n");
  EXPECT_NE(e.find("table.height_m"), std::string::npos) << e;
  EXPECT_NE(e.find("0.05 .. 3"), std::string::npos) << e;
}

TEST(SceneFiles, PadContactNamesTheAllowedModels) {
  EXPECT_EQ(scene::parse_scene("[physics]\npad_contact = \"foundation\"\n", "test.toml").physics.pad_contact,
            scene::PhysicsSpec::PadContact::kFoundation);
  EXPECT_EQ(scene::parse_scene("name = \"x\"\n", "test.toml").physics.pad_contact, scene::PhysicsSpec::PadContact::kPoints);
  const std::string e = error_of("[physics]\npad_contact = \"soft\"\n");
  EXPECT_NE(e.find("physics.pad_contact"), std::string::npos) << e;
  EXPECT_NE(e.find("'soft'"), std::string::npos) << e;
  EXPECT_NE(e.find("points, foundation"), std::string::npos) << e;
}

TEST(SceneFiles, WrongTypeIsRejected) {
  const std::string e = error_of("[ramp]\nangle_deg = \"steep\"\n");
  EXPECT_NE(e.find("ramp.angle_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(SceneFiles, UnknownObjectListsTheKnownOnes) {
  const std::string e = error_of("[[object]]\nname = \"anvil\"\nin_hand = [0, 0, 0]\n");
  EXPECT_NE(e.find("anvil"), std::string::npos) << e;
  EXPECT_NE(e.find("screwdriver"), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
}

TEST(SceneFiles, ContradictoryPlacementIsRejected) {
  const std::string e = error_of("[[object]]\nname = \"probe\"\nin_hand = [0, 0, 0]\nposition_m = [0, 0, 1]\n");
  EXPECT_NE(e.find("either in_hand"), std::string::npos) << e;
}

TEST(SceneFiles, GripperBelowTheTableIsRejected) {
  const std::string e = error_of("[table]\nheight_m = 0.8\n[gripper]\nposition_m = [0, 0, 0.5]\n");
  EXPECT_NE(e.find("above the table"), std::string::npos) << e;
}

TEST(SceneFiles, TactileSectionConfiguresDenserPads) {
  const auto s = scene::parse_scene("[tactile]\nrows = 16\ncols = 16\npitch_mm = [10, 10]\n[tactile.pad1]\npitch_mm = [9.5, 10.5]\n", "t.toml");
  EXPECT_EQ(s.tactile.pads[0].rows, 16);
  EXPECT_EQ(s.tactile.pads[1].cols, 16);
  EXPECT_DOUBLE_EQ(s.tactile.pads[0].pitch_x_m, 0.010);
  EXPECT_DOUBLE_EQ(s.tactile.pads[1].pitch_x_m, 0.0095);
  EXPECT_DOUBLE_EQ(s.tactile.pads[1].pitch_y_m, 0.0105);
}

TEST(ObjectFiles, EveryToolHasItsPartsAndAPlausibleMass) {
  for (const auto& name : {"hammer", "screwdriver", "tape", "saw", "spatula", "probe"}) {
    const auto o = scene::load_object(name);
    EXPECT_FALSE(o.parts.empty()) << name;
    EXPECT_GT(o.mass_kg(), 0.01) << name;
    EXPECT_LT(o.mass_kg(), 1.0) << name;
  }
  EXPECT_NEAR(scene::load_object("hammer").mass_kg(), 0.57, 1e-9);
  EXPECT_DOUBLE_EQ(scene::load_object("tape").symmetry_deg, 180.0);
}

}  // namespace
}  // namespace tactus
