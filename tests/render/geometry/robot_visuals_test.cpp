// An arm's URDF visuals as the renderer's parts: shapes, sizes, colours and frames of the shipped
// arm, and the three ways a mesh visual is drawn (its triangles, the box of its bounds, left out).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/render/default_view.hpp"
#include "engine/render/mesh.hpp"
#include "engine/render/robot_visuals.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {
namespace {

namespace fs = std::filesystem;

Eigen::AlignedBox3d bounds(const MeshData& m) {
  Eigen::AlignedBox3d b;
  for (const auto& p : m.positions) b.extend(p.cast<double>());
  return b;
}

TEST(RobotVisuals, TheShippedArmIsItsVisualCylindersInTheirMaterials) {
  const auto spec = scene::load_scene("scrape-arm");
  ASSERT_TRUE(spec.robot.has_value());
  const robot::RobotModel model = robot::load_urdf(spec.robot->urdf);
  const RobotVisuals v = robot_visuals(model);
  std::size_t visuals = 0;
  for (const auto& l : model.links) visuals += l.visuals.size();
  ASSERT_EQ(v.parts.size(), visuals);
  ASSERT_GE(visuals, 8u);  // base and seven moving links
  EXPECT_EQ(v.meshes_as_triangles + v.meshes_as_boxes + v.meshes_left_out, 0);

  for (const LinkPart& lp : v.parts) {
    const robot::Geometry& g = model.links[static_cast<std::size_t>(lp.link)].visuals.front();
    ASSERT_EQ(g.type, robot::GeometryType::kCylinder);
    ASSERT_EQ(lp.part.shape, scene::PartShape::kCylinder);
    EXPECT_DOUBLE_EQ(lp.part.radius_m, g.radius_m);
    EXPECT_DOUBLE_EQ(lp.part.length_m, g.length_m);
    EXPECT_TRUE(lp.part.color.isApprox(g.rgba.head<3>())) << model.links[static_cast<std::size_t>(lp.link)].name;
    // The drawn cylinder spans the URDF one: along the link's z from origin - L/2 to origin + L/2.
    const MeshData mesh = tessellate(lp.part);
    Eigen::AlignedBox3d in_link;
    for (const auto& p : mesh.positions) in_link.extend(lp.part.pose * p.cast<double>());
    const Eigen::Vector3d c = g.origin.translation();
    EXPECT_NEAR(in_link.min().z(), c.z() - 0.5 * g.length_m, 1e-6);
    EXPECT_NEAR(in_link.max().z(), c.z() + 0.5 * g.length_m, 1e-6);
    EXPECT_NEAR(in_link.max().x(), c.x() + g.radius_m, 1e-6);
  }
  // The materials of the file: the base grey, the first moving link orange.
  EXPECT_TRUE(v.parts[0].part.color.isApprox(Eigen::Vector3f(0.55f, 0.57f, 0.60f)));
  EXPECT_TRUE(v.parts[1].part.color.isApprox(Eigen::Vector3f(0.93f, 0.45f, 0.12f)));
}

TEST(RobotVisuals, PlacedPartsSitAtTheirLinksWorldPoses) {
  const auto spec = scene::load_scene("scrape-arm");
  const robot::RobotModel model = robot::load_urdf(spec.robot->urdf);
  const RobotVisuals v = robot_visuals(model);
  std::vector<Eigen::Isometry3d> poses(model.links.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = Eigen::Translation3d(0.1 * static_cast<double>(i), 0.0, 1.0) *
               Eigen::AngleAxisd(0.2 * static_cast<double>(i), Eigen::Vector3d::UnitZ());
  }
  std::vector<PlacedPart> placed;
  place_parts(v, poses, placed);
  ASSERT_EQ(placed.size(), v.parts.size());
  for (std::size_t k = 0; k < placed.size(); ++k) {
    EXPECT_EQ(placed[k].part, &v.parts[k].part);
    EXPECT_TRUE(placed[k].pose.isApprox(poses[static_cast<std::size_t>(v.parts[k].link)] * v.parts[k].part.pose));
  }
}

TEST(RobotVisuals, TheDefaultViewOfAnArmSceneHasTheWholeArmInTheStudiosNarrowView) {
  world::World w(scene::load_scene("scrape-arm"), 0);
  const auto arm = robot::attach_scene_robot(w);
  const OrbitCamera floating = default_view(w), with_arm = default_view(w, arm.get());
  EXPECT_EQ(with_arm.yaw_deg, floating.yaw_deg);  // the same direction, from farther
  EXPECT_GT(with_arm.distance_m, floating.distance_m);
  const Viewport vp{0, 0, 600, 800};  // the 3D view of a 1280 x 800 window
  const auto inside = [&](const OrbitCamera& cam, const Eigen::Vector3d& p) {
    const auto px = cam.project(vp, p);
    return px && px->x() > 0 && px->x() < vp.width && px->y() > 0 && px->y() < vp.height;
  };
  int cut_off = 0;
  for (const Eigen::Isometry3d& p : arm->link_world_poses()) {
    EXPECT_TRUE(inside(with_arm, p.translation())) << p.translation().transpose();
    cut_off += inside(floating, p.translation()) ? 0 : 1;
  }
  EXPECT_GT(cut_off, 0) << "the gripper's own view leaves part of the arm out";
  EXPECT_TRUE(inside(with_arm, w.gripper().hand_pose().translation()));
}

class MeshVisuals : public ::testing::Test {
 protected:
  MeshVisuals() : dir_(fs::temp_directory_path() / ("tactus_robot_visuals_" + std::to_string(::getpid()))) {
    fs::create_directories(dir_);
  }
  ~MeshVisuals() override { fs::remove_all(dir_); }

  // A unit cube (0 .. 1 on each axis) as OBJ, outward faces; without its top it is not a solid.
  void write_cube(const std::string& name, bool with_top) const {
    std::ofstream f(dir_ / name);
    f << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
         "f 1 4 3\nf 1 3 2\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n";
    if (with_top) f << "f 5 6 7\nf 5 7 8\n";
  }

  robot::RobotModel load(const std::string& visuals) const {
    std::ofstream(dir_ / "mesh_robot.urdf") << "<robot name=\"m\"><material name=\"red\"><color rgba=\"1 0 0 1\"/>"
                                               "</material><link name=\"base\">" << visuals << "</link></robot>\n";
    return robot::load_urdf(dir_ / "mesh_robot.urdf");
  }

  fs::path dir_;
};

TEST_F(MeshVisuals, AClosedMeshIsDrawnAsItsScaledTriangles) {
  write_cube("cube.obj", true);
  const RobotVisuals v = robot_visuals(load(
      "<visual><origin xyz=\"0 0 0.1\"/><geometry><mesh filename=\"cube.obj\" scale=\"2 1 0.5\"/></geometry>"
      "<material name=\"red\"/></visual>"));
  ASSERT_EQ(v.parts.size(), 1u);
  EXPECT_EQ(v.meshes_as_triangles, 1);
  const scene::ObjectPart& p = v.parts[0].part;
  ASSERT_TRUE(p.mesh);
  EXPECT_TRUE(p.mesh_owner);
  const MeshData m = tessellate(p);
  EXPECT_EQ(m.triangle_count(), 12u);
  const Eigen::AlignedBox3d b = bounds(m);
  EXPECT_TRUE(b.min().isApprox(Eigen::Vector3d::Zero(), 1e-6)) << b.min().transpose();
  EXPECT_TRUE(b.max().isApprox(Eigen::Vector3d(2.0, 1.0, 0.5), 1e-6)) << b.max().transpose();
  EXPECT_TRUE(p.pose.translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_TRUE(p.color.isApprox(Eigen::Vector3f(1, 0, 0)));
}

TEST_F(MeshVisuals, AnOpenMeshIsDrawnAsTheBoxOfItsBoundsAndAnUnreadableOneIsLeftOut) {
  write_cube("open.obj", false);
  std::ofstream(dir_ / "empty.stl") << "solid s\nendsolid s\n";  // no triangles
  const RobotVisuals v = robot_visuals(load(
      "<visual><origin xyz=\"0 0 0.1\"/><geometry><mesh filename=\"open.obj\" scale=\"1 3 1\"/></geometry></visual>"
      "<visual><geometry><mesh filename=\"empty.stl\"/></geometry></visual>"));
  EXPECT_EQ(v.meshes_as_boxes, 1);
  EXPECT_EQ(v.meshes_left_out, 1);
  ASSERT_EQ(v.parts.size(), 1u);
  const scene::ObjectPart& p = v.parts[0].part;
  EXPECT_FALSE(p.mesh);
  EXPECT_EQ(p.shape, scene::PartShape::kBox);
  EXPECT_TRUE(p.half_extents_m.isApprox(Eigen::Vector3d(0.5, 1.5, 0.5), 1e-9)) << p.half_extents_m.transpose();
  EXPECT_TRUE(p.pose.translation().isApprox(Eigen::Vector3d(0.5, 1.5, 0.6), 1e-9)) << p.pose.translation().transpose();
  // No material: the model's grey.
  EXPECT_TRUE(p.color.isApprox(robot::Geometry{}.rgba.head<3>()));
}

}  // namespace
}  // namespace tactus::render
