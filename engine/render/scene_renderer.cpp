#include "engine/render/scene_renderer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/render/colormap.hpp"
#include "engine/render/gl.hpp"
#include "engine/render/picking.hpp"
#include "engine/render/robot_visuals.hpp"

namespace tactus::render {

namespace {

// Lighting per vertex (Gouraud), fog per fragment: llvmpipe shades every pixel on the CPU, so the
// fragment shader is kept to a few instructions. Flat faces have their own vertices, so boxes and
// hulls still get one colour per face.
const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform mat3 u_normal_matrix;
uniform vec3 u_color;
uniform int u_unlit;
uniform vec3 u_eye;
uniform vec3 u_light;
out vec3 v_pos;
out vec3 v_color;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_pos = w.xyz;
  vec3 c = u_color;
  if (u_unlit == 0) {
    vec3 n = normalize(u_normal_matrix * a_normal);
    vec3 v = normalize(u_eye - w.xyz);
    float diffuse = max(dot(n, u_light), 0.0);
    float fill = max(dot(n, v), 0.0);
    float hemi = 0.5 + 0.5 * n.z;
    vec3 h = normalize(u_light + v);
    float spec = pow(max(dot(n, h), 0.0), 24.0);
    c = u_color * (0.20 + 0.16 * hemi + 0.60 * diffuse + 0.16 * fill) + vec3(0.10 * spec);
  }
  v_color = c;
  gl_Position = u_view_proj * w;
}
)";

const char* kLitFragment = R"(#version 330 core
in vec3 v_pos;
in vec3 v_color;
uniform float u_alpha;
uniform vec3 u_eye;
uniform vec3 u_fog_color;
uniform vec2 u_fog;
out vec4 o_color;
void main() {
  float f = clamp((length(u_eye - v_pos) - u_fog.x) / (u_fog.y - u_fog.x), 0.0, 1.0);
  o_color = vec4(mix(v_color, u_fog_color, f), u_alpha);
}
)";

const char* kColorVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view_proj;
out vec4 v_color;
out vec3 v_pos;
void main() {
  v_color = a_color;
  v_pos = a_pos;
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

const char* kColorFragment = R"(#version 330 core
in vec4 v_color;
in vec3 v_pos;
uniform vec3 u_eye;
uniform vec3 u_fog_color;
uniform vec2 u_fog;
out vec4 o_color;
void main() {
  float f = clamp((length(u_eye - v_pos) - u_fog.x) / (u_fog.y - u_fog.x), 0.0, 1.0);
  o_color = vec4(mix(v_color.rgb, u_fog_color, f), v_color.a);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(std::string("render: shader compilation failed: ") + log);
  }
  return s;
}

GLuint link(const char* vs, const char* fs) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs);
  const GLuint f = compile(GL_FRAGMENT_SHADER, fs);
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    throw std::runtime_error(std::string("render: shader link failed: ") + log);
  }
  return p;
}

struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
};

struct ColorVertex {
  float x, y, z;
  float r, g, b, a;
};

Eigen::Matrix4f to_gl(const Eigen::Matrix4d& m) { return m.cast<float>(); }

// Projects points along the direction towards the light onto the plane z = h.
Eigen::Matrix4d planar_shadow(const Eigen::Vector3d& light, double h) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 2) = -light.x() / light.z();
  m(0, 3) = light.x() * h / light.z();
  m(1, 2) = -light.y() / light.z();
  m(1, 3) = light.y() * h / light.z();
  m(2, 2) = 0.0;
  m(2, 3) = h;
  return m;
}

// Table, floor, elevation, ramp: static and not moved by the program (kinematic pushers are static
// bodies too, but they move and cast shadows).
bool is_scenery(const world::SimBody& b) {
  return b.kind == world::BodyKind::kStatic && !b.body->isKinematicObject();
}

Eigen::Vector3f brighten(const Eigen::Vector3f& c, float amount) {
  return (c + amount * (Eigen::Vector3f::Ones() - c)).cwiseMin(1.0f);
}

}  // namespace

struct SceneRenderer::Impl {
  GLuint lit = 0, colored = 0;
  GLint lit_model = -1, lit_view_proj = -1, lit_normal = -1, lit_color = -1, lit_alpha = -1, lit_unlit = -1,
        lit_eye = -1, lit_light = -1, lit_fog_color = -1, lit_fog = -1;
  GLint col_view_proj = -1, col_eye = -1, col_fog_color = -1, col_fog = -1;
  GLuint dyn_vao = 0, dyn_vbo = 0;
  std::size_t dyn_capacity = 0;
  MeshCache cpu_meshes;
  std::unordered_map<std::string, GpuMesh> gpu_meshes;
  std::vector<ColorVertex> lines, quads;  // reused every frame
  std::vector<const world::SimBody*> order;
  RobotVisualsCache robots;
  RenderStats stats;
  Eigen::Vector3d light = Eigen::Vector3d(0.30, -0.45, 1.0).normalized();

  Impl() {
    lit = link(kLitVertex, kLitFragment);
    colored = link(kColorVertex, kColorFragment);
    lit_model = glGetUniformLocation(lit, "u_model");
    lit_view_proj = glGetUniformLocation(lit, "u_view_proj");
    lit_normal = glGetUniformLocation(lit, "u_normal_matrix");
    lit_color = glGetUniformLocation(lit, "u_color");
    lit_alpha = glGetUniformLocation(lit, "u_alpha");
    lit_unlit = glGetUniformLocation(lit, "u_unlit");
    lit_eye = glGetUniformLocation(lit, "u_eye");
    lit_light = glGetUniformLocation(lit, "u_light");
    lit_fog_color = glGetUniformLocation(lit, "u_fog_color");
    lit_fog = glGetUniformLocation(lit, "u_fog");
    col_view_proj = glGetUniformLocation(colored, "u_view_proj");
    col_eye = glGetUniformLocation(colored, "u_eye");
    col_fog_color = glGetUniformLocation(colored, "u_fog_color");
    col_fog = glGetUniformLocation(colored, "u_fog");
    glGenVertexArrays(1, &dyn_vao);
    glGenBuffers(1, &dyn_vbo);
    glBindVertexArray(dyn_vao);
    glBindBuffer(GL_ARRAY_BUFFER, dyn_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(ColorVertex), nullptr);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(ColorVertex),
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
  }

  ~Impl() {
    for (auto& [k, m] : gpu_meshes) {
      glDeleteVertexArrays(1, &m.vao);
      glDeleteBuffers(1, &m.vbo);
      glDeleteBuffers(1, &m.ebo);
    }
    glDeleteVertexArrays(1, &dyn_vao);
    glDeleteBuffers(1, &dyn_vbo);
    glDeleteProgram(lit);
    glDeleteProgram(colored);
  }

  const GpuMesh& mesh(const scene::ObjectPart& part) {
    const std::string key = geometry_key(part);
    auto it = gpu_meshes.find(key);
    if (it != gpu_meshes.end()) return it->second;
    const MeshData& data = cpu_meshes.get(part);
    std::vector<float> interleaved;
    interleaved.reserve(data.positions.size() * 6);
    for (std::size_t i = 0; i < data.positions.size(); ++i) {
      interleaved.insert(interleaved.end(), {data.positions[i].x(), data.positions[i].y(), data.positions[i].z(),
                                             data.normals[i].x(), data.normals[i].y(), data.normals[i].z()});
    }
    GpuMesh m;
    m.count = static_cast<GLsizei>(data.indices.size());
    glGenVertexArrays(1, &m.vao);
    glGenBuffers(1, &m.vbo);
    glGenBuffers(1, &m.ebo);
    glBindVertexArray(m.vao);
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                 data.indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    return gpu_meshes.emplace(key, m).first->second;
  }

  void draw_part(const scene::ObjectPart& part, const Eigen::Isometry3d& pose, const Eigen::Vector3f& color,
                 float alpha, const Eigen::Matrix4d* pre = nullptr) {
    const GpuMesh& m = mesh(part);
    Eigen::Matrix4d model = pose.matrix();
    if (pre != nullptr) model = *pre * model;
    const Eigen::Matrix4f mf = to_gl(model);
    const Eigen::Matrix3f nm = pose.linear().cast<float>();  // rigid: the normal matrix is the rotation
    glUniformMatrix4fv(lit_model, 1, GL_FALSE, mf.data());
    glUniformMatrix3fv(lit_normal, 1, GL_FALSE, nm.data());
    glUniform3f(lit_color, color.x(), color.y(), color.z());
    glUniform1f(lit_alpha, alpha);
    glBindVertexArray(m.vao);
    glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
    ++stats.draw_calls;
    stats.triangles += m.count / 3;
  }

  void draw_colored(const std::vector<ColorVertex>& v, GLenum mode) {
    if (v.empty()) return;
    glBindVertexArray(dyn_vao);
    glBindBuffer(GL_ARRAY_BUFFER, dyn_vbo);
    const std::size_t bytes = v.size() * sizeof(ColorVertex);
    if (bytes > dyn_capacity) {
      dyn_capacity = bytes * 2;
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(dyn_capacity), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), v.data());
    glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
    ++stats.draw_calls;
  }

  static void add_line(std::vector<ColorVertex>& out, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector4f& c) {
    out.push_back({float(a.x()), float(a.y()), float(a.z()), c[0], c[1], c[2], c[3]});
    out.push_back({float(b.x()), float(b.y()), float(b.z()), c[0], c[1], c[2], c[3]});
  }

  static void add_quad(std::vector<ColorVertex>& out, const Eigen::Isometry3d& frame, double x0, double y0,
                       double x1, double y1, double z, const Eigen::Vector4f& c) {
    const Eigen::Vector3d p[4] = {frame * Eigen::Vector3d(x0, y0, z), frame * Eigen::Vector3d(x1, y0, z),
                                  frame * Eigen::Vector3d(x1, y1, z), frame * Eigen::Vector3d(x0, y1, z)};
    for (int i : {0, 1, 2, 0, 2, 3}) {
      out.push_back({float(p[i].x()), float(p[i].y()), float(p[i].z()), c[0], c[1], c[2], c[3]});
    }
  }

  void build_grids(const world::World& world) {
    lines.clear();
    const Eigen::Vector4f floor_line(0.22f, 0.23f, 0.25f, 1.0f);
    for (int i = -20; i <= 20; ++i) {
      const double s = 0.5 * i;
      add_line(lines, {s, -10.0, 0.001}, {s, 10.0, 0.001}, floor_line);
      add_line(lines, {-10.0, s, 0.001}, {10.0, s, 0.001}, floor_line);
    }
    const auto& t = world.spec().table;
    const Eigen::Vector4f table_line(0.50f, 0.38f, 0.27f, 1.0f);
    const double z = t.height_m + 0.0004;
    const double x0 = t.center_m.x() - 0.5 * t.size_m.x(), x1 = t.center_m.x() + 0.5 * t.size_m.x();
    const double y0 = t.center_m.y() - 0.5 * t.size_m.y(), y1 = t.center_m.y() + 0.5 * t.size_m.y();
    for (double x = std::ceil(x0 * 10.0) / 10.0; x <= x1 + 1e-9; x += 0.1) add_line(lines, {x, y0, z}, {x, y1, z}, table_line);
    for (double y = std::ceil(y0 * 10.0) / 10.0; y <= y1 + 1e-9; y += 0.1) add_line(lines, {x0, y, z}, {x1, y, z}, table_line);
  }

  void build_tint(const world::World& world, const sensors::TactileFrame& frame, double max_kpa) {
    quads.clear();
    const auto& layout = frame.pressure.layout;
    if (!layout || frame.pressure.pressure_kpa.size() != layout->total_cells()) return;
    const world::Gripper& g = world.gripper();
    const Eigen::Isometry3d hand_inv = g.hand_pose().inverse();
    const double foam = g.params().foam_thickness_m;
    const double back = g.params().backing_thickness_m;
    for (int pad = 0; pad < std::min(2, layout->pad_count()); ++pad) {
      const PadLayout& pl = layout->pads[pad];
      const Eigen::Isometry3d surface = g.pad_surface_pose(pad);
      const Eigen::Vector2d centre = (hand_inv * surface.translation()).head<2>();
      // Cell size from the spacing of neighbouring cells.
      double pitch_x = 0.02, pitch_y = 0.02;
      if (pl.cols > 1) pitch_x = std::abs(pl.cell_centers_m(0, 1) - pl.cell_centers_m(0, 0));
      if (pl.rows > 1) pitch_y = std::abs(pl.cell_centers_m(1, pl.cols) - pl.cell_centers_m(1, 0));
      const double hx = 0.45 * pitch_x, hy = 0.45 * pitch_y;
      const double side = pad == 0 ? 1.0 : -1.0;  // the inner surface faces +z for pad 0
      const double z_inner = side * 0.0004;
      const double z_outer = -side * (foam + back + 0.0004);
      for (int k = 0; k < pl.cells(); ++k) {
        const double x = pl.cell_centers_m(0, k) - centre.x();
        const double y = pl.cell_centers_m(1, k) - centre.y();
        const double kpa = frame.pressure.pressure_kpa[layout->pad_offset(pad) + k];
        const Eigen::Vector3f c = colormap(kpa, max_kpa);
        const Eigen::Vector4f rgba(c.x(), c.y(), c.z(), 1.0f);
        add_quad(quads, surface, x - hx, y - hy, x + hx, y + hy, z_inner, rgba);
        add_quad(quads, surface, x - hx, y - hy, x + hx, y + hy, z_outer, rgba);
      }
    }
  }
};

SceneRenderer::SceneRenderer() : impl_(std::make_unique<Impl>()) {}
SceneRenderer::~SceneRenderer() = default;

std::size_t SceneRenderer::cached_meshes() const { return impl_->gpu_meshes.size(); }
const RenderStats& SceneRenderer::last_stats() const { return impl_->stats; }

void SceneRenderer::draw(const world::World& world, const OrbitCamera& camera, const Viewport& vp,
                         int framebuffer_height, const RenderOptions& options, const sensors::TactileFrame* frame,
                         const robot::ArmSim* arm) {
  Impl& r = *impl_;
  r.stats = {};
  static const std::vector<PlacedPart> kNoArm;
  const std::vector<PlacedPart>& arm_parts = arm != nullptr ? r.robots.place(*arm) : kNoArm;
  const int gl_y = framebuffer_height - (vp.y + vp.height);
  glViewport(vp.x, gl_y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, gl_y, vp.width, vp.height);
  const Eigen::Vector3f bg = options.background;
  glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  glClearStencil(0);
  glDepthMask(GL_TRUE);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glEnable(GL_STENCIL_TEST);

  const Eigen::Matrix4f view_proj = to_gl(camera.projection(vp.aspect()) * camera.view());
  const Eigen::Vector3f eye = camera.eye().cast<float>();
  const Eigen::Vector2f fog(4.0f, 16.0f);

  glUseProgram(r.lit);
  glUniformMatrix4fv(r.lit_view_proj, 1, GL_FALSE, view_proj.data());
  glUniform3f(r.lit_eye, eye.x(), eye.y(), eye.z());
  glUniform3f(r.lit_light, float(r.light.x()), float(r.light.y()), float(r.light.z()));
  glUniform3f(r.lit_fog_color, bg.x(), bg.y(), bg.z());
  glUniform2f(r.lit_fog, fog.x(), fog.y());
  glUniform1i(r.lit_unlit, 0);

  // Bodies, nearest and smallest first so that the depth test rejects the hidden parts of the
  // table and floor early; the table, elevation and ramp mark the stencil as shadow receivers.
  std::vector<const world::SimBody*>& order = r.order;
  order.clear();
  for (const auto& b : world.bodies()) {
    if (!is_scenery(*b)) order.push_back(b.get());
  }
  for (const auto& b : world.bodies()) {
    if (is_scenery(*b) && b->name != "floor") order.push_back(b.get());
  }
  for (const auto& b : world.bodies()) {
    if (is_scenery(*b) && b->name == "floor") order.push_back(b.get());
  }
  // The arm first: near, and no shadow receiver.
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  for (const PlacedPart& p : arm_parts) r.draw_part(*p.part, p.pose, p.part->color, 1.0f);
  for (const world::SimBody* body : order) {
    const bool receiver = is_scenery(*body) && body->name != "floor";
    glStencilFunc(GL_ALWAYS, receiver ? 1 : 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    const bool gripper_part = body->kind == world::BodyKind::kPalm || body->kind == world::BodyKind::kJaw;
    float lift = 0.0f;
    if (body == options.highlight) lift = 0.22f;
    if (options.dragging && gripper_part) lift = 0.30f;
    const Eigen::Isometry3d frame_pose = body->frame_pose();
    for (const auto& part : body->parts) {
      r.draw_part(part, frame_pose * part.pose, lift > 0 ? brighten(part.color, lift) : part.color, 1.0f);
    }
  }
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);

  // Grids.
  glUseProgram(r.colored);
  glUniformMatrix4fv(r.col_view_proj, 1, GL_FALSE, view_proj.data());
  glUniform3f(r.col_eye, eye.x(), eye.y(), eye.z());
  glUniform3f(r.col_fog_color, bg.x(), bg.y(), bg.z());
  glUniform2f(r.col_fog, fog.x(), fog.y());
  if (options.grid) {
    r.build_grids(world);
    r.draw_colored(r.lines, GL_LINES);
  }

  // Planar shadows of the dynamic bodies on the surface below the hand, each pixel darkened once.
  const Eigen::Vector3d hand = world.gripper().hand_pose().translation();
  if (options.shadows) {
    const double h = world.surface_height_m(hand.x(), hand.y());
    if (h > 0.0) {
      const Eigen::Matrix4d shadow = planar_shadow(r.light, h + 0.0006);
      glUseProgram(r.lit);
      glUniform1i(r.lit_unlit, 1);
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glDisable(GL_CULL_FACE);
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(-2.0f, -2.0f);
      glStencilFunc(GL_EQUAL, 1, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
      for (const auto& body : world.bodies()) {
        if (is_scenery(*body)) continue;
        const Eigen::Isometry3d frame_pose = body->frame_pose();
        for (const auto& part : body->parts) {
          r.draw_part(part, frame_pose * part.pose, Eigen::Vector3f(0.05f, 0.05f, 0.08f), 0.35f, &shadow);
        }
      }
      for (const PlacedPart& p : arm_parts) {
        r.draw_part(*p.part, p.pose, Eigen::Vector3f(0.05f, 0.05f, 0.08f), 0.35f, &shadow);
      }
      glDisable(GL_POLYGON_OFFSET_FILL);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
      glUniform1i(r.lit_unlit, 0);
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
  }

  // Pressure on the pads' cells, on the foam surface and on the back of each jaw.
  if (options.tint_pads && frame != nullptr) {
    r.build_tint(world, *frame, options.tint_max_kpa);
    glUseProgram(r.colored);
    glDisable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    r.draw_colored(r.quads, GL_TRIANGLES);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  // The impedance target: a small sphere and a line from the hand, visible through everything.
  const Eigen::Isometry3d target = world.gripper().target();
  const double lead = (target.translation() - hand).norm();
  if (options.show_target && (options.dragging || lead > 0.003)) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glUseProgram(r.colored);
    r.lines.clear();
    Impl::add_line(r.lines, hand, target.translation(), Eigen::Vector4f(1.0f, 0.55f, 0.10f, 0.9f));
    for (int axis = 0; axis < 3; ++axis) {  // the target's hand axes, 3 cm
      Eigen::Vector4f c(0.15f, 0.15f, 0.15f, 0.9f);
      c[axis] = 0.95f;
      Impl::add_line(r.lines, target.translation(), target * Eigen::Vector3d(0.03 * Eigen::Vector3d::Unit(axis)), c);
    }
    r.draw_colored(r.lines, GL_LINES);
    glUseProgram(r.lit);
    scene::ObjectPart ball;
    ball.shape = scene::PartShape::kSphere;
    ball.radius_m = 0.006;
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = target.translation();
    r.draw_part(ball, at, Eigen::Vector3f(1.0f, 0.55f, 0.10f), 0.85f);
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
  }

  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
}

}  // namespace tactus::render
