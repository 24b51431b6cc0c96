#pragma once
// A tool or probe as a compound of convex primitive parts, read from assets/objects/NAME.toml.
// The same parts give Bullet's collision shape, the rendered mesh and the tactile ray casts.
//
// Object frame ("in-hand reference frame"): x along the handle axis, origin at the documented
// point on that axis (where the handle meets the head, shaft or blade); when the object is held,
// the pads press along the object's z axis.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace tactus::scene {

enum class PartShape { kBox, kCylinder, kSphere, kCapsule, kHull };

struct ObjectPart {
  PartShape shape = PartShape::kBox;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  // box
  double radius_m = 0.0;   // cylinder, capsule, sphere
  double length_m = 0.0;   // cylinder: full length along the part's x; capsule: between cap centres
  std::vector<Eigen::Vector3d> hull_points_m;                // hull (convex hull of these points)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();    // part frame in the object frame
  double mass_kg = 0.0;
  Eigen::Vector3f color{0.7f, 0.7f, 0.7f};
};

// Where random in-hand poses of grasp datasets are drawn (documented defaults keep the handle
// between the pads).
struct GraspRange {
  Eigen::Vector2d grip_point_m = Eigen::Vector2d::Zero();  // object-frame (x, y) put near pad centre
  double offset_cm = 2.0;       // |dx|, |dy| of the grip point from the pad centre, at most
  double angle_min_deg = -180;  // handle angle range
  double angle_max_deg = 180;
};

struct ObjectModel {
  std::string name;
  std::string description;
  std::string file;
  double friction = 0.8;
  double symmetry_deg = 0.0;  // 180: the object looks the same turned by half a turn (0: none)
  std::vector<ObjectPart> parts;
  GraspRange grasp;

  [[nodiscard]] double mass_kg() const;
  // Largest extent of the parts along the object's z axis (what the jaws close on), at x-y (0,0)
  // and everywhere: used to pick a safe opening before closing.
  [[nodiscard]] double thickness_z_m() const;
};

// Largest extent along the object's z axis of a set of parts (what the jaws must open for).
double parts_thickness_z_m(const std::vector<ObjectPart>& parts);

ObjectModel load_object_file(const std::filesystem::path& path);
// NAME from assets/objects, or a path to a .toml file.
ObjectModel load_object(const std::string& name_or_path);
std::vector<std::string> object_names();

// Rotation from roll, pitch, yaw in degrees (about x, then y, then z; R = Rz Ry Rx).
Eigen::Matrix3d rotation_from_rpy_deg(const Eigen::Vector3d& rpy_deg);

}  // namespace tactus::scene
