// tactus.io: recordings (engine/io/recording) and grasp datasets (engine/io/grasp_dataset), read by
// the engine's own readers (same checks and messages as the CLI) and written by its writers (same
// bytes); grasp collection as `tactus-headless grasps` runs it.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "engine/io/grasp_dataset.hpp"
#include "engine/io/recording.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "py_world.hpp"

namespace tactus::python {

namespace {

// A new (n, pads, rows, cols) array from n images of one uniform layout.
template <typename T, typename Get>
py::array_t<T> stack_images(const SensorLayout& layout, std::size_t n, Get get) {
  const int pads = layout.pad_count();
  const int rows = pads ? layout.pads[0].rows : 0;
  const int cols = pads ? layout.pads[0].cols : 0;
  py::array_t<T> out({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(pads), static_cast<py::ssize_t>(rows),
                      static_cast<py::ssize_t>(cols)});
  T* dst = out.mutable_data();
  const int cells = layout.total_cells();
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < cells; ++k) dst[i * static_cast<std::size_t>(cells) + static_cast<std::size_t>(k)] = get(i, k);
  }
  return out;
}

void require_uniform(const SensorLayout& layout, const std::string& where) {
  for (const auto& p : layout.pads) {
    if (p.rows != layout.pads[0].rows || p.cols != layout.pads[0].cols) {
      value_error(where + ": the pads have different shapes; (n, pads, rows, cols) arrays need equal pads");
    }
  }
}

py::dict recording_dict(const io::Recording& rec) {
  const auto& h = rec.header;
  const SensorLayout& layout = *h.layout;
  require_uniform(layout, "tactus.io.read_recording");
  const std::size_t n = rec.frames.size();
  py::dict header;
  header["task"] = h.task;
  header["scene"] = h.scene;
  header["source"] = h.source;
  header["object"] = h.object;
  header["seed"] = h.seed ? py::cast(*h.seed) : py::none();
  header["physics_rate_hz"] = h.physics_rate_hz;
  header["sensor_rate_hz"] = h.sensor_rate_hz;
  header["info"] = h.info;
  if (!h.joint_names.empty()) {
    py::dict robot;
    robot["urdf"] = h.robot_urdf;
    robot["joints"] = h.joint_names;
    header["robot"] = robot;
  }
  py::dict out;
  out["header"] = header;
  out["layout"] = PyLayout{h.layout};
  out["truncated"] = rec.truncated;
  out["version"] = rec.version;
  out["complete"] = io::is_complete(rec);
  out["completeness"] = io::completeness(rec);
  if (rec.end) {
    py::dict end;
    end["frames"] = rec.end->frames;
    end["duration_s"] = rec.end->duration_s;
    end["reason"] = rec.end->reason;
    out["end"] = end;
  } else {
    out["end"] = py::none();
  }
  Eigen::VectorXd t(static_cast<Eigen::Index>(n)), opening(static_cast<Eigen::Index>(n));
  Eigen::MatrixXd hand_p(static_cast<Eigen::Index>(n), 3), hand_q(static_cast<Eigen::Index>(n), 4);
  Eigen::MatrixXd target_p(static_cast<Eigen::Index>(n), 3), target_q(static_cast<Eigen::Index>(n), 4);
  Eigen::MatrixXd in_hand(static_cast<Eigen::Index>(n), 3), force(static_cast<Eigen::Index>(n), 2);
  Eigen::MatrixXd accel(static_cast<Eigen::Index>(n), 6);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& f = rec.frames[i];
    const auto r = static_cast<Eigen::Index>(i);
    t[r] = f.sensors.t;
    opening[r] = f.sensors.opening_m;
    hand_p.row(r) = f.hand.translation().transpose();
    const Eigen::Quaterniond qh(f.hand.rotation());
    hand_q.row(r) << qh.w(), qh.x(), qh.y(), qh.z();
    target_p.row(r) = f.target.translation().transpose();
    const Eigen::Quaterniond qt(f.target.rotation());
    target_q.row(r) << qt.w(), qt.x(), qt.y(), qt.z();
    if (f.object_in_hand) {
      in_hand.row(r) << f.object_in_hand->x_cm, f.object_in_hand->y_cm, f.object_in_hand->angle_deg;
    } else {
      in_hand.row(r) << nan, nan, nan;
    }
    force.row(r) << f.sensors.normal_force_n[0], f.sensors.normal_force_n[1];
    accel.row(r) << f.sensors.accel_g[0].transpose(), f.sensors.accel_g[1].transpose();
  }
  out["t"] = t;
  out["opening_m"] = opening;
  out["hand_position_m"] = hand_p;
  out["hand_quat_wxyz"] = hand_q;
  out["target_position_m"] = target_p;
  out["target_quat_wxyz"] = target_q;
  out["object_in_hand"] = in_hand;
  // The arm's joint angles (scenes with [robot]): (n, joints), NaN in frames without them; None
  // for recordings of the floating gripper.
  if (!h.joint_names.empty()) {
    const auto joints = static_cast<Eigen::Index>(h.joint_names.size());
    Eigen::MatrixXd q = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n), joints, nan);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& fq = rec.frames[i].joint_q_rad;
      if (fq.size() == joints) q.row(static_cast<Eigen::Index>(i)) = fq.transpose();
    }
    out["joint_q_rad"] = q;
  } else {
    out["joint_q_rad"] = py::none();
  }
  out["normal_force_n"] = force;
  py::array_t<double> accel_g({static_cast<py::ssize_t>(n), py::ssize_t{2}, py::ssize_t{3}});
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 6; ++k) accel_g.mutable_data()[i * 6 + static_cast<std::size_t>(k)] = accel(static_cast<Eigen::Index>(i), k);
  }
  out["accel_g"] = accel_g;
  out["pressure_kpa"] = stack_images<double>(layout, n, [&](std::size_t i, int k) {
    return rec.frames[i].sensors.pressure.pressure_kpa[k];
  });
  out["adc"] = stack_images<int>(layout, n, [&](std::size_t i, int k) {
    const auto& adc = rec.frames[i].sensors.adc;
    return adc.size() > k ? adc[k] : 0;
  });
  // Shear channels (sensors with shear): (n, pads, rows, cols, 2) and (n, 2, 2); None without.
  const bool shear = n > 0 && rec.frames.front().sensors.shear_n.cols() == layout.total_cells();
  if (shear) {
    const int pads = layout.pad_count();
    py::array_t<double> s({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(pads),
                           static_cast<py::ssize_t>(layout.pads[0].rows), static_cast<py::ssize_t>(layout.pads[0].cols),
                           py::ssize_t{2}});
    py::array_t<double> friction({static_cast<py::ssize_t>(n), py::ssize_t{2}, py::ssize_t{2}});
    const auto cells = static_cast<std::size_t>(layout.total_cells());
    for (std::size_t i = 0; i < n; ++i) {
      const auto& f = rec.frames[i].sensors;
      for (std::size_t k = 0; k < cells; ++k) {
        const bool has = f.shear_n.cols() == static_cast<Eigen::Index>(cells);
        for (int a = 0; a < 2; ++a) {
          s.mutable_data()[(i * cells + k) * 2 + static_cast<std::size_t>(a)] =
              has ? f.shear_n(a, static_cast<Eigen::Index>(k)) : std::numeric_limits<double>::quiet_NaN();
        }
      }
      for (int p = 0; p < 2; ++p) {
        for (int a = 0; a < 2; ++a) friction.mutable_data()[i * 4 + static_cast<std::size_t>(2 * p + a)] = f.friction_force_n[static_cast<std::size_t>(p)][a];
      }
    }
    out["shear_n"] = s;
    out["friction_force_n"] = friction;
  } else {
    out["shear_n"] = py::none();
    out["friction_force_n"] = py::none();
  }
  return out;
}

}  // namespace

void bind_io(py::module_& m) {
  py::module_ io = m.def_submodule("io", "Recordings and grasp datasets (engine/io).");
  io.def(
      "_read_recording", [](const std::filesystem::path& path) { return recording_dict(io::read_recording(path)); }, py::arg("path"));

  // ---------------------------------------------------------------- grasp datasets
  py::class_<io::GraspDataset>(io, "GraspDataset",
                               "A grasp dataset (format tactus.grasp-dataset, docs/localization.md), as the engine reads it.")
      .def_readonly("object", &io::GraspDataset::object)
      .def_readonly("symmetry_deg", &io::GraspDataset::symmetry_deg)
      .def_readonly("grip_force_n", &io::GraspDataset::grip_force_n)
      .def_readonly("seed", &io::GraspDataset::seed)
      .def_readonly("source", &io::GraspDataset::source)
      .def_readonly("notes", &io::GraspDataset::notes)
      .def_readonly("info", &io::GraspDataset::info)
      .def_property_readonly("layout", [](const io::GraspDataset& d) { return PyLayout{d.layout}; })
      .def("__len__", [](const io::GraspDataset& d) { return d.grasps.size(); })
      .def_property_readonly("indices",
                             [](const io::GraspDataset& d) {
                               std::vector<int> v;
                               for (const auto& g : d.grasps) v.push_back(g.index);
                               return v;
                             })
      .def_property_readonly(
          "true_poses",
          [](const io::GraspDataset& d) {
            Eigen::MatrixXd p(static_cast<Eigen::Index>(d.grasps.size()), 3);
            for (std::size_t i = 0; i < d.grasps.size(); ++i) {
              const auto& tp = d.grasps[i].true_pose;
              const double nan = std::numeric_limits<double>::quiet_NaN();
              p.row(static_cast<Eigen::Index>(i)) << (tp ? tp->x_cm : nan), (tp ? tp->y_cm : nan), (tp ? tp->angle_deg : nan);
            }
            return p;
          },
          "(n, 3) x_cm, y_cm, angle_deg of each grasp (NaN where the file has none); a new array")
      .def(
          "images",
          [](const io::GraspDataset& d, const std::string& frames) {
            const io::FrameChoice choice = io::frame_choice_from_name(frames);
            require_uniform(*d.layout, "GraspDataset.images");
            std::vector<TactileImage> images;
            for (const auto& g : d.grasps) images.push_back(io::grasp_image(g, choice));
            return stack_images<double>(*d.layout, d.grasps.size(),
                                        [&](std::size_t i, int k) { return images[i].pressure_kpa[k]; });
          },
          py::arg("frames") = "last",
          "(n, pads, rows, cols) image of each grasp, kPa: its last frame or the mean of its frames\n"
          "(as `localize --frames last|mean`); a new array")
      .def(
          "grasp_frames",
          [](const io::GraspDataset& d, std::size_t i) {
            if (i >= d.grasps.size()) value_error("GraspDataset.grasp_frames: i: " + std::to_string(i) + " is out of range; allowed: 0 .. " + std::to_string(static_cast<long long>(d.grasps.size()) - 1));
            const auto& g = d.grasps[i];
            require_uniform(*d.layout, "GraspDataset.grasp_frames");
            Eigen::VectorXd t(static_cast<Eigen::Index>(g.frames.size()));
            for (std::size_t k = 0; k < g.frames.size(); ++k) t[static_cast<Eigen::Index>(k)] = g.frames[k].t_s;
            auto p = stack_images<double>(*d.layout, g.frames.size(), [&](std::size_t f, int k) { return g.frames[f].pressure.pressure_kpa[k]; });
            return py::make_tuple(t, p);
          },
          py::arg("i"), "(t (k,), pressure_kpa (k, pads, rows, cols)) of grasp number i (new arrays)")
      .def("write", [](const io::GraspDataset& d, const std::filesystem::path& path) { io::write_grasp_dataset(path, d); },
           py::arg("path"), "Writes the dataset atomically with the engine's writer (the CLI's bytes).");
  io.def("read_grasp_dataset", &io::read_grasp_dataset, py::arg("path"),
         "Reads a grasp dataset with the engine's reader (ValueError naming FILE:LINE and the field).");
  io.def(
      "collect_grasps",
      [](const std::string& object, int count, std::optional<std::string> out, double force_n,
         std::optional<double> offset_cm, std::optional<double> angle_min_deg, std::optional<double> angle_max_deg,
         int frames, const std::string& scene, long long seed, std::optional<std::function<void(int, int)>> progress,
         std::optional<std::string> sensor) {
        const std::string where = "tactus.io.collect_grasps";
        const auto model = scene::load_object(object);
        tasks::GraspCollectionOptions o;
        o.count = static_cast<int>(checked_integer(where, "count", count, 1, 10000));
        o.grip_force_n = checked_number(where, "force_n", force_n, 0.5, 200.0);
        if (offset_cm) o.offset_cm = checked_number(where, "offset_cm", *offset_cm, 0.0, 8.0);
        if (angle_min_deg) o.angle_min_deg = checked_number(where, "angle_min_deg", *angle_min_deg, -360.0, 360.0);
        if (angle_max_deg) o.angle_max_deg = checked_number(where, "angle_max_deg", *angle_max_deg, -360.0, 360.0);
        o.frames = static_cast<int>(checked_integer(where, "frames", frames, 1, 100));
        checked_integer(where, "seed", seed, 0, std::numeric_limits<long long>::max());
        auto base = scene::load_scene(scene);
        if (sensor) base = scene_with_sensor(std::move(base), *sensor, where);
        io::GraspDataset d;
        {
          py::gil_scoped_release release;
          std::function<void(int, int)> report;
          if (progress) {
            report = [&progress](int done, int total) {
              py::gil_scoped_acquire acquire;
              (*progress)(done, total);
            };
          }
          d = tasks::collect_grasps(base, model, o, static_cast<std::uint64_t>(seed), report);
        }
        if (out) io::write_grasp_dataset(*out, d);
        return d;
      },
      py::arg("object"), py::arg("count"), py::arg("out") = py::none(), py::arg("force_n") = 15.0,
      py::arg("offset_cm") = py::none(), py::arg("angle_min_deg") = py::none(), py::arg("angle_max_deg") = py::none(),
      py::arg("frames") = 1, py::arg("scene") = "grasp", py::arg("seed") = 0, py::arg("progress") = py::none(),
      py::arg("sensor") = py::none(),
      "Collects a grasp dataset as `tactus-headless grasps` does (same code, options and ranges; out= writes\n"
      "the same bytes). progress(done, total) is called with the GIL held; the grasps run without it.\n"
      "sensor: None (the scene's) or a preset name / sensor file path, as tactus.Scene.with_sensor.");
}

}  // namespace tactus::python
