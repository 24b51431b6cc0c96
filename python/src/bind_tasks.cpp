// tactus.skill.build and tactus.learn: `tactus-headless skill build` and `learn` with the same
// checks, the same engine calls and the same JSON (engine/report builds it for both front ends).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "algorithms/common/error.hpp"
#include "bindings.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/localization_model_json.hpp"
#include "engine/io/recording.hpp"
#include "engine/io/skill_json.hpp"
#include "engine/report/learning_report.hpp"
#include "engine/report/skill_figures.hpp"
#include "engine/report/skill_report.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/tasks/learning.hpp"
#include "engine/tasks/skill.hpp"

namespace tactus::python {

namespace {

using Json = nlohmann::ordered_json;

py::object to_python(const Json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace

void bind_tasks(py::module_& m) {
  py::module_ sk = m.def_submodule("skill", "Skills: motion and sensory DMPs with tactile feedback (engine/tasks/skill).");
  py::class_<tasks::Skill>(sk, "Skill", "A skill file's contents (format of `tactus-headless skill build`).")
      .def_property_readonly("components", &tasks::Skill::components)
      .def_property_readonly("phase_count", &tasks::Skill::phase_count)
      .def_property_readonly("feedback_size", &tasks::Skill::feedback_size)
      .def_readonly("demonstrations", &tasks::Skill::demonstrations)
      .def_property_readonly("alignment", [](const tasks::Skill& s) { return tasks::alignment_name(s.alignment); })
      .def_readonly("motion", &tasks::Skill::motion, "the motion DMP (hand x, y, z)")
      .def_readonly("sensory", &tasks::Skill::sensory, "the sensory DMP (the desired tactile components)")
      .def_property_readonly("phase_of_kernel",
                             [](const tasks::Skill& s) {
                               std::vector<int> v;
                               for (Eigen::Index i = 0; i < s.phases.kernels(); ++i) v.push_back(s.phases.phase_of(i));
                               return v;
                             },
                             "the action phase of each kernel (-1: no feedback)")
      .def_property("feedback_theta", [](const tasks::Skill& s) { return Eigen::VectorXd(s.feedback_theta); },
                    [](tasks::Skill& s, const Eigen::VectorXd& theta) {
                      if (theta.size() != 0 && theta.size() != s.feedback_size()) {
                        value_error("Skill.feedback_theta: " + std::to_string(theta.size()) + " weights; the skill has " +
                                    std::to_string(s.feedback_size()) + " (components x phases x motion dims), or give none");
                      }
                      s.feedback_theta = theta;
                    },
                    "learned feedback weights (a copy; empty: none learned)")
      .def("save", [](const tasks::Skill& s, const std::filesystem::path& path) { io::save_skill(path, s); }, py::arg("path"),
           "Writes the skill file atomically (the CLI's writer).");
  sk.def("load", &io::load_skill, py::arg("path"), "Reads a skill file (ValueError naming the field on a bad file).");

  sk.def(
      "_build",
      [](const std::string& demos_dir, const std::string& out, int components, int phases, int kernels,
         const std::string& align, std::optional<std::string> localization_model, bool allow_incomplete, bool figures,
         long long seed) {
        const std::string where = "tactus.skill.build";
        tasks::SkillBuildOptions o;
        o.components = static_cast<int>(checked_integer(where, "components", components, 1, 8));
        o.phases = static_cast<int>(checked_integer(where, "phases", phases, 1, 6));
        o.kernels = static_cast<int>(checked_integer(where, "kernels", kernels, 5, 200));
        o.alignment = tasks::alignment_from_name(align);
        checked_integer(where, "seed", seed, 0, std::numeric_limits<long long>::max());
        const std::string model_path = localization_model.value_or("");
        if (o.alignment == tasks::Alignment::kVoting) {
          if (model_path.empty()) {
            value_error(where + ": align='voting' needs localization_model=MODEL "
                                "(tactus-headless localize fit --data GRASPS --method voting --out MODEL)");
          }
          auto model = io::read_localization_model(model_path);
          if (localization::model_method(model.model) != localization::Method::kVoting) {
            value_error(where + ": localization_model " + model_path + ": a " +
                        localization::method_name(localization::model_method(model.model)) +
                        " model; align='voting' needs a voting model");
          }
          o.localizer = std::make_shared<const io::LocalizationModelFile>(std::move(model));
        } else if (!model_path.empty()) {
          value_error(where + ": localization_model is used by align='voting' only");
        }
        o.seed = static_cast<std::uint64_t>(seed);
        Json j;
        {
          py::gil_scoped_release release;
          const auto picked = report::read_demonstrations(demos_dir, allow_incomplete, where);
          const std::vector<io::Recording>& demos = picked.recordings;
          const std::vector<std::string>& names = picked.names;
          tasks::SkillBuildReport build;
          const tasks::Skill skill = tasks::build_skill(demos, names, o, &build);
          const std::filesystem::path out_path = out;
          io::save_skill(out_path, skill);
          j = report::skill_build_json(out_path, names, demos, skill, build);
          if (figures) {
            const auto base = out_path.parent_path() / out_path.stem();
            const auto f31 = base.string() + "_fig3_1.png", f32 = base.string() + "_fig3_2.png";
            report::write_component_figure(f31, skill, build);
            report::write_phase_figure(f32, skill, build);
            j["figures"] = {f31, f32};
          }
        }
        return to_python(j);
      },
      py::arg("demos_dir"), py::arg("out"), py::arg("components") = 2, py::arg("phases") = 3, py::arg("kernels") = 50,
      py::arg("align") = "true-pose", py::arg("localization_model") = py::none(), py::arg("allow_incomplete") = false,
      py::arg("figures") = true,
      py::arg("seed") = 0);

  m.def(
      "_learn",
      [](const std::string& skill_path, const std::vector<std::string>& scenes, int updates, int episodes, int runs,
         double sigma, double epsilon, std::optional<int> threads, std::optional<std::string> out, long long seed,
         std::optional<std::function<void(const std::string&, int, int, double, int)>> progress) {
        const std::string where = "tactus.learn";
        tasks::Skill skill = io::load_skill(skill_path);
        tasks::LearnOptions o;
        o.updates = static_cast<int>(checked_integer(where, "updates", updates, 1, 100));
        o.episodes = static_cast<int>(checked_integer(where, "episodes", episodes, 2, 1000));
        o.runs = static_cast<int>(checked_integer(where, "runs", runs, 1, 100));
        o.initial_sigma = checked_number(where, "sigma", sigma, 0.01, 100.0);
        o.epsilon = checked_number(where, "epsilon", epsilon, 0.01, 10.0);
        const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
        o.threads = static_cast<int>(checked_integer(where, "threads", threads.value_or(cores), 1, 256));
        checked_integer(where, "seed", seed, 0, std::numeric_limits<long long>::max());
        if (scenes.empty()) value_error(where + ": scene: give at least one scene (scrape-elevated, scrape-ramp, scrape or a file)");
        if (out) {
          std::error_code ec;
          std::filesystem::create_directories(*out, ec);
          if (!std::filesystem::is_directory(*out)) value_error(where + ": out: cannot create directory '" + *out + "'");
        }
        std::vector<scene::SceneSpec> specs;
        for (const auto& name : scenes) specs.push_back(scene::load_scene(name));
        std::vector<report::LearningCurve> curves;
        Json results = Json::array();
        Json timing = Json::array();
        // The callback runs with the GIL held, from whichever learning thread finished a set; its first
        // exception is kept, stops further calls and is raised once the learning ends.
        std::mutex callback_mutex;
        std::optional<py::error_already_set> callback_error;
        {
          py::gil_scoped_release release;
          for (const auto& scene : specs) {
            auto r = tasks::learn_feedback(skill, scene, o, static_cast<std::uint64_t>(seed),
                                           [&](int run, int set, const tasks::SetStats& s) {
                                             if (!progress) return;
                                             std::lock_guard lock(callback_mutex);
                                             py::gil_scoped_acquire acquire;
                                             if (callback_error) return;
                                             try {
                                               (*progress)(scene.name, run, set, s.run_mean.back(), s.failed);
                                             } catch (py::error_already_set& e) {
                                               callback_error = std::move(e);
                                             }
                                           });
            Json j = report::learn_json(scene.name, skill, r);
            timing.push_back(report::learning_timing_json(scene.name, r));
            if (out) report::write_learning_files(*out, scene.name, skill, r, o.runs, j);
            results.push_back(j);
            curves.push_back({scene.name, std::move(r)});
          }
        }
        if (callback_error) throw std::move(*callback_error);
        Json j;
        j["skill"] = skill_path;
        j["updates"] = o.updates;
        j["episodes"] = o.episodes;
        j["runs"] = o.runs;
        j["threads"] = o.threads;
        j["tasks"] = results;
        j["timing"] = timing;
        if (out) {
          const auto fig = (std::filesystem::path(*out) / "fig4_4.png").string();
          py::gil_scoped_release release;
          report::write_reward_figure(fig, curves);
          j["figure"] = fig;
          io::write_file_atomic(std::filesystem::path(*out) / "timing.json", Json{{"tasks", timing}}.dump(1) + "\n");
        }
        return to_python(j);
      },
      py::arg("skill"), py::arg("scenes"), py::arg("updates") = 6, py::arg("episodes") = 20, py::arg("runs") = 3,
      py::arg("sigma") = 1.5, py::arg("epsilon") = 0.5, py::arg("threads") = py::none(), py::arg("out") = py::none(),
      py::arg("seed") = 0, py::arg("progress") = py::none());
}

}  // namespace tactus::python
