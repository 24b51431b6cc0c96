#include "engine/world/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"
#include "engine/world/bullet_util.hpp"

namespace tactus::world {

namespace {

scene::ObjectPart box(const Eigen::Vector3d& size, const Eigen::Vector3d& center, const Eigen::Vector3f& color) {
  scene::ObjectPart p;
  p.shape = scene::PartShape::kBox;
  p.half_extents_m = 0.5 * size;
  p.pose.translation() = center;
  p.color = color;
  return p;
}

Eigen::Isometry3d at(const Eigen::Vector3d& t, double yaw_rad = 0.0) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.translation() = t;
  return r;
}

// Bullet keeps manifold points until they separate by this much (default 2 cm); millimetre
// contact geometry needs a tighter value. It is a process-wide Bullet setting.
struct BulletGlobals {
  BulletGlobals() { gContactBreakingThreshold = 0.002; }
};

}  // namespace

World::World(const scene::SceneSpec& spec, std::uint64_t seed, const WorldOptions& options)
    : spec_(spec), options_(options), dt_(1.0 / spec.physics.rate_hz), rng_(seed) {
  static const BulletGlobals globals;
  collision_config_ = std::make_unique<PadCollisionConfiguration>();
  // Several contact points per convex pair in one step, so a handle on a pad is supported along
  // its length from the first step instead of pivoting on one point.
  collision_config_->setConvexConvexMultipointIterations(4, 3);
  collision_config_->setPlaneConvexMultipointIterations(4, 3);
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  dynamics_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                        collision_config_.get());
  dynamics_->setGravity(btVector3(0, 0, -spec_.physics.gravity_mps2));
  dynamics_->getSolverInfo().m_numIterations = spec_.physics.solver_iterations;
  // Two friction directions per contact point: with Bullet's default single direction, a grip
  // with few contact points (a ball, a round handle) creeps through the pads at mm/s.
  dynamics_->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  // Static scenery never moves: do not recompute its bounding boxes every step.
  dynamics_->setForceUpdateAllAabbs(false);

  build_static_scenery();
  if (spec_.gripper.geometry) apply_geometry(options_.gripper, *spec_.gripper.geometry);
  options_.gripper.pad_shift_m = spec_.gripper.pad_shift_m;
  gripper_ = std::make_unique<Gripper>(*dynamics_, bodies_, options_.gripper, spec_.gripper);
  if (spec_.physics.pad_contact == scene::PhysicsSpec::PadContact::kFoundation) {
    collision_config_->use_foundation(*gripper_, options_.foam);
  }

  const scene::ObjectPlacement* held_placement = nullptr;
  for (const auto& placement : spec_.objects) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = scene::rotation_from_rpy_deg(placement.rpy_deg);
    pose.translation() = placement.position_m;
    auto body = make_body(placement.model.name, BodyKind::kObject, placement.model.parts, pose,
                          placement.model.friction);
    SimBody& b = add_body(std::move(body));
    objects_.push_back(&b);
    if (placement.in_hand) {
      held_ = &b;
      held_placement = &placement;
    } else if (placement.jitter_m > 0 || placement.jitter_deg > 0) {
      Eigen::Isometry3d p = b.frame_pose();
      for (int k = 0; k < 3; ++k) p.translation()[k] += rng_.uniform(-placement.jitter_m, placement.jitter_m);
      p.linear() = Eigen::AngleAxisd(deg_to_rad(rng_.uniform(-placement.jitter_deg, placement.jitter_deg)),
                                     Eigen::Vector3d::UnitZ()) * p.linear();
      b.body->setWorldTransform(to_bt(p * b.frame_in_com.inverse()));
      b.motion_state->setWorldTransform(b.body->getWorldTransform());
    }
  }
  if (held_ != nullptr) {
    scene::InHandPose pose = *held_placement->in_hand;
    if (held_placement->jitter_m > 0 || held_placement->jitter_deg > 0) {
      pose.x_cm += 100.0 * rng_.uniform(-held_placement->jitter_m, held_placement->jitter_m);
      pose.y_cm += 100.0 * rng_.uniform(-held_placement->jitter_m, held_placement->jitter_m);
      pose.angle_deg += rng_.uniform(-held_placement->jitter_deg, held_placement->jitter_deg);
    }
    grip_in_hand(*held_, pose);
    reset_clock();
  }
}

World::~World() {
  gripper_.reset();
  for (auto& b : bodies_) dynamics_->removeRigidBody(b->body.get());
}

SimBody& World::add_body(std::unique_ptr<SimBody> body) {
  dynamics_->addRigidBody(body->body.get());
  bodies_.push_back(std::move(body));
  return *bodies_.back();
}

void World::build_static_scenery() {
  const auto& t = spec_.table;
  const Eigen::Vector3f wood(0.62f, 0.48f, 0.34f);
  const Eigen::Vector3f leg(0.45f, 0.34f, 0.24f);
  std::vector<scene::ObjectPart> table_parts = {
      box({t.size_m.x(), t.size_m.y(), t.thickness_m}, {0, 0, -0.5 * t.thickness_m}, wood)};
  const double leg_h = t.height_m - t.thickness_m;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      table_parts.push_back(box({0.05, 0.05, leg_h},
                                {sx * (0.5 * t.size_m.x() - 0.05), sy * (0.5 * t.size_m.y() - 0.05),
                                 -t.thickness_m - 0.5 * leg_h},
                                leg));
    }
  }
  add_body(make_body("table", BodyKind::kStatic, std::move(table_parts),
                     at({t.center_m.x(), t.center_m.y(), t.height_m}), t.friction));
  add_body(make_body("floor", BodyKind::kStatic,
                     {box({20.0, 20.0, 0.1}, {0, 0, -0.05}, Eigen::Vector3f(0.30f, 0.31f, 0.33f))},
                     Eigen::Isometry3d::Identity(), 0.8));
  if (spec_.elevation) {
    const auto& e = *spec_.elevation;
    add_body(make_body("elevation", BodyKind::kStatic,
                       {box({e.size_m.x(), e.size_m.y(), e.height_m}, {0, 0, 0.5 * e.height_m},
                            Eigen::Vector3f(0.55f, 0.60f, 0.66f))},
                       at({e.center_m.x(), e.center_m.y(), t.height_m}), t.friction));
  }
  if (spec_.ramp) {
    const auto& r = *spec_.ramp;
    const double h = r.top_height_m();
    const double w = 0.5 * r.width_m;
    scene::ObjectPart wedge;
    wedge.shape = scene::PartShape::kHull;
    wedge.hull_points_m = {{0, -w, 0}, {0, w, 0}, {r.length_m, -w, 0}, {r.length_m, w, 0},
                           {r.length_m, -w, h}, {r.length_m, w, h}};
    wedge.color = Eigen::Vector3f(0.60f, 0.66f, 0.55f);
    add_body(make_body("ramp", BodyKind::kStatic, {wedge},
                       at({r.start_m.x(), r.start_m.y(), t.height_m}, deg_to_rad(r.yaw_deg)), t.friction));
  }
}

SimBody* World::find(const std::string& name) const {
  for (const auto& b : bodies_) {
    if (b->name == name) return b.get();
  }
  return nullptr;
}

Eigen::Vector3d World::gravity() const { return to_eigen(dynamics_->getGravity()); }

void World::step() {
  gripper_->pre_step(dt_);
  dynamics_->stepSimulation(dt_, 0, dt_);
  ++steps_;
  gripper_->post_step(dt_, gravity());
  for (auto& [id, fn] : listeners_) fn(*this);
}

void World::step_seconds(double seconds) {
  const auto n = static_cast<long long>(std::llround(seconds / dt_));
  for (long long i = 0; i < n; ++i) step();
}

double World::surface_height_m(double x, double y) const {
  const btVector3 from(x, y, 10.0), to(x, y, -1.0);
  btCollisionWorld::AllHitsRayResultCallback cb(from, to);
  dynamics_->rayTest(from, to, cb);
  double best = -1.0;
  for (int i = 0; i < cb.m_collisionObjects.size(); ++i) {
    if (!cb.m_collisionObjects[i]->isStaticObject()) continue;
    best = std::max(best, cb.m_hitPointWorld[i].z());
  }
  return best;
}

scene::InHandPose World::in_hand_pose(const SimBody& object) const {
  const Eigen::Isometry3d rel = gripper_->hand_pose().inverse() * object.frame_pose();
  const Eigen::Vector3d x_axis = rel.linear().col(0);
  return {100.0 * rel.translation().x(), 100.0 * rel.translation().y(),
          rad_to_deg(std::atan2(x_axis.y(), x_axis.x()))};
}

void World::grip_in_hand(SimBody& object, const scene::InHandPose& pose) {
  gripper_->snap_opening(std::min(scene::parts_thickness_z_m(object.parts) + 0.002,
                                  gripper_->params().max_opening_m));
  Eigen::Isometry3d rel = Eigen::Isometry3d::Identity();
  rel.translation() = Eigen::Vector3d(0.01 * pose.x_cm, 0.01 * pose.y_cm, 0.0);
  rel.linear() = Eigen::AngleAxisd(deg_to_rad(pose.angle_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d frame = gripper_->hand_pose() * rel;
  object.body->setWorldTransform(to_bt(frame * object.frame_in_com.inverse()));
  object.motion_state->setWorldTransform(object.body->getWorldTransform());
  object.body->setLinearVelocity(btVector3(0, 0, 0));
  object.body->setAngularVelocity(btVector3(0, 0, 0));
  object.body->clearForces();
  reject_overlap_with_hand(object, pose);

  // Open just wide enough and close with the object weightless, so it stays where it was put.
  Gripper& g = *gripper_;
  const double opening = std::min(scene::parts_thickness_z_m(object.parts) + 0.002, g.params().max_opening_m);
  g.open(opening);
  const btVector3 saved_gravity = object.body->getGravity();
  object.body->setGravity(btVector3(0, 0, 0));
  g.close();
  step_seconds(options_.preload_close_s);
  object.body->setGravity(saved_gravity);
  step_seconds(options_.preload_settle_s);
}

void World::reject_overlap_with_hand(SimBody& object, const scene::InHandPose& pose) {
  dynamics_->performDiscreteCollisionDetection();
  btDispatcher* dispatcher = dynamics_->getDispatcher();
  const Gripper& g = *gripper_;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* other = nullptr;
    if (m->getBody0() == object.body.get()) other = m->getBody1();
    if (m->getBody1() == object.body.get()) other = m->getBody0();
    if (other == nullptr) continue;
    const char* what = other == g.palm().body.get()   ? "the palm"
                       : other == g.jaw(0).body.get() ? "jaw 0"
                       : other == g.jaw(1).body.get() ? "jaw 1"
                                                      : nullptr;
    if (what == nullptr) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      if (m->getContactPoint(k).getDistance() < -0.001) {
        throw InputError("in-hand pose (x " + io::format_number(pose.x_cm) + " cm, y " + io::format_number(pose.y_cm) +
                         " cm, angle " + io::format_number(pose.angle_deg) + " deg) puts " + object.name + " inside " +
                         what + "; choose a pose that keeps the object between the pads");
      }
    }
  }
}

std::vector<double> World::state_vector() const {
  std::vector<double> s;
  for (const auto& b : bodies_) {
    if (b->body->isStaticObject()) continue;
    const btTransform& t = b->body->getWorldTransform();
    for (int k = 0; k < 3; ++k) s.push_back(t.getOrigin()[k]);
    const btQuaternion q = t.getRotation();
    s.insert(s.end(), {q.x(), q.y(), q.z(), q.w()});
    for (int k = 0; k < 3; ++k) s.push_back(b->body->getLinearVelocity()[k]);
    for (int k = 0; k < 3; ++k) s.push_back(b->body->getAngularVelocity()[k]);
  }
  return s;
}

SimBody& World::add_kinematic_body(std::string name, std::vector<scene::ObjectPart> parts,
                                   const Eigen::Isometry3d& frame_pose, double friction) {
  for (auto& p : parts) p.mass_kg = 0.0;  // kinematic: infinite mass
  auto body = make_body(std::move(name), BodyKind::kStatic, std::move(parts), frame_pose, friction);
  body->body->setCollisionFlags(body->body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  body->body->setActivationState(DISABLE_DEACTIVATION);
  return add_body(std::move(body));
}

void World::set_kinematic_pose(SimBody& body, const Eigen::Isometry3d& frame_pose) {
  // Bullet reads kinematic bodies' poses from their motion state and derives their velocity.
  body.motion_state->setWorldTransform(to_bt(frame_pose * body.frame_in_com.inverse()));
}

int World::add_step_listener(std::function<void(World&)> listener) {
  listeners_.emplace_back(next_listener_id_, std::move(listener));
  return next_listener_id_++;
}

void World::remove_step_listener(int id) {
  std::erase_if(listeners_, [id](const auto& l) { return l.first == id; });
}

}  // namespace tactus::world
