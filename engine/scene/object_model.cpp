#include "engine/scene/object_model.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/scene/assets.hpp"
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
        for (const auto& q : p.hull_points_m) reach = std::max(reach, std::abs((p.pose.linear() * q).z()));
        break;
    }
    zmax = std::max(zmax, std::abs(p.pose.translation().z()) + reach);
  }
  return 2.0 * zmax;
}

namespace {

constexpr double kMaxSize = 2.0;  // metres: no tool is larger

ObjectPart read_part(const TomlTable& t) {
  ObjectPart part;
  const std::string shape = t.choice_or("shape", {"box", "cylinder", "cone", "sphere", "capsule", "hull"}, "");
  if (shape.empty()) t.fail("shape", "missing; choose one of \"box\", \"cylinder\", \"cone\", \"sphere\", \"capsule\", \"hull\"");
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
  return part;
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
  for (const auto& t : root.tables("part")) model.parts.push_back(read_part(t));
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
