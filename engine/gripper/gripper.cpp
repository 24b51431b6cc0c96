#include "engine/gripper/gripper.hpp"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "engine/gripper/foam_contact.hpp"
#include "engine/gripper/pad_torsion.hpp"
#include "engine/world/bullet_util.hpp"

namespace tactus::world {

namespace {

// Torsional friction of the pads: a pinched tool resists turning about the contact normal (the
// closing axis) like a pressed foam patch of about 1 cm radius, torque <= 0.01 m x the tool's
// friction x the pad's normal force (PadTorsion). Without it Bullet's few contact points of a round
// handle (the screwdriver's cone) carry no torque about the normal once they bunch together: in the
// soak test the screwdriver, held by its handle, swung 84 degrees about the closing axis within
// 0.5 s during a slow drag with nothing touching it (t = 1195.5 s, grasp scene).
constexpr double kPadTorsionRadiusM = 0.01;
// Rolling resistance of the pressed foam, torque <= 0.5 mm x the tool's friction x the normal
// force (PadTorsion's two tangent rows). With Bullet's 0.1 mm the hammer, gripped mid-handle,
// rolled about its handle until its head swung 57 degrees about the closing axis within a
// minute; 1 mm held it but also kept a tool tilted as the closing jaws had left it (the pressure
// images of a screwdriver held up and held down then differed ten times more).
constexpr double kPadRollingLeverM = 5e-4;

scene::ObjectPart box_part(const Eigen::Vector3d& size, const Eigen::Vector3d& center, double mass,
                           const Eigen::Vector3f& color) {
  scene::ObjectPart p;
  p.shape = scene::PartShape::kBox;
  p.half_extents_m = 0.5 * size;
  p.pose.translation() = center;
  p.mass_kg = mass;
  p.color = color;
  return p;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.translation() = t;
  return r;
}

// Rotation taking the constraint's slide axis (x) onto the hand's closing axis (z).
Eigen::Isometry3d slide_axis_frame() {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = Eigen::AngleAxisd(-0.5 * kPi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return r;
}

Eigen::Vector3d clamp_norm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

}  // namespace

void apply_geometry(GripperParams& params, const scene::GripperGeometry& g) {
  // The jaws' drive acts step by step (explicitly): its gains follow the jaw mass, so that a light
  // jaw does not oscillate where the thesis's 0.25 kg one is well damped (the ratio is exactly 1
  // for the thesis's gripper file, which keeps its numbers).
  const double mass_ratio = g.jaw_mass_kg / params.jaw_mass_kg;
  params.sync_stiffness_n_per_m *= mass_ratio;
  params.sync_damping_ns_per_m *= mass_ratio;
  params.open_gain_n_per_m *= mass_ratio;
  params.pad_size_x_m = g.pad_size_x_m;
  params.pad_size_y_m = g.pad_size_y_m;
  params.foam_thickness_m = g.foam_thickness_m;
  params.backing_thickness_m = g.backing_thickness_m;
  params.pad_shift_m = g.pad_shift_m;
  params.jaw_mass_kg = g.jaw_mass_kg;
  params.palm_mass_kg = g.palm_mass_kg;
  params.palm_size_m = g.palm_size_m;
  params.palm_gap_m = g.palm_gap_m;
  params.max_opening_m = g.max_opening_m;
  params.jaw_damping_ns_per_m = g.jaw_damping_ns_per_m;
}

Gripper::Gripper(btDiscreteDynamicsWorld& dynamics, std::vector<std::unique_ptr<SimBody>>& bodies,
                 const GripperParams& params, const scene::GripperSpec& spec)
    : params_(params),
      dynamics_(dynamics),
      target_(spec.hand_pose()),
      impedance_(spec.impedance),
      grip_force_n_(spec.grip_force_n),
      closing_(spec.closed),
      open_target_m_(spec.opening_m) {
  const Eigen::Isometry3d hand = spec.hand_pose();
  const double opening = std::clamp(spec.opening_m, 0.0, params_.max_opening_m);
  const double palm_y = -(0.5 * params_.pad_size_y_m + params_.palm_gap_m + 0.5 * params_.palm_size_m.y());
  palm_frame_in_hand_ = translation({0.0, palm_y, 0.0});

  const Eigen::Vector3f palm_color(0.35f, 0.37f, 0.42f);
  const Eigen::Vector3f foam_color(0.16f, 0.18f, 0.22f);
  const Eigen::Vector3f backing_color(0.72f, 0.74f, 0.78f);
  bodies.push_back(make_body("palm", BodyKind::kPalm,
                             {box_part(params_.palm_size_m, Eigen::Vector3d::Zero(), params_.palm_mass_kg, palm_color)},
                             hand * palm_frame_in_hand_, 0.5));
  palm_ = bodies.back().get();

  const double foam = params_.foam_thickness_m;
  const double back = params_.backing_thickness_m;
  const double back_len = params_.pad_size_y_m + params_.palm_gap_m + 0.004;
  const double back_center_y = 0.5 * (0.5 * params_.pad_size_y_m + 0.004) - 0.5 * (0.5 * params_.pad_size_y_m + params_.palm_gap_m);
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;  // pad 0 on the -z side, facing +z
    const Eigen::Vector2d center = side * 0.5 * params_.pad_shift_m;
    const double foam_mass = 0.02;
    std::vector<scene::ObjectPart> parts = {
        box_part({params_.pad_size_x_m, params_.pad_size_y_m, foam}, {0.0, 0.0, side * 0.5 * foam}, foam_mass, foam_color),
        box_part({params_.pad_size_x_m + 0.01, back_len, back}, {0.0, back_center_y, side * (foam + 0.5 * back)},
                 params_.jaw_mass_kg - foam_mass, backing_color)};
    jaw_frame_in_hand_rest_[i] = translation({center.x(), center.y(), 0.0});
    const Eigen::Isometry3d jaw_pose = hand * jaw_frame_in_hand_rest_[i] * translation({0.0, 0.0, side * 0.5 * opening});
    bodies.push_back(make_body(i == 0 ? "jaw0" : "jaw1", BodyKind::kJaw, std::move(parts), jaw_pose,
                               params_.pad_friction));
    jaws_[i] = bodies.back().get();
  }

  for (SimBody* b : {palm_, jaws_[0], jaws_[1]}) {
    b->body->setFlags(b->body->getFlags() | BT_DISABLE_WORLD_GRAVITY);
    dynamics_.addRigidBody(b->body.get());
    b->body->setGravity(btVector3(0, 0, 0));  // the arm's gravity compensation
  }
  for (SimBody* j : jaws_) {
    j->body->setContactStiffnessAndDamping(params_.foam_stiffness_n_per_m, params_.foam_damping_ns_per_m);
  }

  const double reach = params_.foam_thickness_m;  // pads pressed together compress both foams
  for (int i = 0; i < 2; ++i) {
    const Eigen::Isometry3d a_in_hand = jaw_frame_in_hand_rest_[i] * slide_axis_frame();
    const Eigen::Isometry3d frame_a = palm_->frame_in_com * palm_frame_in_hand_.inverse() * a_in_hand;
    const Eigen::Isometry3d frame_b = jaws_[i]->frame_in_com * slide_axis_frame();
    slides_[i] = std::make_unique<btGeneric6DofSpring2Constraint>(*palm_->body, *jaws_[i]->body, to_bt(frame_a),
                                                                  to_bt(frame_b));
    const double lo = i == 0 ? -0.5 * params_.max_opening_m : -reach;
    const double hi = i == 0 ? reach : 0.5 * params_.max_opening_m;
    slides_[i]->setLinearLowerLimit(btVector3(lo, 0, 0));
    slides_[i]->setLinearUpperLimit(btVector3(hi, 0, 0));
    slides_[i]->setAngularLowerLimit(btVector3(0, 0, 0));
    slides_[i]->setAngularUpperLimit(btVector3(0, 0, 0));
    dynamics_.addConstraint(slides_[i].get(), true);
  }
  for (int i = 0; i < 2; ++i) {
    last_velocity_[i] = Eigen::Vector3d::Zero();
    specific_force_[i] = Eigen::Vector3d::Zero();
  }
}

Gripper::~Gripper() {
  for (auto& s : slides_) dynamics_.removeConstraint(s.get());
  for (auto& t : torsion_) dynamics_.removeConstraint(t.constraint.get());
}

PadTorsion& Gripper::pad_torsion(int jaw, btRigidBody& object) {
  for (auto& t : torsion_) {
    if (t.jaw == jaw && t.object == &object) return *t.constraint;
  }
  auto c = std::make_unique<PadTorsion>(*jaws_[jaw]->body, object);
  dynamics_.addConstraint(c.get(), false);  // the pair must keep colliding
  torsion_.push_back({jaw, &object, std::move(c)});
  return *torsion_.back().constraint;
}

void Gripper::update_pad_torsion() {
  for (auto& t : torsion_) t.constraint->set_limit(btVector3(0, 0, 1), 0, 0);
  btDispatcher& dispatcher = *dynamics_.getDispatcher();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold& manifold = *dispatcher.getManifoldByIndexInternal(m);
    if (manifold.getNumContacts() == 0) continue;
    for (int jaw = 0; jaw < 2; ++jaw) {
      const btCollisionObject* jaw_body = jaws_[jaw]->body.get();
      const btCollisionObject* other = manifold.getBody0() == jaw_body   ? manifold.getBody1()
                                       : manifold.getBody1() == jaw_body ? manifold.getBody0()
                                                                         : nullptr;
      if (other == nullptr) continue;
      auto* body = const_cast<btRigidBody*>(btRigidBody::upcast(other));
      const auto* sim = body != nullptr ? static_cast<const SimBody*>(body->getUserPointer()) : nullptr;
      if (sim == nullptr || sim->kind != BodyKind::kObject) continue;
      // The last step's normal impulses: the grip is quasi-static, and Bullet keeps them for warm starting.
      // The foundation's points need no rows: its pressed patch resists torsion and rolling by
      // its extent. With the rows as well the held spatula crept in pitch (0.47 degrees per
      // minute at 6 solver iterations, 0.08 without them) and the scene stepped 11 % slower.
      double normal_impulse = 0.0;
      bool bullet_points = false;
      for (int k = 0; k < manifold.getNumContacts(); ++k) {
        const btManifoldPoint& point = manifold.getContactPoint(k);
        if (is_foundation_point(point)) continue;
        bullet_points = true;
        normal_impulse += point.m_appliedImpulse;
      }
      if (!bullet_points) continue;
      PadTorsion& row = pad_torsion(jaw, *body);
      // Compound pairs bring several manifolds: their limits add up.
      row.set_limit(to_bt(pad_inward_normal(jaw)),
                    row.max_torque_impulse() + kPadTorsionRadiusM * other->getFriction() * normal_impulse,
                    row.max_rolling_impulse() + kPadRollingLeverM * other->getFriction() * normal_impulse);
    }
  }
}

void Gripper::open(double opening_m) {
  closing_ = false;
  open_target_m_ = std::clamp(opening_m, 0.0, params_.max_opening_m);
}

void Gripper::snap_opening(double opening_m) {
  const double opening = std::clamp(opening_m, 0.0, params_.max_opening_m);
  const Eigen::Isometry3d hand = hand_pose();
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1.0 : 1.0;
    const Eigen::Isometry3d frame = hand * jaw_frame_in_hand_rest_[i] * translation({0.0, 0.0, side * 0.5 * opening});
    const btTransform com = to_bt(frame * jaws_[i]->frame_in_com.inverse());
    jaws_[i]->body->setWorldTransform(com);
    jaws_[i]->motion_state->setWorldTransform(com);
    jaws_[i]->body->setLinearVelocity(palm_->body->getLinearVelocity());
    jaws_[i]->body->setAngularVelocity(palm_->body->getAngularVelocity());
    last_velocity_[i] = to_eigen(palm_->body->getLinearVelocity());
  }
}

Eigen::Isometry3d Gripper::hand_pose() const { return palm_->frame_pose() * palm_frame_in_hand_.inverse(); }

Eigen::Vector3d Gripper::hand_linear_velocity() const {
  const Eigen::Vector3d r = hand_pose().translation() - palm_->com_pose().translation();
  return palm_->linear_velocity() + palm_->angular_velocity().cross(r);
}

double Gripper::jaw_travel_m(int jaw) const {
  const Eigen::Isometry3d hand = hand_pose();
  const double u = (jaws_[jaw]->frame_pose().translation() - hand.translation()).dot(hand.linear().col(2));
  return jaw == 0 ? -u : u;
}

double Gripper::opening_m() const { return jaw_travel_m(0) + jaw_travel_m(1); }

Eigen::Isometry3d Gripper::pad_surface_pose(int pad) const { return jaws_[pad]->frame_pose(); }

Eigen::Vector3d Gripper::pad_inward_normal(int pad) const {
  const Eigen::Vector3d z = jaws_[pad]->frame_pose().linear().col(2);
  return pad == 0 ? z : Eigen::Vector3d(-z);
}

void Gripper::pre_step(double /*dt*/) {
  update_pad_torsion();
  const Eigen::Isometry3d hand = hand_pose();
  const Eigen::Vector3d p_hand = hand.translation();
  const Eigen::Vector3d p_palm = palm_->com_pose().translation();
  const Eigen::Vector3d v_palm = palm_->linear_velocity();
  const Eigen::Vector3d w_palm = palm_->angular_velocity();

  // Cartesian impedance at the hand frame origin.
  const Eigen::Vector3d v_hand = v_palm + w_palm.cross(p_hand - p_palm);
  Eigen::Vector3d force = impedance_.stiffness_n_per_m * (target_.translation() - p_hand) -
                          impedance_.damping_ns_per_m * v_hand;
  force = clamp_norm(force, params_.max_force_n);
  const Eigen::AngleAxisd err(target_.linear() * hand.linear().transpose());
  Eigen::Vector3d torque = impedance_.rot_stiffness_nm_per_rad * err.angle() * err.axis() -
                           impedance_.rot_damping_nms_per_rad * w_palm;
  torque = clamp_norm(torque, params_.max_torque_nm);
  palm_->body->applyForce(to_bt(force), to_bt(Eigen::Vector3d(p_hand - p_palm)));
  palm_->body->applyTorque(to_bt(torque));

  // Jaw drive: force closing, or position-controlled opening; a symmetric coupling term keeps
  // both jaws equally far from the hand plane.
  const Eigen::Vector3d z = hand.linear().col(2);
  std::array<double, 2> s{}, sdot{};
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d p_jaw = jaws_[i]->com_pose().translation();
    const Eigen::Vector3d v_rel = jaws_[i]->linear_velocity() - (v_palm + w_palm.cross(p_jaw - p_palm));
    const double sign = i == 0 ? -1.0 : 1.0;
    s[i] = jaw_travel_m(i);
    sdot[i] = sign * v_rel.dot(z);
  }
  const double s_avg = 0.5 * (s[0] + s[1]);
  const double sdot_avg = 0.5 * (sdot[0] + sdot[1]);
  const double limit = std::max(grip_force_n_, 20.0);
  for (int i = 0; i < 2; ++i) {
    double q = closing_ ? -grip_force_n_
                        : std::clamp(params_.open_gain_n_per_m * (0.5 * open_target_m_ - s[i]), -limit, limit);
    q -= params_.jaw_damping_ns_per_m * sdot[i];
    q -= params_.sync_stiffness_n_per_m * (s[i] - s_avg) + params_.sync_damping_ns_per_m * (sdot[i] - sdot_avg);
    const double sign = i == 0 ? -1.0 : 1.0;
    const Eigen::Vector3d f = sign * q * z;
    const Eigen::Vector3d p_jaw = jaws_[i]->com_pose().translation();
    jaws_[i]->body->applyCentralForce(to_bt(f));
    palm_->body->applyForce(to_bt(Eigen::Vector3d(-f)), to_bt(Eigen::Vector3d(p_jaw - p_palm)));
  }
}

void Gripper::post_step(double dt, const Eigen::Vector3d& gravity) {
  const Eigen::Matrix3d world_to_hand = hand_pose().linear().transpose();
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d v = jaws_[i]->linear_velocity();
    const Eigen::Vector3d a = (v - last_velocity_[i]) / dt;
    last_velocity_[i] = v;
    specific_force_[i] = world_to_hand * (a - gravity);
  }
}

}  // namespace tactus::world
