// Grippers from URDF (issue 17, items 2 and 4): the thesis's gripper file gives exactly the
// built-in gripper (so the default scenes, which name it, step through the same states), the
// narrow gripper of another shape holds a small tool on its fine pads, and gripper files that do
// not describe a parallel gripper are refused naming the element and what is allowed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "algorithms/common/error.hpp"
#include "engine/gripper/gripper.hpp"
#include "engine/robot/parallel_gripper.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus::robot {
namespace {

namespace fs = std::filesystem;

const fs::path kRobots = fs::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path() / "assets" / "robots";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ParallelGripper, TheThesisGripperFileGivesExactlyTheBuiltInParameters) {
  const scene::GripperGeometry g = parallel_gripper_geometry(load_urdf(kRobots / "thesis_gripper.urdf"));
  const world::GripperParams built_in;
  world::GripperParams p;
  p.pad_shift_m.setZero();  // so that the shift below comes from the file
  apply_geometry(p, g);
  // Exact: the default scenes name this file, and their results must stay the same bytes.
  EXPECT_EQ(p.pad_size_x_m, built_in.pad_size_x_m);
  EXPECT_EQ(p.pad_size_y_m, built_in.pad_size_y_m);
  EXPECT_EQ(p.foam_thickness_m, built_in.foam_thickness_m);
  EXPECT_EQ(p.backing_thickness_m, built_in.backing_thickness_m);
  EXPECT_EQ(p.pad_shift_m, built_in.pad_shift_m);
  EXPECT_EQ(p.jaw_mass_kg, built_in.jaw_mass_kg);
  EXPECT_EQ(p.palm_mass_kg, built_in.palm_mass_kg);
  EXPECT_EQ(p.palm_size_m, built_in.palm_size_m);
  EXPECT_EQ(p.palm_gap_m, built_in.palm_gap_m);
  EXPECT_EQ(p.max_opening_m, built_in.max_opening_m);
  EXPECT_EQ(p.jaw_damping_ns_per_m, built_in.jaw_damping_ns_per_m);
  EXPECT_EQ(g.name, "thesis_gripper");
}

TEST(ParallelGripper, TheNarrowGripperFileGivesItsOwnShape) {
  const scene::GripperGeometry g = parallel_gripper_geometry(load_urdf(kRobots / "narrow_gripper.urdf"));
  // The numbers the file's comment states: 3 x 5 cm pads on 3 mm foam, a 6 x 3 x 8 cm palm
  // (hand x, y, z), fingers 6 cm past the pads, 8 cm opening, pads facing without offset.
  EXPECT_EQ(g.pad_size_x_m, 0.03);
  EXPECT_EQ(g.pad_size_y_m, 0.05);
  EXPECT_EQ(g.foam_thickness_m, 0.003);
  EXPECT_EQ(g.backing_thickness_m, 0.004);
  EXPECT_EQ(g.palm_size_m, Eigen::Vector3d(0.08, 0.03, 0.06));
  EXPECT_EQ(g.palm_gap_m, 0.06);
  EXPECT_EQ(g.max_opening_m, 0.08);
  EXPECT_EQ(g.pad_shift_m, Eigen::Vector2d::Zero());
  EXPECT_EQ(g.jaw_mass_kg, 0.08);
  EXPECT_EQ(g.palm_mass_kg, 0.4);
}

// The shipped scenes name thesis_gripper.urdf; written without that line (the built-in gripper)
// the same scene steps through the same states, bit for bit.
TEST(ParallelGripper, DefaultScenesBuiltFromTheUrdfStepLikeTheBuiltInGripper) {
  for (const char* name : {"grasp", "scrape"}) {
    const scene::SceneSpec from_urdf = scene::load_scene(name);
    ASSERT_TRUE(from_urdf.gripper.geometry.has_value()) << name << " names the thesis's gripper file";
    const std::string text = std::regex_replace(slurp(from_urdf.file), std::regex("\nurdf = \"thesis_gripper\"[^\n]*"), "");
    const scene::SceneSpec built_in = scene::parse_scene(text, from_urdf.file);
    ASSERT_FALSE(built_in.gripper.geometry.has_value());
    world::World a(from_urdf, 3), b(built_in, 3);
    sensors::TactileSensor sa(a, from_urdf.tactile), sb(b, built_in.tactile);
    a.gripper().set_target(a.gripper().target() * Eigen::Translation3d(0.0, -0.03, 0.0));
    b.gripper().set_target(b.gripper().target() * Eigen::Translation3d(0.0, -0.03, 0.0));
    a.step_seconds(0.5);
    b.step_seconds(0.5);
    EXPECT_EQ(a.state_vector(), b.state_vector()) << name;
    EXPECT_EQ(sa.read_now().pressure.pressure_kpa, sb.read_now().pressure.pressure_kpa) << name;
  }
}

TEST(ParallelGripper, TheNarrowGripperHoldsTheHexKeyOnItsFinePads) {
  const scene::SceneSpec spec = scene::load_scene("grasp-narrow");
  world::World world(spec, 1);
  sensors::TactileSensor sensor(world, spec.tactile);
  EXPECT_EQ(world.gripper().params().pad_size_x_m, 0.03);
  const world::SimBody& key = *world.held_object();
  const scene::InHandPose start = world.in_hand_pose(key);
  world.step_seconds(2.0);
  const scene::InHandPose end = world.in_hand_pose(key);
  // Held: the key neither falls out nor turns in the grip under gravity.
  EXPECT_LT(std::hypot(end.x_cm - start.x_cm, end.y_cm - start.y_cm), 0.1);
  EXPECT_LT(std::abs(end.angle_deg - start.angle_deg), 1.0);
  const sensors::TactileFrame f = sensor.read_now();
  ASSERT_EQ(f.pressure.layout->pads[0].rows, 20);
  ASSERT_EQ(f.pressure.layout->pads[0].cols, 12);
  for (int pad = 0; pad < 2; ++pad) {
    EXPECT_NEAR(f.normal_force_n[static_cast<std::size_t>(pad)], 10.0, 2.0) << "the grip force on pad " << pad;
    std::string image;  // the footprint, for the failure message
    int stripe_rows = 0, bar_rows = 0, bar_rows_at_the_bend = 0;
    for (int r = 0; r < 20; ++r) {
      int cols = 0;
      for (int c = 0; c < 12; ++c) {
        const bool on = f.pressure.at(pad, r, c) > 0;
        cols += on ? 1 : 0;
        image += on ? '#' : '.';
      }
      image += '\n';
      stripe_rows += cols > 0 && cols <= 6 ? 1 : 0;
      bar_rows += cols >= 8 ? 1 : 0;
      bar_rows_at_the_bend += cols >= 8 && r < 6 ? 1 : 0;  // rows 0..5: hand y -2.5 .. -1 cm
    }
    // An L: the 5 mm long arm presses a stripe (widened by the foam's spread) down most rows, the
    // short arm at the bend (hand y = -2 cm) a bar across the pad.
    EXPECT_GE(stripe_rows, 12) << "pad " << pad << "\n" << image;
    EXPECT_GE(bar_rows, 2) << "pad " << pad << "\n" << image;
    EXPECT_EQ(bar_rows_at_the_bend, bar_rows) << "pad " << pad << "\n" << image;
  }
}

class BadGripperUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tactus_gripper_urdf_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The narrow gripper's file with every `from` replaced by `to`.
  std::string error_of_edit(const std::string& from, const std::string& to) {
    std::string xml = slurp(kRobots / "narrow_gripper.urdf");
    EXPECT_NE(xml.find(from), std::string::npos) << from;
    for (std::size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) {
      xml.replace(at, from.size(), to);
    }
    return error_of(parse_urdf(xml, dir_ / "g.urdf"));
  }
  static std::string error_of(const RobotModel& m) {
    try {
      (void)parallel_gripper_geometry(m);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string scene_error(const std::string& text) {
    const fs::path p = dir_ / "s.toml";
    std::ofstream(p) << text;
    try {
      (void)scene::load_scene_file(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(BadGripperUrdf, AnArmIsNoGripper) {
  const std::string e = error_of(load_urdf(kRobots / "lwr4_arm.urdf"));
  EXPECT_NE(e.find("<robot name=\"lwr4_class_arm\">"), std::string::npos) << e;
  EXPECT_NE(e.find("a gripper needs a link \"hand\""), std::string::npos) << e;
}

TEST_F(BadGripperUrdf, EachRuleNamesItsElement) {
  std::string e = error_of_edit(R"(<mimic joint="jaw_0_joint" multiplier="1" offset="0"/>)",
                                R"(<mimic joint="jaw_0_joint" multiplier="2" offset="0"/>)");
  EXPECT_NE(e.find("<joint name=\"jaw_1_joint\">: one jaw joint must mimic the other with multiplier 1"), std::string::npos) << e;
  e = error_of_edit(R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 1 0"/>)");
  EXPECT_NE(e.find("<joint name=\"jaw_1_joint\">: a jaw must slide along the hand's +z axis"), std::string::npos) << e;
  {  // the grasp centre renamed and the palm (the root) called "hand"
    std::string xml = slurp(kRobots / "narrow_gripper.urdf");
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"hand\"", "\"centre\""}, {"\"palm\"", "\"hand\""}}) {
      for (std::size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) xml.replace(at, from.size(), to);
    }
    e = error_of(parse_urdf(xml, dir_ / "g.urdf"));
    EXPECT_NE(e.find("<link name=\"hand\">: the hand (the grasp centre) cannot be the root link"), std::string::npos) << e;
  }
  e = error_of_edit("pad_1", "tip_1");
  EXPECT_NE(e.find("<link name=\"jaw_1\">: a jaw needs a pad frame"), std::string::npos) << e;
  e = error_of_edit(R"(<mass value="0.08"/>)", R"(<mass value="0.01"/>)");
  EXPECT_NE(e.find("<link name=\"jaw_0\">: a jaw needs an <inertial> mass above 0.02 kg"), std::string::npos) << e;
  e = error_of_edit(R"(<geometry><box size="0.06 0.08 0.03"/></geometry>
    </collision>)", R"(<geometry><sphere radius="0.03"/></geometry>
    </collision>)");
  EXPECT_NE(e.find("<link name=\"palm\">: the palm must be a <box> collision, not a sphere"), std::string::npos) << e;
}

TEST_F(BadGripperUrdf, ScenesNameTheKeyAndTheFitOfTheCells) {
  std::string e = scene_error("[gripper]\nurdf = \"lwr4_arm\"\n");
  EXPECT_NE(e.find("urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("a gripper needs a link \"hand\""), std::string::npos) << e;
  e = scene_error("[gripper]\nurdf = \"narrow_gripper\"\npad_shift_mm = [1, 0]\n");
  EXPECT_NE(e.find("give urdf or pad_shift_mm, not both"), std::string::npos) << e;
  // The thesis's 8 x 8 cells of 20 mm do not fit on 30 x 50 mm pads: their centres span 140 mm.
  e = scene_error("[gripper]\nurdf = \"narrow_gripper\"\n");
  EXPECT_NE(e.find("pad 0's cell centres span 140.0 x 140.0 mm, but the pads of gripper 'narrow_gripper' are 30.0 x 50.0 mm"),
            std::string::npos)
      << e;
  // Cells may overhang the edge: the thesis's first sensor, 21.2 mm apart on 160 mm pads, still loads.
  EXPECT_EQ(scene_error("[gripper]\nurdf = \"thesis_gripper\"\n[tactile.pad0]\npitch_mm = [21.2, 20.0]\n"), "");
}

}  // namespace
}  // namespace tactus::robot
