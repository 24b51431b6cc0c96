// The rigid body of a mesh object carries the mesh's own mass properties (divergence theorem),
// not Bullet's estimate from the convex pieces: a box turned inside its mesh file reports the
// box's principal moments and axes, a spun one keeps the angular momentum that the box's analytic
// tensor gives, a mesh mixed with a primitive part combines by the parallel-axis theorem; bodies
// without meshes keep Bullet's own principal transform, bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "engine/scene/object_model.hpp"
#include "engine/world/bullet_util.hpp"
#include "engine/world/sim_body.hpp"
#include "tests/engine/mesh/mesh_files.hpp"

namespace tactus {
namespace {

using testing::box_obj;
using testing::fresh_mesh_dir;
using testing::put;

// box_obj's vertices moved by `pose` (the faces keep their outward orientation under a rotation).
std::string moved_obj(const std::string& obj, const Eigen::Isometry3d& pose) {
  std::istringstream in(obj);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0) {
      Eigen::Vector3d v;
      std::sscanf(line.c_str(), "v %lf %lf %lf", &v.x(), &v.y(), &v.z());
      v = pose * v;
      char buf[128];
      std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g", v.x(), v.y(), v.z());
      line = buf;
    }
    out += line + "\n";
  }
  return out;
}

constexpr double kA = 0.10, kB = 0.04, kC = 0.02, kMass = 0.3;  // box size (m) and mass (kg)

Eigen::Vector3d box_moments(double m, double a, double b, double c) {
  return {m / 12 * (b * b + c * c), m / 12 * (a * a + c * c), m / 12 * (a * a + b * b)};
}

// The box's pose in the mesh file (turned 30 deg about z, then 20 deg about x, off the origin),
// and where the part puts the mesh in the object (center_m, rpy_deg below).
Eigen::Isometry3d box_in_mesh() {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = scene::rotation_from_rpy_deg({20, 0, 30});
  p.translation() = Eigen::Vector3d(0.02, -0.01, 0.005);
  return p;
}
Eigen::Isometry3d mesh_in_object() {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = scene::rotation_from_rpy_deg({0, 0, 15});
  p.translation() = Eigen::Vector3d(0.01, 0.02, 0.0);
  return p;
}

scene::ObjectModel turned_box_object(const std::string& name, const std::string& extra_parts = "") {
  const auto dir = fresh_mesh_dir(name);
  put(dir / "box.obj", moved_obj(box_obj(kA, kB, kC), box_in_mesh()));
  put(dir / "box.toml", "name = \"turned_box\"\n[[part]]\nshape = \"mesh\"\nfile = \"box.obj\"\nmass_kg = 0.3\n"
                        "center_m = [0.01, 0.02, 0.0]\nrpy_deg = [0, 0, 15]\n" + extra_parts);
  return scene::load_object_file(dir / "box.toml");
}

// The body's inertia tensor about its centre of mass in body-frame axes, from what Bullet holds.
Eigen::Matrix3d body_tensor(const world::SimBody& b) {
  const Eigen::Matrix3d axes = b.frame_in_com.inverse().linear();  // COM frame axes in the body frame
  const Eigen::Vector3d moments = world::to_eigen(b.body->getLocalInertia());
  return axes * moments.asDiagonal() * axes.transpose();
}

// The principal frame and moments Bullet's own calculatePrincipalAxisTransform gives the body's
// pieces (what bodies without meshes use, and what mesh bodies used before their mesh's tensor).
struct BulletPrincipal {
  btTransform frame;
  btVector3 moments;
};
BulletPrincipal bullet_principal_axes(const scene::ObjectModel& m, const world::SimBody& body) {
  btCompoundShape compound(false);
  std::vector<btScalar> masses;
  for (std::size_t i = 0; i < m.parts.size(); ++i) {
    compound.addChildShape(world::to_bt(m.parts[i].pose), body.child_shapes[i].get());
    masses.push_back(m.parts[i].mass_kg);
  }
  BulletPrincipal p;
  compound.calculatePrincipalAxisTransform(masses.data(), p.frame, p.moments);
  return p;
}

TEST(MeshBody, ATurnedBoxReportsTheBoxsPrincipalMomentsAxesAndCentre) {
  const scene::ObjectModel m = turned_box_object("body_turned");
  auto body = world::make_body("box", world::BodyKind::kObject, m.parts, Eigen::Isometry3d::Identity(), 0.8);
  const Eigen::Isometry3d box = mesh_in_object() * box_in_mesh();
  EXPECT_NEAR(body->mass_kg(), kMass, 1e-12);
  // Assimp reads coordinates as 32-bit floats: the figures agree to float precision.
  EXPECT_LT((body->frame_in_com.inverse().translation() - box.translation()).norm(), 1e-8);
  Eigen::Vector3d got = world::to_eigen(body->body->getLocalInertia());
  Eigen::Vector3d want = box_moments(kMass, kA, kB, kC);
  std::sort(got.data(), got.data() + 3);
  std::sort(want.data(), want.data() + 3);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-6 * want.maxCoeff()) << k;
  const Eigen::Matrix3d expected = box.linear() * box_moments(kMass, kA, kB, kC).asDiagonal() * box.linear().transpose();
  EXPECT_LT((body_tensor(*body) - expected).cwiseAbs().maxCoeff(), 1e-6 * want.maxCoeff()) << body_tensor(*body);

  // What Bullet alone makes of the pieces (its hull inertia is that of the hull's bounding box in
  // the piece's axes) is far from it: the test above tells the two apart.
  Eigen::Vector3d hull = world::to_eigen(bullet_principal_axes(m, *body).moments);
  std::sort(hull.data(), hull.data() + 3);
  EXPECT_GT((hull - want).cwiseAbs().maxCoeff(), 0.1 * want.maxCoeff()) << hull.transpose();
}

// Spins `body` (no gravity) and returns the largest drift, as a fraction of |L|, of the angular
// momentum computed from the box's closed-form tensor, and how far the spin axis turned (rad).
std::pair<double, double> spin_turned_box(world::SimBody& body) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics(&dispatcher, &broadphase, &solver, &config);
  dynamics.setGravity(btVector3(0, 0, 0));
  dynamics.addRigidBody(body.body.get());
  const Eigen::Isometry3d box_in_object = mesh_in_object() * box_in_mesh();
  const Eigen::Matrix3d tensor_box = box_moments(kMass, kA, kB, kC).asDiagonal();  // box axes
  // Angular momentum from the box's closed-form tensor, carried by the body's current orientation.
  auto momentum = [&] {
    const Eigen::Matrix3d r = body.frame_pose().linear() * box_in_object.linear();
    return (r * tensor_box * r.transpose() * body.angular_velocity()).eval();
  };
  // 10 rad/s about a direction 25 deg off the box's long axis: the spin axis wobbles (precesses).
  // Steps of 0.1 ms: Bullet's implicit gyroscopic step loses |L| in proportion to (omega dt)^2.
  const Eigen::Vector3d axis_box = Eigen::AngleAxisd(0.436, Eigen::Vector3d::UnitY()) * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d w0 = box_in_object.linear() * (10.0 * axis_box);
  body.body->setAngularVelocity(world::to_bt(w0));
  const Eigen::Vector3d l0 = momentum();
  double max_error = 0, max_turn = 0;
  for (int i = 0; i < 10000; ++i) {  // 1 s
    dynamics.stepSimulation(1e-4, 0, 1e-4);
    max_error = std::max(max_error, (momentum() - l0).norm() / l0.norm());
    max_turn = std::max(max_turn, std::acos(std::clamp(body.angular_velocity().normalized().dot(w0.normalized()), -1.0, 1.0)));
  }
  dynamics.removeRigidBody(body.body.get());
  return {max_error, max_turn};
}

TEST(MeshBody, ASpunTurnedBoxKeepsTheAngularMomentumOfTheBoxsTensor) {
  const scene::ObjectModel m = turned_box_object("body_spun");
  auto body = world::make_body("box", world::BodyKind::kObject, m.parts, Eigen::Isometry3d::Identity(), 0.8);
  const auto [error, turn] = spin_turned_box(*body);
  RecordProperty("momentum_drift", std::to_string(error));
  RecordProperty("spin_axis_turn_rad", std::to_string(turn));
  EXPECT_GT(turn, 0.2) << "the spin axis must move for the test to mean anything";
  EXPECT_LT(error, 0.01) << "angular momentum drift (fraction of |L|)";
  // The same body given Bullet's moments from the convex piece (its bounding box) drifts far more:
  // the check above tells the tensors apart.
  ASSERT_EQ(m.parts.size(), 1u);  // a box decomposes into one convex piece
  auto wrong = world::make_body("box", world::BodyKind::kObject, m.parts, Eigen::Isometry3d::Identity(), 0.8);
  btCompoundShape compound(false);
  compound.addChildShape(world::to_bt(m.parts[0].pose), wrong->child_shapes[0].get());
  const btScalar mass = kMass;
  btTransform principal;
  btVector3 hull_inertia;
  compound.calculatePrincipalAxisTransform(&mass, principal, hull_inertia);
  wrong->body->setMassProps(kMass, hull_inertia);
  wrong->body->updateInertiaTensor();
  const auto [wrong_error, wrong_turn] = spin_turned_box(*wrong);
  RecordProperty("momentum_drift_with_hull_inertia", std::to_string(wrong_error));
  EXPECT_GT(wrong_error, 0.05) << "Bullet's hull moments: drift " << wrong_error << ", turn " << wrong_turn;
}

TEST(MeshBody, AMeshAndAPrimitivePartCombineByTheParallelAxisTheorem) {
  // The turned box and a 2 cm sphere of 0.2 kg 8 cm away along the object's x axis.
  const scene::ObjectModel m = turned_box_object(
      "body_mixed", "[[part]]\nshape = \"sphere\"\nradius_m = 0.02\ncenter_m = [0.09, 0.02, 0.0]\nmass_kg = 0.2\n");
  auto body = world::make_body("mixed", world::BodyKind::kObject, m.parts, Eigen::Isometry3d::Identity(), 0.8);
  const Eigen::Isometry3d box = mesh_in_object() * box_in_mesh();
  const Eigen::Vector3d sphere_c(0.09, 0.02, 0.0);
  const double ms = 0.2;
  const Eigen::Vector3d com = (kMass * box.translation() + ms * sphere_c) / (kMass + ms);
  auto shifted = [&](double mass, const Eigen::Vector3d& c) {
    const Eigen::Vector3d d = c - com;
    return (mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  const Eigen::Matrix3d expected = box.linear() * box_moments(kMass, kA, kB, kC).asDiagonal() * box.linear().transpose() +
                                   shifted(kMass, box.translation()) + 0.4 * ms * 0.02 * 0.02 * Eigen::Matrix3d::Identity() +
                                   shifted(ms, sphere_c);
  EXPECT_NEAR(body->mass_kg(), kMass + ms, 1e-12);
  EXPECT_LT((body->frame_in_com.inverse().translation() - com).norm(), 1e-8);
  EXPECT_LT((body_tensor(*body) - expected).cwiseAbs().maxCoeff(), 1e-6 * expected.norm()) << body_tensor(*body);
}

TEST(MeshBody, ObjectsWithoutMeshesKeepBulletsPrincipalTransformBitForBit) {
  for (const char* name : {"screwdriver", "spatula", "hammer", "tape", "probe", "saw"}) {
    const scene::ObjectModel m = scene::load_object(name);
    auto body = world::make_body(name, world::BodyKind::kObject, m.parts, Eigen::Isometry3d::Identity(), 0.8);
    const BulletPrincipal bullet = bullet_principal_axes(m, *body);
    const btVector3& inertia = bullet.moments;
    // The body keeps the reciprocals (getLocalInertia inverts them back, not always to the same bits).
    const btVector3 got = body->body->getInvInertiaDiagLocal();
    for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k], 1.0 / inertia[k]) << name << " axis " << k;
    const Eigen::Isometry3d want = world::to_eigen(bullet.frame.inverse());
    EXPECT_EQ(body->frame_in_com.matrix(), want.matrix()) << name;
  }
}

}  // namespace
}  // namespace tactus
