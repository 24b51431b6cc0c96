#pragma once
// A scripted demonstrator for the scraping task (thesis 4.4): it drives the impedance target the way
// a person's hand guides the gripper holding the spatula: down towards the table until the blade
// touches, along the surface with gentle pressure, then up and back to the start. Timing, path and
// pressure vary from one demonstration to the next (seeded), as a person's do.
#include <Eigen/Geometry>

#include "algorithms/common/rng.hpp"
#include "engine/world/world.hpp"

namespace tactus::tasks {

struct ScrapeScript {
  double pause_s = 0.3;            // still at the start and at the end
  double approach_s = 1.6;         // down to the table
  double scrape_s = 3.0;           // along the surface
  double retreat_s = 1.6;          // up and back to the start
  double press_depth_m = 0.008;    // target below the touching height while scraping (gentle: ~K * depth)
  double scrape_length_m = 0.12;
  Eigen::Vector2d direction{1.0, 0.0};  // scraping direction on the table (world x, y)
  // Variability between demonstrations.
  double timing_jitter = 0.12;     // each duration scaled by 1 +- this (uniform)
  double path_jitter_m = 0.01;     // start offset, and twice this on the length
  double depth_jitter_m = 0.002;
  double wobble_m = 0.002;         // slow sideways wander of the hand while scraping
};

// Where the blade's lowest point is: the hand height at which it touches the surface below.
double touching_hand_height_m(const world::World& world);

class ScrapeDemonstration {
 public:
  // Samples this demonstration's variations from `rng`; the start is the world's current hand pose.
  ScrapeDemonstration(const world::World& world, const ScrapeScript& script, Rng& rng);

  [[nodiscard]] Eigen::Isometry3d target_at(double t_s) const;
  [[nodiscard]] double duration_s() const { return t_end_; }
  // Ends of the three phases as scripted (approach ends, scraping ends, retreat ends).
  [[nodiscard]] double approach_end_s() const { return t_approach_; }
  [[nodiscard]] double scrape_end_s() const { return t_scrape_; }
  [[nodiscard]] double retreat_end_s() const { return t_retreat_; }

 private:
  Eigen::Isometry3d start_;
  Eigen::Vector3d p_start_, p_down_, p_end_;
  Eigen::Vector3d side_;
  double t_pause_, t_approach_, t_scrape_, t_retreat_, t_end_;
  double wobble_amp_[2], wobble_freq_hz_[2], wobble_phase_[2];
};

}  // namespace tactus::tasks
