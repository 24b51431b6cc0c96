// The shipped mesh objects through the CLI like any other object (grasp, grasps, localize), and
// malformed meshes exiting with status 2 and a message naming the file, the field and the fault.
// tactus-test-labels: slow
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "tests/engine/mesh/mesh_files.hpp"
#include "tests/headless/bad_input/cli_process.hpp"

namespace tactus {
namespace {

using test::run_headless;

struct MeshGrip {
  const char* object;
  const char* x_cm;  // puts the object's grip point near the pad centre
};

class MeshObjectGrasp : public ::testing::TestWithParam<MeshGrip> {};

TEST_P(MeshObjectGrasp, GraspTakesTheShippedMeshObject) {
  const auto dir = testing::fresh_mesh_dir(std::string("cli_grasp_") + GetParam().object);
  const auto r = run_headless({"grasp", "--object", GetParam().object, "--x", GetParam().x_cm, "--y", "0", "--angle", "10", "--json"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("contact_count").get<int>(), 0) << r.out;
  // Held: it stayed near where it was put (a dropped object ends far below the hand plane's pose).
  EXPECT_NEAR(j.at("true_pose").at("angle_deg").get<double>(), 10.0, 15.0) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Shipped, MeshObjectGrasp,
                         ::testing::Values(MeshGrip{"screwdriver_ridged", "6"}, MeshGrip{"mug", "0"}, MeshGrip{"hex_key", "4"}),
                         [](const ::testing::TestParamInfo<MeshGrip>& i) { return std::string(i.param.object); });

TEST(MeshObjectCli, GraspsAndLocalizeTakeAMeshObject) {
  const auto dir = testing::fresh_mesh_dir("cli_grasps");
  const std::string data = (dir / "ridged.jsonl").string();
  const auto g = run_headless({"grasps", "--object", "screwdriver_ridged", "--count", "8", "--seed", "3", "--out", data}, dir);
  ASSERT_EQ(g.status, 0) << g.err;
  std::ifstream in(data);
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(nlohmann::json::parse(header).at("grasp_count").get<int>(), 8);
  int lines = 0;
  for (std::string line; std::getline(in, line);) lines += line.empty() ? 0 : 1;
  EXPECT_EQ(lines, 8);  // one line per grasp after the header
  const auto l = run_headless({"localize", "--data", data, "--method", "voting", "--cv", "loo", "--json"}, dir);
  ASSERT_EQ(l.status, 0) << l.err;
  const auto j = nlohmann::json::parse(l.out);
  EXPECT_TRUE(j.is_object()) << l.out;
}

struct BadCli {
  const char* name;
  std::string mesh_text;  // written as mesh.obj unless empty
  std::string extra;
  std::vector<std::string> expected;
};

class MeshCliBadInput : public ::testing::TestWithParam<BadCli> {};

TEST_P(MeshCliBadInput, ExitsTwoNamingWhatIsWrong) {
  const BadCli& c = GetParam();
  const auto dir = testing::fresh_mesh_dir(std::string("cli_bad_") + c.name);
  if (!c.mesh_text.empty()) testing::put(dir / "mesh.obj", c.mesh_text);
  testing::put(dir / "object.toml", testing::mesh_object_toml("mesh.obj", c.extra));
  const auto r = run_headless({"grasp", "--object", (dir / "object.toml").string(), "--x", "0", "--y", "0", "--angle", "0"}, dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.signal, 0);
  for (const auto& s : c.expected) EXPECT_NE(r.err.find(s), std::string::npos) << "'" << s << "' not in: " << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MeshCliBadInput,
    ::testing::Values(BadCli{"absent", "", "mass_kg = 0.1\n", {"object.toml", "part[1].file", "mesh.obj", "not found"}},
                      BadCli{"not_a_mesh", "hello\n", "mass_kg = 0.1\n", {"object.toml", "part[1].file", "mesh.obj"}},
                      BadCli{"open", testing::box_obj(0.1, 0.04, 0.02, 0, 0, 0, 0), "mass_kg = 0.1\n", {"part[1].file", "open"}},
                      BadCli{"zero_volume", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n", "mass_kg = 0.1\n",
                             {"part[1].file", "zero volume"}},
                      BadCli{"bad_scale", testing::box_obj(0.1, 0.04, 0.02), "mass_kg = 0.1\nscale = -1\n", {"part[1].scale"}}),
    [](const ::testing::TestParamInfo<BadCli>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace tactus
