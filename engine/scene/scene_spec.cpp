#include "engine/scene/scene_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/robot/parallel_gripper.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/scene/assets.hpp"
#include "engine/scene/toml_reader.hpp"
#include "engine/sensors/sensor_file.hpp"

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
  t.allow_only({"rate_hz", "gravity_mps2", "solver_iterations", "pad_contact"});
  s.physics.rate_hz = t.number_or("rate_hz", 1000.0, 100.0, 20000.0);
  s.physics.gravity_mps2 = t.number_or("gravity_mps2", 9.81, 0.0, 100.0);
  s.physics.solver_iterations = static_cast<int>(t.integer_or("solver_iterations", 10, 1, 500));
  const std::string contact = t.string_or("pad_contact", "points");
  if (contact == "foundation") {
    s.physics.pad_contact = PhysicsSpec::PadContact::kFoundation;
  } else if (contact != "points") {
    t.fail("pad_contact", "'" + contact + "' is not a pad contact model; allowed: points, foundation");
  }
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

// `urdf = "NAME"` (assets/robots/NAME.urdf) or a path relative to the scene file, loaded here so
// that its errors are the scene's.
robot::RobotModel read_urdf_key(const TomlTable& t, std::filesystem::path& path) {
  const std::string name = t.string("urdf");
  path = name;
  if (name.find('/') == std::string::npos) {
    path = assets_dir() / "robots" / (name.ends_with(".urdf") ? name : name + ".urdf");
  } else if (path.is_relative()) {
    path = std::filesystem::path(t.file()).parent_path() / path;
  }
  try {
    return robot::load_urdf(path);
  } catch (const InputError& e) {
    t.fail("urdf", std::string(e.what()) + " (a name in assets/robots or a path relative to the scene file)");
  }
}

void read_gripper(const TomlTable& t, GripperSpec& g) {
  t.allow_only({"urdf", "position_m", "rpy_deg", "grip_force_n", "opening_m", "closed", "impedance", "pad_shift_mm"});
  if (t.has("urdf")) {
    if (t.has("pad_shift_mm")) t.fail("pad_shift_mm", "the gripper's URDF places the pads; give urdf or pad_shift_mm, not both");
    std::filesystem::path path;
    const robot::RobotModel model = read_urdf_key(t, path);
    try {
      g.geometry = robot::parallel_gripper_geometry(model);
    } catch (const InputError& e) {
      t.fail("urdf", e.what());
    }
    g.urdf = path.string();
    g.pad_shift_m = g.geometry->pad_shift_m;
  } else {
    g.pad_shift_m = 0.001 * t.vec2_or("pad_shift_mm", 1000.0 * g.pad_shift_m, -50.0, 50.0);
  }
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

// `sensor = "NAME"` (assets/sensors) or a path, relative to the scene file's folder.
sensors::SensorFile read_sensor_choice(const TomlTable& t) {
  const std::string name = t.string("sensor");
  std::filesystem::path path(name);
  if (path.is_relative() && path.extension() == ".toml") {
    const auto beside = std::filesystem::path(t.file()).parent_path() / path;
    if (std::filesystem::exists(beside)) path = beside;
  }
  try {
    return sensors::load_sensor(path.string());
  } catch (const InputError& e) {
    t.fail("sensor", e.what());
  }
}

void read_pad_grid(const TomlTable& t, sensors::TactileSensorParams& p, int pad) {
  sensors::PadGrid& g = p.pads[static_cast<std::size_t>(pad)];
  if (t.has("sensor")) {
    try {
      sensors::apply_sensor_to_pad(read_sensor_choice(t), pad, p);
    } catch (const InputError& e) {
      t.fail("sensor", e.what());
    }
  }
  t.allow_only({"rows", "cols", "pitch_mm", "offset_mm", "sensor"});
  g.rows = static_cast<int>(t.integer_or("rows", g.rows, 1, 256));
  g.cols = static_cast<int>(t.integer_or("cols", g.cols, 1, 256));
  const Eigen::Vector2d pitch = t.vec2_or("pitch_mm", {1000.0 * g.pitch_x_m, 1000.0 * g.pitch_y_m}, 0.5, 100.0);
  g.pitch_x_m = 0.001 * pitch.x();
  g.pitch_y_m = 0.001 * pitch.y();
  g.offset_m = 0.001 * t.vec2_or("offset_mm", 1000.0 * g.offset_m, -100.0, 100.0);
}

void read_tactile(const TomlTable& t, sensors::TactileSensorParams& p) {
  t.allow_only({"rows", "cols", "pitch_mm", "samples_per_cell", "spread_mm", "border_cells", "column_scan",
                "noise_counts", "crosstalk", "threshold_kpa", "saturation_kpa", "vcc_v", "pulldown_ohm", "adc_bits",
                "law_a", "law_b", "law_c_kpa", "accel_range_g", "accel_noise_g", "pad0", "pad1", "sensor"});
  if (t.has("sensor")) sensors::apply_sensor(read_sensor_choice(t), p);
  sensors::PadGrid common = p.pads[0];
  common.rows = static_cast<int>(t.integer_or("rows", common.rows, 1, 256));
  common.cols = static_cast<int>(t.integer_or("cols", common.cols, 1, 256));
  const Eigen::Vector2d pitch = t.vec2_or("pitch_mm", {1000.0 * common.pitch_x_m, 1000.0 * common.pitch_y_m}, 0.5, 100.0);
  common.pitch_x_m = 0.001 * pitch.x();
  common.pitch_y_m = 0.001 * pitch.y();
  p.pads = {common, common};
  if (auto pad = t.table("pad0")) read_pad_grid(*pad, p, 0);
  if (auto pad = t.table("pad1")) read_pad_grid(*pad, p, 1);
  p.samples_per_cell = static_cast<int>(t.integer_or("samples_per_cell", p.samples_per_cell, 1, 16));
  p.spread_m = 0.001 * t.number_or("spread_mm", 1000.0 * p.spread_m, 0.0, 50.0);
  p.border_cells = static_cast<int>(t.integer_or("border_cells", p.border_cells, 0, 4));
  p.column_scan = t.boolean_or("column_scan", p.column_scan);
  auto& e = p.electronics;
  e.crosstalk = t.number_or("crosstalk", e.crosstalk, 0.0, 1.0);
  sensors::read_piezo_chain(t, e);
  p.accel_range_g = t.number_or("accel_range_g", p.accel_range_g, 2.0, 8.0);
  if (p.accel_range_g != 2.0 && p.accel_range_g != 4.0 && p.accel_range_g != 8.0) t.fail("accel_range_g", "must be 2, 4 or 8");
  p.accel_noise_g = t.number_or("accel_noise_g", p.accel_noise_g, 0.0, 1.0);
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

// A gripper from a URDF may have pads of any size: the sensor's cell centres must lie on them (cells
// may overhang the edge, as the thesis's first sensor with its measured 21.2 mm pitch did).
void check_grids_fit_pads(const TomlTable& root, const sensors::TactileSensorParams& p, const GripperGeometry& g) {
  for (std::size_t pad = 0; pad < p.pads.size(); ++pad) {
    const sensors::PadGrid& grid = p.pads[pad];
    double half_x = 0, half_y = 0;  // the outermost cell centres from the pad centre
    if (grid.explicit_centers()) {
      for (const Eigen::Vector2d& c : grid.centers_m) {
        half_x = std::max(half_x, std::abs(grid.offset_m.x() + c.x()));
        half_y = std::max(half_y, std::abs(grid.offset_m.y() + c.y()));
      }
    } else {
      half_x = std::abs(grid.offset_m.x()) + 0.5 * (grid.cols - 1) * grid.pitch_x_m;
      half_y = std::abs(grid.offset_m.y()) + 0.5 * (grid.rows - 1) * grid.pitch_y_m;
    }
    constexpr double kSlackM = 1e-9;
    if (half_x > 0.5 * g.pad_size_x_m + kSlackM || half_y > 0.5 * g.pad_size_y_m + kSlackM) {
      char what[256];
      std::snprintf(what, sizeof what,
                    "pad %zu's cell centres span %.1f x %.1f mm, but the pads of gripper '%s' are %.1f x %.1f mm; "
                    "set [tactile] rows, cols, pitch_mm (or [tactile.pad%zu]) to fit",
                    pad, 2000.0 * half_x, 2000.0 * half_y, g.name.c_str(), 1000.0 * g.pad_size_x_m,
                    1000.0 * g.pad_size_y_m, pad);
      root.fail_here(what);
    }
  }
}

// [robot]: the URDF is loaded here once, so a wrong link name or posture is the scene's error.
RobotSpec read_robot(const TomlTable& t) {
  t.allow_only({"urdf", "base_position_m", "base_rpy_deg", "flange", "rest_deg"});
  RobotSpec r;
  std::filesystem::path p;
  const robot::RobotModel model = read_urdf_key(t, p);
  r.urdf = p.string();
  r.base_position_m = t.vec3_or("base_position_m", r.base_position_m, -kWorld, kWorld);
  r.base_rpy_deg = t.vec3_or("base_rpy_deg", r.base_rpy_deg, -360.0, 360.0);
  r.flange_link = t.string_or("flange", r.flange_link);
  if (model.link_index(r.flange_link) < 0) {
    std::string links;
    for (const auto& l : model.links) links += (links.empty() ? "" : ", ") + l.name;
    t.fail("flange", "'" + r.flange_link + "' is not a link of " + p.string() + "; allowed: " + links);
  }
  if (t.has("rest_deg")) {
    const Eigen::VectorXd v = t.numbers("rest_deg", model.dof(), -360.0, 360.0);
    for (int i = 0; i < model.dof(); ++i) {
      const robot::Joint& j = model.joints[static_cast<std::size_t>(model.movable[static_cast<std::size_t>(i)])];
      const double rad = deg_to_rad(v[i]);
      if (rad < j.lower || rad > j.upper) {
        t.fail("rest_deg", "value " + std::to_string(i + 1) + " (" + j.name + ") " + std::to_string(v[i]) +
                               " deg lies outside the joint's limits");
      }
      r.rest_deg.push_back(v[i]);
    }
  } else {
    r.rest_deg.assign(static_cast<std::size_t>(model.dof()), 0.0);
  }
  return r;
}

}  // namespace

Eigen::Isometry3d RobotSpec::base_pose() const {
  const double kDeg = deg_to_rad(1.0);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = base_position_m;
  t.linear() = (Eigen::AngleAxisd(base_rpy_deg.z() * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(base_rpy_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(base_rpy_deg.x() * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

SceneSpec parse_scene(const std::string& text, const std::string& file) {
  TomlDocument doc(text, file);
  const TomlTable root = doc.root();
  root.allow_only({"name", "description", "physics", "sensor", "tactile", "table", "elevation", "ramp",
                   "gripper", "object", "robot"});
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
  if (auto t = root.table("tactile")) read_tactile(*t, s.tactile);
  // A sensor file's scan rate holds unless the scene sets [sensor] rate_hz.
  const auto sensor_table = root.table("sensor");
  const bool scene_rate = sensor_table && sensor_table->has("rate_hz");
  static const std::string kDefaultSensor = sensors::TactileSensorParams{}.sensor_name;
  if (s.tactile.sensor_name != kDefaultSensor && !scene_rate) {
    s.sensor_rate_hz = s.tactile.rate_hz;
    if (s.sensor_rate_hz > s.physics.rate_hz) {
      root.fail_here("the sensor's scan rate_hz (" + std::to_string(s.sensor_rate_hz) +
                     ") must not exceed physics.rate_hz (" + std::to_string(s.physics.rate_hz) + ")");
    }
  }
  s.tactile.rate_hz = s.sensor_rate_hz;
  if (auto t = root.table("table")) read_table(*t, s.table);
  if (auto t = root.table("elevation")) s.elevation = read_elevation(*t);
  if (auto t = root.table("ramp")) s.ramp = read_ramp(*t);
  if (auto t = root.table("gripper")) read_gripper(*t, s.gripper);
  for (const auto& t : root.tables("object")) s.objects.push_back(read_object(t));
  if (auto t = root.table("robot")) s.robot = read_robot(*t);
  if (s.gripper.geometry) {
    check_grids_fit_pads(root, s.tactile, *s.gripper.geometry);
    // The cells read the gripper's own foam: the default sensor takes a URDF gripper's foam
    // thickness, and its lateral spread with it (the default spread equals the thickness). A sensor
    // file names its own foam, and the sensor refuses one that differs from the gripper's.
    if (s.tactile.sensor_name == kDefaultSensor) {
      const auto tactile = root.table("tactile");
      if (!(tactile && tactile->has("spread_mm"))) s.tactile.spread_m = s.gripper.geometry->foam_thickness_m;
      s.tactile.foam_thickness_m = s.gripper.geometry->foam_thickness_m;
    }
  }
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
