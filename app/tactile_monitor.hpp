#pragma once
// The live tactile view's model: the latest sensor frame, scrolling histories of jaw opening,
// accelerations and total normal force, and what the session has seen so far (for the studio's
// exit summary). Also the heat map geometry: where each cell of each pad goes on a canvas, drawn
// at its hand-plane cell centre so that the half-cell shift between the pads shows. No GUI code.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "app/sim_session.hpp"
#include "engine/sensors/tactile_frame.hpp"

namespace tactus::app {

// A fixed-capacity ring of samples, laid out for ImGui::PlotLines (values + offset).
class Series {
 public:
  explicit Series(int capacity = 500) : values_(static_cast<std::size_t>(capacity), 0.0f) {}
  void push(float v);
  void clear() { head_ = count_ = 0; }
  [[nodiscard]] const float* data() const { return values_.data(); }
  [[nodiscard]] int size() const { return count_; }
  [[nodiscard]] int offset() const { return count_ < capacity() ? 0 : head_; }  // index of the oldest
  [[nodiscard]] int capacity() const { return static_cast<int>(values_.size()); }
  [[nodiscard]] float latest() const;
  [[nodiscard]] float min() const;
  [[nodiscard]] float max() const;

 private:
  std::vector<float> values_;
  int head_ = 0;   // next write
  int count_ = 0;
};

struct TactileTotals {
  long long frames = 0;
  long long frames_with_pressure = 0;          // any cell above 0 kPa
  std::array<double, 2> max_pressure_kpa{0, 0};  // per pad, over the session
  double max_total_force_n = 0.0;              // sensed (pressure x cell area), both pads
  double max_true_force_n = 0.0;               // simulator's normal force, both pads
  double max_surface_contact_n = 0.0;          // gripper or held tool against table/ramp/elevation
  double max_pressure_change_kpa = 0.0;        // largest |p - p(first frame)| of a cell
};

class TactileMonitor {
 public:
  explicit TactileMonitor(SimSession& session, int history = 500);
  ~TactileMonitor();
  TactileMonitor(const TactileMonitor&) = delete;
  TactileMonitor& operator=(const TactileMonitor&) = delete;

  void update();  // once per UI frame: follows a replaced world

  [[nodiscard]] const sensors::TactileFrame* latest() const { return have_frame_ ? &frame_ : nullptr; }
  [[nodiscard]] double cell_area_m2(int pad) const;
  [[nodiscard]] double total_force_n(const sensors::TactileFrame& f) const;  // sensed, both pads

  Series opening_mm, accel0_g, accel1_g, force_n, true_force_n, surface_contact_n;
  [[nodiscard]] const TactileTotals& totals() const { return totals_; }       // since the app started
  [[nodiscard]] double latest_surface_contact_n() const { return surface_contact_latest_; }
  // The heat maps' automatic colour scale (docs/sensors.md): the largest cell pressure of the
  // last second of frames, rounded up to 1, 2, 2.5 or 5 x 10^k kPa, and at least twice the
  // sensor's detection threshold (2 kPa at least). A normal grip then fills most of the scale
  // on any sensor, and the scale does not flicker from frame to frame.
  [[nodiscard]] double auto_scale_kpa() const;

 private:
  void attach();
  void detach();
  void on_frame(const sensors::TactileFrame& f);

  SimSession& session_;
  long long generation_ = -1;
  int listener_ = 0;
  sensors::TactileSensor* sensor_ = nullptr;
  sensors::TactileFrame frame_;
  bool have_frame_ = false;
  Eigen::VectorXd first_kpa_;
  TactileTotals totals_;
  double surface_contact_latest_ = 0.0;
  Series peak_kpa_{50};
  double scale_floor_kpa_ = 3.6;
};

// The rounding of auto_scale_kpa: the smallest 1, 2, 2.5 or 5 x 10^k at or above `v` (> 0).
double nice_scale_top(double v);
// The size (x, y) of a pad's cells: grids from neighbouring centres; a taxel list (one row of
// arbitrary centres) from its closest pair of centres.
Eigen::Vector2d cell_size_m(const PadLayout& pad);

// Sum of the normal contact forces between the gripper or the objects near the hand and the
// static scenery except the floor (table, elevation, ramp), from the physics solver.
double surface_contact_force_n(const world::World& world);

// Heat map geometry for a canvas of `width` x `height` pixels. Hand-plane x runs right, y
// (towards the fingertips) down: the pads as seen from behind pad 0 looking towards pad 1. Both
// pads share one scale and the extent of all cells, so pad 1's grid appears half a cell to the
// right of pad 0's.
struct CellRect {
  double x0, y0, x1, y1;  // canvas pixels
};

class HeatmapLayout {
 public:
  HeatmapLayout(const SensorLayout& layout, double width_px, double height_px);
  [[nodiscard]] CellRect cell(int pad, int index) const;    // index = row * cols + col
  [[nodiscard]] CellRect pad_outline(int pad) const;
  // A hand-plane point (metres) on the canvas (pixels): for poses drawn over the maps.
  [[nodiscard]] Eigen::Vector2d canvas_point(const Eigen::Vector2d& hand_m) const;
  // The cell of `pad` under canvas point (x, y), or nullopt.
  [[nodiscard]] std::optional<int> cell_at(int pad, double x, double y) const;
  [[nodiscard]] double pixels_per_metre() const { return scale_; }
  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }

 private:
  const SensorLayout& layout_;
  double width_, height_;
  double scale_ = 1.0;
  double x_min_ = 0.0, y_min_ = 0.0;
  double offset_x_ = 0.0, offset_y_ = 0.0;
  std::vector<Eigen::Vector2d> pitch_;  // per pad
};

}  // namespace tactus::app
