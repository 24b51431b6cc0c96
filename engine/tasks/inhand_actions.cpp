#include "engine/tasks/inhand_actions.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <thread>

#include "algorithms/common/angles.hpp"
#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"
#include "engine/io/recording.hpp"
#include "engine/sensors/tactile_sensor.hpp"
#include "engine/tasks/demonstration.hpp"
#include "engine/tasks/grasp.hpp"
#include "engine/world/world.hpp"

namespace tactus::tasks {

namespace {

constexpr const char* kPusherName = "pusher";
constexpr int kMaxAttempts = 20;

// Lets the pusher touch the held tool only. Other pairs keep Bullet's default group/mask test.
struct PusherFilter : btOverlapFilterCallback {
  const btCollisionObject* tool = nullptr;

  static bool is_pusher(const btCollisionObject* o) {
    const auto* b = static_cast<const world::SimBody*>(o->getUserPointer());
    return b != nullptr && b->name == kPusherName && o->isKinematicObject();
  }

  bool needBroadphaseCollision(btBroadphaseProxy* p0, btBroadphaseProxy* p1) const override {
    const bool collides = (p0->m_collisionFilterGroup & p1->m_collisionFilterMask) != 0 &&
                          (p1->m_collisionFilterGroup & p0->m_collisionFilterMask) != 0;
    if (!collides) return false;
    const auto* a = static_cast<const btCollisionObject*>(p0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(p1->m_clientObject);
    if (is_pusher(a)) return b == tool;
    if (is_pusher(b)) return a == tool;
    return true;
  }
};

// Extent of the parts along the object's x axis (the tool's two ends).
std::pair<double, double> axis_extent_m(const std::vector<scene::ObjectPart>& parts) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto take = [&](const Eigen::Vector3d& p) {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  };
  for (const auto& part : parts) {
    const Eigen::Isometry3d& T = part.pose;
    switch (part.shape) {
      case scene::PartShape::kBox:
        for (int k = 0; k < 8; ++k) {
          const Eigen::Vector3d s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
          take(T * s.cwiseProduct(part.half_extents_m));
        }
        break;
      case scene::PartShape::kHull:
        for (const auto& p : part.hull_points_m) take(T * p);
        break;
      case scene::PartShape::kSphere:
        take(T.translation() - Eigen::Vector3d(part.radius_m, 0, 0));
        take(T.translation() + Eigen::Vector3d(part.radius_m, 0, 0));
        break;
      case scene::PartShape::kCylinder:
      case scene::PartShape::kCapsule: {
        // Along the part's x axis; the rim (cylinder) or cap (capsule) adds at most the radius.
        const Eigen::Vector3d axis = T.linear().col(0);
        const double r = part.radius_m;
        const double rim = part.shape == scene::PartShape::kCapsule ? r : r * std::sqrt(std::max(0.0, 1.0 - axis.x() * axis.x()));
        for (double e : {-0.5 * part.length_m, 0.5 * part.length_m}) {
          const Eigen::Vector3d c = T.translation() + e * axis;
          take(c - Eigen::Vector3d(rim, 0, 0));
          take(c + Eigen::Vector3d(rim, 0, 0));
        }
        break;
      }
    }
  }
  return {lo, hi};
}

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

Eigen::Isometry3d in_hand_plane(const Eigen::Vector2d& p, double yaw_rad) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  r.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return r;
}

Eigen::Vector2d grip_point_in_hand(const scene::InHandPose& pose, const Eigen::Vector2d& grip_point_m) {
  return Eigen::Vector2d(0.01 * pose.x_cm, 0.01 * pose.y_cm) + rotate(grip_point_m, deg_to_rad(pose.angle_deg));
}

// The world of one action: the pair filter must outlive the world that points to it.
struct ActionWorld {
  PusherFilter filter;
  std::unique_ptr<world::World> world;
  std::unique_ptr<sensors::TactileSensor> sensor;
  ~ActionWorld() {
    sensor.reset();
    world.reset();
  }
};

}  // namespace

std::string action_name(InHandAction a) { return a == InHandAction::kPush ? "push" : "pull"; }

InHandAction action_from_name(const std::string& name) {
  if (name == "push") return InHandAction::kPush;
  if (name == "pull") return InHandAction::kPull;
  throw InputError("unknown in-hand action '" + name + "'; choose push or pull");
}

std::string action_file_name(InHandAction action, int k) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s_%02d.jsonl", action_name(action).c_str(), k);
  return buf;
}

ActionParams draw_action(InHandAction action, const scene::ObjectModel& object, const ActionProtocol& p, Rng& rng) {
  ActionParams a;
  a.action = action;
  const double angle_deg = rng.uniform(p.angle_min_deg, p.angle_max_deg);
  const double lateral_m = 0.01 * rng.uniform(-p.lateral_cm, p.lateral_cm);
  const double along_m = 0.01 * rng.uniform(p.start_min_cm, p.start_max_cm);
  const double jitter_deg = rng.uniform(-p.direction_jitter_deg, p.direction_jitter_deg);
  a.distance_m = 0.01 * rng.uniform(p.distance_min_cm, p.distance_max_cm);
  a.speed_mps = 0.01 * rng.uniform(p.speed_min_cm_s, p.speed_max_cm_s);
  const double ang = deg_to_rad(angle_deg);
  const Eigen::Vector2d u(std::cos(ang), std::sin(ang)), n(-std::sin(ang), std::cos(ang));
  const double side = action == InHandAction::kPush ? -1.0 : 1.0;
  const Eigen::Vector2d grip = side * along_m * u + lateral_m * n;
  const Eigen::Vector2d origin = grip - rotate(object.grasp.grip_point_m, ang);
  a.start_pose = {100.0 * origin.x(), 100.0 * origin.y(), angle_deg};
  a.push_direction_deg = rad_to_deg(wrap_angle(ang + (action == InHandAction::kPush ? 0.0 : kPi) + deg_to_rad(jitter_deg)));
  return a;
}

ActionSummary record_inhand_action(const scene::SceneSpec& base, const scene::ObjectModel& object,
                                   const ActionParams& params, const ActionProtocol& protocol, std::uint64_t seed,
                                   const std::filesystem::path& path) {
  if (params.speed_mps <= 0 || params.distance_m <= 0) throw InputError("in-hand action: speed and distance must be positive");
  scene::SceneSpec spec = base;
  spec.objects.clear();
  scene::ObjectPlacement placement;
  placement.model = object;
  placement.in_hand = params.start_pose;
  spec.objects.push_back(placement);
  spec.gripper.grip_force_n = protocol.grip_force_n;
  world::WorldOptions options;
  options.preload_settle_s = protocol.settle_s;

  ActionWorld aw;
  aw.world = std::make_unique<world::World>(spec, seed, options);  // grips (InputError if the pose does not fit)
  world::World& world = *aw.world;
  world::SimBody& tool = *world.held_object();
  aw.filter.tool = tool.body.get();
  world.dynamics().getPairCache()->setOverlapFilterCallback(&aw.filter);
  world.gripper().set_impedance(protocol.hold_impedance);

  // The tool may settle a little away from where it was put (gravity pulls it towards the
  // fingertips); a pose that moved far is rejected (the protocol's ranges would not hold), a small
  // move is followed: the pusher aims at where the tool is.
  const scene::InHandPose settled = world.in_hand_pose(tool);
  const double moved_cm = std::hypot(settled.x_cm - params.start_pose.x_cm, settled.y_cm - params.start_pose.y_cm);
  const double turned_deg = std::abs(rad_to_deg(angle_diff(deg_to_rad(settled.angle_deg), deg_to_rad(params.start_pose.angle_deg))));
  if (moved_cm > protocol.max_settle_move_cm || turned_deg > protocol.max_settle_turn_deg) {
    throw InputError("in-hand action: the " + object.name + " settled " + io::format_number(moved_cm) + " cm and " +
                     io::format_number(turned_deg) + " degrees away from its start pose");
  }
  // Where the pusher meets the tool: the centre of the handle's end (push) or of the far end (pull).
  const auto [x_lo, x_hi] = axis_extent_m(object.parts);
  const double ang = deg_to_rad(settled.angle_deg);
  const Eigen::Vector2d origin(0.01 * settled.x_cm, 0.01 * settled.y_cm);
  const Eigen::Vector2d contact =
      origin + rotate(Eigen::Vector2d(params.action == InHandAction::kPush ? x_lo : x_hi, 0.0), ang);
  const double dir = deg_to_rad(params.push_direction_deg);
  const Eigen::Vector2d d(std::cos(dir), std::sin(dir));
  const double half_len = 0.005 * protocol.pusher_length_cm;
  const double gap = 0.01 * protocol.approach_gap_cm;
  const Eigen::Vector2d p0 = contact - (gap + half_len) * d;
  const Eigen::Isometry3d hand0 = world.gripper().hand_pose();
  scene::ObjectPart box;
  box.shape = scene::PartShape::kBox;
  box.half_extents_m = 0.005 * Eigen::Vector3d(protocol.pusher_length_cm, protocol.pusher_width_cm, protocol.pusher_height_cm);
  box.color = Eigen::Vector3f(0.35f, 0.55f, 0.85f);
  world::SimBody& pusher = world.add_kinematic_body(kPusherName, {box}, hand0 * in_hand_plane(p0, dir), protocol.pusher_friction);
  aw.sensor = std::make_unique<sensors::TactileSensor>(world, spec.tactile);
  sensors::TactileSensor& sensor = *aw.sensor;

  const double travel = gap + params.distance_m;
  const double t_start = protocol.hold_before_s;
  const double t_stop = t_start + travel / params.speed_mps;
  const double t_end = t_stop + protocol.hold_after_s;

  io::RecordingHeader header = recording_header(spec, action_name(params.action), "scripted", seed, *sensor.layout());
  header.info["start_x_cm"] = params.start_pose.x_cm;
  header.info["start_y_cm"] = params.start_pose.y_cm;
  header.info["start_angle_deg"] = params.start_pose.angle_deg;
  header.info["push_direction_deg"] = params.push_direction_deg;
  header.info["distance_m"] = params.distance_m;
  header.info["speed_mps"] = params.speed_mps;
  header.info["pusher_start_s"] = t_start;
  header.info["pusher_stop_s"] = t_stop;
  header.info["approach_gap_m"] = gap;
  io::RecordingWriter writer(path, header);

  ActionSummary summary;
  summary.params = params;
  summary.file = path;
  summary.seed = seed;
  Eigen::VectorXd first;
  bool have_first = false;
  const Eigen::Vector2d& gp = object.grasp.grip_point_m;
  sensor.add_listener([&](const sensors::TactileFrame& f) {
    const io::RecordedFrame r = recorded_frame(world, f);
    writer.append(r);
    if (!have_first) {
      first = f.pressure.pressure_kpa;
      summary.first_pose = *r.object_in_hand;
      have_first = true;
    } else {
      summary.max_image_change_kpa =
          std::max(summary.max_image_change_kpa, (f.pressure.pressure_kpa - first).cwiseAbs().maxCoeff());
    }
    summary.last_pose = *r.object_in_hand;
    ++summary.frames;
  });

  while (world.time_s() < t_end - 0.5 * world.dt()) {
    const double t = world.time_s() + world.dt();  // where the pusher is at the end of this step
    const double s = std::clamp((t - t_start) * params.speed_mps, 0.0, travel);
    world.set_kinematic_pose(pusher, hand0 * in_hand_plane(p0 + s * d, dir));
    world.step();
  }
  writer.close();
  summary.duration_s = world.time_s();
  const Eigen::Vector2d g0 = grip_point_in_hand(summary.first_pose, gp);
  const Eigen::Vector2d g1 = grip_point_in_hand(summary.last_pose, gp);
  summary.travel_cm = 100.0 * (g1 - g0).dot(d);
  summary.turn_deg = rad_to_deg(wrap_angle(deg_to_rad(summary.last_pose.angle_deg - summary.first_pose.angle_deg)));
  const int contacts = pad_contact_points(world, tool);
  if (contacts == 0) {
    throw InputError("in-hand action " + action_name(params.action) + ": the " + object.name +
                     " left the grip (no contact with the pads at the end)");
  }
  if (summary.travel_cm < protocol.min_travel_fraction * 100.0 * params.distance_m) {
    throw InputError("in-hand action " + action_name(params.action) + ": the " + object.name + " moved " +
                     io::format_number(summary.travel_cm) + " cm of the pusher's " +
                     io::format_number(100.0 * params.distance_m) + " cm");
  }
  return summary;
}

std::vector<ActionSummary> record_inhand_actions(const scene::SceneSpec& base, const scene::ObjectModel& object,
                                                 const ActionSetOptions& o, std::uint64_t seed,
                                                 const std::filesystem::path& dir,
                                                 const std::function<void(int, int)>& progress) {
  if (o.count < 1) throw InputError("in-hand actions: the count must be at least 1");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw InputError("in-hand actions: cannot create directory '" + dir.string() + "'");
  const int total = 2 * o.count;
  std::vector<ActionSummary> out(static_cast<std::size_t>(total));
  std::vector<std::string> errors(static_cast<std::size_t>(total));
  std::atomic<int> next{0};
  std::mutex progress_mutex;
  int done = 0;
  const Rng master(seed);
  auto worker = [&]() {
    for (int i = next++; i < total; i = next++) {
      const InHandAction kind = i < o.count ? InHandAction::kPush : InHandAction::kPull;
      const int k = i % o.count;
      Rng rng = master.split(static_cast<std::uint64_t>(kind == InHandAction::kPush ? 0 : 1) * 100003ULL +
                             static_cast<std::uint64_t>(k));
      const auto path = dir / action_file_name(kind, k);
      std::string last_error;
      bool ok = false;
      for (int attempt = 0; attempt < kMaxAttempts && !ok; ++attempt) {
        const ActionParams params = draw_action(kind, object, o.protocol, rng);
        const std::uint64_t world_seed = rng.next_u64() >> 1;
        try {
          out[static_cast<std::size_t>(i)] = record_inhand_action(base, object, params, o.protocol, world_seed, path);
          ok = true;
        } catch (const InputError& e) {  // start pose does not fit, or the tool was lost: draw again
          last_error = e.what();
        }
      }
      if (!ok) {
        errors[static_cast<std::size_t>(i)] = action_file_name(kind, k) + ": no successful action in " +
                                              std::to_string(kMaxAttempts) + " draws (last: " + last_error + ")";
        std::filesystem::remove(path, ec);
      }
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, total);
      }
    }
  };
  const int t = std::max(1, std::min(o.threads, total));
  std::vector<std::thread> pool;
  for (int w = 1; w < t; ++w) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError("in-hand actions: " + e);
  }
  return out;
}

}  // namespace tactus::tasks
