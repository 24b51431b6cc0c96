#pragma once
// Exact ray intersection with the convex primitive parts objects are made of. The tactile model
// casts thousands of parallel rays per frame through the foam, so these are closed-form tests in
// the part's own frame rather than Bullet's general convex casts.
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <vector>

#include "engine/scene/object_model.hpp"

namespace tactus::sensors {

// A part prepared for ray casting: its shape parameters, its pose in the body frame and, for
// hulls, the outward face planes (n . p + d <= 0 inside).
struct RayPart {
  scene::PartShape shape = scene::PartShape::kBox;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double half_length = 0.0;
  std::vector<Eigen::Vector4d> planes;
  Eigen::Isometry3d pose_in_body = Eigen::Isometry3d::Identity();
  double bounding_radius = 0.0;  // of the part about its own origin
  // A mesh part's original triangles (its convex pieces are collision only and cast no rays).
  std::shared_ptr<const scene::MeshSurface> mesh;
};

std::vector<RayPart> make_ray_parts(const std::vector<scene::ObjectPart>& parts);

// Intersects the line o + t d (part frame, |d| = 1) with the part. Returns true and the entry and
// exit parameters (t_in <= t_out; t_in < 0 when o lies inside) when the line meets the part.
// `t_max`: a caller that needs the chord only up to there (the foam's depth) lets a mesh part skip
// its triangles beyond it; the mesh's t_out is then +inf when the chord runs past t_max, and a
// chord that starts after t_max is not reported (MeshSurface::chord_until).
bool intersect_line(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t_in,
                    double& t_out, double t_max = std::numeric_limits<double>::infinity());

}  // namespace tactus::sensors
