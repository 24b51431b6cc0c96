// The teaching drag, driven without a window: the target moves by the expected amount for a mouse
// delta in each mode, the leash keeps the controller compliant, and dragging the held tool onto
// the table makes real contact and real tactile signals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/studio.hpp"
#include "app/tactile_monitor.hpp"
#include "engine/render/default_view.hpp"
#include "tests/app/studio_options.hpp"

namespace tactus::app {
namespace {


const render::Viewport kViewport{300, 0, 600, 800};

Eigen::Vector2d pixel_of(const render::OrbitCamera& cam, const Eigen::Vector3d& p) {
  const auto px = cam.project(kViewport, p);
  EXPECT_TRUE(px.has_value());
  return px.value_or(Eigen::Vector2d::Zero());
}

class Teach : public ::testing::Test {
 protected:
  Teach() : studio(deterministic_options("scrape")) {
    studio.session().set_running(false);  // the hand stays put while we check the geometry
    cam = studio.camera();
    hand = studio.session().world().gripper().hand_pose();
    grab = hand.translation();
    grab_px = pixel_of(cam, grab);
  }
  Studio studio;
  render::OrbitCamera cam;
  Eigen::Isometry3d hand;
  Eigen::Vector3d grab;
  Eigen::Vector2d grab_px;
};

TEST_F(Teach, ViewPlaneDragMovesTheTargetByTheMouseDeltaAtTheGrabbedDepth) {
  TeachController& t = studio.teach();
  t.settings().max_lead_m = 1.0;  // no leash for this check
  t.begin_drag(cam, kViewport, grab_px, grab, DragMode::kViewPlane);
  EXPECT_TRUE(t.desired().isApprox(hand));  // grabbing alone moves nothing
  const Eigen::Vector2d d(12.0, 30.0);       // right and down, pixels
  t.drag_to(cam, kViewport, grab_px + d, DragMode::kViewPlane);
  const double depth = (grab - cam.eye()).dot(cam.forward());
  const double mpp = cam.metres_per_pixel(kViewport, depth);
  const Eigen::Vector3d expected = mpp * (d.x() * cam.right() - d.y() * cam.up());
  const Eigen::Vector3d moved = t.desired().translation() - hand.translation();
  EXPECT_LT((moved - expected).norm(), 1e-9) << "moved " << moved.transpose() << " expected " << expected.transpose();
  EXPECT_NEAR(moved.dot(cam.forward()), 0.0, 1e-9);  // stays in the plane facing the camera
  EXPECT_TRUE(t.desired().linear().isApprox(hand.linear()));
  // The impedance target is what the mouse asks for.
  const Eigen::Isometry3d target = studio.session().world().gripper().target();
  EXPECT_LT((target.translation() - t.desired().translation()).norm(), 1e-12);
  // The grabbed point stays under the mouse.
  EXPECT_LT((pixel_of(cam, t.grab_point()) - (grab_px + d)).norm(), 1e-6);
}

TEST_F(Teach, ShiftDragMovesAlongTheViewAxis) {
  TeachController& t = studio.teach();
  t.settings().max_lead_m = 1.0;
  t.begin_drag(cam, kViewport, grab_px, grab, DragMode::kViewAxis);
  t.drag_to(cam, kViewport, grab_px + Eigen::Vector2d(5.0, -40.0), DragMode::kViewAxis);  // mouse up: away
  const double depth = (grab - cam.eye()).dot(cam.forward());
  const Eigen::Vector3d expected = 40.0 * cam.metres_per_pixel(kViewport, depth) * cam.forward();
  EXPECT_LT((t.desired().translation() - hand.translation() - expected).norm(), 1e-9);
}

TEST_F(Teach, CtrlDragTurnsAboutTheVertical) {
  TeachController& t = studio.teach();
  t.begin_drag(cam, kViewport, grab_px, grab, DragMode::kYaw);
  t.drag_to(cam, kViewport, grab_px + Eigen::Vector2d(100.0, 17.0), DragMode::kYaw);
  const double angle = 100.0 * t.settings().yaw_deg_per_px * std::numbers::pi / 180.0;
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) * hand.linear();
  EXPECT_TRUE(t.desired().linear().isApprox(expected, 1e-12));
  EXPECT_LT((t.desired().translation() - hand.translation()).norm(), 1e-12);
}

TEST_F(Teach, ChangingTheModifierMidDragDoesNotJump) {
  TeachController& t = studio.teach();
  t.settings().max_lead_m = 1.0;
  t.begin_drag(cam, kViewport, grab_px, grab, DragMode::kViewPlane);
  const Eigen::Vector2d p1 = grab_px + Eigen::Vector2d(0, 25);
  t.drag_to(cam, kViewport, p1, DragMode::kViewPlane);
  const Eigen::Isometry3d before = t.desired();
  t.drag_to(cam, kViewport, p1, DragMode::kViewAxis);  // Shift pressed, mouse still
  EXPECT_TRUE(t.desired().isApprox(before));
  EXPECT_EQ(t.mode(), DragMode::kViewAxis);
  t.drag_to(cam, kViewport, p1 + Eigen::Vector2d(0, -10), DragMode::kViewAxis);
  EXPECT_GT((t.desired().translation() - before.translation()).dot(cam.forward()), 0.0);
}

TEST_F(Teach, TheLeashBoundsHowFarTheTargetLeadsTheHand) {
  TeachController& t = studio.teach();
  t.settings().max_lead_m = 0.03;
  t.begin_drag(cam, kViewport, grab_px, grab, DragMode::kViewPlane);
  t.drag_to(cam, kViewport, grab_px + Eigen::Vector2d(0, 300), DragMode::kViewPlane);  // far down
  const world::Gripper& g = studio.session().world().gripper();
  const Eigen::Vector3d lead = g.target().translation() - g.hand_pose().translation();
  const Eigen::Vector3d wanted = t.desired().translation() - g.hand_pose().translation();
  EXPECT_GT(wanted.norm(), 0.2);
  EXPECT_NEAR(lead.norm(), 0.03, 1e-12);
  EXPECT_GT(lead.normalized().dot(wanted.normalized()), 1.0 - 1e-12);  // same direction
}

TEST_F(Teach, EscapeReturnsTheTargetToWhereTheDragStarted) {
  TeachController& t = studio.teach();
  t.begin_drag(cam, kViewport, grab_px, grab, DragMode::kViewPlane);
  t.drag_to(cam, kViewport, grab_px + Eigen::Vector2d(30, 0), DragMode::kViewPlane);
  studio.apply(intent::CancelDrag{});  // Esc
  EXPECT_FALSE(t.dragging());
  EXPECT_LT((studio.session().world().gripper().target().translation() - hand.translation()).norm(), 1e-12);
}

// Frames of the real studio loop with a synthetic mouse.
void frames(Studio& s, PointerState p, int n) {
  for (int i = 0; i < n; ++i) {
    FrameInput in;
    in.pointer = p;
    in.viewport = kViewport;
    in.wall_dt_s = 1.0 / 60.0;
    s.frame(in);
  }
}

TEST(TeachInSimulation, DraggingTheHeldToolOntoTheTableMakesContactAndTactileSignals) {
  Studio s(deterministic_options("scrape"));
  frames(s, {}, 15);  // settle a quarter second
  const auto* f0 = s.monitor().latest();
  ASSERT_NE(f0, nullptr);
  const double p_before = f0->pressure.pressure_kpa.maxCoeff();
  EXPECT_DOUBLE_EQ(s.monitor().latest_surface_contact_n(), 0.0);
  const double z0 = s.session().world().gripper().hand_pose().translation().z();

  // Press on the palm and drag straight down the screen.
  PointerState p;
  p.position_px = pixel_of(s.camera(), s.session().world().gripper().palm().frame_pose().translation());
  frames(s, p, 1);
  ASSERT_NE(s.viewport().hovered(), nullptr);
  p.left = true;
  frames(s, p, 1);
  ASSERT_TRUE(s.teach().dragging());
  ASSERT_EQ(s.viewport().gesture(), Gesture::kDrag);
  for (int i = 0; i < 90; ++i) {
    p.position_px.y() += 2.5;
    frames(s, p, 1);
  }
  frames(s, p, 60);  // hold it pressed for a second

  const world::World& w = s.session().world();
  const double z1 = w.gripper().hand_pose().translation().z();
  EXPECT_LT(z1, z0 - 0.05) << "the hand came down";
  const double contact = surface_contact_force_n(w);
  EXPECT_GT(contact, 5.0) << "the tool presses on the table";
  // Compliance: the press is bounded by stiffness x leash (plus damping transients).
  const double limit = s.teach().settings().max_lead_m * w.gripper().impedance().stiffness_n_per_m;
  EXPECT_LT(contact, 1.5 * limit);
  const auto* f1 = s.monitor().latest();
  ASSERT_NE(f1, nullptr);
  EXPECT_GT(f1->pressure.pressure_kpa.maxCoeff(), p_before + 2.0) << "the pads feel the tool pushed into them";
  EXPECT_GT(s.monitor().totals().max_surface_contact_n, 5.0);

  // Let go: the hand is not pulled anywhere, the target is where the hand is.
  p.left = false;
  frames(s, p, 1);
  EXPECT_FALSE(s.teach().dragging());
  const world::Gripper& g = w.gripper();
  EXPECT_LT((g.target().translation() - g.hand_pose().translation()).norm(), 0.005);
}

TEST(TeachInSimulation, OpenJawsDropTheToolAndClosingGraspsAToolPlacedBetweenThem) {
  Studio s(deterministic_options("grasp"));
  world::World& w = s.session().world();
  world::SimBody* tool = w.held_object();
  ASSERT_NE(tool, nullptr);
  const double table = w.spec().table.height_m;

  s.apply(intent::OpenJaws{0.08});
  s.session().step(1000);
  EXPECT_GT(w.gripper().opening_m(), 0.07);
  const double lying_z = tool->frame_pose().translation().z();
  EXPECT_LT(lying_z, table + 0.03) << "the screwdriver fell onto the table";

  // Lower the hand around the handle, with a camera looking level so the drag is vertical.
  render::OrbitCamera level = s.camera();
  level.pitch_deg = 0.0;
  level.yaw_deg = 0.0;
  TeachController& t = s.teach();
  const Eigen::Vector3d hand = w.gripper().hand_pose().translation();
  const Eigen::Vector3d handle = tool->frame_pose() * Eigen::Vector3d(-0.05, 0, 0);
  const Eigen::Vector2d px = level.project(kViewport, hand).value();
  t.begin_drag(level, kViewport, px, hand, DragMode::kViewPlane);
  const double depth = (hand - level.eye()).dot(level.forward());
  const double drop_m = hand.z() - (handle.z() + 0.06);  // handle 6 cm from the grasp centre, towards the tips
  const double px_down = drop_m / level.metres_per_pixel(kViewport, depth);
  t.drag_to(level, kViewport, px + Eigen::Vector2d(0, px_down), DragMode::kViewPlane);
  s.session().step(2000);
  t.end_drag();
  EXPECT_NEAR(w.gripper().hand_pose().translation().z(), handle.z() + 0.06, 0.01);

  s.apply(intent::SetGripForce{15.0});
  s.apply(intent::CloseJaws{});
  s.session().step(700);
  EXPECT_LT(w.gripper().opening_m(), 0.04) << "closed on the 3.2 cm handle";

  // Lift by 15 cm: the tool comes along.
  const Eigen::Vector3d low = w.gripper().hand_pose().translation();
  t.begin_drag(level, kViewport, level.project(kViewport, low).value(), low, DragMode::kViewPlane);
  const double up_px = 0.15 / level.metres_per_pixel(kViewport, (low - level.eye()).dot(level.forward()));
  t.drag_to(level, kViewport, level.project(kViewport, low).value() - Eigen::Vector2d(0, up_px), DragMode::kViewPlane);
  s.session().step(2500);
  t.end_drag();
  EXPECT_GT(tool->frame_pose().translation().z(), lying_z + 0.10) << "the grasped tool was lifted";
  s.session().sensor().read_now();
  EXPECT_GT(s.session().sensor().latest().pressure.pressure_kpa.maxCoeff(), 1.8) << "and the pads feel it";
}

}  // namespace
}  // namespace tactus::app
