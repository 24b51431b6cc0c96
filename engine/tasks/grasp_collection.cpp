#include "engine/tasks/grasp_collection.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "algorithms/common/rng.hpp"
#include "engine/tasks/grasp.hpp"

namespace tactus::tasks {

RandomGrasp random_grasp(const scene::SceneSpec& base, const scene::ObjectModel& object, const GraspCollectionOptions& o,
                         Rng& rng, int index) {
  const double offset_cm = o.offset_cm.value_or(object.grasp.offset_cm);
  const double amin = o.angle_min_deg.value_or(object.grasp.angle_min_deg);
  const double amax = o.angle_max_deg.value_or(object.grasp.angle_max_deg);
  if (amin > amax) throw InputError("grasps: angle range [" + std::to_string(amin) + ", " + std::to_string(amax) + "] is empty");
  std::optional<GraspSession> session;
  std::uint64_t physics_seed = 0;
  GraspRequest req;
  req.object = object;
  req.grip_force_n = o.grip_force_n;
  req.settle_s = o.settle_s;
  std::string last_error;
  for (int attempt = 0; attempt < o.max_attempts && !session; ++attempt) {
    const double angle = rng.uniform(amin, amax);
    const Eigen::Vector2d grip(0.01 * rng.uniform(-offset_cm, offset_cm), 0.01 * rng.uniform(-offset_cm, offset_cm));
    const double a = deg_to_rad(angle);
    const Eigen::Vector2d gp = object.grasp.grip_point_m;
    // Frame origin such that the object's grip point lands at `grip`.
    const Eigen::Vector2d origin = grip - Eigen::Vector2d(std::cos(a) * gp.x() - std::sin(a) * gp.y(),
                                                          std::sin(a) * gp.x() + std::cos(a) * gp.y());
    req.pose = {100.0 * origin.x(), 100.0 * origin.y(), angle};
    try {
      physics_seed = rng.next_u64() >> 1;
      session = perform_grasp(base, req, physics_seed);
    } catch (const InputError& e) {  // this pose does not fit in the hand: draw another
      last_error = e.what();
    }
  }
  if (!session) {
    throw InputError("grasps: no reachable pose for grasp " + std::to_string(index) + " of " + object.name + " in " +
                     std::to_string(o.max_attempts) + " attempts (last: " + last_error + ")");
  }
  return {std::move(*session), req, physics_seed};
}

namespace {

// Steps `world` until the sensor completes its next frame.
void next_frame(GraspSession& s) {
  const long long n = s.sensor->frame_count();
  while (s.sensor->frame_count() == n) s.world->step();
}

io::GraspFrame phase_frame(GraspSession& s, io::FramePhase phase) {
  io::GraspFrame f{s.sensor->latest().t, s.sensor->latest().pressure, std::nullopt, std::nullopt};
  f.phase = phase;
  if (phase != io::FramePhase::kRest) f.true_pose = s.world->in_hand_pose(*s.world->held_object());
  return f;
}

// perform_grasp with the sensor attached from the start: the world is built without its own
// preload, and the preload's steps (close with the object weightless, then settle) run here, one
// sensor frame at a time, so every frame of the closing and the settling is recorded into `rec`.
// Ends as perform_grasp does (one more full frame at rest); the rest frames are the caller's.
GraspSession grasp_recording_phases(const scene::SceneSpec& base, const GraspRequest& request, std::uint64_t seed,
                                    io::GraspRecord& rec) {
  const scene::SceneSpec spec = grasp_scene(base, request);
  world::WorldOptions options;
  const double close_s = options.preload_close_s;
  options.preload_close_s = 0.0;
  options.preload_settle_s = 0.0;
  GraspSession session;
  session.world = std::make_unique<world::World>(spec, seed, options);
  world::World& world = *session.world;
  session.sensor = std::make_unique<sensors::TactileSensor>(world, spec.tactile);
  world::SimBody& obj = *world.held_object();
  // The world's grip already commanded the close and restored gravity after its zero steps.
  const btVector3 gravity = obj.body->getGravity();
  obj.body->setGravity(btVector3(0, 0, 0));
  const auto run = [&](double seconds, io::FramePhase phase) {
    const long long steps = std::llround(seconds / world.dt());
    long long frames = session.sensor->frame_count();
    for (long long k = 0; k < steps; ++k) {
      world.step();
      if (session.sensor->frame_count() != frames) {
        frames = session.sensor->frame_count();
        rec.frames.push_back(phase_frame(session, phase));
      }
    }
  };
  run(close_s, io::FramePhase::kClosing);
  obj.body->setGravity(gravity);
  run(request.settle_s, io::FramePhase::kSettling);
  next_frame(session);
  session.frame = session.sensor->latest();
  session.outcome = grasp_outcome(world, obj);
  return session;
}

// The lift of GraspCollectionOptions::phases: the hand's target rises linearly by lift_mm over
// lift_s, then stays for hold_s; every completed frame is recorded.
void record_lift(GraspSession& s, const GraspCollectionOptions& o, io::GraspRecord& rec) {
  world::World& world = *s.world;
  const Eigen::Isometry3d start = world.spec().gripper.hand_pose();
  const long long ramp = std::max(1LL, std::llround(o.lift_s / world.dt()));
  const long long hold = std::llround(o.hold_s / world.dt());
  long long frames = s.sensor->frame_count();
  for (long long k = 1; k <= ramp + hold; ++k) {
    Eigen::Isometry3d target = start;
    target.translation().z() += 0.001 * o.lift_mm * static_cast<double>(std::min(k, ramp)) / static_cast<double>(ramp);
    world.gripper().set_target(target);
    world.step();
    if (s.sensor->frame_count() != frames) {
      frames = s.sensor->frame_count();
      rec.frames.push_back(phase_frame(s, io::FramePhase::kLift));
    }
  }
}

// The re-grasp of GraspCollectionOptions::regrasp_cm, appended to `rec` as exploratory frames.
void record_regrasp(const scene::SceneSpec& base, GraspRequest req, const scene::InHandPose& settled,
                    double distance_cm, int frames, std::uint64_t seed, io::GraspRecord& rec) {
  const double a = deg_to_rad(req.pose.angle_deg);
  // The hand's motion M in its first hand plane: a pure translation along the intended axis.
  const double mx = distance_cm * std::cos(a), my = distance_cm * std::sin(a);
  // The object kept still while the hand moved: its pose in the new hand plane is M^-1 * settled.
  req.pose = {settled.x_cm - mx, settled.y_cm - my, settled.angle_deg};
  std::optional<GraspSession> again;
  try {
    again = perform_grasp(base, req, seed);
  } catch (const InputError&) {  // the shifted pose does not fit in the hand: no exploration
    rec.info["regrasp_failed"] = 1.0;
    return;
  }
  const scene::InHandPose hand{mx, my, 0.0};
  for (int f = 0; f < frames; ++f) {
    if (f > 0) {
      const long long n = again->sensor->frame_count();
      while (again->sensor->frame_count() == n) again->world->step();
    }
    const auto& frame = f == 0 ? again->frame : again->sensor->latest();
    io::GraspFrame gf{frame.t, frame.pressure, std::nullopt, std::nullopt};
    gf.hand_pose = hand;
    gf.true_pose = again->world->in_hand_pose(*again->world->held_object());
    rec.frames.push_back(std::move(gf));
  }
}

}  // namespace

io::GraspDataset collect_grasps(const scene::SceneSpec& base, const scene::ObjectModel& object,
                                const GraspCollectionOptions& o, std::uint64_t seed,
                                const std::function<void(int, int)>& progress) {
  const double offset_cm = o.offset_cm.value_or(object.grasp.offset_cm);
  const double amin = o.angle_min_deg.value_or(object.grasp.angle_min_deg);
  const double amax = o.angle_max_deg.value_or(object.grasp.angle_max_deg);
  if (amin > amax) throw InputError("grasps: angle range [" + std::to_string(amin) + ", " + std::to_string(amax) + "] is empty");
  const Rng master(seed);
  io::GraspDataset d;
  d.object = object.name;
  d.symmetry_deg = object.symmetry_deg;
  d.grip_force_n = o.grip_force_n;
  d.seed = seed;
  d.source = "simulation";
  d.info["offset_cm"] = offset_cm;
  d.info["angle_min_deg"] = amin;
  d.info["angle_max_deg"] = amax;
  d.info["settle_s"] = o.settle_s;
  if (o.regrasp_cm) d.info["regrasp_cm"] = *o.regrasp_cm;
  if (o.phases) d.info["lift_mm"] = o.lift_mm;
  for (int i = 0; i < o.count; ++i) {
    Rng rng = master.split(static_cast<std::uint64_t>(i));
    RandomGrasp g = random_grasp(base, object, o, rng, i);
    const GraspRequest& req = g.request;
    io::GraspRecord rec;
    rec.index = i;
    if (o.phases) {
      // The same grasp again, from the same request and physics seed, recording every phase.
      // The sensor goes before its world (it unregisters from it).
      g.session.sensor.reset();
      g.session.world.reset();
      g.session = grasp_recording_phases(base, req, g.physics_seed, rec);
    }
    GraspSession& session = g.session;
    rec.frames.push_back({session.frame.t, session.frame.pressure, std::nullopt, std::nullopt});
    for (int f = 1; f < o.frames; ++f) {
      next_frame(session);
      rec.frames.push_back({session.sensor->latest().t, session.sensor->latest().pressure, std::nullopt, std::nullopt});
    }
    rec.true_pose = session.world->in_hand_pose(*session.world->held_object());
    if (o.phases) record_lift(session, o, rec);
    if (o.regrasp_cm) record_regrasp(base, req, *rec.true_pose, *o.regrasp_cm, o.frames, rng.next_u64() >> 1, rec);
    rec.info["opening_m"] = session.outcome.opening_m;
    rec.info["contact_count"] = session.outcome.contact_count;
    rec.info["requested_x_cm"] = req.pose.x_cm;
    rec.info["requested_y_cm"] = req.pose.y_cm;
    rec.info["requested_angle_deg"] = req.pose.angle_deg;
    if (!d.layout) d.layout = session.frame.pressure.layout;
    d.grasps.push_back(std::move(rec));
    if (progress) progress(i + 1, o.count);
  }
  return d;
}

}  // namespace tactus::tasks
