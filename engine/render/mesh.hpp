#pragma once
// Triangle meshes tessellated from the primitive parts of a body (box, cylinder, sphere, capsule,
// convex hull), in the part's own frame. Plain CPU data: the renderer uploads it once per distinct
// geometry, and picking intersects rays with the very triangles that are drawn. No OpenGL here.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/object_model.hpp"

namespace tactus::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // one per position (flat faces duplicate their vertices)
  std::vector<std::uint32_t> indices;    // triangles, counter-clockwise seen from outside

  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
  void append(const MeshData& other);
};

struct TessellationOptions {
  int segments = 32;  // around a cylinder, capsule or sphere
  int rings = 16;     // sphere latitude bands (a capsule's cap gets rings / 2)
};

MeshData tessellate(const scene::ObjectPart& part, const TessellationOptions& options = {});

// A key that is equal for two parts exactly when their tessellations are (shape and dimensions;
// not pose, mass or colour), so meshes can be shared between parts and bodies.
std::string geometry_key(const scene::ObjectPart& part);

// Convex hull of points as outward-facing flat triangles; fewer than 4 non-coplanar points give
// an empty mesh.
MeshData convex_hull_mesh(const std::vector<Eigen::Vector3d>& points);

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit length
  [[nodiscard]] Eigen::Vector3d at(double t) const { return origin + t * direction; }
};

// Smallest t >= 0 at which `ray` (given in the mesh's frame) hits a triangle of `mesh`.
std::optional<double> intersect(const MeshData& mesh, const Ray& ray);

}  // namespace tactus::render
