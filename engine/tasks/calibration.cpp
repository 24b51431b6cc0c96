#include "engine/tasks/calibration.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus::tasks {

namespace {

// Least-squares line v = m u + b; returns the RMS residual.
double fit_line(const std::vector<double>& u, const std::vector<double>& v, double& m, double& b) {
  const auto n = static_cast<Eigen::Index>(u.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a(i, 0) = u[static_cast<std::size_t>(i)];
    a(i, 1) = 1.0;
    y[i] = v[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector2d sol = a.colPivHouseholderQr().solve(y);
  m = sol[0];
  b = sol[1];
  return std::sqrt((a * sol - y).squaredNorm() / static_cast<double>(n));
}

}  // namespace

std::array<PadCalibration, 2> calibrate_pads(const scene::SceneSpec& scene, const CalibrationOptions& options,
                                             std::uint64_t seed, const std::function<void(int, int)>& progress) {
  if (scene.objects.empty()) throw InputError("calibration scene '" + scene.name + "' has no probe object");
  const scene::ObjectModel probe = scene.objects.front().model;
  // The regression assumes a compact contact under one cell: a single ball (the thesis's probe).
  const bool ball = probe.parts.size() == 1 && probe.parts.front().shape == scene::PartShape::kSphere;
  if (!ball) {
    throw InputError("calibration scene '" + scene.name + "': its first object '" + probe.name +
                     "' is not a probe ball (one sphere part); use the scene 'calibration' or a scene whose first object is a ball");
  }
  const auto layout = sensors::make_layout(scene.tactile, scene.gripper.pad_shift_m);
  Rng rng(seed);
  std::array<PadCalibration, 2> result{};
  int total = 0;
  for (int p = 0; p < 2; ++p) {
    if (options.pad == -1 || options.pad == p) total += layout->pads[p].cells();
  }
  int done = 0;
  for (int p = 0; p < 2; ++p) {
    if (options.pad != -1 && options.pad != p) continue;
    const auto& pad = layout->pads[p];
    const auto& grid = scene.tactile.pads[p];
    std::vector<double> cols, xs, rows, ys;
    for (int r = 0; r < pad.rows; ++r) {
      for (int c = 0; c < pad.cols; ++c) {
        const int k = r * pad.cols + c;
        GraspRequest req;
        req.object = probe;
        req.grip_force_n = options.grip_force_n;
        req.settle_s = 0.2;
        req.pose.x_cm = 100.0 * (pad.cell_centers_m(0, k) + options.jitter_fraction * grid.pitch_x_m * rng.uniform(-1, 1));
        req.pose.y_cm = 100.0 * (pad.cell_centers_m(1, k) + options.jitter_fraction * grid.pitch_y_m * rng.uniform(-1, 1));
        GraspSession s = perform_grasp(scene, req, rng.split(static_cast<std::uint64_t>(k + 1000 * p)).next_u64());
        const auto values = s.frame.pressure.pad(p);
        Eigen::Index br = 0, bc = 0;
        const double peak = values.maxCoeff(&br, &bc);
        if (peak > 0.0) {
          cols.push_back(static_cast<double>(bc));
          rows.push_back(static_cast<double>(br));
          xs.push_back(0.01 * s.outcome.true_pose.x_cm);  // the ball's centre: its frame origin
          ys.push_back(0.01 * s.outcome.true_pose.y_cm);
        }
        if (progress) progress(++done, total);
      }
    }
    PadCalibration& cal = result[static_cast<std::size_t>(p)];
    cal.presses = static_cast<int>(xs.size());
    if (cal.presses < 3) {
      throw InputError("calibration: only " + std::to_string(cal.presses) + " presses activated pad " + std::to_string(p) +
                       "; raise the grip force or check the [tactile] settings");
    }
    cal.rms_x_m = fit_line(cols, xs, cal.m1_m, cal.b1_m);
    cal.rms_y_m = fit_line(rows, ys, cal.m2_m, cal.b2_m);
  }
  return result;
}

}  // namespace tactus::tasks
