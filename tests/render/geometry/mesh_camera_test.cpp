// The renderer's GL-free parts: tessellation of parts, ray picking and the orbit camera.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/render/camera.hpp"
#include "engine/render/colormap.hpp"
#include "engine/render/default_view.hpp"
#include "engine/render/mesh.hpp"
#include "engine/render/picking.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {
namespace {

scene::ObjectPart box(double hx, double hy, double hz) {
  scene::ObjectPart p;
  p.shape = scene::PartShape::kBox;
  p.half_extents_m = {hx, hy, hz};
  return p;
}

// Every triangle of a convex mesh around the origin faces away from it, and its stored vertex
// normals agree with the winding.
void expect_outward(const MeshData& m) {
  ASSERT_GT(m.triangle_count(), 0u);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3d a = m.positions[m.indices[t]].cast<double>();
    const Eigen::Vector3d b = m.positions[m.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = m.positions[m.indices[t + 2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;  // degenerate (sphere poles)
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    EXPECT_GT(n.dot(centre), 0.0) << "triangle " << t / 3 << " faces inwards";
    EXPECT_GT(n.dot(m.normals[m.indices[t]].cast<double>()), 0.0) << "normal disagrees with winding";
  }
}

Eigen::Vector3f extent(const MeshData& m) {
  Eigen::Vector3f e = Eigen::Vector3f::Zero();
  for (const auto& p : m.positions) e = e.cwiseMax(p.cwiseAbs());
  return e;
}

TEST(Mesh, BoxHasTwelveOutwardTrianglesAtItsHalfExtents) {
  const MeshData m = tessellate(box(0.1, 0.2, 0.3));
  EXPECT_EQ(m.triangle_count(), 12u);
  expect_outward(m);
  EXPECT_TRUE(extent(m).isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.3f)));
}

TEST(Mesh, CylinderSphereCapsuleAreClosedAndOutward) {
  scene::ObjectPart cyl;
  cyl.shape = scene::PartShape::kCylinder;
  cyl.radius_m = 0.02;
  cyl.length_m = 0.1;
  const MeshData c = tessellate(cyl, {16, 8});
  expect_outward(c);
  EXPECT_NEAR(extent(c).x(), 0.05f, 1e-6f);  // the axis is the part's x
  EXPECT_NEAR(extent(c).y(), 0.02f, 1e-6f);

  scene::ObjectPart sph;
  sph.shape = scene::PartShape::kSphere;
  sph.radius_m = 0.03;
  const MeshData s = tessellate(sph, {16, 8});
  expect_outward(s);
  for (const auto& p : s.positions) EXPECT_NEAR(p.norm(), 0.03f, 1e-6f);

  scene::ObjectPart cap;
  cap.shape = scene::PartShape::kCapsule;
  cap.radius_m = 0.01;
  cap.length_m = 0.08;  // between the cap centres
  const MeshData k = tessellate(cap, {16, 8});
  expect_outward(k);
  EXPECT_NEAR(extent(k).x(), 0.05f, 1e-6f);
}

TEST(Mesh, HullOfAWedgeHasItsFiveFaces) {
  // The ramp's wedge: 6 points, 2 triangles + 3 quads = 8 triangles.
  const std::vector<Eigen::Vector3d> pts = {{0, -1, 0}, {0, 1, 0}, {2, -1, 0}, {2, 1, 0}, {2, -1, 1}, {2, 1, 1}};
  MeshData m = convex_hull_mesh(pts);
  EXPECT_EQ(m.triangle_count(), 8u);
  // Orientation relative to the wedge's own centroid.
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const auto& p : pts) c += p.cast<float>();
  c /= 6.0f;
  for (auto& p : m.positions) p -= c;
  expect_outward(m);
}

TEST(Mesh, GeometryKeyIgnoresPoseAndColour) {
  scene::ObjectPart a = box(0.1, 0.1, 0.1), b = a, c = box(0.1, 0.1, 0.2);
  b.pose.translation() = Eigen::Vector3d(1, 2, 3);
  b.color = Eigen::Vector3f(1, 0, 0);
  EXPECT_EQ(geometry_key(a), geometry_key(b));
  EXPECT_NE(geometry_key(a), geometry_key(c));
}

TEST(Mesh, RayHitsTheNearFaceOfABox) {
  const MeshData m = tessellate(box(0.1, 0.1, 0.1));
  const auto t = intersect(m, Ray{{-1.0, 0.02, 0.03}, {1.0, 0.0, 0.0}});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 0.9, 1e-6);  // mesh vertices are floats
  EXPECT_FALSE(intersect(m, Ray{{-1.0, 0.5, 0.0}, {1.0, 0.0, 0.0}}).has_value());
  EXPECT_FALSE(intersect(m, Ray{{-1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}}).has_value());  // behind
}

TEST(Camera, RayThroughTheProjectionOfAPointPassesThroughIt) {
  OrbitCamera cam;
  cam.target = {0.1, -0.2, 0.9};
  cam.yaw_deg = 37;
  cam.pitch_deg = 25;
  cam.distance_m = 1.3;
  const Viewport vp{300, 0, 600, 800};
  const Eigen::Vector3d p(0.05, 0.1, 0.8);
  const auto px = cam.project(vp, p);
  ASSERT_TRUE(px.has_value());
  EXPECT_TRUE(vp.contains(px->x(), px->y()));
  const Ray r = cam.ray(vp, px->x(), px->y());
  const Eigen::Vector3d to_p = p - r.origin;
  EXPECT_LT((to_p - to_p.dot(r.direction) * r.direction).norm(), 1e-9);
  // The target is in the middle of the viewport.
  const auto mid = cam.project(vp, cam.target);
  EXPECT_NEAR(mid->x(), 600.0, 1e-9);
  EXPECT_NEAR(mid->y(), 400.0, 1e-9);
}

TEST(Camera, BasisIsOrthonormalAndUpPointsUp) {
  OrbitCamera cam;
  cam.pitch_deg = 30;
  EXPECT_NEAR(cam.forward().norm(), 1.0, 1e-12);
  EXPECT_NEAR(cam.forward().dot(cam.right()), 0.0, 1e-12);
  EXPECT_NEAR(cam.forward().dot(cam.up()), 0.0, 1e-12);
  EXPECT_GT(cam.up().z(), 0.0);
  EXPECT_LT(cam.forward().z(), 0.0);  // looking down
  EXPECT_NEAR((cam.eye() - cam.target).norm(), cam.distance_m, 1e-12);
}

TEST(Camera, OrbitPanZoom) {
  OrbitCamera cam;
  const Viewport vp{0, 0, 800, 600};
  const double yaw = cam.yaw_deg, pitch = cam.pitch_deg, dist = cam.distance_m;
  cam.orbit(10, -10);
  EXPECT_NEAR(cam.yaw_deg, yaw + 3.0, 1e-12);
  EXPECT_NEAR(cam.pitch_deg, pitch - 3.0, 1e-12);
  cam.orbit(0, 1e6);
  EXPECT_LE(cam.pitch_deg, 89.0);  // never over the top
  const Eigen::Vector3d t0 = cam.target;
  cam.pan(vp, 100, 0);  // mouse right: the scene follows, the target moves left
  EXPECT_NEAR((cam.target - t0).norm(), 100 * cam.metres_per_pixel(vp, cam.distance_m), 1e-12);
  EXPECT_LT((cam.target - t0).dot(cam.right()), 0.0);
  cam.zoom(1);
  EXPECT_LT(cam.distance_m, dist);
}

TEST(Picking, FindsTheGripperFromTheDefaultViewAndNotThroughTheTable) {
  world::World w(scene::load_scene("scrape"), 0);
  const OrbitCamera cam = default_view(w);
  const Viewport vp{0, 0, 600, 800};
  MeshCache cache;
  const Eigen::Vector3d palm = w.gripper().palm().frame_pose().translation();
  const auto px = cam.project(vp, palm);
  ASSERT_TRUE(px.has_value());
  const auto hit = pick(w, cam.ray(vp, px->x(), px->y()), cache, is_gripper);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->body->name, "palm");
  EXPECT_LT((hit->point - palm).norm(), 0.15);
  // A ray at the table far from the gripper hits the table: no gripper there.
  const auto t = cam.project(vp, Eigen::Vector3d(0.3, -0.2, w.spec().table.height_m));
  ASSERT_TRUE(t.has_value());
  EXPECT_FALSE(pick(w, cam.ray(vp, t->x(), t->y()), cache, is_gripper).has_value());
  const auto any = pick(w, cam.ray(vp, t->x(), t->y()), cache);
  ASSERT_TRUE(any.has_value());
  EXPECT_EQ(any->body->name, "table");
}

TEST(Colormap, RunsFromDarkToBrightAndClamps) {
  const Eigen::Vector3f lo = colormap(0, 10), hi = colormap(10, 10), mid = colormap(5, 10);
  EXPECT_LT(lo.sum(), mid.sum());
  EXPECT_LT(mid.sum(), hi.sum());
  EXPECT_TRUE(colormap(-3, 10).isApprox(lo));
  EXPECT_TRUE(colormap(30, 10).isApprox(hi));
  EXPECT_TRUE(colormap(1, 0).isApprox(lo));  // no scale: bottom colour, not NaN
}

}  // namespace
}  // namespace tactus::render
