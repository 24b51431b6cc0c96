// tactus.Scene, tactus.World (with its gripper, objects and tactile sensor), tactus.TactileFrame and
// tactus.grasp: the engine's World driven the way the CLI and the studio drive it (a World plus the
// TactileSensor built from the scene's [tactile] settings, as app/sim_session.cpp does).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "algorithms/common/error.hpp"
#include "engine/robot/scene_robot.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/sensor_file.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/world/world.hpp"
#include "py_world.hpp"

#ifdef TACTUS_HAVE_RENDER
#include "engine/render/default_view.hpp"
#include "engine/render/offscreen_renderer.hpp"
#endif

namespace tactus::python {

namespace {

// ---------------------------------------------------------------- poses
struct Pose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector4d quat_wxyz{1.0, 0.0, 0.0, 0.0};

  static Pose from(const Eigen::Isometry3d& T) {
    Pose p;
    p.position_m = T.translation();
    Eigen::Quaterniond q(T.rotation());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one of the two equal quaternions, w >= 0
    p.quat_wxyz = {q.w(), q.x(), q.y(), q.z()};
    return p;
  }
  [[nodiscard]] Eigen::Matrix4d matrix() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]).toRotationMatrix();
    T.translation() = position_m;
    return T.matrix();
  }
};

Eigen::Isometry3d checked_isometry(const std::string& where, const Eigen::Vector3d& position_m,
                                   const Eigen::Vector4d& quat_wxyz) {
  if (!position_m.allFinite()) value_error(where + ": position_m must be 3 finite numbers (metres)");
  const double n = quat_wxyz.norm();
  if (!quat_wxyz.allFinite() || n < 1e-9) {
    value_error(where + ": quat_wxyz must be 4 finite numbers (w, x, y, z) of non-zero length");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(quat_wxyz[0] / n, quat_wxyz[1] / n, quat_wxyz[2] / n, quat_wxyz[3] / n).toRotationMatrix();
  T.translation() = position_m;
  return T;
}

// ---------------------------------------------------------------- handles that keep the world alive
struct GripperHandle {
  std::shared_ptr<PyWorld> w;
};

struct BodyHandle {
  std::shared_ptr<PyWorld> w;
  world::SimBody* body = nullptr;  // owned by w->world, alive as long as w
};

world::SimBody& body_of(const PyWorld& w, const py::object& obj, const std::string& where) {
  if (py::isinstance<BodyHandle>(obj)) {
    const auto& h = obj.cast<const BodyHandle&>();
    if (h.w.get() != &w) value_error(where + ": the object belongs to another World");
    return *h.body;
  }
  if (py::isinstance<py::str>(obj)) {
    const auto name = obj.cast<std::string>();
    for (world::SimBody* b : w.world->objects()) {
      if (b->name == name) return *b;
    }
    std::string list;
    for (world::SimBody* b : w.world->objects()) list += (list.empty() ? "" : ", ") + b->name;
    value_error(where + ": no object '" + name + "' in this world (objects: " + (list.empty() ? "none" : list) + ")");
  }
  throw py::type_error(where + ": expected a tactus.Body (from world.objects) or an object name, got " +
                       std::string(py::str(py::type::of(obj).attr("__name__"))));
}

// ---------------------------------------------------------------- numpy views of a frame
// A read-only array over `data` whose base is `owner`: the memory lives as long as the array does.
template <typename T>
py::array_t<T> readonly_view(std::vector<py::ssize_t> shape, const T* data, const py::object& owner) {
  py::array_t<T> a(shape, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// A tactus.Scene, or a scene name/path, as the `scene` argument of `who`.
scene::SceneSpec scene_of(const py::object& scene, const char* who) {
  if (py::isinstance<py::str>(scene)) return scene::load_scene(scene.cast<std::string>());
  if (py::isinstance<scene::SceneSpec>(scene)) return scene.cast<const scene::SceneSpec&>();
  throw py::type_error(std::string(who) + ": scene must be a tactus.Scene or a scene name/path (str), got " +
                       std::string(py::str(py::type::of(scene).attr("__name__"))));
}

}  // namespace

scene::SceneSpec scene_with_sensor(scene::SceneSpec spec, const std::string& sensor, const std::string& where) {
  try {
    sensors::apply_sensor(sensors::load_sensor(sensor), spec.tactile);
  } catch (const InputError& e) {
    value_error(where + ": sensor: " + e.what());
  }
  // The file's scan rate, as a scene naming the sensor without [sensor] rate_hz.
  if (spec.tactile.rate_hz > spec.physics.rate_hz) {
    value_error(where + ": sensor: its scan rate_hz (" + std::to_string(spec.tactile.rate_hz) +
                ") exceeds the scene's physics rate_hz (" + std::to_string(spec.physics.rate_hz) + ")");
  }
  spec.sensor_rate_hz = spec.tactile.rate_hz;
  return spec;
}

std::shared_ptr<PyFrame> PyFrame::snapshot(const sensors::TactileFrame& f) {
  auto out = std::make_shared<PyFrame>();
  out->frame = f;
  const auto& layout = *f.pressure.layout;
  out->pads = layout.pad_count();
  out->rows = out->pads > 0 ? layout.pads[0].rows : 0;
  out->cols = out->pads > 0 ? layout.pads[0].cols : 0;
  for (const auto& p : layout.pads) {
    if (p.rows != out->rows || p.cols != out->cols) out->uniform = false;
  }
  out->centers_cm.resize(static_cast<std::size_t>(layout.total_cells()) * 2);
  std::size_t k = 0;
  for (const auto& p : layout.pads) {
    for (int i = 0; i < p.cells(); ++i) {
      out->centers_cm[k++] = 100.0 * p.cell_centers_m(0, i);
      out->centers_cm[k++] = 100.0 * p.cell_centers_m(1, i);
    }
  }
  if (out->frame.adc.size() != f.pressure.pressure_kpa.size()) {
    out->frame.adc = Eigen::VectorXi::Zero(f.pressure.pressure_kpa.size());
  }
  for (int j = 0; j < 2; ++j) {
    for (int a = 0; a < 3; ++a) out->accel[static_cast<std::size_t>(3 * j + a)] = f.accel_g[static_cast<std::size_t>(j)][a];
  }
  return out;
}

std::vector<py::ssize_t> PyFrame::image_shape(const char* what) const {
  if (!uniform) {
    value_error(std::string("TactileFrame.") + what + ": the pads have different shapes; use pad_pressure_kpa(pad)");
  }
  return {pads, rows, cols};
}

PyWorld::PyWorld(const scene::SceneSpec& spec, std::uint64_t seed_in) : seed(seed_in) {
  world = std::make_unique<world::World>(spec, seed);
  arm = robot::attach_scene_robot(*world);  // scenes with [robot]: the arm carries the gripper, as in the CLI
  sensor = std::make_unique<sensors::TactileSensor>(*world, spec.tactile);
}

PyWorld::PyWorld(std::unique_ptr<world::World> w, std::unique_ptr<robot::ArmSim> a,
                 std::unique_ptr<sensors::TactileSensor> s, std::uint64_t seed_in)
    : seed(seed_in), world(std::move(w)), arm(std::move(a)), sensor(std::move(s)) {}

PyWorld::~PyWorld() {
#ifdef TACTUS_HAVE_RENDER
  renderer.reset();
#endif
  sensor.reset();  // before the world it listens to
  arm.reset();
  world.reset();
}

void bind_world(py::module_& m) {
  py::class_<Pose>(m, "Pose", "A rigid pose: position_m (x, y, z in metres) and quat_wxyz (unit quaternion, w >= 0). "
                              "Unpacks as `position_m, quat_wxyz = pose`. Arrays are copies.")
      .def(py::init([](const Eigen::Vector3d& p, const Eigen::Vector4d& q) {
             return Pose::from(checked_isometry("tactus.Pose", p, q));
           }),
           py::arg("position_m"), py::arg("quat_wxyz") = Eigen::Vector4d(1, 0, 0, 0))
      .def_readonly("position_m", &Pose::position_m)
      .def_readonly("quat_wxyz", &Pose::quat_wxyz)
      .def_property_readonly("matrix", &Pose::matrix, "4 x 4 homogeneous transform (a copy)")
      .def("__iter__", [](const Pose& p) { return py::iter(py::make_tuple(p.position_m, p.quat_wxyz)); })
      .def("__repr__", [](const Pose& p) {
        return "Pose(position_m=[" + std::to_string(p.position_m.x()) + ", " + std::to_string(p.position_m.y()) + ", " +
               std::to_string(p.position_m.z()) + "], quat_wxyz=[" + std::to_string(p.quat_wxyz[0]) + ", " +
               std::to_string(p.quat_wxyz[1]) + ", " + std::to_string(p.quat_wxyz[2]) + ", " +
               std::to_string(p.quat_wxyz[3]) + "])";
      });

  // ---------------------------------------------------------------- Scene
  py::class_<scene::SceneSpec>(m, "Scene", "A scene file (assets/scenes/NAME.toml or a path; docs/scenes.md).")
      .def_static("load", &scene::load_scene, py::arg("name_or_path"),
                  "Loads a scene by name (assets/scenes) or from a .toml path. Raises ValueError with the CLI's message.")
      .def_static("names", &scene::scene_names, "Names of the shipped scenes.")
      .def_readonly("name", &scene::SceneSpec::name)
      .def_readonly("description", &scene::SceneSpec::description)
      .def_readonly("file", &scene::SceneSpec::file)
      .def_property_readonly("physics_rate_hz", [](const scene::SceneSpec& s) { return s.physics.rate_hz; })
      .def_readonly("sensor_rate_hz", &scene::SceneSpec::sensor_rate_hz)
      .def_property_readonly(
          "pad_contact",
          [](const scene::SceneSpec& s) {
            return s.physics.pad_contact == scene::PhysicsSpec::PadContact::kFoundation ? "foundation" : "points";
          },
          "how the pads meet tools: 'points' (Bullet's contacts) or 'foundation' ([physics] pad_contact; README, Physics)")
      .def_property_readonly("object_names",
                             [](const scene::SceneSpec& s) {
                               std::vector<std::string> names;
                               for (const auto& o : s.objects) names.push_back(o.model.name);
                               return names;
                             })
      .def(
          "with_sensor",
          [](const scene::SceneSpec& s, const std::string& sensor) { return scene_with_sensor(s, sensor, "tactus.Scene.with_sensor"); },
          py::arg("sensor"),
          "A copy of the scene with another tactile sensor on both pads: a preset of assets/sensors\n"
          "(tactus.sensor_names(): thesis-8x8, fine-16x16, triaxial-4x4) or a path to a sensor file\n"
          "(docs/sensors.md), as `[tactile] sensor = ...` in the scene file; its scan rate becomes the\n"
          "scene's sensor rate. ValueError naming the known presets for an unknown name.")
      .def_property_readonly("sensor", [](const scene::SceneSpec& s) { return s.tactile.sensor_name; },
                             "name of the scene's tactile sensor (thesis-8x8 unless it chose another)")
      .def("__repr__", [](const scene::SceneSpec& s) { return "Scene('" + s.name + "')"; });

  m.def("object_names", &scene::object_names, "Names of the shipped objects (assets/objects).");
  m.def("sensor_names", &sensors::sensor_names, "Names of the shipped sensor presets (assets/sensors).");

  // ---------------------------------------------------------------- Layout
  py::class_<PyLayout>(m, "Layout", "The geometry of a sensor's pads (immutable): cell (r, c) of pad p at flat index\n"
                                    "offset(p) + r * cols + c, the order of every (pads, rows, cols) array.")
      .def_static("thesis_default", [] { return PyLayout{SensorLayout::thesis_default()}; },
                  "two 8 x 8 pads of 2 cm cells, pad 1 shifted 1 cm along x (the thesis's gripper)")
      .def_static(
          "two_pads",
          [](int rows, int cols, double pitch_m, double shift_x_m, double shift_y_m) {
            checked_integer("tactus.Layout.two_pads", "rows", rows, 1, 1024);
            checked_integer("tactus.Layout.two_pads", "cols", cols, 1, 1024);
            checked_number("tactus.Layout.two_pads", "pitch_m", pitch_m, 1e-6, 1.0);
            return PyLayout{SensorLayout::two_pads(rows, cols, pitch_m, shift_x_m, shift_y_m)};
          },
          py::arg("rows"), py::arg("cols"), py::arg("pitch_m"), py::arg("shift_x_m") = 0.0, py::arg("shift_y_m") = 0.0)
      .def_property_readonly("pads", [](const PyLayout& l) { return l.layout->pad_count(); })
      .def_property_readonly("cells", [](const PyLayout& l) { return l.layout->total_cells(); })
      .def_property_readonly("shapes",
                             [](const PyLayout& l) {
                               std::vector<std::pair<int, int>> v;
                               for (const auto& p : l.layout->pads) v.emplace_back(p.rows, p.cols);
                               return v;
                             },
                             "[(rows, cols)] per pad")
      .def_property_readonly(
          "cell_centers_cm",
          [](const PyLayout& l) {
            const auto& L = *l.layout;
            for (const auto& p : L.pads) {
              if (p.rows != L.pads[0].rows || p.cols != L.pads[0].cols) value_error("Layout.cell_centers_cm: the pads have different shapes");
            }
            const int rows = L.pad_count() ? L.pads[0].rows : 0, cols = L.pad_count() ? L.pads[0].cols : 0;
            py::array_t<double> out({L.pad_count(), rows, cols, 2});
            double* d = out.mutable_data();
            for (const auto& p : L.pads) {
              for (int i = 0; i < p.cells(); ++i) {
                *d++ = 100.0 * p.cell_centers_m(0, i);
                *d++ = 100.0 * p.cell_centers_m(1, i);
              }
            }
            return out;
          },
          "float64 (pads, rows, cols, 2) hand-plane cell centres, cm (a new array)")
      .def("__eq__", [](const PyLayout& a, const PyLayout& b) -> bool {
        if (a.layout == b.layout) return true;
        if (a.layout->pad_count() != b.layout->pad_count()) return false;
        for (int p = 0; p < a.layout->pad_count(); ++p) {
          const auto &x = a.layout->pads[static_cast<std::size_t>(p)], &y = b.layout->pads[static_cast<std::size_t>(p)];
          if (x.rows != y.rows || x.cols != y.cols || x.cell_centers_m != y.cell_centers_m) return false;
        }
        return true;
      }, py::is_operator())
      .def("__repr__", [](const PyLayout& l) {
        std::string s = "Layout(";
        for (int p = 0; p < l.layout->pad_count(); ++p) {
          s += (p ? ", " : "") + std::to_string(l.layout->pads[static_cast<std::size_t>(p)].rows) + "x" +
               std::to_string(l.layout->pads[static_cast<std::size_t>(p)].cols);
        }
        return s + ")";
      });

  // ---------------------------------------------------------------- TactileFrame
  py::class_<PyFrame, std::shared_ptr<PyFrame>>(
      m, "TactileFrame",
      "One reading of the gripper's sensors (a snapshot taken when it was returned; later steps do not change it).\n"
      "Its arrays are read-only numpy views into this frame's own memory: each keeps the frame alive, so they\n"
      "stay valid after the World is gone. Copy them (np.array(a)) to modify.")
      .def_property_readonly("t", [](const PyFrame& f) { return f.frame.t; }, "time stamp: end of the frame's column scan, s")
      .def_property_readonly("opening_m", [](const PyFrame& f) { return f.frame.opening_m; }, "jaw opening (potentiometer), m")
      .def_property_readonly(
          "pressure_kpa",
          [](py::object self) {
            auto& f = self.cast<PyFrame&>();
            return readonly_view<double>(f.image_shape("pressure_kpa"), f.frame.pressure.pressure_kpa.data(), self);
          },
          "float64 (pads, rows, cols) pressure per cell, kPa; read-only view (keeps the frame alive)")
      .def_property_readonly(
          "adc",
          [](py::object self) {
            auto& f = self.cast<PyFrame&>();
            return readonly_view<int>(f.image_shape("adc"), f.frame.adc.data(), self);
          },
          "int32 (pads, rows, cols) raw ADC counts; read-only view (keeps the frame alive)")
      .def_property_readonly(
          "cell_centers_cm",
          [](py::object self) {
            auto& f = self.cast<PyFrame&>();
            auto shape = f.image_shape("cell_centers_cm");
            shape.push_back(2);
            return readonly_view<double>(shape, f.centers_cm.data(), self);
          },
          "float64 (pads, rows, cols, 2) hand-plane (x, y) of each cell centre, cm; read-only view")
      .def_property_readonly(
          "accel_g",
          [](py::object self) {
            auto& f = self.cast<PyFrame&>();
            return readonly_view<double>({2, 3}, f.accel.data(), self);
          },
          "float64 (2, 3) each jaw's accelerometer in the hand frame, g; read-only view")
      .def_property_readonly(
          "normal_force_n",
          [](py::object self) {
            auto& f = self.cast<PyFrame&>();
            return readonly_view<double>({2}, f.frame.normal_force_n.data(), self);
          },
          "float64 (2,) solver's normal contact force on each pad, N (simulator ground truth); read-only view")
      .def_property_readonly(
          "has_shear", [](const PyFrame& f) { return f.frame.shear_n.cols() > 0; },
          "True for sensors with shear channels ([shear] enabled, e.g. triaxial-4x4)")
      .def_property_readonly(
          "shear_n",
          [](py::object self) -> py::object {
            auto& f = self.cast<PyFrame&>();
            if (f.frame.shear_n.cols() == 0) return py::none();
            auto shape = f.image_shape("shear_n");
            shape.push_back(2);
            return readonly_view<double>(shape, f.frame.shear_n.data(), self);
          },
          "float64 (pads, rows, cols, 2) each taxel's tangential force (hand-plane x, y), N: its share of the\n"
          "pad's friction force by pressure (docs/sensors.md); None without shear channels; read-only view")
      .def_property_readonly(
          "friction_force_n",
          [](py::object self) {
            auto& f = self.cast<PyFrame&>();
            return readonly_view<double>({2, 2}, f.frame.friction_force_n[0].data(), self);
          },
          "float64 (2, 2) each pad's friction force from the solver (hand-plane x, y), N (ground truth); read-only view")
      .def(
          "pad_pressure_kpa",
          [](py::object self, int pad) {
            auto& f = self.cast<PyFrame&>();
            const auto& layout = *f.frame.pressure.layout;
            checked_integer("TactileFrame.pad_pressure_kpa", "pad", pad, 0, layout.pad_count() - 1);
            const auto& pl = layout.pads[static_cast<std::size_t>(pad)];
            return readonly_view<double>({pl.rows, pl.cols}, f.frame.pressure.pressure_kpa.data() + layout.pad_offset(pad), self);
          },
          py::arg("pad"), "float64 (rows, cols) of one pad, kPa; read-only view")
      .def_property_readonly("layout", [](const PyFrame& f) { return PyLayout{f.frame.pressure.layout}; })
      .def_property_readonly("shape", [](const PyFrame& f) { return py::make_tuple(f.pads, f.rows, f.cols); },
                             "(pads, rows, cols)")
      .def("__repr__", [](const PyFrame& f) {
        return "TactileFrame(t=" + std::to_string(f.frame.t) + ", pads=" + std::to_string(f.pads) +
               ", max_kpa=" + std::to_string(f.frame.pressure.pressure_kpa.size() ? f.frame.pressure.pressure_kpa.maxCoeff() : 0.0) + ")";
      });

  // ---------------------------------------------------------------- Body
  py::class_<BodyHandle>(m, "Body", "An object of a World (a tool, a probe). Keeps its World alive.")
      .def_property_readonly("name", [](const BodyHandle& b) { return b.body->name; })
      .def_property_readonly("pose",
                             [](const BodyHandle& b) {
                               std::lock_guard lock(b.w->mutex);
                               return Pose::from(b.body->frame_pose());
                             },
                             "pose of the object's reference frame in the world (a copy)")
      .def_property_readonly("mass_kg", [](const BodyHandle& b) { return b.body->mass_kg(); })
      .def("__eq__", [](const BodyHandle& a, const BodyHandle& b) { return a.body == b.body; }, py::is_operator())
      .def("__hash__", [](const BodyHandle& b) { return std::hash<const void*>()(b.body); })
      .def("__repr__", [](const BodyHandle& b) { return "Body('" + b.body->name + "')"; });

  // ---------------------------------------------------------------- Gripper
  py::class_<GripperHandle>(m, "Gripper", "The world's parallel gripper. Keeps its World alive.")
      .def(
          "set_target",
          [](const GripperHandle& g, const Eigen::Vector3d& position_m, const Eigen::Vector4d& quat_wxyz) {
            const auto T = checked_isometry("tactus.Gripper.set_target", position_m, quat_wxyz);
            std::lock_guard lock(g.w->mutex);
            g.w->world->gripper().set_target(T);
          },
          py::arg("position_m"), py::arg("quat_wxyz"),
          "Commands the hand frame's pose (world, metres; quaternion w, x, y, z, normalized here); the\n"
          "Cartesian impedance pulls the hand towards it.")
      .def_property_readonly("target",
                             [](const GripperHandle& g) {
                               std::lock_guard lock(g.w->mutex);
                               return Pose::from(g.w->world->gripper().target());
                             })
      .def_property_readonly("hand_pose",
                             [](const GripperHandle& g) {
                               std::lock_guard lock(g.w->mutex);
                               return Pose::from(g.w->world->gripper().hand_pose());
                             })
      .def(
          "open",
          [](const GripperHandle& g, double opening_m) {
            std::lock_guard lock(g.w->mutex);
            auto& gr = g.w->world->gripper();
            checked_number("tactus.Gripper.open", "opening_m", opening_m, 0.0, gr.params().max_opening_m);
            gr.open(opening_m);
          },
          py::arg("opening_m"), "Opens the jaws to opening_m (0 .. max opening, 0.12 m by default).")
      .def(
          "close",
          [](const GripperHandle& g, double force_n) {
            checked_number("tactus.Gripper.close", "force_n", force_n, 0.5, 200.0);
            std::lock_guard lock(g.w->mutex);
            g.w->world->gripper().set_grip_force(force_n);
            g.w->world->gripper().close();
          },
          py::arg("force_n") = 15.0, "Closes the jaws with force_n (0.5 .. 200 N, as `grasp --force`).")
      .def_property_readonly("opening_m", [](const GripperHandle& g) {
        std::lock_guard lock(g.w->mutex);
        return g.w->world->gripper().opening_m();
      })
      .def_property_readonly("grip_force_n", [](const GripperHandle& g) {
        std::lock_guard lock(g.w->mutex);
        return g.w->world->gripper().grip_force_n();
      })
      .def_property_readonly("closing", [](const GripperHandle& g) {
        std::lock_guard lock(g.w->mutex);
        return g.w->world->gripper().closing();
      });

  // ---------------------------------------------------------------- World
  py::class_<PyWorld, std::shared_ptr<PyWorld>>(
      m, "World",
      "The simulated world of one scene (fixed-step Bullet, 1 kHz by default) with the gripper and its tactile\n"
      "sensor. The same scene and seed give the same states, as in the CLI.")
      .def(py::init([](const py::object& scene, long long seed, std::optional<std::string> sensor) {
             checked_integer("tactus.World", "seed", seed, 0, std::numeric_limits<long long>::max());
             scene::SceneSpec spec = scene_of(scene, "tactus.World");
             if (sensor) spec = scene_with_sensor(std::move(spec), *sensor, "tactus.World");
             return std::make_shared<PyWorld>(spec, static_cast<std::uint64_t>(seed));
           }),
           py::arg("scene"), py::arg("seed") = 0, py::arg("sensor") = py::none(),
           "sensor: None (the scene's) or a preset name / sensor file path, as Scene.with_sensor.")
      .def(
          "step",
          [](PyWorld& w, long long n) {
            checked_integer("tactus.World.step", "n", n, 0, 1000000000LL);
            py::gil_scoped_release release;  // the whole call: other Python threads run meanwhile
            std::lock_guard lock(w.mutex);
            for (long long i = 0; i < n; ++i) w.world->step();
          },
          py::arg("n") = 1, "Advances n physics steps (of dt each), releasing the GIL for the whole call.")
      .def_property_readonly("time", [](PyWorld& w) {
        std::lock_guard lock(w.mutex);
        return w.world->time_s();
      }, "simulated time, s")
      .def_property_readonly("dt", [](PyWorld& w) { return w.world->dt(); }, "physics step, s")
      .def_property_readonly("steps", [](PyWorld& w) {
        std::lock_guard lock(w.mutex);
        return w.world->steps();
      })
      .def_property_readonly("seed", [](const PyWorld& w) { return w.seed; })
      .def_property_readonly("scene", [](const PyWorld& w) { return w.world->spec(); }, "the Scene it was built from (a copy)")
      .def_property_readonly("gripper", [](std::shared_ptr<PyWorld> w) { return GripperHandle{std::move(w)}; })
      .def_property_readonly("objects",
                             [](std::shared_ptr<PyWorld> w) {
                               std::vector<BodyHandle> out;
                               for (world::SimBody* b : w->world->objects()) out.push_back(BodyHandle{w, b});
                               return out;
                             },
                             "the scene's objects in file order (list of tactus.Body)")
      .def_property_readonly("held_object",
                             [](std::shared_ptr<PyWorld> w) -> std::optional<BodyHandle> {
                               std::lock_guard lock(w->mutex);
                               if (world::SimBody* b = w->world->held_object()) return BodyHandle{w, b};
                               return std::nullopt;
                             },
                             "the object gripped in hand (tactus.Body) or None")
      .def(
          "in_hand_pose",
          [](PyWorld& w, const py::object& obj) {
            world::SimBody& b = body_of(w, obj, "tactus.World.in_hand_pose");
            std::lock_guard lock(w.mutex);
            const auto p = w.world->in_hand_pose(b);
            return py::make_tuple(p.x_cm, p.y_cm, p.angle_deg);
          },
          py::arg("obj"), "The object's reference frame in the hand plane: (x_cm, y_cm, angle_deg).")
      .def(
          "grip_in_hand",
          [](PyWorld& w, const py::object& obj, double x_cm, double y_cm, double angle_deg) {
            world::SimBody& b = body_of(w, obj, "tactus.World.grip_in_hand");
            scene::InHandPose pose;
            pose.x_cm = checked_number("tactus.World.grip_in_hand", "x_cm", x_cm, -30.0, 30.0);
            pose.y_cm = checked_number("tactus.World.grip_in_hand", "y_cm", y_cm, -30.0, 30.0);
            pose.angle_deg = checked_number("tactus.World.grip_in_hand", "angle_deg", angle_deg, -360.0, 360.0);
            py::gil_scoped_release release;
            std::lock_guard lock(w.mutex);
            w.world->grip_in_hand(b, pose);
          },
          py::arg("obj"), py::arg("x_cm"), py::arg("y_cm"), py::arg("angle_deg"),
          "Puts obj between the pads at the in-hand pose (ranges as `grasp --x/--y/--angle`) and grips it.")
      .def(
          "tactile",
          [](PyWorld& w, bool now) {
            std::lock_guard lock(w.mutex);
            return PyFrame::snapshot(now ? w.sensor->read_now() : w.sensor->latest());
          },
          py::arg("now") = false,
          "The last complete sensor frame (the sensor publishes at the scene's sensor rate, 50 Hz: every\n"
          "20 steps at 1 kHz), as a TactileFrame snapshot. now=True completes a frame from the current state\n"
          "instead (as `render` and `grasp` read a settled grasp).")
      .def_property_readonly("joint_names", [](const PyWorld& w) -> std::optional<std::vector<std::string>> {
        if (!w.arm) return std::nullopt;
        std::vector<std::string> names;
        for (int j : w.arm->model().movable) names.push_back(w.arm->model().joints[static_cast<std::size_t>(j)].name);
        return names;
      }, "the arm's movable joints in the order of joint_q_rad (scenes with [robot], e.g. scrape-arm); None without an arm")
      .def_property_readonly("joint_q_rad", [](PyWorld& w) -> std::optional<Eigen::VectorXd> {
        std::lock_guard lock(w.mutex);
        if (!w.arm) return std::nullopt;
        return w.arm->q();
      }, "the arm's joint angles now (a copy), rad; None without an arm")
      .def_property_readonly("joint_torques_nm", [](PyWorld& w) -> std::optional<Eigen::VectorXd> {
        std::lock_guard lock(w.mutex);
        if (!w.arm) return std::nullopt;
        return w.arm->torques();
      }, "the torques the arm's controller applies in this step (a copy), N m; None without an arm")
      .def_property_readonly("frame_count", [](PyWorld& w) {
        std::lock_guard lock(w.mutex);
        return w.sensor->frame_count();
      }, "frames the sensor has published")
      .def(
          "render",
          [](PyWorld& w, int width, int height) {
            checked_integer("tactus.World.render", "width", width, 16, 8192);
            checked_integer("tactus.World.render", "height", height, 16, 8192);
#ifdef TACTUS_HAVE_RENDER
            cv::Mat bgr;
            {
              std::lock_guard lock(w.mutex);
              if (!w.renderer) w.renderer = std::make_unique<render::OffscreenRenderer>();
              const render::OrbitCamera camera = render::default_view(*w.world, w.arm.get());
              render::RenderOptions options;
              bgr = w.renderer->render(*w.world, camera, width, height, options, &w.sensor->latest(), 4, w.arm.get());
            }
            py::array_t<std::uint8_t> out({height, width, 3});
            auto* dst = out.mutable_data();
            for (int r = 0; r < height; ++r) {
              const auto* src = bgr.ptr<std::uint8_t>(r);
              for (int c = 0; c < width; ++c) {
                dst[(r * width + c) * 3 + 0] = src[c * 3 + 2];
                dst[(r * width + c) * 3 + 1] = src[c * 3 + 1];
                dst[(r * width + c) * 3 + 2] = src[c * 3 + 0];
              }
            }
            return out;
#else
            (void)w;
            throw std::runtime_error("tactus.World.render: this build has no renderer (configured with TACTUS_BUILD_APP=OFF)");
#endif
          },
          py::arg("width") = 640, py::arg("height") = 400,
          "The studio's default view as a new uint8 (height, width, 3) RGB array (an owned copy), drawn\n"
          "through an EGL surfaceless context made on first use (no display needed).")
      .def("__repr__", [](PyWorld& w) {
        return "World(scene='" + w.world->spec().name + "', seed=" + std::to_string(w.seed) + ")";
      });

  // ---------------------------------------------------------------- grasp (tactus-headless grasp)
  m.def(
      "_grasp",
      [](const std::string& object, double x_cm, double y_cm, double angle_deg, double force_n, double settle_s,
         long long seed, std::optional<std::string> sensor, const py::object& scene) {
        tasks::GraspRequest req;
        req.object = scene::load_object(object);
        req.pose.x_cm = checked_number("tactus.grasp", "x_cm", x_cm, -30.0, 30.0);
        req.pose.y_cm = checked_number("tactus.grasp", "y_cm", y_cm, -30.0, 30.0);
        req.pose.angle_deg = checked_number("tactus.grasp", "angle_deg", angle_deg, -360.0, 360.0);
        req.grip_force_n = checked_number("tactus.grasp", "force_n", force_n, 0.5, 200.0);
        req.settle_s = checked_number("tactus.grasp", "settle_s", settle_s, 0.0, 10.0);
        checked_integer("tactus.grasp", "seed", seed, 0, std::numeric_limits<long long>::max());
        scene::SceneSpec base = scene_of(scene, "tactus.grasp");  // "grasp" by default, as the CLI
        if (sensor) base = scene_with_sensor(std::move(base), *sensor, "tactus.grasp");
        tasks::GraspSession session;
        {
          py::gil_scoped_release release;
          session = tasks::perform_grasp(base, req, static_cast<std::uint64_t>(seed));
        }
        py::dict out;
        out["object"] = req.object.name;
        out["requested_pose"] = py::make_tuple(req.pose.x_cm, req.pose.y_cm, req.pose.angle_deg);
        out["true_pose"] = py::make_tuple(session.outcome.true_pose.x_cm, session.outcome.true_pose.y_cm,
                                          session.outcome.true_pose.angle_deg);
        out["opening_m"] = session.outcome.opening_m;
        out["grip_force_n"] = session.outcome.grip_force_n;
        out["contact_count"] = session.outcome.contact_count;
        out["frame"] = PyFrame::snapshot(session.frame);
        out["world"] = std::make_shared<PyWorld>(std::move(session.world), std::move(session.arm), std::move(session.sensor),
                                                 static_cast<std::uint64_t>(seed));
        return out;
      },
      py::arg("object"), py::arg("x_cm"), py::arg("y_cm"), py::arg("angle_deg"), py::arg("force_n") = 15.0,
      py::arg("settle_s") = 0.5, py::arg("seed") = 0, py::arg("sensor") = py::none(), py::arg("scene") = "grasp");
}

}  // namespace tactus::python
