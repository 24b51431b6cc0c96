// tactus._core.envs: the C++ side of the Gymnasium environments (python/tactus/envs/). Each class
// owns its skill, world and sensor; the Python classes only translate spaces, seeds and options.
//   ScrapeControl   tasks::ScrapeControl, one tactile frame per step (TactileScrape-v0)
//   ScrapeEpisodes  tasks::EpisodeRunner, one whole episode per call, as `learn` runs it
//                   (TactileScrapeWeights-v0)
//   InHandPoseTrial tasks::random_grasp, one grasp at a random pose per reset (InHandPose-v0)
// Every call that simulates releases the GIL; arrays handed to Python are new owned copies.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "bindings.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/scene/assets.hpp"
#include "engine/scene/object_model.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/episode.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/scrape_control.hpp"

#ifdef TACTUS_HAVE_RENDER
#include "engine/render/default_view.hpp"
#include "engine/render/offscreen_renderer.hpp"
#endif

namespace tactus::python {

namespace {

using F32Array = py::array_t<float>;

// Observations must lie in their Box: a value is clamped to [lo, hi], NaN becomes 0 (a diverged
// world's last state), so the environments need no numpy pass over them (that cost more than the
// copy itself).
float bounded(double v, double lo, double hi) {
  if (std::isnan(v)) return 0.0f;
  return static_cast<float>(std::clamp(v, lo, hi));
}

// The images of a frame as a new (pads, rows, cols) float32 array; ValueError for pads of
// different shapes (a Box space needs one shape).
F32Array pressure_array(const TactileImage& image, double max_kpa) {
  const SensorLayout& l = *image.layout;
  const int rows = l.pads.front().rows, cols = l.pads.front().cols;
  for (const auto& p : l.pads) {
    if (p.rows != rows || p.cols != cols) value_error("tactus.envs: the pads differ in shape; the environments need equal pads");
  }
  F32Array out({l.pad_count(), rows, cols});
  float* dst = out.mutable_data();
  for (Eigen::Index i = 0; i < image.pressure_kpa.size(); ++i) dst[i] = bounded(image.pressure_kpa[i], 0.0, max_kpa);
  return out;
}

template <typename Vec>
F32Array f32(const Vec& v, double lo = -std::numeric_limits<double>::infinity(),
             double hi = std::numeric_limits<double>::infinity()) {
  F32Array out(static_cast<py::ssize_t>(v.size()));
  float* dst = out.mutable_data();
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) dst[i] = bounded(v[i], lo, hi);
  return out;
}

// Position (m) then unit quaternion (w, x, y, z) with w >= 0.
F32Array pose7(const Eigen::Isometry3d& T, double bound) {
  Eigen::Quaterniond q(T.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d p = T.translation();
  const double v[7] = {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()};
  F32Array out(7);
  for (int i = 0; i < 7; ++i) out.mutable_data()[i] = bounded(v[i], -bound, bound);
  return out;
}

Eigen::VectorXd theta_or_zeros(const std::optional<Eigen::VectorXd>& theta, const tasks::Skill& skill, const char* where) {
  if (!theta) return Eigen::VectorXd::Zero(skill.feedback_size());
  if (theta->size() != skill.feedback_size()) {
    value_error(std::string(where) + ": theta: " + std::to_string(theta->size()) + " feedback weights given, the skill has " +
                std::to_string(skill.feedback_size()));
  }
  if (!theta->allFinite()) value_error(std::string(where) + ": theta: the feedback weights must be finite");
  return *theta;
}

tasks::EpisodeOptions episode_options(const char* where, double extra_s, double sensed_filter_s, double max_speed_mps,
                                      double max_slip_m) {
  tasks::EpisodeOptions o;
  o.extra_s = checked_number(where, "extra_s", extra_s, 0.0, 60.0);
  o.sensed_filter_s = checked_number(where, "sensed_filter_s", sensed_filter_s, 0.0, 10.0);
  o.max_speed_mps = checked_number(where, "max_speed_mps", max_speed_mps, 0.01, 1000.0);
  o.max_slip_m = checked_number(where, "max_slip_m", max_slip_m, 0.001, 1.0);
  return o;
}

#ifdef TACTUS_HAVE_RENDER
// The studio's default view as a new RGB (height, width, 3) array. One EGL renderer per process,
// made on first use; `renderer_mutex` serializes its GL context.
std::mutex renderer_mutex;
py::array_t<std::uint8_t> render_rgb(const world::World& world, const sensors::TactileFrame* frame, int width, int height) {
  static std::unique_ptr<render::OffscreenRenderer> renderer;
  cv::Mat bgr;
  {
    std::lock_guard lock(renderer_mutex);
    if (!renderer) renderer = std::make_unique<render::OffscreenRenderer>();
    bgr = renderer->render(world, render::default_view(world), width, height, render::RenderOptions{}, frame);
  }
  py::array_t<std::uint8_t> out({height, width, 3});
  auto* dst = out.mutable_data();
  for (int r = 0; r < height; ++r) {
    const auto* src = bgr.ptr<std::uint8_t>(r);
    for (int c = 0; c < width; ++c) {
      for (int k = 0; k < 3; ++k) dst[(r * width + c) * 3 + k] = src[c * 3 + 2 - k];
    }
  }
  return out;
}
#endif

py::array_t<std::uint8_t> render_or_throw(const world::World* world, const sensors::TactileFrame* frame, int width, int height,
                                          const char* where) {
  checked_integer(where, "width", width, 16, 8192);
  checked_integer(where, "height", height, 16, 8192);
  if (world == nullptr) value_error(std::string(where) + ": nothing to draw before reset()");
#ifdef TACTUS_HAVE_RENDER
  return render_rgb(*world, frame, width, height);
#else
  (void)frame;
  throw std::runtime_error(std::string(where) + ": this build has no renderer (configured with TACTUS_BUILD_APP=OFF)");
#endif
}

// ---------------------------------------------------------------- TactileScrape-v0
struct PyScrapeControl {
  PyScrapeControl(const std::string& skill_path, const std::string& scene, const tasks::EpisodeOptions& options)
      : skill(std::make_shared<tasks::Skill>(io::load_skill(skill_path))),
        control(std::make_unique<tasks::ScrapeControl>(*skill, scene::load_scene(scene), options)) {}
  std::shared_ptr<const tasks::Skill> skill;  // declared first: the controller refers to it
  std::unique_ptr<tasks::ScrapeControl> control;
};

py::dict scrape_observation(tasks::ScrapeControl& c, double position_bound_m, double component_bound) {
  py::dict obs;
  obs["pressure_kpa"] = pressure_array(c.frame().pressure, c.scene().tactile.electronics.saturation_kpa);
  obs["hand_pose"] = pose7(c.hand_pose(), position_bound_m);
  obs["phase"] = f32(Eigen::Matrix<double, 1, 1>(c.phase_z()), 0.0, 1.0);
  obs["action_phase"] = py::int_(c.action_phase());
  obs["desired"] = f32(c.desired(), -component_bound, component_bound);
  obs["sensed"] = f32(c.sensed(), -component_bound, component_bound);
  return obs;
}

void bind_scrape_control(py::module_& m) {
  py::class_<PyScrapeControl>(m, "ScrapeControl",
                              "The scraping skill's closed loop one tactile frame per step (tasks::ScrapeControl).")
      .def(py::init([](const std::string& skill, const std::string& scene, double extra_s, double sensed_filter_s,
                       double max_speed_mps, double max_slip_m, double max_correction_m) {
             const char* where = "tactus.envs.TactileScrape-v0";
             auto o = episode_options(where, extra_s, sensed_filter_s, max_speed_mps, max_slip_m);
             checked_number(where, "max_correction_m", max_correction_m, 0.0, 0.1);
             auto p = std::make_unique<PyScrapeControl>(skill, scene, o);
             p->control->set_max_correction_m(max_correction_m);
             return p;
           }),
           py::arg("skill"), py::arg("scene"), py::arg("extra_s") = 0.2, py::arg("sensed_filter_s") = 0.05,
           py::arg("max_speed_mps") = 5.0, py::arg("max_slip_m") = 0.05, py::arg("max_correction_m") = 0.02)
      .def(
          "reset",
          [](PyScrapeControl& p, std::optional<Eigen::VectorXd> theta, std::uint64_t seed) {
            const Eigen::VectorXd t = theta_or_zeros(theta, *p.skill, "tactus.envs.TactileScrape-v0");
            py::gil_scoped_release release;
            p.control->reset(t, seed);
          },
          py::arg("theta") = py::none(), py::arg("seed") = 0)
      .def(
          "step",
          [](PyScrapeControl& p, const Eigen::Vector3d& correction_m) {
            tasks::ScrapeStep s;
            {
              py::gil_scoped_release release;
              s = p.control->step(correction_m);
            }
            return py::make_tuple(s.reward, s.frames, s.done);
          },
          py::arg("correction_m"), "(reward, frames, done) of one frame's control; the correction in metres")
      .def("observation", [](PyScrapeControl& p, double position_bound_m, double component_bound) {
             return scrape_observation(*p.control, position_bound_m, component_bound);
           }, py::arg("position_bound_m"), py::arg("component_bound"),
           "new float32 arrays, each value clamped to its bound (NaN: 0)")
      .def("render", [](PyScrapeControl& p, int width, int height) {
             return render_or_throw(p.control->started() ? &p.control->world() : nullptr,
                                    p.control->started() ? &p.control->frame() : nullptr, width, height,
                                    "tactus.envs.TactileScrape-v0.render");
           }, py::arg("width") = 640, py::arg("height") = 400)
      .def_property_readonly("status", [](PyScrapeControl& p) { return tasks::episode_status_name(p.control->status()); })
      .def_property_readonly("message", [](PyScrapeControl& p) { return p.control->message(); })
      .def_property_readonly("done", [](PyScrapeControl& p) { return p.control->done(); })
      .def_property_readonly("frames", [](PyScrapeControl& p) { return p.control->frames(); })
      .def_property_readonly("time_s", [](PyScrapeControl& p) { return p.control->started() ? p.control->world().time_s() : 0.0; })
      .def_property_readonly("episode_reward", [](PyScrapeControl& p) { return p.control->reward(); })
      .def_property_readonly("duration_s", [](PyScrapeControl& p) { return p.skill->motion.demo_duration_s(); })
      .def_property_readonly("frame_period_s", [](PyScrapeControl& p) {
        return p.control->started() ? p.control->sensor().frame_period_s() : 0.0;
      })
      .def_property_readonly("components", [](PyScrapeControl& p) { return p.skill->components(); })
      .def_property_readonly("phase_count", [](PyScrapeControl& p) { return p.skill->phase_count(); })
      .def_property_readonly("feedback_size", [](PyScrapeControl& p) { return p.skill->feedback_size(); })
      .def_property_readonly("pad_shape", [](PyScrapeControl& p) {
        const SensorLayout& l = *p.skill->layout;
        return py::make_tuple(l.pad_count(), l.pads.front().rows, l.pads.front().cols);
      })
      .def_property_readonly("scene", [](PyScrapeControl& p) { return p.control->scene().name; })
      .def_property_readonly("saturation_kpa", [](PyScrapeControl& p) { return p.control->scene().tactile.electronics.saturation_kpa; })
      .def_property_readonly("skill_theta", [](PyScrapeControl& p) { return p.skill->feedback_theta; },
                             "the skill file's learned weights (empty when none were learned)");
}

// ---------------------------------------------------------------- TactileScrapeWeights-v0
struct PyScrapeEpisodes {
  PyScrapeEpisodes(const std::string& skill_path, const std::string& scene, const tasks::EpisodeOptions& options)
      : skill(std::make_shared<tasks::Skill>(io::load_skill(skill_path))), runner(*skill, scene::load_scene(scene), options),
        options(options) {}
  std::shared_ptr<const tasks::Skill> skill;
  tasks::EpisodeRunner runner;
  tasks::EpisodeOptions options;
};

void bind_scrape_episodes(py::module_& m) {
  py::class_<PyScrapeEpisodes>(m, "ScrapeEpisodes", "Whole episodes of a skill, as `tactus-headless learn` runs them (tasks::EpisodeRunner).")
      .def(py::init([](const std::string& skill, const std::string& scene, double extra_s, double sensed_filter_s,
                       double max_speed_mps, double max_slip_m) {
             auto o = episode_options("tactus.envs.TactileScrapeWeights-v0", extra_s, sensed_filter_s, max_speed_mps, max_slip_m);
             return std::make_unique<PyScrapeEpisodes>(skill, scene, o);
           }),
           py::arg("skill"), py::arg("scene"), py::arg("extra_s") = 0.2, py::arg("sensed_filter_s") = 0.05,
           py::arg("max_speed_mps") = 5.0, py::arg("max_slip_m") = 0.05)
      .def(
          "run",
          [](PyScrapeEpisodes& p, const Eigen::VectorXd& theta, std::uint64_t seed) {
            const Eigen::VectorXd t = theta_or_zeros(theta, *p.skill, "tactus.envs.TactileScrapeWeights-v0");
            tasks::EpisodeResult r;
            {
              py::gil_scoped_release release;
              r = p.runner.run(t, seed);
            }
            py::dict d;
            d["reward"] = r.reward;
            d["status"] = tasks::episode_status_name(r.status);
            d["message"] = r.message;
            d["frames"] = r.frames;
            d["simulated_s"] = r.simulated_s;
            return d;
          },
          py::arg("theta"), py::arg("seed"))
      .def(
          "final_render",
          [](PyScrapeEpisodes& p, const Eigen::VectorXd& theta, std::uint64_t seed, int width, int height) {
            // The same episode replayed frame by frame (the runner keeps no world), drawn at its end.
            const Eigen::VectorXd t = theta_or_zeros(theta, *p.skill, "tactus.envs.TactileScrapeWeights-v0");
            tasks::ScrapeControl control(*p.skill, p.runner.scene(), p.options);
            {
              py::gil_scoped_release release;
              control.reset(t, seed);
              while (!control.done()) (void)control.step();
            }
            return render_or_throw(&control.world(), &control.frame(), width, height, "tactus.envs.TactileScrapeWeights-v0.render");
          },
          py::arg("theta"), py::arg("seed"), py::arg("width") = 640, py::arg("height") = 400)
      .def_property_readonly("feedback_size", [](PyScrapeEpisodes& p) { return p.skill->feedback_size(); })
      .def_property_readonly("phase_count", [](PyScrapeEpisodes& p) { return p.skill->phase_count(); })
      .def_property_readonly("components", [](PyScrapeEpisodes& p) { return p.skill->components(); })
      .def_property_readonly("scene", [](PyScrapeEpisodes& p) { return p.runner.scene().name; });
}

// ---------------------------------------------------------------- InHandPose-v0
struct PyInHandPoseTrial {
  scene::SceneSpec base;
  std::optional<tasks::RandomGrasp> grasp;
  double symmetry_deg = 0.0;
};

void bind_inhand_pose(py::module_& m) {
  py::class_<PyInHandPoseTrial>(m, "InHandPoseTrial", "One grasp of a tool at a random in-hand pose (tasks::random_grasp).")
      .def(py::init([](const std::string& scene) {
             auto p = std::make_unique<PyInHandPoseTrial>();
             p->base = scene::load_scene(scene);
             return p;
           }),
           py::arg("scene") = "grasp")
      .def(
          "reset",
          [](PyInHandPoseTrial& p, const std::string& object, std::uint64_t seed, double grip_force_n, double settle_s) {
            const char* where = "tactus.envs.InHandPose-v0";
            tasks::GraspCollectionOptions o;
            o.grip_force_n = checked_number(where, "grip_force_n", grip_force_n, 0.5, 200.0);
            o.settle_s = checked_number(where, "settle_s", settle_s, 0.0, 10.0);
            const scene::ObjectModel model = scene::load_object(object);
            py::gil_scoped_release release;
            // Grasp 0 of `tactus-headless grasps --seed SEED` draws from the same generator.
            Rng rng = Rng(seed).split(0);
            p.grasp.reset();
            p.grasp = tasks::random_grasp(p.base, model, o, rng, 0);
            p.symmetry_deg = model.symmetry_deg;
          },
          py::arg("object"), py::arg("seed"), py::arg("grip_force_n") = 15.0, py::arg("settle_s") = 0.5)
      .def("observation",
           [](PyInHandPoseTrial& p) {
             if (!p.grasp) value_error("tactus.envs.InHandPose-v0: observation before reset()");
             const sensors::TactileFrame& f = p.grasp->session.frame;
             py::dict obs;
             const auto& t = p.base.tactile;
             obs["pressure_kpa"] = pressure_array(f.pressure, t.electronics.saturation_kpa);
             obs["opening_m"] = f32(Eigen::Matrix<double, 1, 1>(f.opening_m), 0.0, t.opening_range_m);
             F32Array accel({2, 3});
             for (int j = 0; j < 2; ++j) {
               for (int k = 0; k < 3; ++k) {
                 accel.mutable_data()[j * 3 + k] = bounded(f.accel_g[static_cast<std::size_t>(j)][k], -t.accel_range_g, t.accel_range_g);
               }
             }
             obs["accel_g"] = accel;
             return obs;
           })
      .def_property_readonly("true_pose",
                             [](PyInHandPoseTrial& p) {
                               if (!p.grasp) value_error("tactus.envs.InHandPose-v0: true_pose before reset()");
                               const auto& t = p.grasp->session.outcome.true_pose;
                               return py::make_tuple(t.x_cm, t.y_cm, t.angle_deg);
                             },
                             "(x_cm, y_cm, angle_deg) of the object's frame after settling")
      .def_property_readonly("symmetry_deg", [](PyInHandPoseTrial& p) { return p.symmetry_deg; })
      .def_property_readonly("saturation_kpa", [](PyInHandPoseTrial& p) { return p.base.tactile.electronics.saturation_kpa; })
      .def_property_readonly("accel_range_g", [](PyInHandPoseTrial& p) { return p.base.tactile.accel_range_g; })
      .def_property_readonly("opening_range_m", [](PyInHandPoseTrial& p) { return p.base.tactile.opening_range_m; })
      .def_property_readonly("pad_shape", [](PyInHandPoseTrial& p) {
        const auto l = sensors::make_layout(p.base.tactile, p.base.gripper.pad_shift_m);
        return py::make_tuple(l->pad_count(), l->pads.front().rows, l->pads.front().cols);
      })
      .def_property_readonly("cell_centers_cm", [](PyInHandPoseTrial& p) {
        // (pads, rows, cols, 2): hand-plane x, y of every cell centre, a new array.
        const auto l = sensors::make_layout(p.base.tactile, p.base.gripper.pad_shift_m);
        const auto& first = l->pads.front();
        py::array_t<double> out({l->pad_count(), first.rows, first.cols, 2});
        double* dst = out.mutable_data();
        for (const auto& pad : l->pads) {
          if (pad.rows != first.rows || pad.cols != first.cols) value_error("tactus.envs: the pads differ in shape");
          for (int i = 0; i < pad.cells(); ++i) {
            *dst++ = 100.0 * pad.cell_centers_m(0, i);
            *dst++ = 100.0 * pad.cell_centers_m(1, i);
          }
        }
        return out;
      })
      .def(
          "pose_error",
          [](PyInHandPoseTrial& p, double x_cm, double y_cm, double angle_deg) {
            if (!p.grasp) value_error("tactus.envs.InHandPose-v0: pose_error before reset()");
            const auto& t = p.grasp->session.outcome.true_pose;
            const localization::PoseError e =
                localization::pose_error(Se2{0.01 * x_cm, 0.01 * y_cm, deg_to_rad(angle_deg)},
                                         Se2{0.01 * t.x_cm, 0.01 * t.y_cm, deg_to_rad(t.angle_deg)}, deg_to_rad(p.symmetry_deg));
            return py::make_tuple(100.0 * e.position_m, rad_to_deg(e.angle_rad));
          },
          py::arg("x_cm"), py::arg("y_cm"), py::arg("angle_deg"),
          "(position_error_cm, angle_error_deg): the angle modulo the object's symmetry, with wrap-around")
      .def("render", [](PyInHandPoseTrial& p, int width, int height) {
             return render_or_throw(p.grasp ? p.grasp->session.world.get() : nullptr, p.grasp ? &p.grasp->session.frame : nullptr,
                                    width, height, "tactus.envs.InHandPose-v0.render");
           }, py::arg("width") = 640, py::arg("height") = 400);
}

}  // namespace

void bind_control(py::module_& m) {
  py::module_ envs = m.def_submodule("envs", "C++ side of tactus.envs (the Gymnasium environments)");
  envs.def("assets_dir", [] { return scene::assets_dir().string(); }, "the assets folder scenes, objects and skills come from");
  bind_scrape_control(envs);
  bind_scrape_episodes(envs);
  bind_inhand_pose(envs);
}

}  // namespace tactus::python
