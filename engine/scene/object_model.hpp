#pragma once
// A tool or probe as a compound of convex primitive parts, read from assets/objects/NAME.toml.
// The same parts give Bullet's collision shape, the rendered mesh and the tactile ray casts.
//
// Object frame ("in-hand reference frame"): x along the handle axis, origin at the documented
// point on that axis (where the handle meets the head, shaft or blade); when the object is held,
// the pads press along the object's z axis.
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace tactus::scene {

enum class PartShape { kBox, kCylinder, kSphere, kCapsule, kHull };

class MeshSurface;

// A [[part]] with shape = "mesh" (docs/objects.md), shared by the convex pieces it becomes.
struct MeshPartInfo {
  std::filesystem::path file;
  std::shared_ptr<const MeshSurface> surface;  // the original triangles, about their box centre
  Eigen::Vector3d surface_offset_m = Eigen::Vector3d::Zero();  // that centre in the owner piece's frame
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();                // object frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();        // about com_m, object-frame axes
  // The same centre and tensor in the owner piece's frame (position and axes), so a body made of
  // the pieces wherever they are placed gets the mesh's own inertia (engine/world/sim_body.cpp).
  Eigen::Vector3d com_in_owner_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_in_owner_kg_m2 = Eigen::Matrix3d::Zero();
  double volume_m3 = 0.0;
  int pieces = 0;                    // convex pieces (hull parts) of its collision
  bool decomposed_now = false;       // HACD ran during this load (not read from the cache)
  std::filesystem::path cache_file;  // empty when the pieces came from collision_file
};

struct ObjectPart {
  PartShape shape = PartShape::kBox;
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  // box
  double radius_m = 0.0;   // cylinder, capsule, sphere
  double length_m = 0.0;   // cylinder: full length along the part's x; capsule: between cap centres
  std::vector<Eigen::Vector3d> hull_points_m;                // hull (convex hull of these points)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();    // part frame in the object frame
  double mass_kg = 0.0;
  Eigen::Vector3f color{0.7f, 0.7f, 0.7f};
  // Set on the hull pieces a mesh part becomes: the hulls are the collision shape; the piece with
  // mesh_owner also carries the triangles, which the tactile rays hit and the studio draws (the
  // other pieces are neither cast against nor drawn).
  std::shared_ptr<const MeshPartInfo> mesh;
  bool mesh_owner = false;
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
