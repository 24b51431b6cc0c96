// Closed-form ray intersections against hand-computed chords.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sensors/ray_cast.hpp"

namespace tactus::sensors {
namespace {

RayPart part_of(const scene::ObjectPart& p) { return make_ray_parts({p}).front(); }

TEST(RayCast, BoxChord) {
  scene::ObjectPart b;
  b.shape = scene::PartShape::kBox;
  b.half_extents_m = {0.1, 0.2, 0.3};
  double t0, t1;
  ASSERT_TRUE(intersect_line(part_of(b), {0.05, 0.0, -1.0}, {0, 0, 1}, t0, t1));
  EXPECT_NEAR(t0, 0.7, 1e-12);
  EXPECT_NEAR(t1, 1.3, 1e-12);
  EXPECT_FALSE(intersect_line(part_of(b), {0.15, 0.0, -1.0}, {0, 0, 1}, t0, t1));
}

TEST(RayCast, CylinderAcrossItsAxis) {
  scene::ObjectPart c;
  c.shape = scene::PartShape::kCylinder;
  c.radius_m = 0.02;
  c.length_m = 0.1;
  double t0, t1;
  // A ray along z at y = 0.01 crosses the circle with half chord sqrt(0.02^2 - 0.01^2).
  ASSERT_TRUE(intersect_line(part_of(c), {0.0, 0.01, -1.0}, {0, 0, 1}, t0, t1));
  const double half = std::sqrt(0.02 * 0.02 - 0.01 * 0.01);
  EXPECT_NEAR(t0, 1.0 - half, 1e-12);
  EXPECT_NEAR(t1, 1.0 + half, 1e-12);
  EXPECT_FALSE(intersect_line(part_of(c), {0.06, 0.0, -1.0}, {0, 0, 1}, t0, t1));  // past the end
}

TEST(RayCast, SphereAndCapsule) {
  scene::ObjectPart s;
  s.shape = scene::PartShape::kSphere;
  s.radius_m = 0.5;
  double t0, t1;
  ASSERT_TRUE(intersect_line(part_of(s), {0, 0, -2}, {0, 0, 1}, t0, t1));
  EXPECT_NEAR(t0, 1.5, 1e-12);
  EXPECT_NEAR(t1, 2.5, 1e-12);
  scene::ObjectPart cap;
  cap.shape = scene::PartShape::kCapsule;
  cap.radius_m = 0.1;
  cap.length_m = 0.4;
  // Along the axis: from one cap's tip to the other's, 0.4 + 2 * 0.1 long.
  ASSERT_TRUE(intersect_line(part_of(cap), {-1, 0, 0}, {1, 0, 0}, t0, t1));
  EXPECT_NEAR(t1 - t0, 0.6, 1e-12);
  // Through a cap off the cylinder part.
  ASSERT_TRUE(intersect_line(part_of(cap), {0.25, 0, -1}, {0, 0, 1}, t0, t1));
  EXPECT_NEAR(t1 - t0, 2 * std::sqrt(0.01 - 0.0025), 1e-12);
}

TEST(RayCast, HullMatchesTheBoxItSpans) {
  scene::ObjectPart h;
  h.shape = scene::PartShape::kHull;
  for (double x : {-0.1, 0.1})
    for (double y : {-0.2, 0.2})
      for (double z : {-0.3, 0.3}) h.hull_points_m.emplace_back(x, y, z);
  double t0, t1;
  ASSERT_TRUE(intersect_line(part_of(h), {0.05, 0.0, -1.0}, {0, 0, 1}, t0, t1));
  EXPECT_NEAR(t0, 0.7, 1e-9);
  EXPECT_NEAR(t1, 1.3, 1e-9);
  EXPECT_FALSE(intersect_line(part_of(h), {0.0, 0.25, -1.0}, {0, 0, 1}, t0, t1));
}

}  // namespace
}  // namespace tactus::sensors
