#pragma once
// Synthetic tactile series for the tests: a tool handle gripped between the two pads, seen as a
// pressure field in the hand plane and sampled at each pad's cell centres, through the three
// phases of a scraping demonstration -- approach in the air, scraping on the table (the contact
// tilts the handle's pressure towards one end and presses it harder into one jaw), retreat in the
// air -- with sensor noise and the real sensor's smallest detectable pressure.
#include <cmath>
#include <vector>

#include "algorithms/common/rng.hpp"
#include "algorithms/common/se2.hpp"
#include "algorithms/tactile/tactile_series.hpp"

namespace tactus::testing {

struct ScrapeDemoSpec {
  int approach_frames = 100;
  int scrape_frames = 150;
  int retreat_frames = 100;
  double rate_hz = 50.0;
  double grip_kpa = 20.0;            // handle pressure in the air
  double handle_width_m = 0.008;     // std of the pressure across the handle
  double handle_half_length_m = 0.05;
  double scrape_tilt = 0.8;          // relative pressure gradient along the handle while scraping
  double scrape_jaw_shift = 0.4;     // pad 0 gets (1 + this), pad 1 (1 - this) while scraping
  double stroke_hz = 1.5;            // scraping strokes modulate the tilt ...
  double stroke_depth = 0.3;         // ... by this fraction
  double contact_ramp_frames = 3.0;  // frames for the contact to build up
  double scrape_trend = 0.0;         // the tilt grows by this fraction over the scraping
  double air_tilt = 0.0;             // inertial tilt in the air: -this moving down, +this back up
  double retreat_slip_m = 0.0;       // handle slip during scraping, across the handle
  double noise_kpa = 0.3;
  double threshold_kpa = 1.8;        // readings below this are 0
  double scale = 1.0;                // all pressures times this (after the threshold)
  Se2 handle_pose;                   // handle frame in the hand plane (its axis is local y)
};

struct SyntheticDemo {
  TactileSeries series;
  std::vector<int> phase;  // 0 approach, 1 scrape, 2 retreat
};

// Pressure of the handle at hand-plane point `x` (kPa, before noise).
inline double handle_pressure(const Eigen::Vector2d& x, const Se2& pose, double width_m,
                              double half_length_m, double tilt) {
  const Eigen::Vector2d local = pose.inverse().apply(x);
  const double across = std::exp(-0.5 * local.x() * local.x() / (width_m * width_m));
  const double along = 1.0 / (1.0 + std::exp((std::abs(local.y()) - half_length_m) / 0.004));
  return across * along * std::max(0.0, 1.0 + tilt * local.y() / half_length_m);
}

inline SyntheticDemo make_scrape_demo(const ScrapeDemoSpec& spec, Rng& rng,
                                      std::shared_ptr<const SensorLayout> layout =
                                          SensorLayout::thesis_default()) {
  const int n = spec.approach_frames + spec.scrape_frames + spec.retreat_frames;
  SyntheticDemo demo;
  Eigen::MatrixXd frames(layout->total_cells(), n);
  Eigen::VectorXd t(n);
  for (int f = 0; f < n; ++f) {
    t[f] = f / spec.rate_hz;
    int phase = 0;
    double tilt = -spec.air_tilt, jaw = 0.0;
    Se2 pose = spec.handle_pose;
    if (f >= spec.approach_frames) phase = 1;
    if (f >= spec.approach_frames + spec.scrape_frames) phase = 2;
    if (phase == 1) {
      const int into = f - spec.approach_frames;
      const double ramp = std::min(1.0, (into + 1) / spec.contact_ramp_frames);
      const double stroke = std::sin(2.0 * 3.141592653589793 * spec.stroke_hz * into / spec.rate_hz);
      const double trend = 1.0 + spec.scrape_trend * into / double(spec.scrape_frames);
      tilt = ramp * trend * spec.scrape_tilt * (1.0 + spec.stroke_depth * stroke);
      jaw = ramp * spec.scrape_jaw_shift;
      const double slip = spec.retreat_slip_m * std::min(1.0, into / double(spec.scrape_frames));
      pose = pose * Se2{slip, 0.0, 0.0};
    } else if (phase == 2) {
      tilt = spec.air_tilt;
      pose = pose * Se2{spec.retreat_slip_m, 0.0, 0.0};
    }
    demo.phase.push_back(phase);
    int k = 0;
    for (int p = 0; p < layout->pad_count(); ++p) {
      const PadLayout& pad = layout->pads[p];
      const double jaw_factor = p == 0 ? 1.0 + jaw : 1.0 - jaw;
      for (int c = 0; c < pad.cells(); ++c, ++k) {
        double v = spec.grip_kpa * jaw_factor *
                   handle_pressure(pad.cell_centers_m.col(c), pose, spec.handle_width_m,
                                   spec.handle_half_length_m, tilt);
        v += rng.normal(0.0, spec.noise_kpa);
        frames(k, f) = (v < spec.threshold_kpa ? 0.0 : v) * spec.scale;
      }
    }
  }
  demo.series = TactileSeries(std::move(layout), std::move(t), std::move(frames));
  return demo;
}

}  // namespace tactus::testing
