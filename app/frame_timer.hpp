#pragma once
// Frame timing of the studio: frame rate over the last second, per-frame phase times, and the
// whole-run statistics the exit summary reports. No GUI code.
#include <vector>

namespace tactus::app {

struct FramePhases {
  double ui_s = 0.0;       // ImGui panels and controllers
  double physics_s = 0.0;  // simulation steps
  double render_s = 0.0;   // 3D scene + ImGui drawing (finished on the GPU when profiling)
  double scene_s = 0.0;    // of which the 3D scene (only measured when profiling)
  double swap_s = 0.0;     // buffer swap (llvmpipe under Xvfb: copy to the X server)
  double frame_s = 0.0;    // whole frame, start to start
};

class FrameTimer {
 public:
  void record(const FramePhases& phases);
  [[nodiscard]] double fps() const { return fps_; }  // over roughly the last second
  [[nodiscard]] const FramePhases& last() const { return last_; }
  [[nodiscard]] long long frames() const { return static_cast<long long>(frame_s_.size()); }
  // Whole run, skipping the first `skip` frames (start-up): mean fps and frame-time percentiles.
  [[nodiscard]] double mean_fps(int skip = 10) const;
  [[nodiscard]] double percentile_ms(double q, int skip = 10) const;
  [[nodiscard]] double mean_phase_ms(double FramePhases::*phase, int skip = 10) const;

 private:
  std::vector<double> frame_s_;
  std::vector<FramePhases> phases_;
  FramePhases last_;
  double window_s_ = 0.0;
  int window_frames_ = 0;
  double fps_ = 0.0;
};

}  // namespace tactus::app
