// Objects from meshes: mass properties against closed forms, line casts against the triangles,
// the convex-decomposition cache, and the errors malformed meshes give.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/scene/mesh_decomposition.hpp"
#include "engine/scene/mesh_surface.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/sensors/ray_cast.hpp"
#include "tests/engine/mesh/mesh_files.hpp"

namespace tactus {
namespace {

using testing::box_obj;
using testing::fresh_mesh_dir;
using testing::mesh_object_toml;
using testing::put;

const scene::MeshPartInfo& mesh_info(const scene::ObjectModel& m) {
  for (const auto& p : m.parts) {
    if (p.mesh && p.mesh_owner) return *p.mesh;
  }
  throw std::runtime_error("no mesh part");
}

TEST(MeshMass, BoxMassCentreAndInertiaEqualTheBoxs) {
  const auto dir = fresh_mesh_dir("box_mass");
  const double a = 0.10, b = 0.04, c = 0.02, rho = 1200.0;
  put(dir / "box.obj", box_obj(a, b, c, 0.03, -0.01, 0.005));
  put(dir / "box.toml", mesh_object_toml("box.obj", "density_kg_m3 = 1200\n"));
  const scene::ObjectModel m = scene::load_object_file(dir / "box.toml");
  const auto& info = mesh_info(m);
  const double mass = rho * a * b * c;
  // Assimp reads coordinates as 32-bit floats: the figures agree to float precision (1e-7).
  EXPECT_NEAR(info.volume_m3, a * b * c, 1e-6 * a * b * c);
  EXPECT_NEAR(info.mass_kg, mass, 1e-6 * mass);
  EXPECT_NEAR(m.mass_kg(), info.mass_kg, 1e-12);  // the convex pieces carry the whole mass
  EXPECT_NEAR((info.com_m - Eigen::Vector3d(0.03, -0.01, 0.005)).norm(), 0.0, 1e-8);
  const Eigen::Vector3d expected(mass / 12 * (b * b + c * c), mass / 12 * (a * a + c * c), mass / 12 * (a * a + b * b));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(info.inertia_kg_m2(i, i), expected[i], 1e-6 * expected.maxCoeff()) << i;
    for (int j = 0; j < 3; ++j) {
      if (i != j) {
        EXPECT_NEAR(info.inertia_kg_m2(i, j), 0.0, 1e-6 * expected.maxCoeff());
      }
    }
  }
}

TEST(MeshMass, RotatedPartRotatesTheInertiaAndMassKgScalesIt) {
  const auto dir = fresh_mesh_dir("box_rotated");
  const double a = 0.10, b = 0.04, c = 0.02, mass = 0.25;
  put(dir / "box.stl",  // the same box as ASCII STL: the other format Assimp reads for us
      [&] {
        std::string s = "solid box\n";
        const Eigen::Vector3d h(a / 2, b / 2, c / 2);
        auto corner = [&](int k) { return Eigen::Vector3d((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z()); };
        const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (const auto& q : quads) {
          for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
            s += "facet normal 0 0 0\nouter loop\n";
            for (int k : tri) {
              const Eigen::Vector3d p = corner(k);
              s += "vertex " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
            }
            s += "endloop\nendfacet\n";
          }
        }
        return s + "endsolid box\n";
      }());
  put(dir / "box.toml", mesh_object_toml("box.stl", "mass_kg = 0.25\nrpy_deg = [0, 0, 90]\ncenter_m = [0.01, 0, 0]\n"));
  const auto model = scene::load_object_file(dir / "box.toml");  // mesh_info refers into it
  const auto& info = mesh_info(model);
  EXPECT_NEAR(info.mass_kg, mass, 1e-12);
  EXPECT_NEAR((info.com_m - Eigen::Vector3d(0.01, 0, 0)).norm(), 0.0, 1e-8);
  // Turned a quarter about z: the box's long side now lies along y.
  EXPECT_NEAR(info.inertia_kg_m2(0, 0), mass / 12 * (a * a + c * c), 1e-6 * mass / 12 * (a * a + b * b));
  EXPECT_NEAR(info.inertia_kg_m2(1, 1), mass / 12 * (b * b + c * c), 1e-6 * mass / 12 * (a * a + b * b));
  EXPECT_NEAR(info.inertia_kg_m2(2, 2), mass / 12 * (a * a + b * b), 1e-6 * mass / 12 * (a * a + b * b));
}

TEST(MeshMass, ScaleScalesVolumeByItsCube) {
  const auto dir = fresh_mesh_dir("box_scale");
  put(dir / "box_mm.obj", box_obj(100, 40, 20));  // millimetres
  put(dir / "box.toml", mesh_object_toml("box_mm.obj", "density_kg_m3 = 1000\nscale = 0.001\n"));
  const auto model = scene::load_object_file(dir / "box.toml");  // mesh_info refers into it
  const auto& info = mesh_info(model);
  EXPECT_NEAR(info.volume_m3, 0.1 * 0.04 * 0.02, 1e-6 * 0.1 * 0.04 * 0.02);
  EXPECT_NEAR(info.mass_kg, 0.08, 1e-6);
}

TEST(MeshRays, ChordThroughTheTrianglesEqualsTheBoxSlab) {
  const auto dir = fresh_mesh_dir("box_rays");
  put(dir / "box.obj", box_obj(0.1, 0.04, 0.02));
  scene::TriangleMesh mesh = scene::read_mesh_file(dir / "box.obj");
  scene::check_and_orient_solid(mesh, "box.obj");
  const scene::MeshSurface s(mesh);
  double t0 = 0, t1 = 0;
  // Through the centre of the z faces: the line meets each face on the diagonal shared by its two
  // triangles, and must count each face once.
  ASSERT_TRUE(s.chord({0, 0, -1}, {0, 0, 1}, t0, t1));
  EXPECT_NEAR(t0, 0.99, 1e-9);
  EXPECT_NEAR(t1, 1.01, 1e-9);
  ASSERT_TRUE(s.chord({0.02, 0.01, 0.0}, {0, 0, 1}, t0, t1));  // from inside
  EXPECT_NEAR(t0, -0.01, 1e-9);
  EXPECT_NEAR(t1, 0.01, 1e-9);
  EXPECT_FALSE(s.chord({0.06, 0, -1}, {0, 0, 1}, t0, t1));     // past the end
  EXPECT_FALSE(s.chord({0, 0, 0.5}, {0, 0, 1}, t0, t1));       // the box lies behind
  // The tactile model's entry point: the mesh part's ray part hits the same triangles.
  const auto dir2 = fresh_mesh_dir("box_rays_part");
  put(dir2 / "box.obj", box_obj(0.1, 0.04, 0.02));
  put(dir2 / "box.toml", mesh_object_toml("box.obj"));
  const auto parts = sensors::make_ray_parts(scene::load_object_file(dir2 / "box.toml").parts);
  ASSERT_EQ(parts.size(), 1u);  // the convex pieces cast no rays of their own
  ASSERT_TRUE(parts[0].mesh);
  const Eigen::Vector3d o = parts[0].pose_in_body.inverse() * Eigen::Vector3d(0.03, 0, -1);
  ASSERT_TRUE(sensors::intersect_line(parts[0], o, parts[0].pose_in_body.linear().transpose() * Eigen::Vector3d::UnitZ(), t0, t1));
  EXPECT_NEAR(t0, 0.99, 1e-9);
  EXPECT_NEAR(t1, 1.01, 1e-9);
}

TEST(MeshRays, ANonConvexMeshGivesTheChordAtOrAfterTheOrigin) {
  // Non-convex: two disjoint chords along one line; the first after the origin is returned.
  const auto dir = fresh_mesh_dir("two_boxes");
  const std::string two = "o a\n" + box_obj(0.02, 0.02, 0.02, 0, 0, -0.02);
  const std::string shifted = testing::shift_faces(box_obj(0.02, 0.02, 0.02, 0, 0, 0.02), 8);
  put(dir / "two.obj", two + "o b\n" + shifted);
  scene::TriangleMesh mesh = scene::read_mesh_file(dir / "two.obj");
  scene::check_and_orient_solid(mesh, "two.obj");
  const scene::MeshSurface s(mesh);
  double t0 = 0, t1 = 0;
  ASSERT_TRUE(s.chord({0, 0, -1}, {0, 0, 1}, t0, t1));
  EXPECT_NEAR(t0, 0.97, 1e-9);
  EXPECT_NEAR(t1, 0.99, 1e-9);
  ASSERT_TRUE(s.chord({0, 0, 0}, {0, 0, 1}, t0, t1));  // in the gap between them
  EXPECT_NEAR(t0, 0.01, 1e-9);
  EXPECT_NEAR(t1, 0.03, 1e-9);
}

// chord_until (the tactile rays' cast, limited to the foam's depth) against chord on lines through
// a ridged handle from every side, from inside and outside, with limits before, inside and past
// the solid: the same chord bit for bit while it starts by t_max (t_out beyond t_max reported as
// +inf), none when chord's starts after t_max.
TEST(MeshRays, ChordUntilIsChordCutAtTheLimitBitForBit) {
  const auto dir = fresh_mesh_dir("chord_until");
  put(dir / "handle.obj", testing::handle_obj(-0.12, 0.0, 0.015, 0.0015, 0.04, 61, 24));
  scene::TriangleMesh mesh = scene::read_mesh_file(dir / "handle.obj");
  scene::check_and_orient_solid(mesh, "handle.obj");
  const scene::MeshSurface s(mesh);
  Rng rng(7);
  int compared = 0, cut = 0, beyond = 0;
  for (int k = 0; k < 4000; ++k) {
    const Eigen::Vector3d o(rng.uniform(-0.14, 0.02), rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03));
    Eigen::Vector3d d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (k % 4 == 0) d = Eigen::Vector3d(0, 0, 1);  // axis-parallel, as the tactile rays often are
    if (d.norm() < 1e-3) continue;
    d.normalize();
    const double t_max = rng.uniform(0.0, 0.06);
    double a = 0, b = 0, a2 = 0, b2 = 0;
    const bool full = s.chord(o, d, a, b);
    const bool until = s.chord_until(o, d, t_max, a2, b2);
    if (full && a <= t_max) {
      ASSERT_TRUE(until) << k;
      EXPECT_EQ(a2, a) << k;
      if (b <= t_max) {
        EXPECT_EQ(b2, b) << k;
      } else {
        EXPECT_EQ(b2, std::numeric_limits<double>::infinity()) << k;
        ++cut;
      }
      ++compared;
    } else {
      EXPECT_FALSE(until) << k << (full ? ": chord starts at " + std::to_string(a) : ": no chord");
      beyond += full ? 1 : 0;
    }
  }
  EXPECT_GT(compared, 300);  // the lines do meet the handle, within and past the limits
  EXPECT_GT(cut, 100);
  EXPECT_GT(beyond, 100);
}

TEST(MeshCache, SecondLoadReadsTheCacheAndAChangedMeshIsDecomposedAgain) {
  const auto dir = fresh_mesh_dir("cache");
  put(dir / "handle.obj", testing::handle_obj(-0.1, 0.0, 0.015, 0.0015, 0.04, 41, 16));
  put(dir / "handle.toml", mesh_object_toml("handle.obj"));
  const auto cache = dir / "handle.obj.hulls";
  ASSERT_FALSE(std::filesystem::exists(cache));
  const scene::ObjectModel first = scene::load_object_file(dir / "handle.toml");
  EXPECT_TRUE(mesh_info(first).decomposed_now);
  ASSERT_TRUE(std::filesystem::exists(cache));
  EXPECT_EQ(mesh_info(first).cache_file, cache);
  const std::string cache_bytes = testing::slurp_text(cache);

  const scene::ObjectModel second = scene::load_object_file(dir / "handle.toml");
  EXPECT_FALSE(mesh_info(second).decomposed_now);
  ASSERT_EQ(first.parts.size(), second.parts.size());
  for (std::size_t k = 0; k < first.parts.size(); ++k) {
    EXPECT_EQ(first.parts[k].hull_points_m, second.parts[k].hull_points_m) << k;
    EXPECT_EQ(first.parts[k].pose.matrix(), second.parts[k].pose.matrix()) << k;
  }

  // Deterministic: decomposing again from scratch writes the same bytes.
  std::filesystem::remove(cache);
  EXPECT_TRUE(mesh_info(scene::load_object_file(dir / "handle.toml")).decomposed_now);
  EXPECT_EQ(testing::slurp_text(cache), cache_bytes);

  // Other parameters: a different key, decomposed again.
  put(dir / "handle.toml", mesh_object_toml("handle.obj", "mass_kg = 0.1\nhacd_concavity = 50\n"));
  EXPECT_TRUE(mesh_info(scene::load_object_file(dir / "handle.toml")).decomposed_now);
  EXPECT_FALSE(mesh_info(scene::load_object_file(dir / "handle.toml")).decomposed_now);

  // A changed mesh (other ridges): the cache's content hash no longer matches.
  put(dir / "handle.obj", testing::handle_obj(-0.1, 0.0, 0.015, 0.0025, 0.04, 41, 16));
  EXPECT_TRUE(mesh_info(scene::load_object_file(dir / "handle.toml")).decomposed_now);
  EXPECT_NE(testing::slurp_text(cache), cache_bytes);

  // A damaged cache is not trusted: it is recomputed and replaced.
  put(cache, "# Tactus convex decomposition cache\nkey garbage\n");
  EXPECT_TRUE(mesh_info(scene::load_object_file(dir / "handle.toml")).decomposed_now);
  EXPECT_FALSE(mesh_info(scene::load_object_file(dir / "handle.toml")).decomposed_now);
}

TEST(MeshCache, PiecesCoverTheMeshAndCarryItsMass) {
  const auto dir = fresh_mesh_dir("pieces");
  put(dir / "handle.obj", testing::handle_obj(-0.1, 0.0, 0.015, 0.0015, 0.04, 41, 16));
  put(dir / "handle.toml", mesh_object_toml("handle.obj", "mass_kg = 0.08\n"));
  const scene::ObjectModel m = scene::load_object_file(dir / "handle.toml");
  ASSERT_GE(m.parts.size(), 1u);
  EXPECT_NEAR(m.mass_kg(), 0.08, 1e-12);
  int owners = 0;
  for (const auto& p : m.parts) {
    EXPECT_EQ(p.shape, scene::PartShape::kHull);
    EXPECT_GE(p.hull_points_m.size(), 4u);
    owners += p.mesh_owner ? 1 : 0;
  }
  EXPECT_EQ(owners, 1);
  // The collision pieces reach as far as the mesh does (its ridge crests, 16.5 mm).
  EXPECT_NEAR(m.thickness_z_m(), 2 * 0.0165, 0.0015);
}

TEST(MeshCache, TheUsersOwnConvexPartsReplaceTheDecomposition) {
  const auto dir = fresh_mesh_dir("own_parts");
  put(dir / "handle.obj", testing::handle_obj(-0.1, 0.0, 0.015, 0.0015, 0.04, 41, 16));
  put(dir / "hulls.obj", "o left\n" + box_obj(0.05, 0.033, 0.033, -0.075) + "o right\n" +
                             testing::shift_faces(box_obj(0.05, 0.033, 0.033, -0.025), 8));
  put(dir / "handle.toml", mesh_object_toml("handle.obj", "mass_kg = 0.08\ncollision_file = \"hulls.obj\"\n"));
  const scene::ObjectModel m = scene::load_object_file(dir / "handle.toml");
  EXPECT_EQ(m.parts.size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(dir / "handle.obj.hulls"));  // no decomposition was run
  EXPECT_NEAR(m.parts[0].mass_kg, 0.04, 1e-12);                      // equal volumes, equal shares
  EXPECT_NEAR(m.parts[0].pose.translation().x(), -0.075, 1e-8);      // each piece at its centroid
}

struct BadMesh {
  const char* name;
  std::string mesh_file;  // written into the folder unless empty
  std::string mesh_text;
  std::string part_extra;
  std::vector<std::string> expected;  // in the message
};

class MalformedMesh : public ::testing::TestWithParam<BadMesh> {};

TEST_P(MalformedMesh, IsAnInputErrorNamingWhatIsWrong) {
  const BadMesh& c = GetParam();
  const auto dir = fresh_mesh_dir(std::string("bad_") + c.name);
  if (!c.mesh_text.empty()) put(dir / c.mesh_file, c.mesh_text);
  put(dir / "object.toml", mesh_object_toml(c.mesh_file, c.part_extra));
  try {
    (void)scene::load_object_file(dir / "object.toml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("object.toml"), std::string::npos) << msg;
    for (const auto& s : c.expected) EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' not in: " << msg;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / (c.mesh_file + ".hulls")));  // nothing cached for a bad mesh
}

// A square pillow of zero thickness: closed, consistently oriented, but encloses nothing.
const std::string kFlat = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedMesh,
    ::testing::Values(
        BadMesh{"absent", "nosuch.obj", "", "mass_kg = 0.1\n", {"part[1].file", "nosuch.obj", "not found"}},
        BadMesh{"wrong_extension", "handle.ply", "ply\n", "mass_kg = 0.1\n", {"part[1].file", ".obj or .stl", ".ply"}},
        BadMesh{"not_a_mesh", "notes.obj", "this is a shopping list\nmilk\n", "mass_kg = 0.1\n", {"part[1].file", "notes.obj"}},
        BadMesh{"open", "open.obj", box_obj(0.1, 0.04, 0.02, 0, 0, 0, 3), "mass_kg = 0.1\n", {"part[1].file", "open", "exactly two triangles"}},
        BadMesh{"degenerate", "degenerate.obj", box_obj(0.1, 0.04, 0.02) + "v 0.2 0 0\nv 0.3 0 0\nv 0.4 0 0\nf 9 10 11\n", "mass_kg = 0.1\n",
                {"part[1].file", "degenerate (zero area)"}},
        BadMesh{"zero_volume", "flat.obj", kFlat, "mass_kg = 0.1\n", {"part[1].file", "zero volume"}},
        BadMesh{"scale_zero", "box.obj", box_obj(0.1, 0.04, 0.02), "mass_kg = 0.1\nscale = 0\n", {"part[1].scale"}},
        BadMesh{"scale_too_large", "box.obj", box_obj(0.1, 0.04, 0.02), "mass_kg = 0.1\nscale = 100\n", {"part[1].scale", "at most 2 m", "scale = 0.001"}},
        BadMesh{"mass_and_density", "box.obj", box_obj(0.1, 0.04, 0.02), "mass_kg = 0.1\ndensity_kg_m3 = 1000\n", {"exactly one of mass_kg and density_kg_m3"}},
        BadMesh{"no_mass", "box.obj", box_obj(0.1, 0.04, 0.02), "", {"exactly one of mass_kg and density_kg_m3"}},
        BadMesh{"density_too_light", "box.obj", box_obj(0.01, 0.01, 0.01), "density_kg_m3 = 10\n", {"part[1].density_kg_m3", "kg"}},
        BadMesh{"unknown_key", "box.obj", box_obj(0.1, 0.04, 0.02), "mass_kg = 0.1\nsize_m = [1, 1, 1]\n", {"size_m"}}),
    [](const ::testing::TestParamInfo<BadMesh>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace tactus
