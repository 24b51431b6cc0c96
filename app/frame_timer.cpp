#include "app/frame_timer.hpp"

#include <algorithm>
#include <cmath>

namespace tactus::app {

void FrameTimer::record(const FramePhases& phases) {
  last_ = phases;
  frame_s_.push_back(phases.frame_s);
  phases_.push_back(phases);
  window_s_ += phases.frame_s;
  ++window_frames_;
  if (window_s_ >= 1.0) {
    fps_ = window_frames_ / window_s_;
    window_s_ = 0.0;
    window_frames_ = 0;
  } else if (fps_ == 0.0 && window_frames_ >= 3 && window_s_ > 0) {
    fps_ = window_frames_ / window_s_;  // a first estimate before the first full second
  }
}

double FrameTimer::mean_fps(int skip) const {
  if (static_cast<int>(frame_s_.size()) <= skip) return 0.0;
  double total = 0.0;
  for (std::size_t i = static_cast<std::size_t>(skip); i < frame_s_.size(); ++i) total += frame_s_[i];
  return total > 0 ? static_cast<double>(frame_s_.size() - static_cast<std::size_t>(skip)) / total : 0.0;
}

double FrameTimer::percentile_ms(double q, int skip) const {
  if (static_cast<int>(frame_s_.size()) <= skip) return 0.0;
  std::vector<double> v(frame_s_.begin() + skip, frame_s_.end());
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1) + 0.5);
  return 1000.0 * v[i];
}

double FrameTimer::mean_phase_ms(double FramePhases::*phase, int skip) const {
  if (static_cast<int>(phases_.size()) <= skip) return 0.0;
  double total = 0.0;
  for (std::size_t i = static_cast<std::size_t>(skip); i < phases_.size(); ++i) total += phases_[i].*phase;
  return 1000.0 * total / static_cast<double>(phases_.size() - static_cast<std::size_t>(skip));
}

}  // namespace tactus::app
