#include "engine/scene/scene_spec.hpp"

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/scene/assets.hpp"
#include "engine/scene/toml_reader.hpp"

namespace tactus::scene {

double RampSpec::top_height_m() const { return length_m * std::tan(deg_to_rad(angle_deg)); }

Eigen::Matrix3d downward_hand_rotation() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, 1, 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(-1, 0, 0);
  return r;
}

Eigen::Isometry3d GripperSpec::hand_pose() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation_from_rpy_deg(rpy_deg) * downward_hand_rotation();
  pose.translation() = position_m;
  return pose;
}

namespace {

constexpr double kWorld = 20.0;  // metres: every position lies within this

void read_physics(const TomlTable& t, SceneSpec& s) {
  t.allow_only({"rate_hz", "gravity_mps2", "solver_iterations"});
  s.physics.rate_hz = t.number_or("rate_hz", 1000.0, 100.0, 20000.0);
  s.physics.gravity_mps2 = t.number_or("gravity_mps2", 9.81, 0.0, 100.0);
  s.physics.solver_iterations = static_cast<int>(t.integer_or("solver_iterations", 20, 1, 500));
}

void read_table(const TomlTable& t, TableSpec& table) {
  t.allow_only({"height_m", "size_m", "thickness_m", "center_m", "friction"});
  table.height_m = t.number_or("height_m", table.height_m, 0.05, 3.0);
  table.size_m = t.vec2_or("size_m", table.size_m, 0.05, kWorld);
  table.thickness_m = t.number_or("thickness_m", table.thickness_m, 0.005, 1.0);
  table.center_m = t.vec2_or("center_m", table.center_m, -kWorld, kWorld);
  table.friction = t.number_or("friction", table.friction, 0.0, 5.0);
}

ElevationSpec read_elevation(const TomlTable& t) {
  t.allow_only({"height_m", "size_m", "center_m"});
  ElevationSpec e;
  e.height_m = t.number_or("height_m", e.height_m, 0.001, 1.0);
  e.size_m = t.vec2_or("size_m", e.size_m, 0.01, kWorld);
  e.center_m = t.vec2_or("center_m", e.center_m, -kWorld, kWorld);
  return e;
}

RampSpec read_ramp(const TomlTable& t) {
  t.allow_only({"angle_deg", "length_m", "width_m", "start_m", "yaw_deg"});
  RampSpec r;
  r.angle_deg = t.number_or("angle_deg", r.angle_deg, 0.5, 60.0);
  r.length_m = t.number_or("length_m", r.length_m, 0.01, kWorld);
  r.width_m = t.number_or("width_m", r.width_m, 0.01, kWorld);
  r.start_m = t.vec2_or("start_m", r.start_m, -kWorld, kWorld);
  r.yaw_deg = t.number_or("yaw_deg", r.yaw_deg, -360.0, 360.0);
  return r;
}

void read_gripper(const TomlTable& t, GripperSpec& g) {
  t.allow_only({"position_m", "rpy_deg", "grip_force_n", "opening_m", "closed", "impedance"});
  g.position_m = t.vec3_or("position_m", g.position_m, -kWorld, kWorld);
  g.rpy_deg = t.vec3_or("rpy_deg", g.rpy_deg, -360.0, 360.0);
  g.grip_force_n = t.number_or("grip_force_n", g.grip_force_n, 0.5, 200.0);
  g.opening_m = t.number_or("opening_m", g.opening_m, 0.0, 0.12);
  g.closed = t.boolean_or("closed", g.closed);
  if (auto imp = t.table("impedance")) {
    imp->allow_only({"stiffness_n_per_m", "damping_ns_per_m", "rot_stiffness_nm_per_rad",
                     "rot_damping_nms_per_rad"});
    auto& i = g.impedance;
    i.stiffness_n_per_m = imp->number_or("stiffness_n_per_m", i.stiffness_n_per_m, 1.0, 1e5);
    i.damping_ns_per_m = imp->number_or("damping_ns_per_m", i.damping_ns_per_m, 0.0, 1e4);
    i.rot_stiffness_nm_per_rad = imp->number_or("rot_stiffness_nm_per_rad", i.rot_stiffness_nm_per_rad, 0.01, 1e4);
    i.rot_damping_nms_per_rad = imp->number_or("rot_damping_nms_per_rad", i.rot_damping_nms_per_rad, 0.0, 1e3);
  }
}

ObjectPlacement read_object(const TomlTable& t) {
  t.allow_only({"name", "in_hand", "position_m", "rpy_deg", "jitter_m", "jitter_deg"});
  ObjectPlacement o;
  const std::string name = t.string("name");
  try {
    o.model = load_object(name);
  } catch (const InputError& e) {
    t.fail("name", e.what());
  }
  if (t.has("in_hand") && (t.has("position_m") || t.has("rpy_deg"))) {
    t.fail("in_hand", "give either in_hand (held between the pads) or position_m/rpy_deg (free), not both");
  }
  if (t.has("in_hand")) {
    const Eigen::VectorXd v = t.numbers("in_hand", 3, -360.0, 360.0);
    if (std::abs(v[0]) > 30.0 || std::abs(v[1]) > 30.0) {
      t.fail("in_hand", "x_cm and y_cm must lie within -30 .. 30 (the pads are 16 cm wide)");
    }
    o.in_hand = InHandPose{v[0], v[1], v[2]};
  } else {
    o.position_m = t.vec3_or("position_m", o.position_m, -kWorld, kWorld);
    o.rpy_deg = t.vec3_or("rpy_deg", o.rpy_deg, -360.0, 360.0);
  }
  o.jitter_m = t.number_or("jitter_m", 0.0, 0.0, 0.1);
  o.jitter_deg = t.number_or("jitter_deg", 0.0, 0.0, 180.0);
  return o;
}

}  // namespace

SceneSpec parse_scene(const std::string& text, const std::string& file) {
  TomlDocument doc(text, file);
  const TomlTable root = doc.root();
  root.allow_only({"name", "description", "physics", "sensor", "table", "elevation", "ramp",
                   "gripper", "object"});
  SceneSpec s;
  s.file = file;
  s.name = root.string_or("name", std::filesystem::path(file).stem().string());
  s.description = root.string_or("description", "");
  if (auto t = root.table("physics")) read_physics(*t, s);
  if (auto t = root.table("sensor")) {
    t->allow_only({"rate_hz"});
    s.sensor_rate_hz = t->number_or("rate_hz", 50.0, 1.0, 1000.0);
  }
  if (s.sensor_rate_hz > s.physics.rate_hz) {
    root.fail_here("sensor.rate_hz (" + std::to_string(s.sensor_rate_hz) +
                   ") must not exceed physics.rate_hz (" + std::to_string(s.physics.rate_hz) + ")");
  }
  if (auto t = root.table("table")) read_table(*t, s.table);
  if (auto t = root.table("elevation")) s.elevation = read_elevation(*t);
  if (auto t = root.table("ramp")) s.ramp = read_ramp(*t);
  if (auto t = root.table("gripper")) read_gripper(*t, s.gripper);
  for (const auto& t : root.tables("object")) s.objects.push_back(read_object(t));
  int held = 0;
  for (const auto& o : s.objects) held += o.in_hand ? 1 : 0;
  if (held > 1) root.fail_here("at most one [[object]] may be in_hand, found " + std::to_string(held));
  if (s.gripper.position_m.z() <= s.table.height_m) {
    root.fail_here("gripper.position_m z (" + std::to_string(s.gripper.position_m.z()) +
                   " m) must lie above the table top (" + std::to_string(s.table.height_m) + " m)");
  }
  return s;
}

SceneSpec load_scene_file(const std::filesystem::path& path) {
  return parse_scene(io::read_file(path), path.string());
}

SceneSpec load_scene(const std::string& name_or_path) {
  return load_scene_file(resolve_asset("scenes", name_or_path, "scene"));
}

std::vector<std::string> scene_names() { return asset_names("scenes"); }

}  // namespace tactus::scene
