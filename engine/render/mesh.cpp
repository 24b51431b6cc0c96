#include "engine/render/mesh.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/scene/mesh_surface.hpp"

namespace tactus::render {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr double kPi = std::numbers::pi;

void add_quad(MeshData& m, const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& d,
              const Vector3f& n) {
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (const Vector3f* p : {&a, &b, &c, &d}) {
    m.positions.push_back(*p);
    m.normals.push_back(n);
  }
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

MeshData box_mesh(const Vector3d& h) {
  MeshData m;
  const Vector3f e = h.cast<float>();
  // For each axis and sign, a face whose corners run counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (float s : {-1.0f, 1.0f}) {
      Vector3f n = Vector3f::Zero();
      n[axis] = s;
      auto corner = [&](float cu, float cv) {
        Vector3f p;
        p[axis] = s * e[axis];
        p[u] = cu * e[u];
        p[v] = cv * e[v];
        return p;
      };
      if (s > 0) {
        add_quad(m, corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), n);
      } else {
        add_quad(m, corner(-1, -1), corner(-1, 1), corner(1, 1), corner(1, -1), n);
      }
    }
  }
  return m;
}

// A surface of revolution about the x axis: profile points (x, radius) with normals (nx, nr),
// from x = -end to x = +end. Rings of `segments` vertices, triangles between consecutive rings.
MeshData revolve(const std::vector<Eigen::Vector2d>& profile, const std::vector<Eigen::Vector2d>& normals,
                 int segments) {
  MeshData m;
  const int rings = static_cast<int>(profile.size());
  for (int i = 0; i < rings; ++i) {
    for (int k = 0; k <= segments; ++k) {
      const double phi = 2.0 * kPi * k / segments;
      const double c = std::cos(phi), s = std::sin(phi);
      m.positions.emplace_back(static_cast<float>(profile[i].x()), static_cast<float>(profile[i].y() * c),
                               static_cast<float>(profile[i].y() * s));
      m.normals.push_back(Vector3d(normals[i].x(), normals[i].y() * c, normals[i].y() * s).normalized().cast<float>());
    }
  }
  const int stride = segments + 1;
  for (int i = 0; i + 1 < rings; ++i) {
    for (int k = 0; k < segments; ++k) {
      const auto a = static_cast<std::uint32_t>(i * stride + k);
      const auto b = static_cast<std::uint32_t>((i + 1) * stride + k);
      // Outward orientation for a profile running from -x to +x with positive radius.
      m.indices.insert(m.indices.end(), {a, a + 1, b + 1, a, b + 1, b});
    }
  }
  return m;
}

MeshData disc(double x, double r, double nx, int segments) {
  MeshData m;
  const Vector3f n(static_cast<float>(nx), 0, 0);
  m.positions.emplace_back(static_cast<float>(x), 0.0f, 0.0f);
  m.normals.push_back(n);
  for (int k = 0; k < segments; ++k) {
    const double phi = 2.0 * kPi * k / segments;
    m.positions.emplace_back(static_cast<float>(x), static_cast<float>(r * std::cos(phi)),
                             static_cast<float>(r * std::sin(phi)));
    m.normals.push_back(n);
  }
  for (int k = 0; k < segments; ++k) {
    const auto a = static_cast<std::uint32_t>(1 + k);
    const auto b = static_cast<std::uint32_t>(1 + (k + 1) % segments);
    if (nx > 0) {
      m.indices.insert(m.indices.end(), {0u, a, b});
    } else {
      m.indices.insert(m.indices.end(), {0u, b, a});
    }
  }
  return m;
}

MeshData cylinder_mesh(double r, double length, int segments) {
  const double h = 0.5 * length;
  MeshData m = revolve({{-h, r}, {h, r}}, {{0, 1}, {0, 1}}, segments);
  m.append(disc(-h, r, -1.0, segments));
  m.append(disc(h, r, 1.0, segments));
  return m;
}

// Sphere (half_length 0) or capsule: two hemispheres of radius r centred at x = -/+ half_length.
MeshData capsule_mesh(double r, double half_length, int segments, int rings) {
  std::vector<Eigen::Vector2d> profile, normals;
  const int cap_rings = std::max(2, rings / 2);
  for (int i = 0; i <= cap_rings; ++i) {  // left cap: angle from -90 (pole) to 0 (equator)
    const double a = -0.5 * kPi + 0.5 * kPi * i / cap_rings;
    profile.emplace_back(-half_length + r * std::sin(a), r * std::cos(a));
    normals.emplace_back(std::sin(a), std::cos(a));
  }
  for (int i = 0; i <= cap_rings; ++i) {  // right cap: 0 .. 90
    const double a = 0.5 * kPi * i / cap_rings;
    profile.emplace_back(half_length + r * std::sin(a), r * std::cos(a));
    normals.emplace_back(std::sin(a), std::cos(a));
  }
  return revolve(profile, normals, segments);
}

std::string number_key(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

void MeshData::append(const MeshData& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (auto i : other.indices) indices.push_back(base + i);
}

MeshData convex_hull_mesh(const std::vector<Eigen::Vector3d>& points) {
  MeshData m;
  if (points.size() < 4) return m;
  std::vector<btScalar> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), static_cast<int>(3 * sizeof(btScalar)), static_cast<int>(points.size()), 0, 0);
  if (hull.faces.size() < 4) return m;
  Vector3d centroid = Vector3d::Zero();
  for (int i = 0; i < hull.vertices.size(); ++i) {
    centroid += Vector3d(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  }
  centroid /= hull.vertices.size();
  for (int f = 0; f < hull.faces.size(); ++f) {
    std::vector<Vector3d> poly;
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* e = first;
    do {
      const btVector3& v = hull.vertices[e->getSourceVertex()];
      poly.emplace_back(v.x(), v.y(), v.z());
      e = e->getNextEdgeOfFace();
    } while (e != first && poly.size() < 1024);
    if (poly.size() < 3) continue;
    Vector3d n = Vector3d::Zero();  // Newell's normal
    Vector3d face_centre = Vector3d::Zero();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vector3d& a = poly[i];
      const Vector3d& b = poly[(i + 1) % poly.size()];
      n += Vector3d((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()),
                    (a.x() - b.x()) * (a.y() + b.y()));
      face_centre += a;
    }
    face_centre /= static_cast<double>(poly.size());
    if (n.norm() < 1e-15) continue;
    n.normalize();
    const bool flip = n.dot(face_centre - centroid) < 0;
    if (flip) {
      std::reverse(poly.begin(), poly.end());
      n = -n;
    }
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const auto& p : poly) {
      m.positions.push_back(p.cast<float>());
      m.normals.push_back(n.cast<float>());
    }
    for (std::uint32_t i = 1; i + 1 < poly.size(); ++i) {
      m.indices.insert(m.indices.end(), {base, base + i, base + i + 1});
    }
  }
  return m;
}

namespace {

// A mesh part's original triangles, flat shaded (the owner piece draws them; the other pieces are
// collision only and draw nothing).
MeshData surface_mesh(const scene::ObjectPart& part) {
  MeshData m;
  if (!part.mesh_owner || !part.mesh->surface) return m;
  const scene::TriangleMesh& tm = part.mesh->surface->mesh();
  const Vector3d& offset = part.mesh->surface_offset_m;  // the triangles' frame in the part's
  for (const auto& t : tm.triangles) {
    const Vector3d a = tm.vertices[t[0]] + offset;
    const Vector3d b = tm.vertices[t[1]] + offset;
    const Vector3d c = tm.vertices[t[2]] + offset;
    const Vector3f n = (b - a).cross(c - a).normalized().cast<float>();
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const Vector3d* p : {&a, &b, &c}) {
      m.positions.push_back(p->cast<float>());
      m.normals.push_back(n);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
  }
  return m;
}

}  // namespace

MeshData tessellate(const scene::ObjectPart& part, const TessellationOptions& options) {
  if (part.mesh) return surface_mesh(part);
  const int seg = std::max(6, options.segments);
  const int rings = std::max(4, options.rings);
  switch (part.shape) {
    case scene::PartShape::kBox:
      return box_mesh(part.half_extents_m);
    case scene::PartShape::kCylinder:
      return cylinder_mesh(part.radius_m, part.length_m, seg);
    case scene::PartShape::kSphere:
      return capsule_mesh(part.radius_m, 0.0, seg, rings);
    case scene::PartShape::kCapsule:
      return capsule_mesh(part.radius_m, 0.5 * part.length_m, seg, rings);
    case scene::PartShape::kHull:
      return convex_hull_mesh(part.hull_points_m);
  }
  return {};
}

std::string geometry_key(const scene::ObjectPart& part) {
  if (part.mesh) {
    if (!part.mesh_owner || !part.mesh->surface) return "mesh-piece";
    char hash[40];
    std::snprintf(hash, sizeof hash, "mesh:%016llx@", static_cast<unsigned long long>(part.mesh->surface->content_hash()));
    const Vector3d& o = part.mesh->surface_offset_m;
    return hash + number_key(o.x()) + "," + number_key(o.y()) + "," + number_key(o.z());
  }
  switch (part.shape) {
    case scene::PartShape::kBox:
      return "box:" + number_key(part.half_extents_m.x()) + "," + number_key(part.half_extents_m.y()) + "," +
             number_key(part.half_extents_m.z());
    case scene::PartShape::kCylinder:
      return "cyl:" + number_key(part.radius_m) + "," + number_key(part.length_m);
    case scene::PartShape::kSphere:
      return "sph:" + number_key(part.radius_m);
    case scene::PartShape::kCapsule:
      return "cap:" + number_key(part.radius_m) + "," + number_key(part.length_m);
    case scene::PartShape::kHull: {
      std::string k = "hull:";
      for (const auto& p : part.hull_points_m) {
        k += number_key(p.x()) + "," + number_key(p.y()) + "," + number_key(p.z()) + ";";
      }
      return k;
    }
  }
  return "?";
}

std::optional<double> intersect(const MeshData& mesh, const Ray& ray) {
  std::optional<double> best;
  const Vector3d& o = ray.origin;
  const Vector3d& d = ray.direction;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {  // Moeller-Trumbore
    const Vector3d a = mesh.positions[mesh.indices[t]].cast<double>();
    const Vector3d b = mesh.positions[mesh.indices[t + 1]].cast<double>();
    const Vector3d c = mesh.positions[mesh.indices[t + 2]].cast<double>();
    const Vector3d e1 = b - a, e2 = c - a;
    const Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const double inv = 1.0 / det;
    const Vector3d s = o - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Vector3d q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double dist = e2.dot(q) * inv;
    if (dist >= 0.0 && (!best || dist < *best)) best = dist;
  }
  return best;
}

}  // namespace tactus::render
