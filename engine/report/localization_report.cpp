#include "engine/report/localization_report.hpp"

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "algorithms/localization/pose_error.hpp"

namespace tactus::report {

namespace loc = localization;
using Json = nlohmann::ordered_json;

namespace {

constexpr double kCmPerM = 100.0;

Json params_json(const tasks::LocalizationSetup& s) {
  switch (s.method) {
    case loc::Method::kVoting: return io::voting_params_json(s.params.voting);
    case loc::Method::kIcp: return io::icp_params_json(s.params.icp);
    case loc::Method::kPhor: return io::phor_params_json(s.params.phor);
  }
  return Json::object();
}

// A mode's covariance in the files' units: rows and columns x_cm, y_cm, angle_deg.
Json covariance_cm_deg(const Eigen::Matrix3d& cov_si) {
  const Eigen::Vector3d scale(kCmPerM, kCmPerM, rad_to_deg(1.0));
  Json rows = Json::array();
  for (int r = 0; r < 3; ++r) {
    Json row = Json::array();
    for (int c = 0; c < 3; ++c) row.push_back(cov_si(r, c) * scale(r) * scale(c));
    rows.push_back(std::move(row));
  }
  return rows;
}

// Fractions of the trials whose error lies inside the best mode's 1-, 2- and 3-sigma regions,
// beside a Gaussian's.
Json calibration_json(const tasks::UncertaintyCalibration& c) {
  auto frac = [&](int k) { return c.trials > 0 ? static_cast<double>(k) / c.trials : 0.0; };
  const auto& g1 = tasks::kGaussianCoverage1d;
  const auto& g2 = tasks::kGaussianCoverage2d;
  return {{"trials", c.trials},
          {"x_within_1sd", frac(c.x_1sd)}, {"x_within_2sd", frac(c.x_2sd)}, {"x_within_3sd", frac(c.x_3sd)},
          {"y_within_1sd", frac(c.y_1sd)}, {"y_within_2sd", frac(c.y_2sd)}, {"y_within_3sd", frac(c.y_3sd)},
          {"angle_within_1sd", frac(c.angle_1sd)}, {"angle_within_2sd", frac(c.angle_2sd)},
          {"angle_within_3sd", frac(c.angle_3sd)},
          {"position_within_1sd", frac(c.position_1sd)}, {"position_within_2sd", frac(c.position_2sd)},
          {"position_within_3sd", frac(c.position_3sd)},
          {"gaussian", {{"per_axis_1sd", g1[0]}, {"per_axis_2sd", g1[1]}, {"per_axis_3sd", g1[2]},
                        {"position_2d_1sd", g2[0]}, {"position_2d_2sd", g2[1]}, {"position_2d_3sd", g2[2]}}},
          {"mean_sd_x_cm", c.mean_sd_x_cm}, {"mean_sd_y_cm", c.mean_sd_y_cm}, {"mean_sd_angle_deg", c.mean_sd_angle_deg},
          {"mean_weight", c.mean_weight},
          {"mean_position_scale", c.mean_position_scale}, {"mean_angle_scale", c.mean_angle_scale}};
}

Json spread_scale_json(const io::SpreadScaleRecord& s) {
  return {{"position", s.position}, {"angle", s.angle}, {"trials", s.trials}, {"folds", s.folds}};
}

}  // namespace

Json localization_setup_json(const tasks::LocalizationSetup& s) {
  return {{"threshold_kpa", s.features.threshold_kpa},
          {"frames", io::frame_choice_name(s.frames)},
          {"explore", s.explore},
          {"calibration_folds", s.calibration_folds},
          {"calibration_trials", s.calibration_trials},
          {"seed", s.seed},
          {"params", params_json(s)}};
}

Json pose_cm_deg_json(const Se2& p) {
  const scene::InHandPose h = tasks::in_hand_from_pose(p);
  return {{"x_cm", h.x_cm}, {"y_cm", h.y_cm}, {"angle_deg", h.angle_deg}};
}

Json estimate_json(const loc::PoseEstimate& e, int max_modes) {
  Json out;
  out["observations"] = e.observation_count;
  out["estimate"] = e.valid ? pose_cm_deg_json(e.pose) : Json(nullptr);
  Json modes = Json::array();
  for (std::size_t m = 0; m < e.modes.size() && static_cast<int>(m) < max_modes; ++m) {
    Json j = pose_cm_deg_json(e.modes[m].pose);
    j["weight"] = e.modes[m].weight;
    j["cov"] = covariance_cm_deg(e.modes[m].covariance);
    j[e.score_name] = e.modes[m].score;
    j["support"] = e.modes[m].support;
    modes.push_back(std::move(j));
  }
  out["mode_count"] = e.modes.size();
  out["modes"] = std::move(modes);
  return out;
}

Json localization_evaluation_json(const std::string& data_path, const io::GraspDataset& data,
                                  const tasks::LocalizationSetup& setup, const tasks::LocalizationEvaluation& ev,
                                  const std::string& cv_name, int max_modes) {
  Json out;
  out["data"] = data_path;
  out["object"] = ev.object;
  out["symmetry_deg"] = data.symmetry_deg;
  out["method"] = loc::method_name(setup.method);
  out["cv"] = cv_name;
  out["group_size"] = ev.group_size;
  out["grasps"] = ev.grasp_count;
  out["trials"] = ev.trials.size();
  out["mean_position_error_cm"] = ev.mean_position_error_cm;
  out["mean_angle_error_deg"] = ev.mean_angle_error_deg;
  out["failed"] = ev.failed;
  out["calibration"] = calibration_json(ev.calibration);
  // The methods' own spread before the inner-cross-validation scale (equal to calibration when
  // setup.calibration_folds is 0).
  out["calibration_raw"] = calibration_json(ev.calibration_raw);
  out["setup"] = localization_setup_json(setup);
  Json trials = Json::array();
  for (const auto& t : ev.trials) {
    Json j;
    j["grasps"] = t.grasp_indices;
    j["true_pose"] = pose_cm_deg_json(t.truth);
    const Json e = estimate_json(t.estimate, max_modes);
    j["estimate"] = e["estimate"];
    j["position_error_cm"] = t.position_error_cm;
    j["angle_error_deg"] = t.angle_error_deg;
    j["observations"] = e["observations"];
    j["mode_count"] = e["mode_count"];
    j["modes"] = e["modes"];
    trials.push_back(std::move(j));
  }
  out["per_trial"] = std::move(trials);
  return out;
}

Json fit_localization_model(const std::string& data_path, const io::GraspDataset& data,
                            const tasks::LocalizationSetup& setup, const std::string& out_path) {
  if (data.grasps.empty()) throw InputError(data_path + ": no grasps to build a model from");
  std::vector<int> all(data.grasps.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const auto grasps = tasks::training_grasps(data, all, setup);
  io::LocalizationModelFile file;
  file.object = data.object;
  file.symmetry_deg = data.symmetry_deg;
  file.features = setup.features;
  file.frames = setup.frames;
  file.trained_on_file = data_path;
  file.trained_on_grasps = static_cast<int>(grasps.size());
  file.fuse_phases = setup.fuse_phases;
  file.model = loc::fit_model(setup.method, grasps, setup.params, setup.seed);
  const tasks::SpreadScale scale = tasks::model_spread_scale(data, setup);
  file.spread_scale = io::SpreadScaleRecord{scale.position, scale.angle, scale.trials, scale.folds};
  io::write_localization_model(out_path, file);
  int observations = 0;
  for (const auto& g : grasps) observations += static_cast<int>(g.observations.size());
  Json out;
  out["model"] = out_path;
  out["method"] = loc::method_name(setup.method);
  out["object"] = data.object;
  out["grasps"] = grasps.size();
  out["observations"] = observations;
  if (const auto* v = std::get_if<loc::VotingModel>(&file.model)) out["model_entries"] = v->size();
  if (const auto* i = std::get_if<loc::IcpModel>(&file.model)) out["model_points"] = i->size();
  if (const auto* p = std::get_if<loc::PhorModel>(&file.model)) {
    out["primitive_features"] = p->primitive_count();
    out["nodes"] = p->nodes.size();
  }
  out["spread_scale"] = spread_scale_json(*file.spread_scale);
  out["setup"] = localization_setup_json(setup);
  return out;
}

Json infer_localization(const std::string& model_path, const io::LocalizationModelFile& file,
                        const std::string& data_path, const io::GraspDataset& data, int max_modes,
                        std::uint64_t seed, bool explore) {
  tasks::LocalizationSetup setup;
  setup.features = file.features;
  setup.frames = file.frames;
  setup.fuse_phases = file.fuse_phases;
  setup.explore = explore;
  // The model's stored calibration (an older file without one: factor 1, said in the output).
  const io::SpreadScaleRecord stored = file.spread_scale.value_or(io::SpreadScaleRecord{});
  const tasks::SpreadScale scale{stored.position, stored.angle, stored.trials, stored.folds};
  const Rng seeds(seed);
  const double symmetry = deg_to_rad(file.symmetry_deg);
  Json estimates = Json::array();
  double sum_pos = 0.0, sum_ang = 0.0;
  int with_truth = 0, failed = 0;
  for (std::size_t k = 0; k < data.grasps.size(); ++k) {
    const auto& g = data.grasps[k];
    auto est = loc::infer_pose(file.model, tasks::grasp_observed_parts(g, setup), seeds.split(k).next_u64());
    tasks::apply_spread_scale(est, scale);
    if (!est.valid) ++failed;
    Json j;
    j["index"] = g.index;
    const Json e = estimate_json(est, max_modes);
    for (const auto& [key, value] : e.items()) j[key] = value;
    if (g.true_pose) {
      const Se2 truth = tasks::pose_from_in_hand(*g.true_pose);
      const auto err = loc::pose_error(est.valid ? est.pose : Se2::identity(), truth, symmetry);
      j["true_pose"] = pose_cm_deg_json(truth);
      j["position_error_cm"] = err.position_m * kCmPerM;
      j["angle_error_deg"] = rad_to_deg(err.angle_rad);
      sum_pos += err.position_m * kCmPerM;
      sum_ang += rad_to_deg(err.angle_rad);
      ++with_truth;
    }
    estimates.push_back(std::move(j));
  }
  Json out;
  out["model"] = model_path;
  out["method"] = loc::method_name(loc::model_method(file.model));
  out["object"] = file.object;
  out["data"] = data_path;
  out["grasps"] = data.grasps.size();
  out["failed"] = failed;
  out["with_true_pose"] = with_truth;
  Json applied = spread_scale_json(stored);
  applied["source"] = file.spread_scale ? "model file" : "none";
  if (!file.spread_scale) {
    applied["note"] = "the model file has no spread_scale (written before models stored their calibration): "
                      "each mode's cov is the method's raw spread, factor 1";
  }
  out["spread_scale"] = std::move(applied);
  if (with_truth > 0) {
    out["mean_position_error_cm"] = sum_pos / with_truth;
    out["mean_angle_error_deg"] = sum_ang / with_truth;
  }
  out["estimates"] = std::move(estimates);
  return out;
}

}  // namespace tactus::report
