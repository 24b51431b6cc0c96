#pragma once
// Convex decomposition of a closed mesh for collision (Bullet's HACD, libbullet-extras-dev), cached
// beside the mesh file so it is computed once: `<mesh file>.hulls`, a text file keyed by the mesh
// file's content hash and the decomposition parameters (format in docs/objects.md), written
// atomically. A cache whose key differs, or that does not parse, is recomputed and replaced.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/scene/mesh_surface.hpp"

namespace tactus::scene {

struct HacdParams {
  int min_hulls = 2;           // HACD stops merging at this many clusters
  double concavity = 100.0;    // largest concavity a hull may hide, in HACD's normalized units
  int max_triangles = 1500;    // HACD works on a copy clustered down to at most this many
  [[nodiscard]] std::string key() const;  // the parameters as written into the cache key
};

using ConvexPieces = std::vector<std::vector<Eigen::Vector3d>>;  // the points of each hull

// HACD on a checked mesh (its own coordinates), on a vertex-clustered copy when the mesh has more
// than max_triangles; each piece is the convex hull of the original vertices of its triangles.
// Deterministic: same mesh, same pieces.
ConvexPieces decompose_hacd(const TriangleMesh& mesh, const HacdParams& params);

struct CachedDecomposition {
  ConvexPieces pieces;
  bool from_cache = false;           // false: HACD ran during this call
  std::filesystem::path cache_file;  // `<mesh file>.hulls`
  bool cache_written = false;        // false when the folder is not writable (recomputed next time)
};

// The pieces of `mesh` (read from `mesh_file` with content `mesh_bytes`) from the cache beside it,
// or HACD's and then cached.
CachedDecomposition cached_decomposition(const std::filesystem::path& mesh_file, const std::string& mesh_bytes,
                                         const TriangleMesh& mesh, const HacdParams& params);

// The cache file's text for a key and pieces, and its reading (false if it is not for `key`).
std::string decomposition_cache_text(const std::string& key, const ConvexPieces& pieces);
bool parse_decomposition_cache(const std::string& text, const std::string& key, ConvexPieces& pieces);
std::string decomposition_cache_key(const std::string& mesh_bytes, const HacdParams& params);

}  // namespace tactus::scene
