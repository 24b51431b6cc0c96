// tactus-headless robot info / robot fk: the JSON the issue specifies, forward kinematics of the
// shipped arm at hand-computed postures, and exit status 2 with a message naming the problem for
// malformed URDFs and bad arguments.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../bad_input/cli_process.hpp"

namespace tactus {
namespace {

namespace fs = std::filesystem;
using test::CliResult;

const fs::path kRobots = fs::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path() / "assets" / "robots";
const std::string kArm = (kRobots / "lwr4_arm.urdf").string();
const std::string kGripper = (kRobots / "thesis_gripper.urdf").string();

class RobotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tactus_robot_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  CliResult run(const std::vector<std::string>& args) { return test::run_headless(args, dir_); }
  nlohmann::json run_json(const std::vector<std::string>& args) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out);
  }
  std::string write(const std::string& name, const std::string& body) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << "<robot name=\"r\">\n" << body << "</robot>\n";
    return p.string();
  }
  void expect_exit_2(const std::vector<std::string>& args, const std::vector<std::string>& expected) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    for (const auto& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << "expected '" << e << "' in " << r.err;
  }
  fs::path dir_;
};

TEST_F(RobotCli, InfoOfTheArm) {
  const nlohmann::json j = run_json({"robot", "info", "--urdf", kArm, "--json"});
  EXPECT_EQ(j["dof"], 7);
  ASSERT_EQ(j["joints"].size(), 8u);  // a1 .. a7 and the fixed flange joint
  const double limit_deg[7] = {170, 120, 170, 120, 170, 120, 170};
  for (int i = 0; i < 7; ++i) {
    const auto& joint = j["joints"][static_cast<std::size_t>(i)];
    EXPECT_EQ(joint["name"], "a" + std::to_string(i + 1));
    EXPECT_EQ(joint["type"], "revolute");
    EXPECT_EQ(joint["parent"], i == 0 ? std::string("base_link") : "link_" + std::to_string(i));
    EXPECT_EQ(joint["child"], "link_" + std::to_string(i + 1));
    EXPECT_NEAR(joint["upper"].get<double>(), limit_deg[i] * M_PI / 180, 1e-5);
    EXPECT_NEAR(joint["lower"].get<double>(), -limit_deg[i] * M_PI / 180, 1e-5);
    EXPECT_EQ(joint["q_index"], i);
  }
  EXPECT_EQ(j["joints"][7]["type"], "fixed");
  EXPECT_TRUE(j["joints"][7]["lower"].is_null());
  ASSERT_EQ(j["links"].size(), 9u);
  EXPECT_EQ(j["links"][0]["name"], "base_link");
  EXPECT_EQ(j["links"][8]["name"], "flange");
  EXPECT_EQ(j["links"][1]["collision"][0]["type"], "cylinder");
  EXPECT_NEAR(j["total_mass_kg"].get<double>(), 16.0, 1e-9);
  EXPECT_TRUE(j["pads"].empty());
}

TEST_F(RobotCli, InfoOfTheGripper) {
  const nlohmann::json j = run_json({"robot", "info", "--urdf", kGripper, "--json"});
  EXPECT_EQ(j["dof"], 1);
  EXPECT_EQ(j["pads"], nlohmann::json::array({"pad_0", "pad_1"}));
  bool found = false;
  for (const auto& joint : j["joints"]) {
    if (joint["name"] == "jaw_1_joint") {
      found = true;
      EXPECT_EQ(joint["type"], "prismatic");
      EXPECT_EQ(joint["mimic"]["joint"], "jaw_0_joint");
      EXPECT_TRUE(joint["q_index"].is_null());
      EXPECT_NEAR(joint["upper"].get<double>(), 0.06, 1e-12);
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(RobotCli, FkOfTheArmAtHandComputedPostures) {
  // Straight up: the flange 0.31 + 0.40 + 0.39 + 0.078 m above the base, unrotated.
  nlohmann::json j = run_json({"robot", "fk", "--urdf", kArm, "--q", "0,0,0,0,0,0,0", "--json"});
  EXPECT_EQ(j["link"], "flange");
  const std::vector<double> p0 = j["position_m"], q0 = j["quat_wxyz"];
  EXPECT_NEAR(p0[0], 0.0, 1e-12);
  EXPECT_NEAR(p0[1], 0.0, 1e-12);
  EXPECT_NEAR(p0[2], 1.178, 1e-12);
  EXPECT_NEAR(q0[0], 1.0, 1e-12);
  // A2 at +90 deg tips everything above the shoulder over, about -y, towards -x.
  j = run_json({"robot", "fk", "--urdf", kArm, "--q", "0,1.5707963267948966,0,0,0,0,0", "--json"});
  const std::vector<double> p1 = j["position_m"], q1 = j["quat_wxyz"];
  EXPECT_NEAR(p1[0], -0.868, 1e-9);
  EXPECT_NEAR(p1[1], 0.0, 1e-9);
  EXPECT_NEAR(p1[2], 0.31, 1e-9);
  EXPECT_NEAR(q1[0], std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(q1[2], -std::sqrt(0.5), 1e-9);
  // A1 at 90 deg turns A4's axis from +y to -x; A4 at 90 deg about -x then lays the forearm
  // horizontal along +y.
  j = run_json({"robot", "fk", "--urdf", kArm, "--q", "1.5707963267948966,0,0,1.5707963267948966,0,0,0",
                "--link", "link_5", "--json"});
  EXPECT_EQ(j["link"], "link_5");
  const std::vector<double> p2 = j["position_m"];
  // link_5's frame sits 0.195 m along the forearm from the elbow (0.71 m up).
  EXPECT_NEAR(p2[0], 0.0, 1e-9);
  EXPECT_NEAR(p2[1], 0.195, 1e-9);
  EXPECT_NEAR(p2[2], 0.71, 1e-9);
}

TEST_F(RobotCli, FkOfTheGripperPads) {
  const nlohmann::json j = run_json({"robot", "fk", "--urdf", kGripper, "--q", "0.04", "--link", "pad_1", "--json"});
  // Mount frame: pad 1 is 4 cm along the closing axis (mount x), 5 mm along hand x (mount y),
  // 0.08 + 0.11 + 0.04 m along the fingers (mount z).
  const std::vector<double> p = j["position_m"];
  EXPECT_NEAR(p[0], 0.04, 1e-12);
  EXPECT_NEAR(p[1], 0.005, 1e-12);
  EXPECT_NEAR(p[2], 0.23, 1e-12);
}

TEST_F(RobotCli, BadArgumentsExit2) {
  expect_exit_2({"robot", "fk", "--urdf", kArm, "--q", "0,0,0", "--json"},
                {"--q: 3 values given", "has 7 movable joints"});
  expect_exit_2({"robot", "fk", "--urdf", kArm, "--q", "0,0,0,0,0,0,0", "--link", "hand"},
                {"--link: 'hand' is not a link", "allowed: base_link, link_1"});
  expect_exit_2({"robot", "fk", "--urdf", kArm, "--q", "0,3,0,0,0,0,0"}, {"value 2 (a2) is 3", "allowed: -2.0944"});
  expect_exit_2({"robot", "fk", "--urdf", kArm, "--q", "0,zero,0,0,0,0,0"}, {"'zero'", "is not a number"});
  expect_exit_2({"robot", "info", "--urdf", (dir_ / "absent.urdf").string()}, {"absent.urdf: cannot read"});
}

TEST_F(RobotCli, MalformedUrdfsExit2) {
  const std::string links = "<link name=\"base\"/><link name=\"arm\"/>\n";
  expect_exit_2({"robot", "info", "--urdf", write("parent.urdf", links +
      "<joint name=\"j\" type=\"fixed\"><parent link=\"nowhere\"/><child link=\"arm\"/></joint>\n")},
                {"parent.urdf: not a valid URDF", "nowhere"});
  expect_exit_2({"robot", "info", "--urdf", write("type.urdf", links +
      "<joint name=\"j\" type=\"ball\"><parent link=\"base\"/><child link=\"arm\"/></joint>\n")},
                {"type.urdf: not a valid URDF", "[ball]", "fixed, revolute, continuous or prismatic"});
  expect_exit_2({"robot", "fk", "--q", "", "--urdf", write("mass.urdf",
      "<link name=\"base\"><inertial><mass value=\"-2\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
      "izz=\"1\"/></inertial></link>\n")},
                {"mass.urdf: <link name=\"base\"> <inertial><mass value>: -2", "allowed: a finite mass >= 0"});
  expect_exit_2({"robot", "info", "--urdf", write("mesh.urdf",
      "<link name=\"base\"><collision><geometry><mesh filename=\"gone.stl\"/></geometry></collision></link>\n")},
                {"mesh.urdf: <link name=\"base\"> <collision> #1 <mesh filename>: mesh file 'gone.stl' not found"});
}

// teach -> skill build -> learn with the arm (scrape-arm scenes), as a user runs it: the
// recordings carry the arm's joints, and learning on the arm writes its report.
TEST_F(RobotCli, TeachBuildLearnWithTheArm) {
  const fs::path demos = dir_ / "demos", skill = dir_ / "skill.json", out = dir_ / "learn";
  ASSERT_EQ(run({"teach", "--task", "scrape", "--scene", "scrape-arm", "--demos", "3", "--seed", "5", "--out", demos.string()}).status, 0);
  std::ifstream in(demos / "demo_00.jsonl");
  std::string header_line, frame_line;
  std::getline(in, header_line);
  std::getline(in, frame_line);
  const auto header = nlohmann::json::parse(header_line);
  EXPECT_EQ(header["scene"], "scrape-arm");
  EXPECT_EQ(header["robot"]["urdf"], "lwr4_arm.urdf");
  EXPECT_EQ(header["robot"]["joints"], nlohmann::json({"a1", "a2", "a3", "a4", "a5", "a6", "a7"}));
  const auto frame = nlohmann::json::parse(frame_line);
  ASSERT_EQ(frame["joint_q_rad"].size(), 7u);
  // At the start the arm stands at the scene's rest posture's elbow (a4 = 90 deg, within IK's reach).
  EXPECT_NEAR(frame["joint_q_rad"][3].get<double>(), M_PI / 2, 0.35);

  ASSERT_EQ(run({"skill", "build", "--demos", demos.string(), "--out", skill.string()}).status, 0);
  const auto s = nlohmann::json::parse(test::read_all(skill));
  EXPECT_EQ(s["phases"]["phases"].get<int>(), 3) << "moving down, scraping, moving back";
  const CliResult learned = run({"learn", "--skill", skill.string(), "--scene", "scrape-arm-elevated", "--updates", "1",
                                 "--episodes", "4", "--runs", "1", "--seed", "3", "--json", "--out", out.string()});
  ASSERT_EQ(learned.status, 0) << learned.err;
  const auto j = nlohmann::json::parse(test::read_all(out / "learning_scrape-arm-elevated.json"));
  ASSERT_EQ(j["sets"].size(), 2u);  // before learning, after one update
  for (const auto& set : j["sets"]) EXPECT_TRUE(std::isfinite(set["mean_reward"].get<double>()));
}


// `grasp --scene` grips with that scene's gripper: the narrow gripper's 3 x 5 cm pads on the hex
// key, read through its 12 x 20 cells; with the arm scene the arm holds the hand after the grip.
TEST_F(RobotCli, GraspTakesTheScenesGripper) {
  const auto narrow = run_json({"grasp", "--scene", "grasp-narrow", "--object", "hex_key", "--x", "0", "--y", "-2",
                                "--angle", "-90", "--force", "10", "--json"});
  EXPECT_EQ(narrow["scene"], "grasp-narrow");
  const auto& pads = narrow["frame"]["pads"];
  ASSERT_EQ(pads.size(), 2u);
  EXPECT_EQ(pads[0]["rows"], 20);
  EXPECT_EQ(pads[0]["cols"], 12);
  EXPECT_GT(narrow["contact_count"].get<int>(), 0);
  EXPECT_NEAR(narrow["true_pose"]["y_cm"].get<double>(), -2.0, 0.2);
  const auto arm = run_json({"grasp", "--scene", "scrape-arm", "--object", "spatula", "--x", "0", "--y", "6.5",
                             "--angle", "90", "--json"});
  EXPECT_EQ(arm["scene"], "scrape-arm");
  EXPECT_NEAR(arm["true_pose"]["y_cm"].get<double>(), 6.5, 0.5);
  EXPECT_GT(arm["contact_count"].get<int>(), 0);
  EXPECT_EQ(run({"grasp", "--scene", "no-such-scene", "--object", "hex_key", "--x", "0", "--y", "0", "--angle", "0"}).status, 2);
}

}  // namespace
}  // namespace tactus
