// The pads as an elastic foundation (scene option pad_contact = "foundation"): a squeezed block
// sinks by grip force / (k_A x pressed area), what the pads carry is the grip, and round parts,
// which the foundation leaves to Bullet's own contacts, are still held.
#include <gtest/gtest.h>

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "engine/gripper/foam_contact.hpp"
#include "engine/scene/scene_spec.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/world/world.hpp"

namespace tactus {
namespace {

// The scrape scene with the foundation.
scene::SceneSpec foundation_scrape() {
  scene::SceneSpec s = scene::load_scene("scrape");
  s.physics.pad_contact = scene::PhysicsSpec::PadContact::kFoundation;
  return s;
}

Eigen::Isometry3d held_pose(const world::World& w) { return w.gripper().hand_pose().inverse() * w.held_object()->frame_pose(); }

// The scrape scene with gravity off and a flat block of `x` by `y` cm (1 cm thick) held at the
// pads' centre: the grip's squeeze alone presses it into both foams.
scene::SceneSpec squeezed_block(double x_cm, double y_cm) {
  scene::SceneSpec s = foundation_scrape();
  s.physics.gravity_mps2 = 0.0;
  scene::ObjectPart block;
  block.shape = scene::PartShape::kBox;
  block.half_extents_m = {0.005 * x_cm, 0.005 * y_cm, 0.005};
  block.mass_kg = 0.05;
  scene::ObjectPlacement held;
  held.model.name = "block";
  held.model.parts = {block};
  held.in_hand = scene::InHandPose{0.0, 0.0, 0.0};
  s.objects = {held};
  return s;
}

// Each pad's foam depth from the jaws' travel: the block is 1 cm thick.
double foam_depth_m(const world::World& w) { return 0.5 * (0.01 - w.gripper().opening_m()); }

TEST(FoamContact, ASqueezedBlockSinksByGripOverStiffnessTimesArea) {
  const world::FoamFoundation foam;
  for (const auto& [x_cm, y_cm] : {std::pair{8.0, 6.0}, std::pair{4.0, 6.0}}) {
    world::World w(squeezed_block(x_cm, y_cm), 0);
    w.step_seconds(1.0);
    const double area_m2 = 1e-4 * x_cm * y_cm;
    const double expected_m = w.gripper().grip_force_n() / (foam.stiffness_n_per_m3 * area_m2);
    EXPECT_NEAR(foam_depth_m(w), expected_m, 0.02 * expected_m) << x_cm << " x " << y_cm << " cm";
  }
}

TEST(FoamContact, EachPadCarriesTheGripForce) {
  const auto spec = squeezed_block(8.0, 6.0);
  world::World w(spec, 0);
  sensors::TactileSensor sensor(w, spec.tactile);
  w.step_seconds(1.0);
  const sensors::TactileFrame frame = sensor.read_now();
  for (int pad = 0; pad < 2; ++pad) EXPECT_NEAR(frame.normal_force_n[pad], w.gripper().grip_force_n(), 0.15) << pad;
}

TEST(FoamContact, ATurnedBlockPressesWithTheSameArea) {
  // The foundation's samples are fixed on the block's face: turning it in the pad plane keeps
  // the pressed area, so the depth stays what the straight block gives.
  auto spec = squeezed_block(8.0, 6.0);
  world::World straight(spec, 0);
  spec.objects[0].in_hand->angle_deg = 30.0;
  world::World turned(spec, 0);
  straight.step_seconds(1.0);
  turned.step_seconds(1.0);
  EXPECT_NEAR(foam_depth_m(turned), foam_depth_m(straight), 0.01 * foam_depth_m(straight));
}

TEST(FoamContact, TheHeldSpatulaMovesLessThanATenthOfAMillimetrePerMinute) {
  world::World w(foundation_scrape(), 0);
  w.step_seconds(1.0);
  const Eigen::Isometry3d before = held_pose(w);
  w.step_seconds(60.0);
  const Eigen::Isometry3d after = held_pose(w);
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-4);
  EXPECT_LT(rad_to_deg(Eigen::AngleAxisd(before.linear().transpose() * after.linear()).angle()), 0.5);
}

TEST(FoamContact, TheDefaultModelKeepsBulletsPointsOnTheSpatula) {
  // Scenes without the option step exactly as before: eight box-box points, none of the foundation's.
  world::World points(scene::load_scene("scrape"), 0);
  world::World foundation(foundation_scrape(), 0);
  const auto pad_points = [](world::World& w) {
    int n = 0;
    btDispatcher& d = *w.dynamics().getDispatcher();
    for (int m = 0; m < d.getNumManifolds(); ++m) {
      const btPersistentManifold& man = *d.getManifoldByIndexInternal(m);
      if (man.getBody0() == w.gripper().jaw(0).body.get() || man.getBody1() == w.gripper().jaw(0).body.get()) n += man.getNumContacts();
    }
    return n;
  };
  EXPECT_EQ(pad_points(points), 8);
  EXPECT_EQ(pad_points(foundation), 4);
}

TEST(FoamContact, RoundPartsKeepBulletsContactsAndAreHeld) {
  // The screwdriver (cylinders and a cone) in a foundation scene: Bullet's own points hold it.
  scene::SceneSpec s = foundation_scrape();
  s.objects[0].model = scene::load_object("screwdriver");
  s.objects[0].in_hand = scene::InHandPose{-100.0 * s.objects[0].model.grasp.grip_point_m.x(), 0.0, 0.0};
  world::World w(s, 0);
  w.step_seconds(1.0);
  const Eigen::Isometry3d before = held_pose(w);
  w.step_seconds(5.0);
  const Eigen::Isometry3d after = held_pose(w);
  EXPECT_LT((after.translation() - before.translation()).norm(), 1e-4);
  EXPECT_GT(w.gripper().opening_m(), 0.0);
}

}  // namespace
}  // namespace tactus
