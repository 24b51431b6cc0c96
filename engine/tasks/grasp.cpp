#include "engine/tasks/grasp.hpp"

#include <btBulletDynamicsCommon.h>

#include "engine/robot/scene_robot.hpp"

namespace tactus::tasks {

int contact_points_between(world::World& world, const world::SimBody& a, const world::SimBody& b) {
  btDispatcher* dispatcher = world.dynamics().getDispatcher();
  int count = 0;
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const bool match = (m->getBody0() == a.body.get() && m->getBody1() == b.body.get()) ||
                       (m->getBody0() == b.body.get() && m->getBody1() == a.body.get());
    if (!match) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      if (m->getContactPoint(k).getDistance() <= 0.0) ++count;
    }
  }
  return count;
}

int pad_contact_points(world::World& world, const world::SimBody& object) {
  return contact_points_between(world, object, world.gripper().jaw(0)) +
         contact_points_between(world, object, world.gripper().jaw(1));
}

GraspOutcome grasp_outcome(world::World& world, const world::SimBody& object) {
  GraspOutcome outcome;
  outcome.true_pose = world.in_hand_pose(object);
  outcome.opening_m = world.gripper().opening_m();
  outcome.grip_force_n = world.gripper().grip_force_n();
  outcome.contact_count = pad_contact_points(world, object);
  return outcome;
}

scene::SceneSpec grasp_scene(const scene::SceneSpec& base, const GraspRequest& request) {
  scene::SceneSpec spec = base;
  spec.objects.clear();
  scene::ObjectPlacement placement;
  placement.model = request.object;
  placement.in_hand = request.pose;
  spec.objects.push_back(placement);
  spec.gripper.grip_force_n = request.grip_force_n;
  return spec;
}

GraspSession perform_grasp(const GraspRequest& request, std::uint64_t seed) {
  return perform_grasp(scene::load_scene("grasp"), request, seed);
}

GraspSession perform_grasp(const scene::SceneSpec& base, const GraspRequest& request, std::uint64_t seed) {
  const scene::SceneSpec spec = grasp_scene(base, request);
  world::WorldOptions options;
  options.preload_settle_s = request.settle_s;
  GraspSession session;
  session.world = std::make_unique<world::World>(spec, seed, options);
  world::World& world = *session.world;
  session.arm = robot::attach_scene_robot(world);
  session.sensor = std::make_unique<sensors::TactileSensor>(world, spec.tactile);
  // One full frame period, so the frame is a real column scan of the settled grasp.
  const long long frames = session.sensor->frame_count();
  while (session.sensor->frame_count() == frames) world.step();
  session.frame = session.sensor->latest();
  session.outcome = grasp_outcome(world, *world.held_object());
  return session;
}

}  // namespace tactus::tasks
