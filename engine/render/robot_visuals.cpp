#include "engine/render/robot_visuals.hpp"

#include <memory>
#include <numbers>

#include "algorithms/common/error.hpp"
#include "engine/scene/mesh_surface.hpp"

namespace tactus::render {

namespace {

// A mesh visual: its file's triangles when they bound a solid (the renderer's flat-shaded, culled
// mesh path needs outward faces), else the box of its bounds. False when the file cannot be read.
bool mesh_part(const robot::Geometry& g, scene::ObjectPart& part, RobotVisuals& counts) {
  scene::TriangleMesh mesh;
  try {
    mesh = scene::read_mesh_file(g.mesh_file);
  } catch (const InputError&) {
    return false;
  }
  for (auto& v : mesh.vertices) v = v.cwiseProduct(g.mesh_scale);
  try {
    scene::check_and_orient_solid(mesh, g.mesh_file);
    auto info = std::make_shared<scene::MeshPartInfo>();
    info->file = g.mesh_file;
    info->surface = std::make_shared<const scene::MeshSurface>(std::move(mesh));
    part.mesh = std::move(info);
    part.mesh_owner = true;
    ++counts.meshes_as_triangles;
  } catch (const InputError&) {
    Eigen::AlignedBox3d box;
    for (const auto& v : mesh.vertices) box.extend(v);
    part.shape = scene::PartShape::kBox;
    part.half_extents_m = (0.5 * box.sizes()).cwiseMax(1e-4);  // a flat mesh still shows
    part.pose = part.pose * Eigen::Translation3d(box.center());
    ++counts.meshes_as_boxes;
  }
  return true;
}

}  // namespace

RobotVisuals robot_visuals(const robot::RobotModel& model) {
  RobotVisuals out;
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    for (const robot::Geometry& g : model.links[l].visuals) {
      LinkPart lp;
      lp.link = static_cast<int>(l);
      scene::ObjectPart& p = lp.part;
      p.pose = g.origin;
      p.color = g.rgba.head<3>();
      switch (g.type) {
        case robot::GeometryType::kBox:
          p.shape = scene::PartShape::kBox;
          p.half_extents_m = 0.5 * g.box_size_m;
          break;
        case robot::GeometryType::kCylinder:
          // A URDF cylinder's axis is its z; a Tactus part's is its x.
          p.shape = scene::PartShape::kCylinder;
          p.radius_m = g.radius_m;
          p.length_m = g.length_m;
          p.pose.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
          break;
        case robot::GeometryType::kSphere:
          p.shape = scene::PartShape::kSphere;
          p.radius_m = g.radius_m;
          break;
        case robot::GeometryType::kMesh:
          if (!mesh_part(g, p, out)) {
            ++out.meshes_left_out;
            continue;
          }
          break;
      }
      out.parts.push_back(std::move(lp));
    }
  }
  return out;
}

void place_parts(const RobotVisuals& visuals, const std::vector<Eigen::Isometry3d>& link_poses,
                 std::vector<PlacedPart>& out) {
  out.clear();
  for (const LinkPart& lp : visuals.parts) {
    if (lp.link < 0 || static_cast<std::size_t>(lp.link) >= link_poses.size()) continue;
    out.push_back({&lp.part, link_poses[static_cast<std::size_t>(lp.link)] * lp.part.pose});
  }
}

const RobotVisuals& RobotVisualsCache::get(const robot::RobotModel& model) {
  auto it = by_file_.find(model.source);
  if (it == by_file_.end()) it = by_file_.emplace(model.source, robot_visuals(model)).first;
  return it->second;
}

const std::vector<PlacedPart>& RobotVisualsCache::place(const robot::ArmSim& arm) {
  place_parts(get(arm.model()), arm.link_world_poses(), placed_);
  return placed_;
}

}  // namespace tactus::render
