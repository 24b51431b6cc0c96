#include "app/localization_controller.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/pose_error.hpp"
#include "engine/tasks/grasp_collection.hpp"
#include "engine/tasks/localization_eval.hpp"

namespace tactus::app {

namespace loc = localization;

localization::PoseEstimate localize_frame(const io::LocalizationModelFile& model, const TactileImage& pressure, std::uint64_t seed) {
  tasks::LocalizationSetup setup;
  setup.features = model.features;
  setup.frames = model.frames;
  io::GraspRecord g;
  g.frames.push_back({0.0, pressure, std::nullopt, std::nullopt});
  loc::PoseEstimate e = loc::infer_pose(model.model, {{tasks::grasp_observations(g, setup), Se2::identity()}}, seed);
  // The model's calibrated spread, as `localize infer` reports it (a file without one: factor 1).
  if (model.spread_scale) {
    const io::SpreadScaleRecord& s = *model.spread_scale;
    tasks::apply_spread_scale(e, tasks::SpreadScale{s.position, s.angle, s.trials, s.folds});
  }
  return e;
}

std::vector<ModeEllipse> mode_ellipses(const loc::PoseEstimate& e, int max_modes, double sigmas, int outline_points) {
  std::vector<ModeEllipse> out;
  if (!e.valid) return out;
  for (std::size_t m = 0; m < e.modes.size() && static_cast<int>(m) < max_modes; ++m) {
    const loc::PoseMode& mode = e.modes[m];
    ModeEllipse el;
    el.center_m = mode.pose.translation();
    el.angle_rad = mode.pose.theta;
    el.angle_spread_rad = sigmas * std::sqrt(std::max(0.0, mode.covariance(2, 2)));
    el.weight = mode.weight;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(mode.covariance.topLeftCorner<2, 2>());
    const Eigen::Vector2d values = eig.eigenvalues().cwiseMax(0.0);  // ascending
    const Eigen::Vector2d major = eig.eigenvectors().col(1), minor = eig.eigenvectors().col(0);
    el.semi_major_m = sigmas * std::sqrt(values(1));
    el.semi_minor_m = sigmas * std::sqrt(values(0));
    el.major_direction_rad = std::atan2(major.y(), major.x());
    for (int k = 0; k < outline_points; ++k) {
      const double t = 2.0 * kPi * k / outline_points;
      el.outline_m.push_back(el.center_m + el.semi_major_m * std::cos(t) * major + el.semi_minor_m * std::sin(t) * minor);
    }
    out.push_back(std::move(el));
  }
  return out;
}

namespace {

LocalizationShown localized(const io::LocalizationModelFile* model, loc::Method method, const sensors::TactileFrame& frame,
                            const scene::InHandPose& truth, double symmetry_deg, std::uint64_t seed) {
  LocalizationShown s;
  s.frame = frame;
  s.truth = truth;
  s.method = method;
  if (model == nullptr) return s;
  s.estimate = localize_frame(*model, frame.pressure, seed);
  s.ellipses = mode_ellipses(*s.estimate);
  const Se2 t = tasks::pose_from_in_hand(truth);
  const auto err = loc::pose_error(s.estimate->valid ? s.estimate->pose : Se2::identity(), t, deg_to_rad(symmetry_deg));
  s.position_error_cm = 100.0 * err.position_m;
  s.angle_error_deg = rad_to_deg(err.angle_rad);
  return s;
}

}  // namespace

std::shared_ptr<const io::LocalizationModelFile> LocalizationController::model(loc::Method m) const {
  const auto it = models_.find({settings.object, m});
  return it == models_.end() ? nullptr : it->second;
}

bool LocalizationController::fit() {
  if (fit_job_.running()) return false;
  error_.clear();
  const LocalizationSettings s = settings;
  const auto it = datasets_.find(s.object);
  std::shared_ptr<const io::GraspDataset> cached = it == datasets_.end() ? nullptr : it->second;
  return fit_job_.start([s, cached](JobProgress& p) {
    std::shared_ptr<const io::GraspDataset> data = cached;
    if (!data || static_cast<int>(data->grasps.size()) != s.training_grasps) {
      const auto object = scene::load_object(s.object);
      tasks::GraspCollectionOptions o;
      o.count = s.training_grasps;
      o.grip_force_n = s.grip_force_n;
      p.set(0.0, "collecting grasps");
      data = std::make_shared<io::GraspDataset>(tasks::collect_grasps(
          scene::load_scene("grasp"), object, o, s.seed, [&p](int done, int total) {
            if (p.cancel.load()) throw std::runtime_error("cancelled");
            p.set(0.9 * done / std::max(1, total), "collecting grasps " + std::to_string(done) + "/" + std::to_string(total));
          }));
    }
    p.set(0.9, "fitting " + loc::method_name(s.method));
    tasks::LocalizationSetup setup;
    setup.method = s.method;
    setup.features.threshold_kpa = s.threshold_kpa;
    setup.seed = s.seed;
    std::vector<int> all(data->grasps.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const auto grasps = tasks::training_grasps(*data, all, setup);
    auto file = std::make_shared<io::LocalizationModelFile>();
    file->object = data->object;
    file->symmetry_deg = data->symmetry_deg;
    file->features = setup.features;
    file->frames = setup.frames;
    file->trained_on_file = "grasps collected in the studio";
    file->trained_on_grasps = static_cast<int>(grasps.size());
    file->model = loc::fit_model(s.method, grasps, setup.params, setup.seed);
    p.set(0.95, "calibrating the spread");
    const tasks::SpreadScale scale = tasks::model_spread_scale(*data, setup);
    file->spread_scale = io::SpreadScaleRecord{scale.position, scale.angle, scale.trials, scale.folds};
    p.set(1.0, "done");
    return FitResult{data, file};
  });
}

void LocalizationController::load_model(const std::string& path) {
  auto file = std::make_shared<io::LocalizationModelFile>(io::read_localization_model(path));
  const loc::Method m = loc::model_method(file->model);
  settings.object = file->object;
  settings.method = m;
  models_[{file->object, m}] = std::move(file);
}

bool LocalizationController::grasp_random() { return start_grasp(std::nullopt); }
bool LocalizationController::grasp_at(const scene::InHandPose& pose) { return start_grasp(pose); }

bool LocalizationController::start_grasp(std::optional<scene::InHandPose> pose) {
  if (grasp_job_.running()) return false;
  error_.clear();
  const LocalizationSettings s = settings;
  const auto m = model(s.method);
  const std::uint64_t seed = Rng(s.seed).split(0x6A5 + static_cast<std::uint64_t>(grasps_done_)).next_u64() >> 1;
  ++grasps_done_;
  return grasp_job_.start([s, m, pose, seed](JobProgress& p) {
    p.set(0.1, "grasping");
    tasks::GraspRequest req;
    req.object = scene::load_object(s.object);
    req.grip_force_n = s.grip_force_n;
    const auto base = scene::load_scene("grasp");
    std::shared_ptr<tasks::GraspSession> session;
    Rng rng(seed);
    std::string last_error;
    // A random pose as grasp datasets draw it: the object's grip point within the offset range of
    // the pad centre, the handle angle within the object's range; poses that do not fit are redrawn.
    for (int attempt = 0; attempt < 50 && !session; ++attempt) {
      if (pose) {
        req.pose = *pose;
      } else {
        const auto& g = req.object.grasp;
        const double a = deg_to_rad(rng.uniform(g.angle_min_deg, g.angle_max_deg));
        const Eigen::Vector2d grip(0.01 * rng.uniform(-g.offset_cm, g.offset_cm), 0.01 * rng.uniform(-g.offset_cm, g.offset_cm));
        const Eigen::Vector2d gp = g.grip_point_m;
        const Eigen::Vector2d origin =
            grip - Eigen::Vector2d(std::cos(a) * gp.x() - std::sin(a) * gp.y(), std::sin(a) * gp.x() + std::cos(a) * gp.y());
        req.pose = {100.0 * origin.x(), 100.0 * origin.y(), rad_to_deg(a)};
      }
      try {
        session = std::make_shared<tasks::GraspSession>(tasks::perform_grasp(base, req, rng.next_u64() >> 1));
      } catch (const InputError& e) {
        if (pose) throw;  // a chosen pose that does not fit: say so
        last_error = e.what();
      }
    }
    if (!session) throw InputError("no reachable pose in 50 attempts (last: " + last_error + ")");
    p.set(0.6, "localizing");
    const scene::InHandPose truth = session->world->in_hand_pose(*session->world->held_object());
    GraspResult r;
    r.shown = localized(m.get(), s.method, session->frame, truth, req.object.symmetry_deg, seed);
    r.session = std::move(session);
    return r;
  });
}

bool LocalizationController::estimate_again() {
  if (!shown_ || grasp_job_.running()) return false;
  const auto m = model(settings.method);
  if (!m) return false;
  const LocalizationShown last = *shown_;
  const loc::Method method = settings.method;
  const std::uint64_t seed = settings.seed;
  return grasp_job_.start([last, m, method, seed](JobProgress& p) {
    p.set(0.5, "localizing");
    GraspResult r;
    r.shown = localized(m.get(), method, last.frame, last.truth, m->symmetry_deg, seed);
    return r;
  });
}

void LocalizationController::poll() {
  if (fit_job_.finished()) {
    if (auto r = fit_job_.take_result()) {
      datasets_[r->dataset->object] = r->dataset;
      models_[{r->model->object, loc::model_method(r->model->model)}] = r->model;
    } else {
      error_ = fit_job_.error();
    }
  }
  if (grasp_job_.finished()) {
    if (auto r = grasp_job_.take_result()) {
      shown_ = r->shown;
      if (r->session) {
        // The grasp's world becomes the studio's scene: the viewport shows the tool as it is held
        // (by the hand alone: an arm would have to move with its world, and the grasp scene has none).
        r->session->arm.reset();
        session_.adopt(std::move(r->session->world), std::move(r->session->sensor), "grasp: " + settings.object);
      }
    } else {
      error_ = grasp_job_.error();
    }
  }
}

}  // namespace tactus::app
