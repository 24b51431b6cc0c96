#include "engine/scene/mesh_decomposition.hpp"

#include <HACD/hacdHACD.h>

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"

namespace tactus::scene {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::string HacdParams::key() const {
  return "min_hulls=" + std::to_string(min_hulls) + " concavity=" + fmt("%.17g", concavity) +
         " max_triangles=" + std::to_string(max_triangles);
}

namespace {

// A coarse copy of a mesh for HACD, whose run time grows about with the square of the triangle
// count: vertices clustered on a grid (each cluster at the mean of its vertices), collapsed and
// repeated triangles dropped; `coarse_of` maps each original vertex to its cluster.
struct CoarseMesh {
  TriangleMesh mesh;
  std::vector<int> coarse_of;
};

CoarseMesh cluster_vertices(const TriangleMesh& mesh, double cell) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  CoarseMesh c;
  std::map<std::array<long long, 3>, int> index_of;
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  c.coarse_of.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d g = (mesh.vertices[i] - box.min()) / cell;
    const std::array<long long, 3> key = {std::llround(std::floor(g.x())), std::llround(std::floor(g.y())), std::llround(std::floor(g.z()))};
    auto [it, inserted] = index_of.emplace(key, static_cast<int>(sum.size()));
    if (inserted) {
      sum.emplace_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    sum[it->second] += mesh.vertices[i];
    ++count[it->second];
    c.coarse_of[i] = it->second;
  }
  for (std::size_t k = 0; k < sum.size(); ++k) c.mesh.vertices.push_back(sum[k] / count[k]);
  std::map<std::array<int, 3>, int> seen;
  std::vector<Eigen::Vector3i> tris;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i q(c.coarse_of[t[0]], c.coarse_of[t[1]], c.coarse_of[t[2]]);
    if (q[0] == q[1] || q[1] == q[2] || q[0] == q[2]) continue;
    std::array<int, 3> key = {q[0], q[1], q[2]};
    std::sort(key.begin(), key.end());
    if (seen[key]++ == 0) tris.push_back(q);
  }
  for (const auto& q : tris) {
    std::array<int, 3> key = {q[0], q[1], q[2]};
    std::sort(key.begin(), key.end());
    if (seen[key] == 1) c.mesh.triangles.push_back(q);  // a triangle and its twin cancel
  }
  return c;
}

CoarseMesh coarse_for_hacd(const TriangleMesh& mesh, int max_triangles) {
  if (static_cast<int>(mesh.triangles.size()) <= max_triangles) {
    CoarseMesh c{mesh, {}};
    c.coarse_of.resize(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) c.coarse_of[i] = static_cast<int>(i);
    return c;
  }
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices) box.extend(v);
  double cell = box.diagonal().norm() / 400.0;
  for (;;) {
    CoarseMesh c = cluster_vertices(mesh, cell);
    if (static_cast<int>(c.mesh.triangles.size()) <= max_triangles) return c;
    cell *= 1.2;
  }
}

}  // namespace

ConvexPieces decompose_hacd(const TriangleMesh& mesh, const HacdParams& params) {
  const CoarseMesh coarse = coarse_for_hacd(mesh, params.max_triangles);
  std::vector<HACD::Vec3<HACD::Real>> points;
  std::vector<HACD::Vec3<long>> triangles;
  points.reserve(coarse.mesh.vertices.size());
  for (const auto& v : coarse.mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  for (const auto& t : coarse.mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  if (triangles.size() < 4) throw InputError("the mesh is too small to decompose");
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  hacd.SetNClusters(static_cast<std::size_t>(params.min_hulls));
  hacd.SetNVerticesPerCH(100);
  hacd.SetConcavity(params.concavity);
  hacd.SetAddExtraDistPoints(false);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(false);
  if (!hacd.Compute()) throw InputError("HACD could not decompose the mesh");
  // HACD partitions the (coarse) triangles; each piece is the exact convex hull of the original
  // vertices of its triangles (HACD's own hulls are simplified and may stand proud of the mesh).
  const std::size_t clusters = hacd.GetNClusters();
  const long* partition = hacd.GetPartition();
  std::vector<std::vector<char>> uses(clusters, std::vector<char>(coarse.mesh.vertices.size(), 0));
  for (std::size_t t = 0; t < coarse.mesh.triangles.size(); ++t) {
    const long p = partition[t];
    if (p < 0 || static_cast<std::size_t>(p) >= clusters) continue;
    for (int k = 0; k < 3; ++k) uses[static_cast<std::size_t>(p)][static_cast<std::size_t>(coarse.mesh.triangles[t][k])] = 1;
  }
  ConvexPieces pieces;
  for (std::size_t p = 0; p < clusters; ++p) {
    std::vector<double> coords;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      if (uses[p][static_cast<std::size_t>(coarse.coarse_of[i])]) coords.insert(coords.end(), {mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z()});
    }
    if (coords.size() < 12) continue;
    btConvexHullComputer hull;
    hull.compute(coords.data(), 3 * sizeof(double), static_cast<int>(coords.size() / 3), 0.0, 0.0);
    std::vector<Eigen::Vector3d> points_of_hull;
    for (int i = 0; i < hull.vertices.size(); ++i) points_of_hull.emplace_back(hull.vertices[i].x(), hull.vertices[i].y(), hull.vertices[i].z());
    if (points_of_hull.size() < 4 || hull_mass_properties(points_of_hull).volume_m3 <= 0) continue;  // flat: no volume
    pieces.push_back(std::move(points_of_hull));
  }
  if (pieces.empty()) throw InputError("HACD gave no convex piece with a volume");
  return pieces;
}

std::string decomposition_cache_key(const std::string& mesh_bytes, const HacdParams& params) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(mesh_bytes)));
  return std::string("hacd1 mesh_fnv1a64=") + hash + " " + params.key();
}

std::string decomposition_cache_text(const std::string& key, const ConvexPieces& pieces) {
  std::string out = "# Tactus convex decomposition cache (docs/objects.md); safe to delete, it is recomputed.\n";
  out += "key " + key + "\n";
  out += "hulls " + std::to_string(pieces.size()) + "\n";
  char line[128];
  for (const auto& h : pieces) {
    out += "hull " + std::to_string(h.size()) + "\n";
    for (const auto& p : h) {
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x(), p.y(), p.z());
      out += line;
    }
  }
  out += "end\n";
  return out;
}

bool parse_decomposition_cache(const std::string& text, const std::string& key, ConvexPieces& pieces) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("#", 0) != 0) return false;
  if (!std::getline(in, line) || line != "key " + key) return false;
  std::string word;
  std::size_t count = 0;
  if (!(in >> word >> count) || word != "hulls" || count == 0 || count > 100000) return false;
  ConvexPieces out(count);
  for (auto& h : out) {
    std::size_t n = 0;
    if (!(in >> word >> n) || word != "hull" || n < 4 || n > 1000000) return false;
    h.resize(n);
    for (auto& p : h) {
      if (!(in >> p.x() >> p.y() >> p.z())) return false;
    }
  }
  if (!(in >> word) || word != "end") return false;
  pieces = std::move(out);
  return true;
}

CachedDecomposition cached_decomposition(const std::filesystem::path& mesh_file, const std::string& mesh_bytes,
                                         const TriangleMesh& mesh, const HacdParams& params) {
  CachedDecomposition result;
  result.cache_file = mesh_file;
  result.cache_file += ".hulls";
  const std::string key = decomposition_cache_key(mesh_bytes, params);
  std::error_code ec;
  if (std::filesystem::is_regular_file(result.cache_file, ec)) {
    try {
      if (parse_decomposition_cache(io::read_file(result.cache_file), key, result.pieces)) {
        result.from_cache = true;
        return result;
      }
    } catch (const InputError&) {
      // unreadable: recompute below
    }
  }
  try {
    result.pieces = decompose_hacd(mesh, params);
  } catch (const InputError& e) {
    throw InputError(mesh_file.string() + ": " + e.what() + " (give the convex pieces yourself with collision_file)");
  }
  try {
    io::write_file_atomic(result.cache_file, decomposition_cache_text(key, result.pieces));
    result.cache_written = true;
  } catch (const InputError&) {
    // A read-only asset folder: the decomposition still serves this load.
  }
  return result;
}

}  // namespace tactus::scene
