#include "engine/world/sim_body.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/world/bullet_util.hpp"

namespace tactus::world {

using scene::ObjectPart;
using scene::PartShape;

Eigen::Isometry3d SimBody::com_pose() const { return to_eigen(body->getWorldTransform()); }

Eigen::Vector3d SimBody::linear_velocity() const { return to_eigen(body->getLinearVelocity()); }
Eigen::Vector3d SimBody::angular_velocity() const { return to_eigen(body->getAngularVelocity()); }
double SimBody::mass_kg() const { return body->getInvMass() > 0 ? 1.0 / body->getInvMass() : 0.0; }

double SimBody::lowest_z_m() const {
  const Eigen::Isometry3d frame = frame_pose();
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& p : parts) {
    const Eigen::Isometry3d pose = frame * p.pose;
    const double cz = pose.translation().z();
    const Eigen::Vector3d row_z = pose.linear().row(2).transpose();  // z of each part axis
    double low = cz;
    switch (p.shape) {
      case PartShape::kBox:
        low = cz - row_z.cwiseAbs().dot(p.half_extents_m);
        break;
      case PartShape::kSphere:
        low = cz - p.radius_m;
        break;
      case PartShape::kCylinder:
        low = cz - std::abs(row_z.x()) * 0.5 * p.length_m - p.radius_m * std::sqrt(std::max(0.0, 1.0 - row_z.x() * row_z.x()));
        break;
      case PartShape::kCapsule:
        low = cz - std::abs(row_z.x()) * 0.5 * p.length_m - p.radius_m;
        break;
      case PartShape::kHull:
        for (const auto& q : p.hull_points_m) low = std::min(low, (pose * q).z());
        break;
    }
    lowest = std::min(lowest, low);
  }
  return lowest;
}

namespace {

std::unique_ptr<btCollisionShape> make_child(const ObjectPart& p) {
  std::unique_ptr<btCollisionShape> s;
  switch (p.shape) {
    case PartShape::kBox:
      s = std::make_unique<btBoxShape>(to_bt(p.half_extents_m));
      break;
    case PartShape::kCylinder:
      s = std::make_unique<btCylinderShapeX>(btVector3(0.5 * p.length_m, p.radius_m, p.radius_m));
      break;
    case PartShape::kSphere:
      s = std::make_unique<btSphereShape>(p.radius_m);
      break;
    case PartShape::kCapsule:
      s = std::make_unique<btCapsuleShapeX>(p.radius_m, p.length_m);
      break;
    case PartShape::kHull: {
      // Bullet inflates a hull by its margin; shrink the faces by the margin first so the
      // collision surface stays where the file puts it.
      std::vector<double> coords;
      for (const auto& q : p.hull_points_m) coords.insert(coords.end(), {q.x(), q.y(), q.z()});
      btConvexHullComputer shrunk;
      shrunk.compute(coords.data(), 3 * sizeof(double), static_cast<int>(p.hull_points_m.size()), kCollisionMargin, 0.25);
      auto hull = std::make_unique<btConvexHullShape>();
      for (int i = 0; i < shrunk.vertices.size(); ++i) hull->addPoint(shrunk.vertices[i], false);
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      s = std::move(hull);
      break;
    }
  }
  // Box and cylinder margins lie inside the shape; hull margins add outside (0.5 mm at most).
  if (p.shape != PartShape::kSphere && p.shape != PartShape::kCapsule) s->setMargin(kCollisionMargin);
  return s;
}

// The principal frame (origin at the centre of mass, axes along the principal axes, in the body
// frame) and principal moments of a body with mesh parts: each mesh contributes its mass, centre
// and tensor from its triangles (divergence theorem, scene::MeshPartInfo) once, through the piece
// that owns it; the other pieces of a mesh add nothing of their own; primitive parts contribute
// Bullet's own inertia of their shape, as calculatePrincipalAxisTransform would take it.
void mesh_principal_axes(const std::vector<ObjectPart>& parts,
                         const std::vector<std::unique_ptr<btCollisionShape>>& shapes, btTransform& principal,
                         btVector3& inertia) {
  struct Mass {
    double m;
    Eigen::Vector3d c;
    Eigen::Matrix3d tensor;  // about c, body-frame axes
  };
  std::vector<Mass> masses;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const ObjectPart& p = parts[i];
    const Eigen::Matrix3d r = p.pose.linear();
    if (p.mesh) {
      if (!p.mesh_owner) continue;
      masses.push_back({p.mesh->mass_kg, p.pose * p.mesh->com_in_owner_m, r * p.mesh->inertia_in_owner_kg_m2 * r.transpose()});
      continue;
    }
    btVector3 local(0, 0, 0);
    shapes[i]->calculateLocalInertia(p.mass_kg, local);
    masses.push_back({p.mass_kg, p.pose.translation(), r * to_eigen(local).asDiagonal() * r.transpose()});
  }
  double total = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (const Mass& m : masses) {
    total += m.m;
    com += m.m * m.c;
  }
  com /= total;
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  for (const Mass& m : masses) {
    const Eigen::Vector3d d = m.c - com;  // parallel axes
    tensor += m.tensor + m.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (tensor + tensor.transpose()));
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = axes;
  frame.translation() = com;
  principal = to_bt(frame);
  inertia = to_bt(Eigen::Vector3d(eig.eigenvalues()));
}

}  // namespace

std::unique_ptr<SimBody> make_body(std::string name, BodyKind kind, std::vector<ObjectPart> parts,
                                   const Eigen::Isometry3d& frame_pose, double friction) {
  if (parts.empty()) throw std::invalid_argument("body '" + name + "' has no parts");
  auto b = std::make_unique<SimBody>();
  b->name = std::move(name);
  b->kind = kind;
  b->parts = std::move(parts);

  double total_mass = 0;
  for (const auto& p : b->parts) total_mass += p.mass_kg;
  const bool dynamic = kind != BodyKind::kStatic && total_mass > 0;

  // Children in the body frame first; for a dynamic body, move the compound's origin to the
  // centre of mass with principal axes, as Bullet's inertia model requires.
  btCompoundShape frame_compound(false);
  for (const auto& p : b->parts) {
    b->child_shapes.push_back(make_child(p));
    frame_compound.addChildShape(to_bt(p.pose), b->child_shapes.back().get());
  }
  btTransform principal;
  principal.setIdentity();
  btVector3 inertia(0, 0, 0);
  const bool has_mesh = std::any_of(b->parts.begin(), b->parts.end(), [](const ObjectPart& p) { return p.mesh_owner; });
  if (dynamic && has_mesh) {
    // The mesh's own inertia, not Bullet's estimate from its convex pieces (their bounding boxes).
    mesh_principal_axes(b->parts, b->child_shapes, principal, inertia);
  } else if (dynamic) {
    std::vector<btScalar> masses;
    for (const auto& p : b->parts) masses.push_back(p.mass_kg);
    frame_compound.calculatePrincipalAxisTransform(masses.data(), principal, inertia);
  }
  b->shape = std::make_unique<btCompoundShape>(false);
  for (std::size_t i = 0; i < b->parts.size(); ++i) {
    b->shape->addChildShape(principal.inverse() * to_bt(b->parts[i].pose), b->child_shapes[i].get());
  }
  b->shape->setMargin(kCollisionMargin);
  b->frame_in_com = to_eigen(principal.inverse());

  const Eigen::Isometry3d com = frame_pose * to_eigen(principal);
  b->motion_state = std::make_unique<btDefaultMotionState>(to_bt(com));
  btRigidBody::btRigidBodyConstructionInfo info(dynamic ? total_mass : 0.0, b->motion_state.get(),
                                                b->shape.get(), inertia);
  info.m_friction = friction;
  info.m_restitution = 0.0;
  b->body = std::make_unique<btRigidBody>(info);
  b->body->setWorldTransform(to_bt(com));
  b->body->setUserPointer(b.get());  // contact manifolds lead back to the SimBody
  if (dynamic) b->body->setActivationState(DISABLE_DEACTIVATION);
  // Bullet solves contacts up to this far apart (speculatively, default: any distance); at 1 kHz
  // nothing moves more than a fraction of a millimetre per step, so nearly-touching pairs (pads a
  // hair apart, a tool above the table) need no solver rows.
  b->body->setContactProcessingThreshold(kContactProcessingThreshold);
  return b;
}

}  // namespace tactus::world
