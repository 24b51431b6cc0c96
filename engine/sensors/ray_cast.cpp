#include "engine/sensors/ray_cast.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/mesh_surface.hpp"

namespace tactus::sensors {

using scene::PartShape;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Slab test on one axis; narrows [t_in, t_out]. Returns false when the slab is missed.
bool slab(double o, double d, double lo, double hi, double& t_in, double& t_out) {
  if (std::abs(d) < 1e-15) return o >= lo && o <= hi;
  double t0 = (lo - o) / d;
  double t1 = (hi - o) / d;
  if (t0 > t1) std::swap(t0, t1);
  t_in = std::max(t_in, t0);
  t_out = std::min(t_out, t1);
  return t_in <= t_out;
}

// Line against the infinite cylinder y^2 + z^2 = r^2 (axis x).
bool infinite_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double& t_in, double& t_out) {
  const double a = d.y() * d.y() + d.z() * d.z();
  const double c = o.y() * o.y() + o.z() * o.z() - r * r;
  if (a < 1e-15) {
    if (c > 0) return false;
    return true;  // parallel to the axis and inside: no radial limit
  }
  const double b = o.y() * d.y() + o.z() * d.z();
  const double disc = b * b - a * c;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  t_in = std::max(t_in, (-b - s) / a);
  t_out = std::min(t_out, (-b + s) / a);
  return t_in <= t_out;
}

bool sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double& t_in, double& t_out) {
  const double b = o.dot(d);
  const double c = o.squaredNorm() - r * r;
  const double disc = b * b - c;
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  t_in = -b - s;
  t_out = -b + s;
  return true;
}

}  // namespace

std::vector<RayPart> make_ray_parts(const std::vector<scene::ObjectPart>& parts) {
  std::vector<RayPart> out;
  out.reserve(parts.size());
  for (const auto& p : parts) {
    RayPart r;
    r.shape = p.shape;
    r.pose_in_body = p.pose;
    if (p.mesh) {
      if (!p.mesh_owner) continue;
      r.mesh = p.mesh->surface;
      r.pose_in_body = p.pose * Eigen::Translation3d(p.mesh->surface_offset_m);
      r.bounding_radius = r.mesh->bounding_radius();
      out.push_back(std::move(r));
      continue;
    }
    switch (p.shape) {
      case PartShape::kBox:
        r.half_extents = p.half_extents_m;
        r.bounding_radius = p.half_extents_m.norm();
        break;
      case PartShape::kCylinder:
      case PartShape::kCapsule:
        r.radius = p.radius_m;
        r.half_length = 0.5 * p.length_m;
        r.bounding_radius = std::hypot(r.half_length, r.radius) + (p.shape == PartShape::kCapsule ? r.radius : 0.0);
        break;
      case PartShape::kSphere:
        r.radius = p.radius_m;
        r.bounding_radius = p.radius_m;
        break;
      case PartShape::kHull: {
        // Faces of the hull (Bullet's hull computer, robust for thin and small hulls), each as an
        // outward plane n . p + d = 0 from Newell's normal of its vertex loop.
        std::vector<double> coords;
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (const auto& q : p.hull_points_m) {
          coords.insert(coords.end(), {q.x(), q.y(), q.z()});
          centroid += q;
          r.bounding_radius = std::max(r.bounding_radius, q.norm());
        }
        centroid /= static_cast<double>(p.hull_points_m.size());
        btConvexHullComputer hull;
        hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(p.hull_points_m.size()), 0.0, 0.0);
        for (int f = 0; f < hull.faces.size(); ++f) {
          const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
          const btConvexHullComputer::Edge* e = first;
          Eigen::Vector3d n = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
          int count = 0;
          do {
            const btVector3& a = hull.vertices[e->getSourceVertex()];
            const btVector3& b = hull.vertices[e->getTargetVertex()];
            n += Eigen::Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                                 (a.x() - b.x()) * (a.y() + b.y()));
            mean += Eigen::Vector3d(a.x(), a.y(), a.z());
            ++count;
            e = e->getNextEdgeOfFace();
          } while (e != first && count < 1000);
          if (n.norm() <= 0) continue;
          n.normalize();
          mean /= count;
          if (n.dot(centroid - mean) > 0) n = -n;  // outward
          r.planes.emplace_back(n.x(), n.y(), n.z(), -n.dot(mean));
        }
        break;
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

bool intersect_line(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t_in,
                    double& t_out, double t_max) {
  t_in = -kInf;
  t_out = kInf;
  if (part.mesh) return part.mesh->chord_until(o, d, t_max, t_in, t_out);
  switch (part.shape) {
    case PartShape::kBox:
      for (int k = 0; k < 3; ++k) {
        if (!slab(o[k], d[k], -part.half_extents[k], part.half_extents[k], t_in, t_out)) return false;
      }
      return true;
    case PartShape::kCylinder:
      if (!slab(o.x(), d.x(), -part.half_length, part.half_length, t_in, t_out)) return false;
      return infinite_cylinder(o, d, part.radius, t_in, t_out);
    case PartShape::kSphere:
      return sphere(o, d, part.radius, t_in, t_out);
    case PartShape::kCapsule: {
      // Convex, so its chord is the hull of the chords of its three pieces.
      bool hit = false;
      double a = -kInf, b = kInf;
      if (slab(o.x(), d.x(), -part.half_length, part.half_length, a, b) && infinite_cylinder(o, d, part.radius, a, b)) {
        t_in = a;
        t_out = b;
        hit = true;
      }
      for (double sx : {-part.half_length, part.half_length}) {
        double s0 = 0, s1 = 0;
        if (sphere(o - Eigen::Vector3d(sx, 0, 0), d, part.radius, s0, s1)) {
          t_in = hit ? std::min(t_in, s0) : s0;
          t_out = hit ? std::max(t_out, s1) : s1;
          hit = true;
        }
      }
      return hit;
    }
    case PartShape::kHull:
      for (const auto& pl : part.planes) {
        const double denom = pl.head<3>().dot(d);
        const double dist = pl.head<3>().dot(o) + pl[3];
        if (std::abs(denom) < 1e-15) {
          if (dist > 0) return false;
          continue;
        }
        const double t = -dist / denom;
        if (denom < 0) t_in = std::max(t_in, t);
        else t_out = std::min(t_out, t);
        if (t_in > t_out) return false;
      }
      return true;
  }
  return false;
}

}  // namespace tactus::sensors
