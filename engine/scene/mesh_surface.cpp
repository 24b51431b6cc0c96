#include "engine/scene/mesh_surface.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "algorithms/common/error.hpp"

namespace tactus::scene {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string point_text(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g, %.6g)", p.x(), p.y(), p.z());
  return buf;
}

// Welds vertices at exactly equal positions (files repeat a vertex per face or per normal).
TriangleMesh weld(const aiMesh& m) {
  TriangleMesh out;
  std::map<std::array<double, 3>, int> index_of;
  std::vector<int> remap(m.mNumVertices);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    const std::array<double, 3> key = {m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z};
    auto [it, inserted] = index_of.emplace(key, static_cast<int>(out.vertices.size()));
    if (inserted) out.vertices.emplace_back(key[0], key[1], key[2]);
    remap[i] = it->second;
  }
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines of the file are not surface
    out.triangles.emplace_back(remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]);
  }
  return out;
}

}  // namespace

std::vector<TriangleMesh> read_mesh_file_groups(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  if (ext != ".obj" && ext != ".stl") {
    throw InputError(path.string() + ": a mesh file must be .obj or .stl (found '" + path.extension().string() + "')");
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path.string() + ": mesh file not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate);
  if (scene == nullptr) {
    throw InputError(path.string() + ": not a readable " + ext.substr(1) + " mesh (" + importer.GetErrorString() + ")");
  }
  std::vector<TriangleMesh> groups;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    TriangleMesh g = weld(*scene->mMeshes[i]);
    if (!g.triangles.empty()) groups.push_back(std::move(g));
  }
  if (groups.empty()) throw InputError(path.string() + ": holds no triangles (not a mesh)");
  return groups;
}

TriangleMesh read_mesh_file(const std::filesystem::path& path) {
  TriangleMesh all;
  std::map<std::array<double, 3>, int> index_of;
  for (const auto& g : read_mesh_file_groups(path)) {
    std::vector<int> remap(g.vertices.size());
    for (std::size_t i = 0; i < g.vertices.size(); ++i) {
      const Eigen::Vector3d& v = g.vertices[i];
      auto [it, inserted] = index_of.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, static_cast<int>(all.vertices.size()));
      if (inserted) all.vertices.push_back(v);
      remap[i] = it->second;
    }
    for (const auto& t : g.triangles) all.triangles.emplace_back(remap[t[0]], remap[t[1]], remap[t[2]]);
  }
  return all;
}

void check_and_orient_solid(TriangleMesh& mesh, const std::string& where) {
  if (mesh.triangles.size() < 4) throw InputError(where + ": a closed mesh needs at least 4 triangles (found " + std::to_string(mesh.triangles.size()) + ")");
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  const double diag = box.diagonal().norm();
  if (!(diag > 0)) throw InputError(where + ": the mesh has no extent (zero volume)");
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    const auto& t = mesh.triangles[k];
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const double area2 = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
    if (!(area2 > 1e-14 * diag * diag)) {
      throw InputError(where + ": triangle " + std::to_string(k + 1) + " at " + point_text(a) +
                       " is degenerate (zero area); a solid's triangles must each span an area");
    }
  }
  // Directed edges: a closed, consistently oriented surface traverses each edge once each way.
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) ++directed[key(t[e], t[(e + 1) % 3])];
  }
  for (const auto& [k, count] : directed) {
    const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
    const auto back = directed.find(key(b, a));
    const int reverse = back == directed.end() ? 0 : back->second;
    std::string what;
    if (count > 1) what = "is traversed " + std::to_string(count) + " times in one direction (non-manifold or inconsistently oriented triangles)";
    else if (reverse == 0) what = "belongs to one triangle only (the mesh is open: a hole or a border)";
    else if (reverse > 1) continue;  // reported from the other direction
    if (!what.empty()) {
      throw InputError(where + ": the edge " + point_text(mesh.vertices[a]) + " - " + point_text(mesh.vertices[b]) + " " + what +
                       "; a solid needs a closed surface whose every edge joins exactly two triangles");
    }
  }
  const MassProperties mp = mass_properties(mesh);
  if (std::abs(mp.volume_m3) <= 1e-9 * diag * diag * diag) {
    throw InputError(where + ": the mesh encloses zero volume");
  }
  if (mp.volume_m3 < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
}

MassProperties mass_properties(const TriangleMesh& mesh) {
  // Divergence theorem over tetrahedra (reference point, triangle): signed volume, first and second
  // moments; the reference point is the bounding box centre so far-off meshes lose no digits.
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  const Eigen::Vector3d ref = box.isEmpty() ? Eigen::Vector3d::Zero().eval() : box.center().eval();
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - ref, b = mesh.vertices[t[1]] - ref, c = mesh.vertices[t[2]] - ref;
    const double det = a.dot(b.cross(c));
    volume += det / 6.0;
    const Eigen::Vector3d s = a + b + c;
    first += det / 24.0 * s;
    second += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties mp;
  mp.volume_m3 = volume;
  if (volume == 0) return mp;
  const Eigen::Vector3d com_rel = first / volume;
  const Eigen::Matrix3d second_com = second - volume * com_rel * com_rel.transpose();
  mp.center_of_mass = ref + com_rel;
  mp.inertia_about_com = second_com.trace() * Eigen::Matrix3d::Identity() - second_com;
  if (volume < 0) {  // inward triangles: the same solid
    mp.volume_m3 = -volume;
    mp.inertia_about_com = -mp.inertia_about_com;
  }
  return mp;
}

MassProperties hull_mass_properties(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> coords;
  for (const auto& q : points) coords.insert(coords.end(), {q.x(), q.y(), q.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()), 0.0, 0.0);
  TriangleMesh m;
  for (int i = 0; i < hull.vertices.size(); ++i) m.vertices.emplace_back(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const int v0 = first->getSourceVertex();
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    int guard = 0;
    while (e->getTargetVertex() != v0 && guard++ < 1000) {
      m.triangles.emplace_back(v0, e->getSourceVertex(), e->getTargetVertex());
      e = e->getNextEdgeOfFace();
    }
  }
  return mass_properties(m);
}

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

MeshSurface::MeshSurface(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  std::vector<double> coords;
  std::vector<int> indices;
  for (const auto& v : mesh_.vertices) {
    coords.insert(coords.end(), {v.x(), v.y(), v.z()});
    bounding_radius_ = std::max(bounding_radius_, v.norm());
    box_.extend(v);
  }
  for (const auto& t : mesh_.triangles) indices.insert(indices.end(), {t[0], t[1], t[2]});
  std::string bytes;
  bytes.append(reinterpret_cast<const char*>(coords.data()), coords.size() * sizeof(double));
  bytes.append(reinterpret_cast<const char*>(indices.data()), indices.size() * sizeof(int));
  hash_ = fnv1a64(bytes);
  order_.resize(mesh_.triangles.size());
  for (std::size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<int>(k);
  nodes_.reserve(2 * order_.size() / 4 + 1);
  build(0, static_cast<int>(order_.size()));
}

MeshSurface::~MeshSurface() = default;

int MeshSurface::build(int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centres;
  auto centre = [&](int t) {
    const auto& tri = mesh_.triangles[static_cast<std::size_t>(t)];
    return ((mesh_.vertices[tri[0]] + mesh_.vertices[tri[1]] + mesh_.vertices[tri[2]]) / 3.0).eval();
  };
  for (int k = first; k < first + count; ++k) {
    const auto& tri = mesh_.triangles[static_cast<std::size_t>(order_[k])];
    for (int e = 0; e < 3; ++e) box.extend(mesh_.vertices[tri[e]]);
    centres.extend(centre(order_[k]));
  }
  nodes_[index].box = box;
  constexpr int kLeaf = 4;
  if (count <= kLeaf) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count, [&](int a, int b) {
    const double ca = centre(a)[axis], cb = centre(b)[axis];
    return ca < cb || (ca == cb && a < b);  // ties by index: the same tree on every run
  });
  build(first, half);
  const int right = build(first + half, count - half);
  nodes_[index].right = right;
  return index;
}

namespace {

struct Crossing {
  double t;
  int sign;  // +1 entering the solid, -1 leaving it
};

// The crossings of one line: the first 32 in place (no allocation per ray), the rest on the heap.
class CrossingList {
 public:
  void push_back(const Crossing& c) {
    if (size_ < kInPlace) {
      in_place_[size_++] = c;
      return;
    }
    if (size_ == kInPlace) heap_.assign(in_place_.begin(), in_place_.end());
    heap_.push_back(c);
    ++size_;
  }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  Crossing* begin() { return size_ <= kInPlace ? in_place_.data() : heap_.data(); }
  Crossing* end() { return begin() + size_; }

 private:
  static constexpr std::size_t kInPlace = 32;
  std::array<Crossing, kInPlace> in_place_{};
  std::vector<Crossing> heap_;
  std::size_t size_ = 0;
};

}  // namespace

bool MeshSurface::chord_until(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double& t_in,
                              double& t_out) const {
  if (nodes_.empty()) return false;
  const Eigen::Vector3d inv(1.0 / d.x(), 1.0 / d.y(), 1.0 / d.z());
  // A limit before the origin would cut a chord short of the exit that chord() looks for (t > 0).
  t_max = std::max(t_max, 0.0);
  // A box whose every point lies farther than this along the line holds no crossing up to t_max
  // (the margin covers the rounding of a triangle's t against its box's slabs).
  const double prune_t = t_max + 1e-9;
  bool beyond = false;  // some crossing may lie past t_max (pruned or dropped)
  // Line against a box: the parameter interval inside it (IEEE infinities handle d[k] = 0).
  auto enters = [&](const Eigen::AlignedBox3d& b) {
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      double a = (b.min()[k] - o[k]) * inv[k], c = (b.max()[k] - o[k]) * inv[k];
      if (std::isnan(a) || std::isnan(c)) {  // 0 * inf: o on the slab's face with d parallel to it
        if (o[k] < b.min()[k] || o[k] > b.max()[k]) return false;
        continue;
      }
      if (a > c) std::swap(a, c);
      lo = std::max(lo, a);
      hi = std::min(hi, c);
      if (lo > hi) return false;
      if (lo > prune_t) {
        beyond = true;
        return false;
      }
    }
    return true;
  };
  // Crossings on the stack (a tactile ray meets a handle a few times); a heap vector only past that.
  CrossingList hits;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int index = stack[--top];
    const Node& node = nodes_[static_cast<std::size_t>(index)];
    if (!enters(node.box)) continue;
    if (node.right >= 0) {
      if (top + 2 > 64) throw std::logic_error("mesh tree deeper than 64 levels");
      stack[top++] = node.right;
      stack[top++] = index + 1;  // the left child follows its parent
      continue;
    }
    for (int k = node.first; k < node.first + node.count; ++k) {
      // Moeller-Trumbore, edges inclusive.
      const auto& tri = mesh_.triangles[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
      const Eigen::Vector3d& a = mesh_.vertices[tri[0]];
      const Eigen::Vector3d e1 = mesh_.vertices[tri[1]] - a, e2 = mesh_.vertices[tri[2]] - a;
      const Eigen::Vector3d p = d.cross(e2);
      const double det = e1.dot(p);
      if (std::abs(det) < 1e-300) continue;  // the line lies in the triangle's plane
      const double f = 1.0 / det;
      const Eigen::Vector3d sv = o - a;
      const double u = sv.dot(p) * f;
      if (u < 0.0 || u > 1.0) continue;
      const Eigen::Vector3d q = sv.cross(e1);
      const double v = d.dot(q) * f;
      if (v < 0.0 || u + v > 1.0) continue;
      // det = -d . (e1 x e2): positive when the line runs against the outward normal (entering).
      const double t = e2.dot(q) * f;
      if (!(t <= t_max)) {  // only the crossings chord() sorts first
        beyond = true;
        continue;
      }
      hits.push_back({t, det > 0 ? 1 : -1});
    }
  }
  if (hits.empty()) return false;
  std::sort(hits.begin(), hits.end(), [](const Crossing& x, const Crossing& y) { return x.t < y.t || (x.t == y.t && x.sign > y.sign); });
  // A line through an edge or vertex crosses several triangles at one point: count such a crossing
  // once per direction.
  const double reach = o.norm() + bounding_radius_;
  const double eps = 1e-12 * (reach + 1.0);
  int depth = 0;
  double start = -reach;
  double last_t[2] = {-1e300, -1e300};
  for (const Crossing& h : hits) {
    double& last = last_t[h.sign > 0 ? 0 : 1];
    if (h.t - last <= eps) continue;
    last = h.t;
    const int before = depth;
    depth += h.sign;
    if (before <= 0 && depth > 0) start = h.t;
    if (before > 0 && depth <= 0 && h.t > 0) {
      t_in = start;
      t_out = h.t;
      return true;
    }
  }
  // Inside the solid at t_max: chord() would close this chord at a crossing past t_max.
  if (beyond && depth > 0) {
    t_in = start;
    t_out = std::numeric_limits<double>::infinity();
    return true;
  }
  return false;
}

}  // namespace tactus::scene
