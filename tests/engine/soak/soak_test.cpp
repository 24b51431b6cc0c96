// tactus-test-labels: long
//
// Soak test (issue 10, docs/hardening.md): an hour of simulated time, split over the two in-hand
// scenes, of random drags of the hand (some pressing the tool onto the table, as in scraping) and
// random re-grasps (open, let the tool drop onto the table, grip it again at a new in-hand pose),
// with the tactile sensor running. Every 10 steps the world is checked for the faults the episode
// runner stops on and for those that would only show in long runs:
//   - a non-finite position or velocity, or a body faster than 5 m/s (physics diverged);
//   - an object's lowest point more than 2 cm below the table top above the table (fell through);
//   - a gripped object whose in-hand frame (on the grasp plane) left the jaws along the closing
//     axis (slipped through a pad);
//   - a non-finite tactile frame.
// Labelled `long`: `make test` leaves it out (ctest -LE long); run it with
//   ctest --test-dir build/release -L long --output-on-failure
// TACTUS_SOAK_SECONDS sets the simulated seconds per scene (default 1800, i.e. an hour in all).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus {
namespace {

double soak_seconds() {
  const char* s = std::getenv("TACTUS_SOAK_SECONDS");
  return s != nullptr ? std::atof(s) : 1800.0;
}

struct Soak {
  long long checks = 0, drags = 0, presses = 0, regrasps = 0, regrasp_rejected = 0, frames = 0;
};

// The first fault of the world, or "" (see the file comment).
std::string fault(world::World& w, const sensors::TactileSensor& sensor, bool gripped) {
  const double table = w.spec().table.height_m;
  const Eigen::Vector2d half = w.spec().table.size_m / 2.0;
  for (const auto& b : w.bodies()) {
    if (b->body->isStaticObject()) continue;
    const Eigen::Vector3d p = b->com_pose().translation();
    const Eigen::Vector3d v = b->linear_velocity();
    if (!p.allFinite() || !v.allFinite()) return b->name + ": non-finite state";
    if (v.norm() > 5.0) return b->name + ": speed " + std::to_string(v.norm()) + " m/s";
  }
  for (const world::SimBody* o : w.objects()) {
    const Eigen::Vector3d p = o->com_pose().translation();
    if (std::abs(p.x()) < half.x() && std::abs(p.y()) < half.y() && o->lowest_z_m() < table - 0.02) {
      return o->name + ": " + std::to_string((table - o->lowest_z_m()) * 100) + " cm into the table";
    }
  }
  if (gripped && w.held_object() != nullptr) {
    const Eigen::Vector3d in_hand = w.gripper().hand_pose().inverse() * w.held_object()->frame_pose().translation();
    const double half_opening = w.gripper().opening_m() / 2.0 + 0.01;
    if (std::abs(in_hand.z()) > half_opening && std::abs(in_hand.x()) < 0.08 && std::abs(in_hand.y()) < 0.08) {
      return w.held_object()->name + ": outside the jaws (" + std::to_string(in_hand.z() * 100) + " cm along the closing axis)";
    }
  }
  if (!sensor.latest().pressure.pressure_kpa.allFinite()) return "tactile frame not finite";
  return "";
}

// Moves the hand target from where it is to `to` over `seconds` (a person's drag: smooth in time),
// checking every 10 steps. Returns the first fault or "".
std::string drag(world::World& w, const sensors::TactileSensor& sensor, const Eigen::Isometry3d& to, double seconds,
                 bool gripped, Soak& s) {
  const Eigen::Isometry3d from = w.gripper().target();
  const Eigen::Quaterniond q0(from.linear()), q1(to.linear());
  const auto steps = static_cast<long long>(seconds / w.dt());
  for (long long i = 1; i <= steps; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(steps);
    const double e = u * u * (3 - 2 * u);  // smoothstep: starts and ends at rest
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = q0.slerp(e, q1).toRotationMatrix();
    t.translation() = (1 - e) * from.translation() + e * to.translation();
    w.gripper().set_target(t);
    w.step();
    if (i % 10 == 0) {
      ++s.checks;
      if (auto f = fault(w, sensor, gripped); !f.empty()) return f;
    }
  }
  return "";
}

void soak(const std::string& scene_name, std::uint64_t seed) {
  const scene::SceneSpec spec = scene::load_scene(scene_name);
  world::World w(spec, seed);
  sensors::TactileSensor sensor(w, spec.tactile);
  ASSERT_NE(w.held_object(), nullptr) << scene_name;
  Rng rng(seed);
  const double table = spec.table.height_m;
  const scene::InHandPose home = w.in_hand_pose(*w.held_object());
  const Eigen::Isometry3d start = w.gripper().target();
  Soak s;
  bool gripped = true;
  const double total = soak_seconds();
  while (w.time_s() < total) {
    const double r = rng.uniform(0.0, 1.0);
    Eigen::Isometry3d to = start;
    if (r < 0.85) {
      // A drag: anywhere above the table's middle, turned about the vertical; a third of them go
      // low enough for the tool to press on and scrape along the table.
      const bool press = rng.uniform(0.0, 1.0) < 0.33;
      to.translation() = Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2),
                                         press ? start.translation().z() - rng.uniform(0.05, 0.25)
                                               : start.translation().z() + rng.uniform(-0.05, 0.15));
      to.translation().z() = std::max(to.translation().z(), table + 0.06);  // the palm stays off the table
      to.linear() = Eigen::AngleAxisd(rng.uniform(-0.8, 0.8), Eigen::Vector3d::UnitZ()) * start.rotation();
      const std::string f = drag(w, sensor, to, rng.uniform(0.5, 3.0), gripped, s);
      ASSERT_EQ(f, "") << scene_name << " at t = " << w.time_s() << " s, drag " << s.drags;
      ++(press ? s.presses : s.drags);
    } else {
      // A re-grasp: open, let the tool fall onto the table and rest, then grip it again at a new
      // in-hand pose near the scene's (placed between the pads as the grasp experiments do).
      w.gripper().open(0.11);
      gripped = false;
      ASSERT_EQ(drag(w, sensor, w.gripper().target(), 1.5, gripped, s), "") << scene_name << " at t = " << w.time_s() << " s, drop";
      // Back up to the start pose first: grip_in_hand places the tool between the pads at once, and
      // with the hand low after a press the spatula's blade would be put into the table (the first
      // full run failed so at t = 259 s: "11.6 cm into the table").
      ASSERT_EQ(drag(w, sensor, start, 1.0, gripped, s), "") << scene_name << " at t = " << w.time_s() << " s, lift";
      const scene::InHandPose p{home.x_cm + rng.uniform(-2.0, 2.0), home.y_cm + rng.uniform(-2.0, 2.0),
                                home.angle_deg + rng.uniform(-15.0, 15.0)};
      try {
        w.grip_in_hand(*w.held_object(), p);
        ++s.regrasps;
      } catch (const InputError&) {
        ++s.regrasp_rejected;  // that pose overlaps the palm: grip at the scene's pose instead
        w.grip_in_hand(*w.held_object(), home);
      }
      gripped = true;
      ASSERT_EQ(drag(w, sensor, w.gripper().target(), 0.5, gripped, s), "") << scene_name << " at t = " << w.time_s() << " s, grip";
    }
  }
  s.frames = sensor.frame_count();
  std::printf("soak %s: %.0f s simulated, %lld drags, %lld presses, %lld re-grasps (%lld at the scene's pose), "
              "%lld checks, %lld tactile frames, no fault\n",
              scene_name.c_str(), w.time_s(), s.drags, s.presses, s.regrasps, s.regrasp_rejected, s.checks, s.frames);
  EXPECT_GE(w.time_s(), total);
  EXPECT_GT(s.drags + s.presses, 0);
  EXPECT_NEAR(static_cast<double>(s.frames), w.time_s() * spec.sensor_rate_hz, 2.0);  // the sensor never stalled
}

TEST(Soak, GraspSceneRandomDragsAndRegrasps) { soak("grasp", 11); }
TEST(Soak, ScrapeSceneRandomDragsAndRegrasps) { soak("scrape", 12); }

}  // namespace
}  // namespace tactus
