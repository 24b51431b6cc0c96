#pragma once
// Mesh and object files written by the tests themselves (independent of scripts/make_meshes.py):
// boxes, handles of revolution with or without ridges, and broken meshes.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace tactus::testing {

inline std::filesystem::path fresh_mesh_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("tactus_mesh_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline void put(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

struct ObjText {
  std::string text;
  int vertices = 0;
  void v(double x, double y, double z) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", x, y, z);
    text += buf;
    ++vertices;
  }
  void f(int a, int b, int c) {  // 1-based, counter-clockwise from outside
    text += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
  }
};

// Axis-aligned box of size (a, b, c) centred at `center`; `skip` leaves triangle `skip` (0-based) out.
inline std::string box_obj(double a, double b, double c, double cx = 0, double cy = 0, double cz = 0, int skip = -1) {
  ObjText o;
  for (int k = 0; k < 8; ++k) {
    o.v(cx + ((k & 1) ? 0.5 : -0.5) * a, cy + ((k & 2) ? 0.5 : -0.5) * b, cz + ((k & 4) ? 0.5 : -0.5) * c);
  }
  // Faces as quads (vertex numbers 1..8 = k + 1), counter-clockwise from outside.
  const int quads[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  int t = 0;
  for (const auto& q : quads) {
    if (t++ != skip) o.f(q[0], q[1], q[2]);
    if (t++ != skip) o.f(q[0], q[2], q[3]);
  }
  return o.text;
}

// A handle along x from x0 to x1: radius r0 plus `ridge_m` * cos(2 pi (x - x0 - period/2) / period)
// (ridges every `period` starting half a period in), closed by flat caps.
inline std::string handle_obj(double x0, double x1, double r0, double ridge_m, double period, int rings = 97,
                              int segments = 32) {
  ObjText o;
  o.v(x0, 0, 0);
  for (int i = 0; i < rings; ++i) {
    const double x = x0 + (x1 - x0) * i / (rings - 1);
    const double r = r0 + ridge_m * std::cos(2 * M_PI * (x - x0 - 0.5 * period) / period);
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * M_PI * k / segments;
      o.v(x, r * std::cos(a), r * std::sin(a));
    }
  }
  o.v(x1, 0, 0);
  auto ring = [&](int i, int k) { return 2 + i * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) o.f(1, ring(0, k + 1), ring(0, k));
  for (int i = 0; i + 1 < rings; ++i) {
    for (int k = 0; k < segments; ++k) {
      o.f(ring(i, k), ring(i, k + 1), ring(i + 1, k + 1));
      o.f(ring(i, k), ring(i + 1, k + 1), ring(i + 1, k));
    }
  }
  const int last = o.vertices;
  for (int k = 0; k < segments; ++k) o.f(last, ring(rings - 1, k), ring(rings - 1, k + 1));
  return o.text;
}

inline std::string slurp_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// OBJ text whose face lines refer to vertex numbers `offset` higher (to append after another mesh).
inline std::string shift_faces(const std::string& obj, int offset) {
  std::string out;
  std::size_t pos = 0;
  while (pos < obj.size()) {
    const std::size_t end = obj.find('\n', pos);
    std::string line = obj.substr(pos, end - pos);
    if (line.rfind("f ", 0) == 0) {
      int a = 0, b = 0, c = 0;
      std::sscanf(line.c_str(), "f %d %d %d", &a, &b, &c);
      line = "f " + std::to_string(a + offset) + " " + std::to_string(b + offset) + " " + std::to_string(c + offset);
    }
    out += line + "\n";
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return out;
}

inline std::string mesh_object_toml(const std::string& mesh_file, const std::string& extra = "mass_kg = 0.1\n") {
  return "name = \"meshed\"\n[[part]]\nshape = \"mesh\"\nfile = \"" + mesh_file + "\"\n" + extra;
}

}  // namespace tactus::testing
