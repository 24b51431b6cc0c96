#pragma once
// Closed triangle meshes for objects made from OBJ or STL files ([[part]] shape = "mesh",
// docs/objects.md): reading (Assimp), the checks a solid needs (closed, consistently oriented, no
// degenerate triangles, non-zero volume), mass properties by the divergence theorem, and exact line
// casts against the original triangles through a bounding-volume tree (the tactile model's rays).
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace tactus::scene {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside once checked
};

// The meshes of an OBJ or STL file, one per mesh of the file (an OBJ's `o`/`g` groups), each with
// coincident vertices welded. Throws InputError naming the file when it cannot be read, is not
// OBJ/STL, or holds no triangles.
std::vector<TriangleMesh> read_mesh_file_groups(const std::filesystem::path& path);
// All meshes of the file merged into one.
TriangleMesh read_mesh_file(const std::filesystem::path& path);

// Throws InputError ("<where>: ...") unless `mesh` bounds a solid: no degenerate triangle, every
// edge shared by exactly two triangles that traverse it in opposite directions, non-zero volume.
// Turns the triangles outward when the file has them all inward.
void check_and_orient_solid(TriangleMesh& mesh, const std::string& where);

// Uniform-density mass properties of a closed mesh (density 1: mass = volume).
struct MassProperties {
  double volume_m3 = 0.0;
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_com = Eigen::Matrix3d::Zero();  // per unit density (kg m^2 / (kg/m^3))
};
MassProperties mass_properties(const TriangleMesh& mesh);

// Signed volume of the convex hull of `points` (Bullet's hull computer), and its centroid.
MassProperties hull_mass_properties(const std::vector<Eigen::Vector3d>& points);

// 64-bit FNV-1a of bytes: the content hash that keys the convex-decomposition cache.
std::uint64_t fnv1a64(const std::string& bytes);

// A checked mesh prepared for line casts: the triangles in a bounding-volume tree (axis-aligned
// boxes, median splits; built once and only read afterwards, so casts from several threads are
// safe). Bullet's btBvhTriangleMeshShape was 2 to 3 times slower per ray for these short, parallel
// tactile rays.
class MeshSurface {
 public:
  explicit MeshSurface(TriangleMesh mesh);
  ~MeshSurface();
  MeshSurface(const MeshSurface&) = delete;
  MeshSurface& operator=(const MeshSurface&) = delete;

  [[nodiscard]] const TriangleMesh& mesh() const { return mesh_; }
  [[nodiscard]] double bounding_radius() const { return bounding_radius_; }  // about the mesh origin
  [[nodiscard]] std::uint64_t content_hash() const { return hash_; }          // of the vertex data

  // The line o + t d (|d| = 1) against the solid: the chord [t_in, t_out] that contains t = 0 or,
  // if o lies outside, the first one after it. Returns false when there is none.
  bool chord(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t_in, double& t_out) const {
    return chord_until(o, d, std::numeric_limits<double>::infinity(), t_in, t_out);
  }
  // The same chord when only its part up to t_max matters (the tactile rays: the foam's depth).
  // Whenever chord() gives [a, b] with a <= t_max, this gives [a, b] too, or [a, +inf] when
  // b > t_max; when chord() gives a chord starting after t_max, or none, this returns false.
  // A negative t_max counts as 0.
  // Bit for bit: the crossings up to t_max are the first ones of chord()'s sorted crossings, and
  // the tree is not descended where a box lies wholly beyond t_max (the far side of a handle).
  bool chord_until(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max, double& t_in,
                   double& t_out) const;

 private:
  TriangleMesh mesh_;
  struct Node {
    Eigen::AlignedBox3d box;
    int first = 0, count = 0;  // leaf: triangles order_[first, first + count)
    int right = -1;            // inner node: left child follows it, right child here
  };
  int build(int first, int count);
  std::vector<Node> nodes_;
  std::vector<int> order_;
  double bounding_radius_ = 0.0;
  Eigen::AlignedBox3d box_;
  std::uint64_t hash_ = 0;
};

}  // namespace tactus::scene
