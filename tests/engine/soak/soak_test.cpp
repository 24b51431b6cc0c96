// tactus-test-labels: long
//
// Soak test (issue 10, docs/hardening.md): an hour of simulated time, split over the two in-hand
// scenes, of random drags of the hand (some pressing the tool onto the table, as in scraping) and
// random re-grasps (open, let the tool drop onto the table, grip it again at a new in-hand pose),
// with the tactile sensor running. Presses go 0.5 to 2.5 cm below the tool's touching height (5 to
// 25 N, within what the 15 N grip holds). Every 10 steps the world is checked for the faults the
// episode runner stops on and for those that would only show in long runs:
//   - a non-finite position or velocity, or a body faster than 5 m/s (physics diverged);
//   - an object's lowest point more than 2 cm below the table top above the table (fell through);
//   - a gripped tool that left the jaws: its frame moved more than 5 cm in the hand since it was
//     gripped (the episode runner's lost-object limit), wherever it went;
//   - a gripped tool pushed through a pad: its frame more than the foam's 5 mm beyond a pad's
//     undeformed surface along the closing axis (measured from the pads, not the palm);
//   - a non-finite tactile frame.
// Labelled `long`: `make test` leaves it out (ctest -LE long); run it with
//   ctest --test-dir build/release -L long --output-on-failure
// TACTUS_SOAK_SECONDS sets the simulated seconds per scene (default 1800, i.e. an hour in all).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

#include <btBulletDynamicsCommon.h>

namespace tactus {
namespace {

double soak_seconds() {
  const char* s = std::getenv("TACTUS_SOAK_SECONDS");
  return s != nullptr ? std::atof(s) : 1800.0;
}

struct Soak {
  long long checks = 0, drags = 0, presses = 0, regrasps = 0, regrasp_rejected = 0, frames = 0;
  double max_drift_m = 0, max_beyond_pad_m = -1;  // of a gripped tool (ToolInJaws), over the run
};

// Where a gripped tool was put between the pads (its frame in the hand frame, set at every grip).
struct GripRef {
  Eigen::Vector3d frame_in_hand = Eigen::Vector3d::Zero();
};

// How far a gripped tool may drift in the hand before it counts as lost: the episode runner's
// limit (tasks::EpisodeOptions::max_slip_m).
constexpr double kMaxSlipM = 0.05;

// Where a gripped tool is with respect to the jaws.
struct ToolInJaws {
  // Left the jaws: how far the tool's frame moved in the hand since it was gripped (slipped out,
  // fell out, or was pulled along the pads). Anywhere: a tool that fell to the floor is as lost as
  // one hanging at the pads' edge.
  double drift_m = 0;
  // Pushed through a pad: how far the frame (on the grasp plane when gripped) is beyond the nearer
  // pad's undeformed surface along the closing axis, outside the space between the pads (<= 0:
  // between them). The foam is all a tool may sink into; beyond it is the jaw's backing plate.
  // Measured from the pads, not from the palm-fixed hand plane: the two jaws may shift together
  // along the closing axis (their coupling keeps them symmetric only elastically).
  double beyond_pad_m = 0;
  double foam_m = 0, frame_z_m = 0;
  std::array<double, 2> pad_z_m{};  // pad surfaces on the hand z axis
};

ToolInJaws tool_in_jaws(const world::World& w, const GripRef& grip) {
  const world::Gripper& g = w.gripper();
  const Eigen::Vector3d in_hand = g.hand_pose().inverse() * w.held_object()->frame_pose().translation();
  ToolInJaws t;
  t.drift_m = (in_hand - grip.frame_in_hand).norm();
  t.pad_z_m = {-g.jaw_travel_m(0), g.jaw_travel_m(1)};
  t.frame_z_m = in_hand.z();
  t.foam_m = g.params().foam_thickness_m;
  t.beyond_pad_m = std::max(std::min(t.pad_z_m[0], t.pad_z_m[1]) - in_hand.z(), in_hand.z() - std::max(t.pad_z_m[0], t.pad_z_m[1]));
  return t;
}

// The first fault of the world, or "" (see the file comment). `grip` is where the held tool was
// gripped; the tool checks apply while `gripped`.
std::string fault(world::World& w, const sensors::TactileSensor& sensor, bool gripped, const GripRef& grip) {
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
    const ToolInJaws t = tool_in_jaws(w, grip);
    const std::string& name = w.held_object()->name;
    if (t.drift_m > kMaxSlipM) {
      return name + ": left the jaws (its frame moved " + std::to_string(t.drift_m * 100) + " cm in the hand since the grip; limit " +
             std::to_string(kMaxSlipM * 100) + " cm)";
    }
    if (t.beyond_pad_m > t.foam_m) {
      return name + ": pushed through a pad (frame " + std::to_string(t.beyond_pad_m * 100) + " cm beyond the pad surface, foam " +
             std::to_string(t.foam_m * 100) + " cm; pads at " + std::to_string(t.pad_z_m[0] * 100) + " and " +
             std::to_string(t.pad_z_m[1] * 100) + " cm, frame at " + std::to_string(t.frame_z_m * 100) + " cm on the closing axis)";
    }
  }
  if (!sensor.latest().pressure.pressure_kpa.allFinite()) return "tactile frame not finite";
  return "";
}

// The hand height at which the held tool's lowest point touches the surface under the tool (the
// scraping task's touching height, tasks/scrape_demo.cpp).
double touching_hand_z(const world::World& w) {
  const world::SimBody* tool = w.held_object();
  const double below = w.gripper().hand_pose().translation().z() - tool->lowest_z_m();
  const Eigen::Vector3d at = tool->frame_pose().translation();
  return w.surface_height_m(at.x(), at.y()) + below;
}

GripRef grip_ref(const world::World& w) {
  return {w.gripper().hand_pose().inverse() * w.held_object()->frame_pose().translation()};
}

// Moves the hand target from where it is to `to` over `seconds` (a person's drag: smooth in time),
// checking every 10 steps. Returns the first fault or "".
std::string drag(world::World& w, const sensors::TactileSensor& sensor, const Eigen::Isometry3d& to, double seconds,
                 bool gripped, const GripRef& grip, Soak& s) {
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
      if (auto f = fault(w, sensor, gripped, grip); !f.empty()) return f;
      if (gripped && w.held_object() != nullptr) {
        const ToolInJaws t = tool_in_jaws(w, grip);
        s.max_drift_m = std::max(s.max_drift_m, t.drift_m);
        s.max_beyond_pad_m = std::max(s.max_beyond_pad_m, t.beyond_pad_m);
      }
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
  GripRef grip = grip_ref(w);
  const double total = soak_seconds();
  while (w.time_s() < total) {
    const double r = rng.uniform(0.0, 1.0);
    Eigen::Isometry3d to = start;
    if (r < 0.85) {
      // A drag: anywhere above the table's middle, turned about the vertical. A third of them press
      // the tool onto the table and scrape it along: the hand goes 0.5 to 2.5 cm below the height
      // where the tool touches, i.e. 5 to 25 N at the impedance's 1000 N/m (the scraping task presses
      // 0.8 cm, tasks/scrape_demo.hpp); the 15 N grip holds 2 x 15 N x friction 1.0 = 30 N along the
      // pads. The first version sent the hand 5 to 25 cm below the start instead: for the spatula,
      // whose blade reaches 19 cm below the grasp centre, up to 13 cm into the table, 120 N (the
      // impedance's cap) on a bent blade gripped with 15 N, which twisted it out of the grasp plane,
      // forced the jaws 9 cm open and pushed it through pad 0's foam (the fault at t = 116 s).
      const bool press = rng.uniform(0.0, 1.0) < 0.33;
      const double touch = touching_hand_z(w);
      to.translation() = Eigen::Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2),
                                         press ? touch - rng.uniform(0.005, 0.025)
                                               : std::max(start.translation().z() + rng.uniform(-0.05, 0.15), touch + 0.01));
      to.translation().z() = std::max(to.translation().z(), table + 0.06);  // the palm stays off the table
      to.linear() = Eigen::AngleAxisd(rng.uniform(-0.8, 0.8), Eigen::Vector3d::UnitZ()) * start.rotation();
      const std::string f = drag(w, sensor, to, rng.uniform(0.5, 3.0), gripped, grip, s);
      ASSERT_EQ(f, "") << scene_name << " at t = " << w.time_s() << " s, drag " << s.drags + s.presses << (press ? " (press)" : "");
      ++(press ? s.presses : s.drags);
    } else {
      // A re-grasp: open, let the tool fall onto the table and rest, then grip it again at a new
      // in-hand pose near the scene's (placed between the pads as the grasp experiments do).
      w.gripper().open(0.11);
      gripped = false;
      ASSERT_EQ(drag(w, sensor, w.gripper().target(), 1.5, gripped, grip, s), "") << scene_name << " at t = " << w.time_s() << " s, drop";
      // Back up to the start pose first: grip_in_hand places the tool between the pads at once, and
      // with the hand low after a press the spatula's blade would be put into the table (the first
      // full run failed so at t = 259 s: "11.6 cm into the table").
      ASSERT_EQ(drag(w, sensor, start, 1.0, gripped, grip, s), "") << scene_name << " at t = " << w.time_s() << " s, lift";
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
      grip = grip_ref(w);
      ASSERT_EQ(drag(w, sensor, w.gripper().target(), 0.5, gripped, grip, s), "") << scene_name << " at t = " << w.time_s() << " s, grip";
    }
  }
  s.frames = sensor.frame_count();
  std::printf("soak %s: %.0f s simulated, %lld drags, %lld presses, %lld re-grasps (%lld at the scene's pose), "
              "%lld checks, %lld tactile frames, no fault; gripped tool: at most %.2f cm from its grip pose, "
              "at most %.2f cm beyond a pad surface\n",
              scene_name.c_str(), w.time_s(), s.drags, s.presses, s.regrasps, s.regrasp_rejected, s.checks, s.frames,
              s.max_drift_m * 100, s.max_beyond_pad_m * 100);
  EXPECT_GE(w.time_s(), total);
  EXPECT_GT(s.drags + s.presses, 0);
  EXPECT_NEAR(static_cast<double>(s.frames), w.time_s() * spec.sensor_rate_hz, 2.0);  // the sensor never stalled
}

// The tool checks can fail: a tool that really leaves the jaws, or is pushed through a pad, is
// reported; one that is held, also with both jaws shifted together off the hand plane, is not.
void shift(world::SimBody& b, const Eigen::Vector3d& d) {
  btTransform t = b.body->getWorldTransform();
  t.setOrigin(t.getOrigin() + btVector3(d.x(), d.y(), d.z()));
  b.body->setWorldTransform(t);
}

TEST(SoakFaults, ToolThatFallsOutOfTheJawsIsDetected) {
  const scene::SceneSpec spec = scene::load_scene("scrape");
  world::World w(spec, 12);
  sensors::TactileSensor sensor(w, spec.tactile);
  const GripRef grip = grip_ref(w);
  Soak s;
  // Held still for a second: no fault.
  ASSERT_EQ(drag(w, sensor, w.gripper().target(), 1.0, true, grip, s), "");
  // The jaws open while the tool still counts as gripped: it falls out and the check must say so
  // (within 0.1 s of free fall it has dropped 5 cm).
  w.gripper().open(0.11);
  const double t0 = w.time_s();
  const std::string f = drag(w, sensor, w.gripper().target(), 1.0, true, grip, s);
  EXPECT_NE(f.find("spatula: left the jaws"), std::string::npos) << f;
  EXPECT_LT(w.time_s() - t0, 0.3) << f;
}

TEST(SoakFaults, ToolPushedThroughAPadIsDetectedJawsShiftedTogetherAreNot) {
  const scene::SceneSpec spec = scene::load_scene("scrape");
  world::World w(spec, 12);
  sensors::TactileSensor sensor(w, spec.tactile);
  const GripRef grip = grip_ref(w);
  world::Gripper& g = w.gripper();
  const Eigen::Vector3d closing = g.hand_pose().linear().col(2);
  ASSERT_EQ(fault(w, sensor, true, grip), "");
  // Tool and both jaws 1.2 cm along the closing axis from the palm-fixed hand plane: still held
  // between the pads (the check before this one reported it as outside the jaws).
  for (world::SimBody* b : {w.held_object(), &g.jaw(0), &g.jaw(1)}) shift(*b, 0.012 * closing);
  EXPECT_EQ(fault(w, sensor, true, grip), "");
  for (world::SimBody* b : {w.held_object(), &g.jaw(0), &g.jaw(1)}) shift(*b, -0.012 * closing);
  // The tool alone 1.2 cm towards pad 0: its frame is 0.7 cm past the 0.5 cm of foam, in the backing.
  shift(*w.held_object(), -0.012 * closing);
  const std::string f = fault(w, sensor, true, grip);
  EXPECT_NE(f.find("spatula: pushed through a pad"), std::string::npos) << f;
  // 4 mm is within the foam.
  shift(*w.held_object(), 0.008 * closing);
  EXPECT_EQ(fault(w, sensor, true, grip), "");
}

TEST(Soak, GraspSceneRandomDragsAndRegrasps) { soak("grasp", 11); }
TEST(Soak, ScrapeSceneRandomDragsAndRegrasps) { soak("scrape", 12); }

}  // namespace
}  // namespace tactus
