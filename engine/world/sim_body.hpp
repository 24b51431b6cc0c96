#pragma once
// A rigid body of the world together with the primitive parts it is made of. The parts are kept
// in the body's "frame" (for a tool: its in-hand reference frame), which generally differs from
// Bullet's centre-of-mass frame; `frame_in_com` relates the two.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/scene/object_model.hpp"

namespace tactus::world {

enum class BodyKind { kStatic, kPalm, kJaw, kObject };

struct SimBody {
  std::string name;
  BodyKind kind = BodyKind::kStatic;
  std::vector<scene::ObjectPart> parts;                           // in the body frame
  Eigen::Isometry3d frame_in_com = Eigen::Isometry3d::Identity();  // body frame w.r.t. COM frame
  std::vector<std::unique_ptr<btCollisionShape>> child_shapes;
  std::unique_ptr<btCompoundShape> shape;
  std::unique_ptr<btDefaultMotionState> motion_state;
  std::unique_ptr<btRigidBody> body;

  [[nodiscard]] Eigen::Isometry3d com_pose() const;
  [[nodiscard]] Eigen::Isometry3d frame_pose() const { return com_pose() * frame_in_com; }
  [[nodiscard]] Eigen::Vector3d linear_velocity() const;
  [[nodiscard]] Eigen::Vector3d angular_velocity() const;
  [[nodiscard]] double mass_kg() const;
  // Height of the body's lowest point (exact for every primitive, unlike Bullet's loose AABB).
  [[nodiscard]] double lowest_z_m() const;
};

// Builds the Bullet compound shape and rigid body for `parts` (mass 0 for all parts = static),
// with the body frame placed at `frame_pose` in the world. Collision margins are 0.5 mm so that
// millimetre penetrations into the pad foam stay geometric (Bullet's default is 4 cm).
std::unique_ptr<SimBody> make_body(std::string name, BodyKind kind, std::vector<scene::ObjectPart> parts,
                                   const Eigen::Isometry3d& frame_pose, double friction);

inline constexpr double kCollisionMargin = 0.0005;
inline constexpr double kContactProcessingThreshold = 0.0005;

}  // namespace tactus::world
