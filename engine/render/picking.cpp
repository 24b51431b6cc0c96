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

namespace {

// Distance along `ray` (world) to `part` placed at `pose`, if it is hit.
std::optional<double> hit_part(const scene::ObjectPart& part, const Eigen::Isometry3d& pose, const Ray& ray,
                               MeshCache& cache) {
  // Bounding sphere test first.
  const Eigen::Vector3d c = pose.translation() - ray.origin;
  const double r = cache.bounding_radius(part);
  const double along = c.dot(ray.direction);
  if (c.squaredNorm() - along * along > r * r) return std::nullopt;
  if (along + r < 0) return std::nullopt;
  const Eigen::Isometry3d inv = pose.inverse();
  const Ray local{inv * ray.origin, inv.linear() * ray.direction};
  return intersect(cache.get(part), local);
}

}  // namespace

std::optional<PickHit> pick(const world::World& world, const Ray& ray, MeshCache& cache, const BodyFilter& filter,
                            const std::vector<PlacedPart>& occluders) {
  std::optional<PickHit> best;
  std::optional<double> nearest;
  bool best_passes = false;
  for (const auto& body : world.bodies()) {
    const Eigen::Isometry3d frame = body->frame_pose();
    for (const auto& part : body->parts) {
      const auto t = hit_part(part, frame * part.pose, ray, cache);
      if (t && (!nearest || *t < *nearest)) {
        nearest = *t;
        best_passes = !filter || filter(*body);
        best = PickHit{body.get(), ray.at(*t), *t};
      }
    }
  }
  for (const PlacedPart& p : occluders) {
    const auto t = hit_part(*p.part, p.pose, ray, cache);
    if (t && (!nearest || *t < *nearest)) {
      nearest = *t;
      best_passes = false;
    }
  }
  if (!best_passes) return std::nullopt;
  return best;
}

bool is_gripper(const world::SimBody& body) {
  return body.kind == world::BodyKind::kPalm || body.kind == world::BodyKind::kJaw;
}

}  // namespace tactus::render
