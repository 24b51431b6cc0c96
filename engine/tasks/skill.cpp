#include "engine/tasks/skill.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/dmp/dmp_fit.hpp"
#include "algorithms/localization/localizer.hpp"
#include "algorithms/localization/patch_features.hpp"
#include "algorithms/tactile/action_phases.hpp"
#include "algorithms/tactile/alignment.hpp"
#include "algorithms/tactile/kernel_segmentation.hpp"
#include "algorithms/tactile/tactile_series.hpp"

namespace tactus::tasks {

std::string alignment_name(Alignment a) {
  switch (a) {
    case Alignment::kTruePose: return "true-pose";
    case Alignment::kNone: return "none";
    case Alignment::kVoting: return "voting";
  }
  return "none";
}

Alignment alignment_from_name(const std::string& name) {
  if (name == "true-pose") return Alignment::kTruePose;
  if (name == "none") return Alignment::kNone;
  if (name == "voting") return Alignment::kVoting;
  throw InputError("unknown alignment '" + name + "' (choose true-pose, voting or none)");
}

Se2 first_image_pose(Alignment alignment, const io::LocalizationModelFile* localizer, const TactileImage& first,
                     const Se2& truth, std::optional<double> reference_angle_rad) {
  switch (alignment) {
    case Alignment::kNone: return Se2::identity();
    case Alignment::kTruePose: return truth;
    case Alignment::kVoting: break;
  }
  if (localizer == nullptr) throw InputError("voting alignment needs a localization model (tactus-headless localize fit)");
  const localization::ObservedGrasp observed{localization::extract_observations(first, localizer->features), Se2::identity()};
  // Voting draws nothing; the seed only matters to PHOR models.
  const localization::PoseEstimate e = localization::infer_pose(localizer->model, {observed}, 0);
  if (!e.valid) {
    throw InputError("voting alignment: the first image has no pressed patch to localize the " + localizer->object + " from");
  }
  if (!reference_angle_rad) return e.pose;
  for (const auto& m : e.modes) {
    if (std::abs(angle_diff(m.pose.theta, *reference_angle_rad)) <= 0.5 * kPi) return m.pose;
  }
  return e.pose;
}

Se2 first_image_pose(const Skill& skill, const TactileImage& first, const Se2& truth) {
  return first_image_pose(skill.alignment, skill.localizer.get(), first, truth, skill.reference_pose.theta);
}

std::vector<double> mean_abs_weight_by_phase(const Skill& skill, const Eigen::VectorXd& theta) {
  const int k = skill.components(), d = static_cast<int>(skill.motion.dims());
  std::vector<double> out(static_cast<std::size_t>(skill.phase_count()), 0.0);
  for (int ph = 0; ph < skill.phase_count(); ++ph) {
    double magnitude = 0.0;
    for (int m = 0; m < d; ++m) {
      for (int c = 0; c < k; ++c) magnitude += std::abs(theta[feedback_index(skill, m, c, ph)]);
    }
    out[static_cast<std::size_t>(ph)] = magnitude / (k * d);
  }
  return out;
}

Se2 alignment_motion_for(const Skill& skill, const Se2& estimated) {
  if (skill.alignment == Alignment::kNone) return Se2::identity();
  return alignment_motion(estimated, skill.reference_pose);
}

namespace {

// Zero-phase Gaussian smoothing along time (columns) with truncation at the ends: the sensory DMP
// is fitted through second derivatives, which raw sensor noise would swamp.
Eigen::MatrixXd smooth_in_time(const Eigen::MatrixXd& x, double sigma_frames) {
  const int n = static_cast<int>(x.cols());
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_frames));
  Eigen::MatrixXd out(x.rows(), n);
  for (int c = 0; c < n; ++c) {
    double wsum = 0;
    Eigen::VectorXd acc = Eigen::VectorXd::Zero(x.rows());
    for (int k = std::max(0, c - radius); k <= std::min(n - 1, c + radius); ++k) {
      const double w = std::exp(-0.5 * (k - c) * (k - c) / (sigma_frames * sigma_frames));
      acc += w * x.col(k);
      wsum += w;
    }
    out.col(c) = acc / wsum;
  }
  return out;
}

}  // namespace

void sensed_components(const Skill& skill, const Eigen::Ref<const Eigen::VectorXd>& aligned_kpa,
                       Eigen::Ref<Eigen::VectorXd> out) {
  skill.pca.project(aligned_kpa, out);
  out.array() /= skill.component_scale.array();
}

namespace {

Se2 pose_of(const scene::InHandPose& p) { return {0.01 * p.x_cm, 0.01 * p.y_cm, deg_to_rad(p.angle_deg)}; }

// `reference_angle_rad` picks among the voting modes (see first_image_pose); the first
// demonstration, which sets the reference, takes the best mode.
Se2 first_frame_pose(const io::Recording& rec, const std::string& name, const SkillBuildOptions& o,
                     std::optional<double> reference_angle_rad) {
  if (o.alignment == Alignment::kNone) return Se2::identity();
  if (o.alignment == Alignment::kTruePose) {
    if (!rec.frames.front().object_in_hand) {
      throw InputError(name + ": alignment true-pose needs the object's in-hand pose, which this recording does not have "
                              "(use --align voting or none)");
    }
    return pose_of(*rec.frames.front().object_in_hand);
  }
  const TactileImage first(rec.header.layout, rec.frames.front().sensors.pressure.pressure_kpa);
  try {
    return first_image_pose(o.alignment, o.localizer.get(), first, Se2::identity(), reference_angle_rad);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

}  // namespace

Skill build_skill(const std::vector<io::Recording>& demos, const std::vector<std::string>& names,
                  const SkillBuildOptions& o, SkillBuildReport* report) {
  if (demos.empty()) throw InputError("skill build: no demonstrations");
  if (o.components < 1 || o.phases < 1) throw InputError("skill build: components and phases must be >= 1");
  // Everything but the DMPs and phases is gathered here first; the Skill is assembled at the end.
  struct Parts {
    std::string task, scene, object;
    std::vector<std::string> demonstrations;
    std::shared_ptr<const SensorLayout> layout;
    Alignment alignment = Alignment::kTruePose;
    Se2 reference_pose;
    PcaModel pca;
    Eigen::VectorXd component_scale;
    PhaseSummary phase_summary;
    Eigen::Quaterniond hand_orientation;
  } skill;
  skill.task = demos.front().header.task;
  skill.scene = demos.front().header.scene;
  skill.object = demos.front().header.object;
  skill.demonstrations = names;
  skill.layout = demos.front().header.layout;
  skill.alignment = o.alignment;
  const ImageWarper warper(skill.layout);

  // 1. Align every demonstration's frames with the first demonstration's in-hand pose.
  if (o.alignment == Alignment::kVoting) {
    if (!o.localizer) throw InputError("skill build: --align voting needs a localization model (--localization-model MODEL)");
    if (!o.localizer->object.empty() && o.localizer->object != demos.front().header.object) {
      throw InputError("skill build: the localization model is of the " + o.localizer->object + ", the demonstrations hold the " +
                       demos.front().header.object);
    }
  }
  skill.reference_pose = first_frame_pose(demos.front(), names.front(), o, std::nullopt);
  std::vector<TactileSeries> series;
  std::vector<dmp::Demonstration> motion_demos;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const auto& rec = demos[d];
    if (rec.frames.size() < 10) throw InputError(names[d] + ": only " + std::to_string(rec.frames.size()) + " frames; a demonstration needs at least 10");
    if (rec.header.layout->total_cells() != skill.layout->total_cells()) {
      throw InputError(names[d] + ": its sensor layout differs from " + names.front() + "'s");
    }
    const auto n = static_cast<Eigen::Index>(rec.frames.size());
    Eigen::VectorXd t(n);
    Eigen::MatrixXd frames(skill.layout->total_cells(), n), xyz(n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto& f = rec.frames[static_cast<std::size_t>(k)];
      t[k] = f.sensors.t;
      frames.col(k) = f.sensors.pressure.pressure_kpa;
      // The teacher's hand sets the impedance target; replaying it reproduces the contact forces.
      xyz.row(k) = f.target.translation().transpose();
    }
    const Se2 first = d == 0 ? skill.reference_pose : first_frame_pose(rec, names[d], o, skill.reference_pose.theta);
    if (report) report->first_pose.push_back(first);
    const Se2 motion = o.alignment == Alignment::kNone ? Se2::identity() : alignment_motion(first, skill.reference_pose);
    series.emplace_back(skill.layout, t, warper.warp_frames(frames, motion));
    motion_demos.push_back({names[d], t, xyz});
  }
  skill.hand_orientation = Eigen::Quaterniond(demos.front().frames.front().target.linear());

  // 2. Principal components of all aligned frames.
  const Eigen::MatrixXd all = concatenate_frames(series);
  if (o.components > std::min<Eigen::Index>(all.cols(), all.rows())) throw InputError("skill build: too many components for the data");
  skill.pca = fit_pca(all, o.components);
  std::vector<dmp::Demonstration> sensory_demos;
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(o.components), sum2 = Eigen::VectorXd::Zero(o.components);
  std::vector<Eigen::MatrixXd> demo_scores;
  for (std::size_t d = 0; d < series.size(); ++d) {
    const Eigen::MatrixXd scores = skill.pca.project_frames(series[d].frames, o.components);  // k x n
    sum += scores.rowwise().sum();
    sum2 += scores.array().square().rowwise().sum().matrix();
    demo_scores.push_back(scores);
  }
  const double count = static_cast<double>(all.cols());
  skill.component_scale = ((sum2 / count) - (sum / count).array().square().matrix()).cwiseMax(0.0).cwiseSqrt();
  for (Eigen::Index j = 0; j < skill.component_scale.size(); ++j) {
    if (skill.component_scale[j] < 1e-9) skill.component_scale[j] = 1.0;  // a constant component
  }
  // The sensed signal of the skill: component scores in units of their spread over the
  // demonstrations, so feedback weights and rewards do not depend on the pressure scale.
  for (std::size_t d = 0; d < series.size(); ++d) {
    const Eigen::MatrixXd normalized = skill.component_scale.cwiseInverse().asDiagonal() * demo_scores[d];
    sensory_demos.push_back({names[d], series[d].t_s, smooth_in_time(normalized, o.smoothing_frames).transpose()});
    if (report) report->scores.push_back(normalized);
  }

  // 3. Action phases: spectral clustering of the frames, contiguous phases of each demonstration.
  // The phases are found on images smoothed in time: cells flickering at the detection threshold
  // and the jolt of first contact would otherwise stand out as short segments of their own.
  PhaseOptions po;
  po.seed = o.seed;
  std::vector<TactileSeries> smoothed = series;
  for (auto& sm : smoothed) sm.frames = smooth_in_time(sm.frames, o.phase_smoothing_frames);
  const ActionPhases phases = find_action_phases(smoothed, o.phases, po);
  std::vector<double> mean_u(static_cast<std::size_t>(o.phases + 1), 0.0);
  Eigen::Index offset = 0;
  for (std::size_t d = 0; d < series.size(); ++d) {
    // Contiguous phases: the least-scatter segmentation of this demonstration's block of the
    // similarity matrix (kernel_segmentation.hpp), each phase at least 5 % of the movement.
    const int n = series[d].size();
    const auto b = kernel_k_segments(phases.similarity.block(offset, offset, n, n), o.phases, std::max(1, n / 20));
    offset += n;
    const Eigen::VectorXd& t = series[d].t_s;
    const double t0 = t[0];
    const double frame_dt = n > 1 ? (t[n - 1] - t0) / (n - 1) : 0.0;
    std::vector<double> bounds_s;
    for (int s = 0; s <= o.phases; ++s) {
      const int f = b[static_cast<std::size_t>(s)];
      bounds_s.push_back(f < n ? t[f] : t[n - 1] + frame_dt);
    }
    const double duration = bounds_s.back() - t0;
    skill.phase_summary.demo_boundaries_s.push_back(bounds_s);
    for (int s = 0; s <= o.phases; ++s) {
      mean_u[static_cast<std::size_t>(s)] += std::clamp((bounds_s[static_cast<std::size_t>(s)] - t0) / duration, 0.0, 1.0);
    }
    if (report) {
      std::vector<int> labels(static_cast<std::size_t>(n));
      for (int s = 0; s < o.phases; ++s) {
        for (int f = b[static_cast<std::size_t>(s)]; f < b[static_cast<std::size_t>(s + 1)]; ++f) labels[static_cast<std::size_t>(f)] = s;
      }
      report->frame_phase.push_back(labels);
      report->times_s.push_back(t);
    }
  }
  for (auto& u : mean_u) u /= static_cast<double>(series.size());
  mean_u.front() = 0.0;
  mean_u.back() = 1.0;
  skill.phase_summary.boundaries_normalized = mean_u;
  if (report) {
    report->similarity = phases.similarity;
    report->clusters = phases.clusters;
  }

  // 4. Motion and sensory DMPs on the same frame times, so they share the phase.
  dmp::DmpFitOptions fit;
  fit.kernels = o.kernels;
  dmp::Dmp motion = dmp::fit_dmp(motion_demos, fit);
  dmp::Dmp sensory = dmp::fit_dmp(sensory_demos, fit);

  // 5. Kernel i belongs to the phase containing the normalized time its centre is reached.
  std::vector<int> phase_of_kernel(static_cast<std::size_t>(o.kernels));
  const auto& basis = motion.basis();
  const double alpha_z = motion.canonical().alpha_z;
  for (int i = 0; i < o.kernels; ++i) {
    const double u = -std::log(basis.centres()[i]) / alpha_z;
    int s = 0;
    while (s + 1 < o.phases && u >= mean_u[static_cast<std::size_t>(s + 1)]) ++s;
    phase_of_kernel[static_cast<std::size_t>(i)] = s;
  }
  Skill out(std::move(motion), std::move(sensory), dmp::PhaseMap(phase_of_kernel, o.phases));
  out.task = skill.task;
  out.scene = skill.scene;
  out.object = skill.object;
  out.demonstrations = skill.demonstrations;
  out.layout = skill.layout;
  out.alignment = skill.alignment;
  if (skill.alignment == Alignment::kVoting) out.localizer = o.localizer;
  out.reference_pose = skill.reference_pose;
  out.pca = skill.pca;
  out.component_scale = skill.component_scale;
  out.phase_summary = skill.phase_summary;
  out.hand_orientation = skill.hand_orientation;
  return out;
}

}  // namespace tactus::tasks
