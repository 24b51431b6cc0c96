#pragma once
// A scene as written in assets/scenes/NAME.toml: physics settings, the table with an optional
// elevated block and ramp, the gripper and the objects. See docs/scenes.md for the file format.
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/scene/object_model.hpp"
#include "engine/sensors/tactile_params.hpp"

namespace tactus::scene {

struct PhysicsSpec {
  double rate_hz = 1000.0;
  double gravity_mps2 = 9.81;
  int solver_iterations = 10;
  // How pads meet tools: Bullet's contact points ("points"), or the foam as an elastic
  // foundation over the pressed patch ("foundation", engine/gripper/foam_contact.hpp).
  enum class PadContact { kPoints, kFoundation };
  PadContact pad_contact = PadContact::kPoints;
};

struct TableSpec {
  double height_m = 0.75;                          // top surface above the floor
  Eigen::Vector2d size_m{1.2, 0.8};                // x, y
  double thickness_m = 0.04;
  Eigen::Vector2d center_m{0.0, 0.0};
  double friction = 0.5;
};

struct ElevationSpec {  // a block on the table: the "table 5 cm higher" of the thesis
  double height_m = 0.05;
  Eigen::Vector2d size_m{0.6, 0.5};
  Eigen::Vector2d center_m{0.0, 0.0};
};

struct RampSpec {  // a wedge on the table rising from height 0 at `start_m` along `yaw_deg`
  double angle_deg = 10.0;
  double length_m = 0.3;
  double width_m = 0.3;
  Eigen::Vector2d start_m{0.0, 0.0};
  double yaw_deg = 0.0;  // direction of the rise: 0 = +x, 90 = +y
  [[nodiscard]] double top_height_m() const;
};

struct ImpedanceSpec {
  double stiffness_n_per_m = 1000.0;
  double damping_ns_per_m = 80.0;
  double rot_stiffness_nm_per_rad = 60.0;
  double rot_damping_nms_per_rad = 2.0;
};

// What a parallel-gripper URDF ([gripper] urdf, docs/robots.md) sets of the simulated gripper:
// the geometry, masses, travel and jaw damping. Everything else (foam contact stiffness, grip force
// control, the jaws' coupling) is the built-in gripper's.
struct GripperGeometry {
  std::string name;                      // the URDF's robot name
  double pad_size_x_m = 0.0, pad_size_y_m = 0.0;  // each pad's foam, along hand x and y
  double foam_thickness_m = 0.0;
  double backing_thickness_m = 0.0;
  Eigen::Vector2d pad_shift_m{0.0, 0.0};  // pad 1 centre minus pad 0 centre in the hand plane
  double jaw_mass_kg = 0.0, palm_mass_kg = 0.0;
  Eigen::Vector3d palm_size_m{0.0, 0.0, 0.0};  // along hand x, y, z
  double palm_gap_m = 0.0;                      // pads' upper edge to the palm, along hand y
  double max_opening_m = 0.0;                   // twice the jaws' upper limit
  double jaw_damping_ns_per_m = 0.0;
};

struct GripperSpec {
  // [gripper] urdf: the file (resolved path) and what it sets; without it the built-in geometry.
  std::string urdf;
  std::optional<GripperGeometry> geometry;
  Eigen::Vector3d position_m{0.0, 0.0, 1.0};  // hand frame origin (grasp centre) in the world
  Eigen::Vector3d rpy_deg{0.0, 0.0, 0.0};     // rotation applied to the downward-pointing hand
  double grip_force_n = 15.0;
  double opening_m = 0.08;                    // initial distance between the pad surfaces
  bool closed = false;                        // start with the jaws closing
  Eigen::Vector2d pad_shift_m{0.010, 0.0};    // pad 1 centre minus pad 0 centre in the hand plane
  ImpedanceSpec impedance;
  [[nodiscard]] Eigen::Isometry3d hand_pose() const;
};

struct InHandPose {  // pose of the object's reference frame in the hand plane
  double x_cm = 0.0;
  double y_cm = 0.0;
  double angle_deg = 0.0;
};

struct ObjectPlacement {
  ObjectModel model;
  std::optional<InHandPose> in_hand;          // held between the pads (jaws close on it)
  Eigen::Vector3d position_m{0.0, 0.0, 0.0};  // otherwise a free pose in the world
  Eigen::Vector3d rpy_deg{0.0, 0.0, 0.0};
  double jitter_m = 0.0;                      // seeded random offset of the position, per axis
  double jitter_deg = 0.0;                    // seeded random offset of the angle(s)
};

// [robot]: an arm from a URDF carrying the gripper at a link (docs/robots.md). Without it the
// gripper floats, driven by its own Cartesian impedance.
struct RobotSpec {
  std::string urdf;                                // resolved path of the URDF file
  Eigen::Vector3d base_position_m{0.0, 0.0, 0.0};  // base link in the world
  Eigen::Vector3d base_rpy_deg{0.0, 0.0, 0.0};
  std::string flange_link = "flange";              // the link the gripper's palm is mounted on
  std::vector<double> rest_deg;                    // rest posture, one per movable joint
  [[nodiscard]] Eigen::Isometry3d base_pose() const;
};

struct SceneSpec {
  std::string name;
  std::string description;
  std::string file;
  PhysicsSpec physics;
  double sensor_rate_hz = 50.0;
  sensors::TactileSensorParams tactile;       // [tactile]; its rate_hz mirrors sensor_rate_hz
  TableSpec table;
  std::optional<ElevationSpec> elevation;
  std::optional<RampSpec> ramp;
  GripperSpec gripper;
  std::vector<ObjectPlacement> objects;
  std::optional<RobotSpec> robot;
};

SceneSpec parse_scene(const std::string& text, const std::string& file);
SceneSpec load_scene_file(const std::filesystem::path& path);
// NAME from assets/scenes, or a path to a .toml file.
SceneSpec load_scene(const std::string& name_or_path);
std::vector<std::string> scene_names();

// The hand frame of the downward-pointing gripper: hand x = world +y, hand y (towards the
// fingertips) = world -z, hand z (closing axis, from pad 0 to pad 1) = world -x.
Eigen::Matrix3d downward_hand_rotation();

}  // namespace tactus::scene
