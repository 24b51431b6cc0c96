// The 7-DoF arm in the studio: the session attaches it whenever it builds a world of a scene with
// [robot] (synchronously, on reset, on a background load), and a drag played from an input script
// through the studio's frame loop moves the hand after the target by the arm's impedance, turning
// its joints and keeping every one inside its limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "app/input_script.hpp"
#include "app/studio.hpp"
#include "app/tactile_monitor.hpp"
#include "app/ui.hpp"
#include "tests/app/studio_options.hpp"

namespace tactus::app {
namespace {


void wait_for_load(SimSession& s) {
  for (int i = 0; i < 1000 && s.loading(); ++i) {
    s.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(s.loading());
}

TEST(ArmSession, EveryWorldOfAnArmSceneGetsItsArmAndOthersNone) {
  SimSession s("scrape-arm", 0, {}, [] { return 0.0; });
  ASSERT_NE(s.arm(), nullptr);
  EXPECT_EQ(s.arm()->model().dof(), 7);
  // The arm carries the gripper: its flange holds the hand where the scene put it.
  EXPECT_LT((s.world().gripper().hand_pose().translation() - Eigen::Vector3d(0.0, 0.0, 1.0)).norm(), 0.01);
  // The arm took the gripper's impedance over: the drag's press limit and the gripper panel's
  // spring read the arm's.
  EXPECT_DOUBLE_EQ(s.world().gripper().impedance().stiffness_n_per_m, 0.0);
  EXPECT_DOUBLE_EQ(s.hand_impedance().stiffness_n_per_m, 600.0);  // the scene's [gripper.impedance]
  s.step(200);
  const Eigen::VectorXd q_run = s.arm()->q();

  s.reset();  // a fresh world, and a fresh arm in its starting posture
  ASSERT_NE(s.arm(), nullptr);
  EXPECT_EQ(s.world().steps(), 0);
  s.step(200);
  EXPECT_LT((s.arm()->q() - q_run).cwiseAbs().maxCoeff(), 1e-9) << "the same scene and seed move the arm alike";

  s.request_load("scrape");  // a scene without [robot]: the gripper floats
  wait_for_load(s);
  EXPECT_EQ(s.spec().name, "scrape");
  EXPECT_EQ(s.arm(), nullptr);
  EXPECT_GT(s.hand_impedance().stiffness_n_per_m, 0.0);

  s.request_load("scrape-arm-ramp");  // built on the loader's thread, arm included
  wait_for_load(s);
  EXPECT_EQ(s.spec().name, "scrape-arm-ramp");
  ASSERT_NE(s.arm(), nullptr);
  s.step(100);  // its controller runs in the new world's steps
  EXPECT_GT(s.arm()->torques().cwiseAbs().maxCoeff(), 0.1);
}

std::filesystem::path script(const std::string& name) {
  return std::filesystem::path(TACTUS_TEST_DATA_DIR).parent_path() / "app" / "data" / name;
}

// A studio frame loop at 60 Hz with the mouse played from an input script, as `tactus
// --input-script` plays it.
struct ScriptedRun {
  Eigen::Vector3d hand_start, hand_at_release, desired_at_release;
  Eigen::VectorXd q_start, q_end;
  double worst_limit_margin_rad = 1e9;  // smallest distance of any joint from a limit, any frame
  int frames_dragging = 0;
};

ScriptedRun play(Studio& studio, const std::filesystem::path& script_file) {
  InputScript script = InputScript::load(script_file);
  const render::Viewport viewport = compute_layout(1280, 800).viewport;
  ScriptedRun run;
  run.hand_start = studio.session().world().gripper().hand_pose().translation();
  run.q_start = studio.session().arm()->q();
  PointerState pointer;
  bool was_dragging = false;
  for (int frame = 0; frame < 60 * 10 && !script.finished(); ++frame) {
    ScriptOutput out;
    script.apply(frame / 60.0, pointer, out, [&](const std::string& n) { return studio.anchor_px(n); });
    if (was_dragging && !pointer.left) {  // released this frame: where the hand and target were
      run.hand_at_release = studio.session().world().gripper().hand_pose().translation();
      run.desired_at_release = studio.teach().desired().translation();
    }
    FrameInput in;
    in.pointer = pointer;
    in.viewport = viewport;
    in.wall_dt_s = frame == 0 ? 0.0 : 1.0 / 60.0;
    studio.frame(in);
    was_dragging = studio.teach().dragging();
    run.frames_dragging += was_dragging ? 1 : 0;
    const robot::ArmSim& arm = *studio.session().arm();
    const Eigen::VectorXd q = arm.q();
    for (int i = 0; i < q.size(); ++i) {
      const robot::Joint& j = arm.model().joints[static_cast<std::size_t>(arm.model().movable[static_cast<std::size_t>(i)])];
      run.worst_limit_margin_rad = std::min({run.worst_limit_margin_rad, q[i] - j.lower, j.upper - q[i]});
    }
    if (out.quit) break;
  }
  run.q_end = studio.session().arm()->q();
  return run;
}

TEST(ArmDrag, AScriptedDragMovesTheHandThroughTheArmsImpedanceWithinTheJointLimits) {
  Studio studio(deterministic_options("scrape-arm"));
  const ScriptedRun run = play(studio, script("drag_arm.script"));
  EXPECT_GT(run.frames_dragging, 120) << "the press landed on the gripper and dragged it";
  EXPECT_EQ(studio.teach().stats().drags, 1);

  const Eigen::Vector3d asked = run.desired_at_release - run.hand_start;
  const Eigen::Vector3d moved = run.hand_at_release - run.hand_start;
  EXPECT_GT(asked.norm(), 0.08) << "the mouse asked for a real move";
  // The hand went where the mouse led it: most of the way, in that direction.
  EXPECT_GT(moved.dot(asked.normalized()), 0.8 * asked.norm()) << "moved " << moved.transpose() << ", asked " << asked.transpose();
  EXPECT_LT((run.desired_at_release - run.hand_at_release).norm(), 0.2 * asked.norm());

  // The arm carried it: its joints turned.
  EXPECT_GT((run.q_end - run.q_start).cwiseAbs().maxCoeff(), 0.05) << (run.q_end - run.q_start).transpose();
  EXPECT_GT(run.worst_limit_margin_rad, 0.0) << "every joint stayed inside its limits in every frame";

  // Letting go leaves the hand where it is: the target follows it and the arm holds still.
  const world::Gripper& g = studio.session().world().gripper();
  EXPECT_LT((g.target().translation() - run.hand_at_release).norm(), 0.01);
}

TEST(ArmDrag, TurningTheHandFarPastWhatTheJointsAllowStopsThemInsideTheirLimits) {
  Studio studio(deterministic_options("scrape-arm"));
  const ScriptedRun run = play(studio, script("turn_arm_past_limit.script"));
  // The wrist's last joint was turned up to its limit (the controller's repulsion starts 0.1 rad
  // before it) ...
  const robot::ArmSim& arm = *studio.session().arm();
  const robot::Joint& a7 = arm.model().joints[static_cast<std::size_t>(arm.model().movable[6])];
  EXPECT_LT(std::min(run.q_end[6] - a7.lower, a7.upper - run.q_end[6]), 0.15) << run.q_end.transpose();
  // ... and no joint passed a limit in any frame.
  EXPECT_GT(run.worst_limit_margin_rad, 0.0);
}

TEST(ArmDrag, PressingTheHeldSpatulaOnTheTableThroughTheArmGivesContactAndTactileSignals) {
  // The floating gripper's press script, on the arm: the heat maps' source (the tactile monitor)
  // sees the pads of the gripper the arm carries.
  Studio studio(deterministic_options("scrape-arm"));
  const ScriptedRun run = play(studio, script("press_into_table.script"));
  const TactileTotals& t = studio.monitor().totals();
  EXPECT_GT(t.frames, 200);  // 50 Hz over the 4.5 s run
  EXPECT_GT(t.frames_with_pressure, t.frames / 2) << "the held spatula presses on both pads";
  EXPECT_GT(t.max_surface_contact_n, 5.0) << "the blade was pushed onto the table";
  EXPECT_GT(t.max_pressure_change_kpa, 2.0) << "and the pads felt the push";
  EXPECT_GT(std::min(t.max_pressure_kpa[0], t.max_pressure_kpa[1]), 0.0);
  EXPECT_GT(run.worst_limit_margin_rad, 0.0);
}

TEST(ArmDrag, TheArmHidesTheGripperBehindItFromTheMouse) {
  Studio studio(deterministic_options("scrape-arm"));
  const world::World& w = studio.session().world();
  const robot::ArmSim* arm = studio.session().arm();
  // Seen from behind the arm's base, the upper arm stands between the camera and the hand.
  render::OrbitCamera behind = studio.camera();
  behind.yaw_deg = 90.0;
  behind.pitch_deg = 15.0;
  behind.distance_m = 2.2;
  const render::Viewport vp = compute_layout(1280, 800).viewport;
  const auto px = behind.project(vp, w.gripper().hand_pose().translation());
  ASSERT_TRUE(px.has_value());
  ViewportController& v = studio.viewport();
  ASSERT_TRUE(v.pick_grabbable(behind, vp, *px, w).has_value()) << "without the arm the ray reaches the gripper";
  EXPECT_FALSE(v.pick_grabbable(behind, vp, *px, w, arm).has_value()) << "the arm's link is in front of it";
  // From the studio's own view the gripper is in front, and grabbable.
  const auto front = studio.camera().project(vp, w.gripper().palm().frame_pose().translation());
  ASSERT_TRUE(front.has_value());
  EXPECT_TRUE(v.pick_grabbable(studio.camera(), vp, *front, w, arm).has_value());
}

}  // namespace
}  // namespace tactus::app
