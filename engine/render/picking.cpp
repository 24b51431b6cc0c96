#include "engine/render/picking.hpp"

namespace tactus::render {

MeshCache::Entry& MeshCache::entry(const scene::ObjectPart& part) {
  const std::string key = geometry_key(part);
  auto it = meshes_.find(key);
  if (it == meshes_.end()) {
    Entry e;
    e.mesh = tessellate(part, options_);
    for (const auto& p : e.mesh.positions) e.radius = std::max(e.radius, static_cast<double>(p.norm()));
    it = meshes_.emplace(key, std::move(e)).first;
  }
  return it->second;
}

const MeshData& MeshCache::get(const scene::ObjectPart& part) { return entry(part).mesh; }

double MeshCache::bounding_radius(const scene::ObjectPart& part) { return entry(part).radius; }

std::optional<PickHit> pick(const world::World& world, const Ray& ray, MeshCache& cache, const BodyFilter& filter) {
  std::optional<PickHit> best;
  std::optional<double> nearest;
  bool best_passes = false;
  for (const auto& body : world.bodies()) {
    const Eigen::Isometry3d frame = body->frame_pose();
    for (const auto& part : body->parts) {
      const Eigen::Isometry3d pose = frame * part.pose;
      // Bounding sphere test first.
      const Eigen::Vector3d c = pose.translation() - ray.origin;
      const double r = cache.bounding_radius(part);
      const double along = c.dot(ray.direction);
      if (c.squaredNorm() - along * along > r * r) continue;
      if (along + r < 0) continue;
      const Eigen::Isometry3d inv = pose.inverse();
      const Ray local{inv * ray.origin, inv.linear() * ray.direction};
      const auto t = intersect(cache.get(part), local);
      if (t && (!nearest || *t < *nearest)) {
        nearest = *t;
        best_passes = !filter || filter(*body);
        best = PickHit{body.get(), ray.at(*t), *t};
      }
    }
  }
  if (!best_passes) return std::nullopt;
  return best;
}

bool is_gripper(const world::SimBody& body) {
  return body.kind == world::BodyKind::kPalm || body.kind == world::BodyKind::kJaw;
}

}  // namespace tactus::render
