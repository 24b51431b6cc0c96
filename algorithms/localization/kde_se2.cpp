#include "algorithms/localization/kde_se2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "algorithms/common/angles.hpp"

namespace tactus::localization {

namespace {

// angle_diff for two angles already wrapped to (-pi, pi]: one correction instead of a division.
inline double wrapped_diff(double a, double b) {
  double d = a - b;
  if (d > kPi) d -= 2.0 * kPi;
  else if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

}  // namespace

Se2Kde::Se2Kde(Se2Bandwidth bandwidth, double cutoff)
    : h_(bandwidth), cutoff2_(cutoff * cutoff), cutoff_(cutoff) {
  if (!(h_.position_m > 0.0) || !(h_.angle_rad > 0.0) || !(cutoff > 0.0)) {
    throw std::invalid_argument("KDE on SE(2): bandwidths and cutoff must be > 0");
  }
  inv_hp2_ = 1.0 / (h_.position_m * h_.position_m);
  inv_ht2_ = 1.0 / (h_.angle_rad * h_.angle_rad);
}

void Se2Kde::reserve(std::size_t n) {
  x_.reserve(n);
  y_.reserve(n);
  th_.reserve(n);
  w_.reserve(n);
  log_w_.reserve(n);
  cumulative_.reserve(n);
}

void Se2Kde::clear() {
  x_.clear();
  y_.clear();
  th_.clear();
  w_.clear();
  log_w_.clear();
  cumulative_.clear();
  total_w_ = 0.0;
}

void Se2Kde::add(const Se2& pose, double weight) {
  if (!(weight >= 0.0) || !std::isfinite(weight)) {
    throw std::invalid_argument("KDE on SE(2): particle weights must be finite and >= 0");
  }
  x_.push_back(pose.x);
  y_.push_back(pose.y);
  th_.push_back(wrap_angle(pose.theta));
  w_.push_back(weight);
  log_w_.push_back(std::log(weight));  // -inf for weight 0: such particles never count
  total_w_ += weight;
  cumulative_.push_back(total_w_);
}

double Se2Kde::distance2(const Se2& a, const Se2& b) const {
  // angle_diff without its remainder for differences within three half turns: there d - 2 pi is
  // exact (Sterbenz), so the square is that of angle_diff's result.
  double dt = a.theta - b.theta;
  if (dt > kPi) {
    dt = dt < 3.0 * kPi ? dt - 2.0 * kPi : angle_diff(a.theta, b.theta);
  } else if (dt < -kPi) {
    dt = dt > -3.0 * kPi ? dt + 2.0 * kPi : angle_diff(a.theta, b.theta);
  }
  const double dx = a.x - b.x, dy = a.y - b.y;
  return (dx * dx + dy * dy) * inv_hp2_ + dt * dt * inv_ht2_;
}

double Se2Kde::density(const Se2& at) const {
  if (total_w_ <= 0.0) return 0.0;
  const double at_theta = wrap_angle(at.theta);
  double sum = 0.0;
  for (std::size_t j = 0; j < x_.size(); ++j) {
    const double dx = x_[j] - at.x, dy = y_[j] - at.y;
    const double dp2 = (dx * dx + dy * dy) * inv_hp2_;
    if (dp2 > cutoff2_) continue;
    const double dt = wrapped_diff(th_[j], at_theta);
    const double u2 = dp2 + dt * dt * inv_ht2_;
    if (u2 > cutoff2_) continue;
    sum += w_[j] * std::exp(-0.5 * u2);
  }
  return sum / total_w_;
}

double Se2Kde::log_density(const Se2& at) const {
  if (total_w_ <= 0.0) return -std::numeric_limits<double>::infinity();
  // log-sum-exp over all particles.
  const double at_theta = wrap_angle(at.theta);
  thread_local std::vector<double> terms;
  terms.resize(x_.size());
  double max_term = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < x_.size(); ++j) {
    const double dx = x_[j] - at.x, dy = y_[j] - at.y, dt = wrapped_diff(th_[j], at_theta);
    terms[j] = log_w_[j] - 0.5 * ((dx * dx + dy * dy) * inv_hp2_ + dt * dt * inv_ht2_);
    max_term = std::max(max_term, terms[j]);
  }
  if (!std::isfinite(max_term)) return max_term;
  double sum = 0.0;
  for (std::size_t j = 0; j < x_.size(); ++j) sum += std::exp(terms[j] - max_term);
  return max_term + std::log(sum) - std::log(total_w_);
}

Se2 Se2Kde::mean_shift_step(const Se2& at) const {
  const double at_theta = wrap_angle(at.theta);
  double sw = 0.0, sx = 0.0, sy = 0.0, st = 0.0;
  for (std::size_t j = 0; j < x_.size(); ++j) {
    const double dx = x_[j] - at.x, dy = y_[j] - at.y;
    const double dp2 = (dx * dx + dy * dy) * inv_hp2_;
    if (dp2 > cutoff2_) continue;
    const double dt = wrapped_diff(th_[j], at_theta);
    const double u2 = dp2 + dt * dt * inv_ht2_;
    if (u2 > cutoff2_) continue;
    const double k = w_[j] * std::exp(-0.5 * u2);
    sw += k;
    sx += k * x_[j];
    sy += k * y_[j];
    st += k * dt;
  }
  if (sw <= 0.0) return at;
  return {sx / sw, sy / sw, wrap_angle(at_theta + st / sw)};
}

void Se2Kde::particles_within(const Se2& center, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  const double r2 = radius * radius;
  const double c_theta = wrap_angle(center.theta);
  for (std::size_t j = 0; j < x_.size(); ++j) {
    const double dx = x_[j] - center.x, dy = y_[j] - center.y;
    const double dp2 = (dx * dx + dy * dy) * inv_hp2_;
    if (dp2 > r2) continue;
    const double dt = wrapped_diff(th_[j], c_theta);
    if (dp2 + dt * dt * inv_ht2_ > r2) continue;
    out.push_back(static_cast<std::uint32_t>(j));
  }
}

double Se2Kde::density(const Se2& at, const std::vector<std::uint32_t>& candidates) const {
  if (total_w_ <= 0.0) return 0.0;
  const double at_theta = wrap_angle(at.theta);
  double sum = 0.0;
  for (const std::uint32_t j : candidates) {
    const double dx = x_[j] - at.x, dy = y_[j] - at.y;
    const double dp2 = (dx * dx + dy * dy) * inv_hp2_;
    if (dp2 > cutoff2_) continue;
    const double dt = wrapped_diff(th_[j], at_theta);
    const double u2 = dp2 + dt * dt * inv_ht2_;
    if (u2 > cutoff2_) continue;
    sum += w_[j] * std::exp(-0.5 * u2);
  }
  return sum / total_w_;
}

Se2 Se2Kde::mean_shift_step(const Se2& at, const std::vector<std::uint32_t>& candidates) const {
  const double at_theta = wrap_angle(at.theta);
  double sw = 0.0, sx = 0.0, sy = 0.0, st = 0.0;
  for (const std::uint32_t j : candidates) {
    const double dx = x_[j] - at.x, dy = y_[j] - at.y;
    const double dp2 = (dx * dx + dy * dy) * inv_hp2_;
    if (dp2 > cutoff2_) continue;
    const double dt = wrapped_diff(th_[j], at_theta);
    const double u2 = dp2 + dt * dt * inv_ht2_;
    if (u2 > cutoff2_) continue;
    const double k = w_[j] * std::exp(-0.5 * u2);
    sw += k;
    sx += k * x_[j];
    sy += k * y_[j];
    st += k * dt;
  }
  if (sw <= 0.0) return at;
  return {sx / sw, sy / sw, wrap_angle(at_theta + st / sw)};
}

std::size_t Se2Kde::sample_index(Rng& rng) const {
  if (total_w_ <= 0.0) throw std::logic_error("KDE on SE(2): sampling from an empty density");
  const double u = rng.uniform() * total_w_;
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());
  return std::min(i, x_.size() - 1);
}

Se2 Se2Kde::sample(Rng& rng) const {
  const std::size_t i = sample_index(rng);
  const double nx = rng.normal(), ny = rng.normal(), nt = rng.normal();
  return {x_[i] + h_.position_m * nx, y_[i] + h_.position_m * ny,
          wrap_angle(th_[i] + h_.angle_rad * nt)};
}

}  // namespace tactus::localization
