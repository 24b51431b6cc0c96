#include "engine/sensors/tactile_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::sensors {

namespace {

constexpr double kStandardGravity = 9.80665;
constexpr std::uint64_t kSensorStream = 0x7AC7115E;

double quantize(double value, double lsb, long lo, long hi) {
  const long q = std::clamp(std::lround(value / lsb), lo, hi);
  return static_cast<double>(q) * lsb;
}

}  // namespace

TactileSensor::TactileSensor(world::World& world, const TactileSensorParams& params)
    : world_(world),
      params_((validate(params), params)),
      model_(world, params_),
      electronics_(params_.electronics),
      force_readout_(params_.force),
      rng_(world.rng().split(kSensorStream)) {
  if (std::abs(params_.foam_thickness_m - world.gripper().params().foam_thickness_m) > 1e-9) {
    throw InputError("tactile sensor '" + params_.sensor_name + "': foam thickness " +
                     std::to_string(1000.0 * params_.foam_thickness_m) + " mm differs from the gripper's foam (" +
                     std::to_string(1000.0 * world.gripper().params().foam_thickness_m) + " mm)");
  }
  steps_per_frame_ = std::max(1, static_cast<int>(std::lround(1.0 / (params_.rate_hz * world.dt()))));
  const int n = model_.layout()->total_cells();
  ideal_start_ = Eigen::VectorXd::Zero(n);
  ideal_end_ = Eigen::VectorXd::Zero(n);
  scanned_ = Eigen::VectorXd::Zero(n);
  int max_rows = 1, max_cols = 1;
  for (const auto& pad : model_.layout()->pads) {
    max_rows = std::max(max_rows, pad.rows);
    max_cols = std::max(max_cols, pad.cols);
  }
  conductance_scratch_ = Eigen::MatrixXd::Zero(max_rows, max_cols);
  frame_.pressure = TactileImage(model_.layout());
  frame_.adc = Eigen::VectorXi::Zero(n);
  if (params_.shear) frame_.shear_n = Eigen::Matrix2Xd::Zero(2, n);
  model_.compute(world_, ideal_start_, force_);
  step_listener_id_ = world_.add_step_listener([this](world::World&) { on_step(); });
}

TactileSensor::~TactileSensor() { world_.remove_step_listener(step_listener_id_); }

double TactileSensor::frame_period_s() const { return steps_per_frame_ * world_.dt(); }

int TactileSensor::add_listener(std::function<void(const TactileFrame&)> listener) {
  listeners_.emplace_back(next_listener_id_, std::move(listener));
  return next_listener_id_++;
}

void TactileSensor::remove_listener(int id) {
  std::erase_if(listeners_, [id](const auto& l) { return l.first == id; });
}

void TactileSensor::ideal_now(Eigen::VectorXd& pressure_kpa, std::array<double, 2>& normal_force_n) {
  pressure_kpa.resize(model_.layout()->total_cells());
  model_.compute(world_, pressure_kpa, normal_force_n);
}

void TactileSensor::on_step() {
  for (int j = 0; j < 2; ++j) accel_sum_[j] += world_.gripper().jaw_specific_force(j);
  if (++step_in_frame_ < steps_per_frame_) return;
  model_.compute(world_, ideal_end_, force_);
  publish(ideal_start_, ideal_end_);
  std::swap(ideal_start_, ideal_end_);
}

const TactileFrame& TactileSensor::read_now() {
  model_.compute(world_, ideal_end_, force_);
  if (step_in_frame_ == 0) {
    for (int j = 0; j < 2; ++j) accel_sum_[j] = world_.gripper().jaw_specific_force(j);
    step_in_frame_ = 1;
  }
  publish(ideal_end_, ideal_end_);
  ideal_start_ = ideal_end_;
  return frame_;
}

void TactileSensor::publish(const Eigen::VectorXd& start_kpa, const Eigen::VectorXd& end_kpa) {
  const auto& layout = *model_.layout();
  // Column-sequential scan: column c is read at (c + 0.5) / cols of the frame period; the pressure
  // field is interpolated linearly in time between the two ends of the scan.
  for (int p = 0; p < layout.pad_count(); ++p) {
    const auto& pad = layout.pads[p];
    const int off = layout.pad_offset(p);
    for (int r = 0; r < pad.rows; ++r) {
      for (int c = 0; c < pad.cols; ++c) {
        const double alpha = params_.column_scan ? (c + 0.5) / pad.cols : 1.0;
        const int k = off + r * pad.cols + c;
        scanned_[k] = (1.0 - alpha) * start_kpa[k] + alpha * end_kpa[k];
      }
    }
    const PadGrid& grid = params_.pads[static_cast<std::size_t>(p)];
    const double* gain = grid.taxel_gain.empty() ? nullptr : grid.taxel_gain.data();
    const double* offset = grid.taxel_offset_counts.empty() ? nullptr : grid.taxel_offset_counts.data();
    if (params_.readout == ReadoutKind::kForce) {
      force_readout_.read_pad(scanned_.data() + off, pad.cells(), grid.pitch_x_m * grid.pitch_y_m, rng_,
                              frame_.adc.data() + off, frame_.pressure.pressure_kpa.data() + off, gain, offset);
    } else {
      electronics_.read_pad(scanned_.data() + off, pad.rows, pad.cols, rng_, frame_.adc.data() + off,
                            frame_.pressure.pressure_kpa.data() + off, conductance_scratch_, gain, offset);
    }
  }
  if (params_.shear) fill_shear(end_kpa);
  // Accelerometers: mean specific force over the frame (the BMA020's lowest bandwidth), noise, 10 bits.
  const double lsb_g = 2.0 * params_.accel_range_g / (1 << params_.accel_bits);
  const long half = 1L << (params_.accel_bits - 1);
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector3d mean_g = accel_sum_[j] / (step_in_frame_ * kStandardGravity);
    for (int k = 0; k < 3; ++k) {
      frame_.accel_g[j][k] = quantize(mean_g[k] + params_.accel_noise_g * rng_.normal(), lsb_g, -half, half - 1);
    }
    accel_sum_[j].setZero();
  }
  const long opening_max = (1L << params_.opening_bits) - 1;
  const double opening_lsb = params_.opening_range_m / static_cast<double>(opening_max);
  frame_.opening_m = quantize(world_.gripper().opening_m(), opening_lsb, 0, opening_max);
  frame_.normal_force_n = force_;
  frame_.t = world_.time_s();
  step_in_frame_ = 0;
  ++frames_;
  for (auto& [id, fn] : listeners_) fn(frame_);
}

void TactileSensor::fill_shear(const Eigen::VectorXd& ideal_kpa) {
  // The pad's friction force shared out by the ideal (pre-electronics) pressure at the frame's end:
  // a taxel's tangential traction is taken proportional to its normal pressure (uniform friction
  // coefficient over the contact), so the channels of a pad sum to its friction force.
  const auto& layout = *model_.layout();
  for (int p = 0; p < layout.pad_count(); ++p) {
    const int off = layout.pad_offset(p);
    const int n = layout.pads[p].cells();
    const Eigen::Vector2d& friction = model_.friction_force_n(p);
    frame_.friction_force_n[p] = friction;
    const double total = ideal_kpa.segment(off, n).sum();
    for (int k = 0; k < n; ++k) {
      frame_.shear_n.col(off + k) = total > 0.0 ? Eigen::Vector2d(friction * (ideal_kpa[off + k] / total)) : Eigen::Vector2d::Zero();
    }
  }
}

}  // namespace tactus::sensors
