#pragma once
// Which body is under the mouse: rays against the tessellated parts of the world's bodies (the
// same triangles the renderer draws). No OpenGL; the studio's viewport controller and the tests
// use it directly.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/render/mesh.hpp"
#include "engine/render/robot_visuals.hpp"
#include "engine/world/world.hpp"

namespace tactus::render {

// Tessellations by geometry key, each built once.
class MeshCache {
 public:
  explicit MeshCache(TessellationOptions options = {}) : options_(options) {}
  const MeshData& get(const scene::ObjectPart& part);
  [[nodiscard]] double bounding_radius(const scene::ObjectPart& part);  // of the mesh about its origin
  [[nodiscard]] std::size_t size() const { return meshes_.size(); }

 private:
  struct Entry {
    MeshData mesh;
    double radius = 0.0;
  };
  Entry& entry(const scene::ObjectPart& part);
  TessellationOptions options_;
  std::unordered_map<std::string, Entry> meshes_;
};

struct PickHit {
  const world::SimBody* body = nullptr;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world
  double distance_m = 0.0;                          // along the ray
};

using BodyFilter = std::function<bool(const world::SimBody&)>;

// Nearest hit of `ray` (world frame) on the bodies that pass `filter` (all bodies if empty).
// Bodies that fail the filter still occlude: a hidden gripper behind the table is not picked; so do
// `occluders` (an arm's placed visuals), which are never picked themselves.
std::optional<PickHit> pick(const world::World& world, const Ray& ray, MeshCache& cache,
                            const BodyFilter& filter = {}, const std::vector<PlacedPart>& occluders = {});

// The palm and the jaws.
bool is_gripper(const world::SimBody& body);

}  // namespace tactus::render
