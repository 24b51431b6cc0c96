#include "engine/scene/object_model.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/scene/assets.hpp"
#include "engine/scene/mesh_decomposition.hpp"
#include "engine/scene/mesh_surface.hpp"
#include "engine/scene/toml_reader.hpp"

namespace tactus::scene {

Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rpy_deg) {
  return (Eigen::AngleAxisd(deg_to_rad(rpy_deg.z()), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(deg_to_rad(rpy_deg.y()), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(deg_to_rad(rpy_deg.x()), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double ObjectModel::mass_kg() const {
  double m = 0;
  for (const auto& p : parts) m += p.mass_kg;
  return m;
}

double ObjectModel::thickness_z_m() const { return parts_thickness_z_m(parts); }

double parts_thickness_z_m(const std::vector<ObjectPart>& parts) {
  double zmax = 0;
  for (const auto& p : parts) {
    double reach = 0;
    switch (p.shape) {
      case PartShape::kBox:
        reach = (p.pose.linear().cwiseAbs() * p.half_extents_m).z();
        break;
      case PartShape::kCylinder:
      case PartShape::kCapsule:
        reach = p.radius_m + std::abs(p.pose.linear()(2, 0)) * 0.5 * p.length_m;
        break;
      case PartShape::kSphere:
        reach = p.radius_m;
        break;
      case PartShape::kHull:
        // Exact: the hull's farthest point (a hull's points need not be centred on its origin).
        for (const auto& q : p.hull_points_m) zmax = std::max(zmax, std::abs((p.pose * q).z()));
        continue;
    }
    zmax = std::max(zmax, std::abs(p.pose.translation().z()) + reach);
  }
  return 2.0 * zmax;
}

namespace {

constexpr double kMaxSize = 2.0;  // metres: no tool is larger

// A mesh part becomes one hull part per convex piece of its collision (HACD's, cached beside the
// mesh, or the groups of collision_file); the first piece also carries the triangles.
void read_mesh_part(const TomlTable& t, const std::filesystem::path& object_dir, std::vector<ObjectPart>& out) {
  t.allow_only({"shape", "file", "scale", "mass_kg", "density_kg_m3", "center_m", "rpy_deg", "color", "collision_file",
                "hacd_min_hulls", "hacd_concavity", "hacd_max_triangles"});
  const std::filesystem::path mesh_path = object_dir / t.string("file");
  const double scale = t.number_or("scale", 1.0, 1e-6, 1e3);
  if (t.has("mass_kg") == t.has("density_kg_m3")) t.fail_here("a mesh part needs exactly one of mass_kg and density_kg_m3");
  HacdParams hacd;
  hacd.min_hulls = static_cast<int>(t.integer_or("hacd_min_hulls", hacd.min_hulls, 1, 64));
  hacd.concavity = t.number_or("hacd_concavity", hacd.concavity, 1e-3, 1e4);
  hacd.max_triangles = static_cast<int>(t.integer_or("hacd_max_triangles", hacd.max_triangles, 100, 20000));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = t.vec3_or("center_m", Eigen::Vector3d::Zero(), -kMaxSize, kMaxSize);
  pose.linear() = rotation_from_rpy_deg(t.vec3_or("rpy_deg", Eigen::Vector3d::Zero(), -360, 360));
  const Eigen::Vector3f color = t.vec3_or("color", Eigen::Vector3d(0.7, 0.7, 0.7), 0.0, 1.0).cast<float>();

  TriangleMesh mesh;
  std::string bytes;
  try {
    mesh = read_mesh_file(mesh_path);
    bytes = io::read_file(mesh_path);
    check_and_orient_solid(mesh, mesh_path.string());
  } catch (const InputError& e) {
    t.fail("file", e.what());
  }
  Eigen::AlignedBox3d box;
  for (auto& v : mesh.vertices) box.extend(v * scale);
  if (box.sizes().maxCoeff() > kMaxSize) {
    t.fail("scale", "the mesh is " + std::to_string(box.sizes().maxCoeff()) + " m across at scale " + std::to_string(scale) +
                        "; at most 2 m (coordinates are metres: a mesh in millimetres needs scale = 0.001)");
  }

  TriangleMesh scaled = mesh;
  for (auto& v : scaled.vertices) v *= scale;
  const MassProperties mp = mass_properties(scaled);
  double mass = 0;
  if (t.has("mass_kg")) {
    mass = t.number("mass_kg", 1e-4, 50.0);
  } else {
    mass = t.number("density_kg_m3", 1.0, 1e5) * mp.volume_m3;
    if (mass < 1e-4 || mass > 50.0) {
      t.fail("density_kg_m3", "gives " + std::to_string(mass) + " kg for the mesh's " + std::to_string(mp.volume_m3 * 1e6) +
                                  " cm^3; an object's part weighs 0.0001 .. 50 kg");
    }
  }
  auto info = std::make_shared<MeshPartInfo>();
  info->file = mesh_path;
  ConvexPieces pieces;
  if (t.has("collision_file")) {
    const std::filesystem::path parts_path = object_dir / t.string("collision_file");
    try {
      pieces.clear();
      for (const auto& g : read_mesh_file_groups(parts_path)) pieces.push_back(g.vertices);
    } catch (const InputError& e) {
      t.fail("collision_file", e.what());
    }
  } else {
    CachedDecomposition d = cached_decomposition(mesh_path, bytes, mesh, hacd);
    pieces = std::move(d.pieces);
    info->decomposed_now = !d.from_cache;
    info->cache_file = d.cache_file;
  }
  mesh = std::move(scaled);
  for (auto& h : pieces) {
    for (auto& q : h) q *= scale;
  }
  info->volume_m3 = mp.volume_m3;
  info->mass_kg = mass;
  info->com_m = pose * mp.center_of_mass;
  info->inertia_kg_m2 = pose.linear() * (mass / mp.volume_m3 * mp.inertia_about_com) * pose.linear().transpose();
  info->pieces = static_cast<int>(pieces.size());

  // Each piece sits at its hull's centroid, so the compound's centre of mass (Bullet takes each
  // child's origin) is the volume-weighted mean of the pieces'.
  std::vector<MassProperties> hull_mp;
  double hull_volume = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    hull_mp.push_back(hull_mass_properties(pieces[k]));
    if (hull_mp.back().volume_m3 <= 0) {
      t.fail("collision_file", "convex piece " + std::to_string(k + 1) + " is flat (no volume); each group must span a solid");
    }
    hull_volume += hull_mp.back().volume_m3;
  }
  const std::size_t first = out.size();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    ObjectPart part;
    part.shape = PartShape::kHull;
    const Eigen::Vector3d c = hull_mp[k].center_of_mass;
    for (const auto& q : pieces[k]) part.hull_points_m.push_back(q - c);
    part.pose = pose * Eigen::Translation3d(c);
    part.mass_kg = mass * hull_mp[k].volume_m3 / hull_volume;
    part.color = color;
    part.mesh = info;
    out.push_back(std::move(part));
  }
  // The triangles about their own box centre: the tactile model culls a part by a sphere about
  // its origin, and the owner piece's origin (its hull's centroid) may lie near one end.
  Eigen::AlignedBox3d mesh_box;
  for (const auto& v : mesh.vertices) mesh_box.extend(v);
  const Eigen::Vector3d centre = mesh_box.center();
  for (auto& v : mesh.vertices) v -= centre;
  info->surface_offset_m = centre - hull_mp[0].center_of_mass;
  // The owner piece's frame is the mesh's, moved to its hull's centroid (part.pose above).
  info->com_in_owner_m = mp.center_of_mass - hull_mp[0].center_of_mass;
  info->inertia_in_owner_kg_m2 = mass / mp.volume_m3 * mp.inertia_about_com;
  info->surface = std::make_shared<const MeshSurface>(std::move(mesh));
  out[first].mesh_owner = true;
}

void read_part(const TomlTable& t, const std::filesystem::path& object_dir, std::vector<ObjectPart>& out) {
  ObjectPart part;
  const std::string shape = t.choice_or("shape", {"box", "cylinder", "cone", "sphere", "capsule", "hull", "mesh"}, "");
  if (shape.empty()) t.fail("shape", "missing; choose one of \"box\", \"cylinder\", \"cone\", \"sphere\", \"capsule\", \"hull\", \"mesh\"");
  if (shape == "mesh") {
    read_mesh_part(t, object_dir, out);
    return;
  }
  std::vector<std::string> allowed = {"shape", "center_m", "rpy_deg", "mass_kg", "color"};
  if (shape == "box") {
    part.shape = PartShape::kBox;
    part.half_extents_m = 0.5 * Eigen::Vector3d(t.numbers("size_m", 3, 1e-4, kMaxSize));
    allowed.push_back("size_m");
  } else if (shape == "cylinder" || shape == "capsule") {
    part.shape = shape == "cylinder" ? PartShape::kCylinder : PartShape::kCapsule;
    part.radius_m = t.number("radius_m", 1e-4, kMaxSize);
    part.length_m = t.number("length_m", shape == "capsule" ? 0.0 : 1e-4, kMaxSize);
    allowed.insert(allowed.end(), {"radius_m", "length_m"});
  } else if (shape == "cone") {
    // A truncated cone along x (a tapered handle), stored as the hull of two 24-gons.
    part.shape = PartShape::kHull;
    const double r0 = t.number("radius0_m", 1e-4, kMaxSize);
    const double r1 = t.number("radius1_m", 1e-4, kMaxSize);
    const double half = 0.5 * t.number("length_m", 1e-4, kMaxSize);
    constexpr int kSides = 24;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * kPi * k / kSides;
      part.hull_points_m.emplace_back(-half, r0 * std::cos(a), r0 * std::sin(a));
      part.hull_points_m.emplace_back(half, r1 * std::cos(a), r1 * std::sin(a));
    }
    allowed.insert(allowed.end(), {"radius0_m", "radius1_m", "length_m"});
  } else if (shape == "sphere") {
    part.shape = PartShape::kSphere;
    part.radius_m = t.number("radius_m", 1e-4, kMaxSize);
    allowed.push_back("radius_m");
  } else {
    part.shape = PartShape::kHull;
    part.hull_points_m = t.points("points_m", -kMaxSize, kMaxSize);
    if (part.hull_points_m.size() < 4) t.fail("points_m", "a hull needs at least 4 points");
    allowed.push_back("points_m");
  }
  t.allow_only(allowed);
  part.pose.translation() = t.vec3_or("center_m", Eigen::Vector3d::Zero(), -kMaxSize, kMaxSize);
  part.pose.linear() = rotation_from_rpy_deg(t.vec3_or("rpy_deg", Eigen::Vector3d::Zero(), -360, 360));
  part.mass_kg = t.number("mass_kg", 1e-4, 50.0);
  part.color = t.vec3_or("color", Eigen::Vector3d(0.7, 0.7, 0.7), 0.0, 1.0).cast<float>();
  out.push_back(std::move(part));
}

}  // namespace

ObjectModel load_object_file(const std::filesystem::path& path) {
  const std::string text = io::read_file(path);
  TomlDocument doc(text, path.string());
  const TomlTable root = doc.root();
  root.allow_only({"name", "description", "friction", "symmetry_deg", "part", "grasp"});
  ObjectModel model;
  model.file = path.string();
  model.name = root.string_or("name", path.stem().string());
  model.description = root.string_or("description", "");
  model.friction = root.number_or("friction", 0.8, 0.0, 5.0);
  model.symmetry_deg = root.number_or("symmetry_deg", 0.0, 0.0, 360.0);
  for (const auto& t : root.tables("part")) read_part(t, path.parent_path(), model.parts);
  if (model.parts.empty()) root.fail_here("an object needs at least one [[part]]");
  if (auto g = root.table("grasp")) {
    g->allow_only({"grip_point_m", "offset_cm", "angle_deg"});
    model.grasp.grip_point_m = g->vec2_or("grip_point_m", Eigen::Vector2d::Zero(), -kMaxSize, kMaxSize);
    model.grasp.offset_cm = g->number_or("offset_cm", 2.0, 0.0, 8.0);
    if (g->has("angle_deg")) {
      const Eigen::VectorXd a = g->numbers("angle_deg", 2, -360, 360);
      if (a[0] > a[1]) g->fail("angle_deg", "expected [min, max] with min <= max");
      model.grasp.angle_min_deg = a[0];
      model.grasp.angle_max_deg = a[1];
    }
  }
  return model;
}

ObjectModel load_object(const std::string& name_or_path) {
  return load_object_file(resolve_asset("objects", name_or_path, "object"));
}

std::vector<std::string> object_names() { return asset_names("objects"); }

}  // namespace tactus::scene
