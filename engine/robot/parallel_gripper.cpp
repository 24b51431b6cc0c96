#include "engine/robot/parallel_gripper.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/common/error.hpp"

namespace tactus::robot {

namespace {

constexpr double kTolM = 1e-6;       // positions that must coincide (URDFs are written to 0.1 mm or finer)
constexpr double kTolAxis = 1e-6;    // rotation-matrix entries that must be 0 or +-1
constexpr double kFoamMassKg = 0.02;  // the built-in jaw's foam layer (engine/gripper/gripper.cpp)

[[noreturn]] void fail(const RobotModel& g, const std::string& element, const std::string& what) {
  throw InputError(g.source + ": " + element + ": " + what);
}

std::string link_element(const Link& l) { return "<link name=\"" + l.name + "\">"; }
std::string joint_element(const Joint& j) { return "<joint name=\"" + j.name + "\">"; }

// Lengths derived by adding and subtracting the file's numbers are rounded to the nanometre, so
// that a file written with the built-in gripper's dimensions gives exactly its doubles (and every
// result stays the same bytes).
double to_nm(double v) { return std::round(v * 1e9) / 1e9; }
Eigen::Vector3d to_nm(const Eigen::Vector3d& v) { return {to_nm(v.x()), to_nm(v.y()), to_nm(v.z())}; }

bool axis_aligned(const Eigen::Matrix3d& r) {
  for (int i = 0; i < 3; ++i) {
    int ones = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = std::abs(r(i, k));
      if (std::abs(a - 1.0) < kTolAxis) ++ones;
      else if (a > kTolAxis) return false;
    }
    if (ones != 1) return false;
  }
  return true;
}

struct HandBox {  // a box collision seen from the hand frame
  Eigen::Vector3d center;
  Eigen::Vector3d extent;  // edge lengths along hand x, y, z
};

HandBox box_in_hand(const RobotModel& g, const Link& link, const Geometry& geo, const Eigen::Isometry3d& link_in_hand,
                    const std::string& role) {
  if (geo.type != GeometryType::kBox) {
    fail(g, link_element(link), role + " must be a <box> collision, not a " + geometry_type_name(geo.type));
  }
  const Eigen::Isometry3d box = link_in_hand * geo.origin;
  if (!axis_aligned(box.linear())) {
    fail(g, link_element(link), role + " box must be axis-aligned with the hand frame (edges along the pad columns, "
                                       "the fingers and the closing axis)");
  }
  return {box.translation(), box.linear().cwiseAbs() * geo.box_size_m};
}

struct Jaw {
  const Joint* joint = nullptr;
  int pad_link = -1;
  Eigen::Isometry3d pad_in_hand;
  HandBox foam, backing;
};

Jaw read_jaw(const RobotModel& g, const Joint& j, const std::vector<Eigen::Isometry3d>& poses,
             const Eigen::Isometry3d& to_hand, double side) {
  Jaw jaw;
  jaw.joint = &j;
  const Link& link = g.links[static_cast<std::size_t>(j.child)];
  const Eigen::Vector3d axis = to_hand.linear() * poses[static_cast<std::size_t>(j.child)].linear() * j.axis;
  if ((axis - Eigen::Vector3d(0, 0, side)).norm() > kTolAxis) {
    fail(g, joint_element(j), std::string("a jaw must slide along the hand's ") + (side < 0 ? "-z" : "+z") +
                                  " axis as q grows (q: the pad surface's distance from the grasp centre)");
  }
  if (!link.inertial || link.inertial->mass_kg <= kFoamMassKg) {
    fail(g, link_element(link), "a jaw needs an <inertial> mass above 0.02 kg (the simulated foam layer weighs 0.02 kg)");
  }
  for (const Joint& c : g.joints) {
    const Link& child = g.links[static_cast<std::size_t>(c.child)];
    if (c.parent != j.child || c.type != JointType::kFixed || !child.name.starts_with("pad")) continue;
    if (jaw.pad_link >= 0) fail(g, link_element(link), "a jaw carries one pad frame (a fixed child link named pad*), not two");
    jaw.pad_link = c.child;
  }
  if (jaw.pad_link < 0) {
    fail(g, link_element(link), "a jaw needs a pad frame: a fixed child link named pad* on the undeformed foam surface");
  }
  const Link& pad = g.links[static_cast<std::size_t>(jaw.pad_link)];
  jaw.pad_in_hand = to_hand * poses[static_cast<std::size_t>(jaw.pad_link)];
  if (!jaw.pad_in_hand.linear().isIdentity(kTolAxis) || std::abs(jaw.pad_in_hand.translation().z()) > kTolM) {
    fail(g, link_element(pad), "a pad frame must have the hand's axes and lie in the hand plane (z = 0) at q = 0");
  }
  if (link.collisions.size() != 2) {
    fail(g, link_element(link), "a jaw needs two box collisions, the foam against the pad frame and the backing plate; it has " +
                                    std::to_string(link.collisions.size()));
  }
  const Eigen::Isometry3d jaw_in_hand = to_hand * poses[static_cast<std::size_t>(j.child)];
  HandBox a = box_in_hand(g, link, link.collisions[0], jaw_in_hand, "the foam or backing");
  HandBox b = box_in_hand(g, link, link.collisions[1], jaw_in_hand, "the foam or backing");
  const Eigen::Vector3d pad_at = jaw.pad_in_hand.translation();
  if ((b.center - pad_at).norm() < (a.center - pad_at).norm()) std::swap(a, b);
  jaw.foam = a;
  jaw.backing = b;
  const Eigen::Vector3d foam_at = jaw.foam.center - pad_at;
  if (foam_at.head<2>().norm() > kTolM || std::abs(foam_at.z() - side * 0.5 * jaw.foam.extent.z()) > kTolM) {
    fail(g, link_element(link), "the foam box must be centred on the pad frame and lie behind its surface "
                                "(its centre half the foam's thickness towards the jaw)");
  }
  return jaw;
}

}  // namespace

scene::GripperGeometry parallel_gripper_geometry(const RobotModel& g) {
  scene::GripperGeometry out;
  out.name = g.name;
  const Link& palm = g.links[0];
  const int hand = g.link_index("hand");
  if (hand < 0) fail(g, "<robot name=\"" + g.name + "\">", "a gripper needs a link \"hand\" (the grasp centre) fixed to the palm");
  const int hand_parent_joint = g.links[static_cast<std::size_t>(hand)].parent_joint;
  if (hand_parent_joint < 0) {
    fail(g, link_element(g.links[static_cast<std::size_t>(hand)]), "the hand (the grasp centre) cannot be the root link; the root is the palm");
  }
  const Joint& hand_joint = g.joints[static_cast<std::size_t>(hand_parent_joint)];
  if (hand_joint.type != JointType::kFixed || hand_joint.parent != 0) {
    fail(g, joint_element(hand_joint), "the hand link must hang on the root link (the palm) by a fixed joint");
  }
  const std::vector<Eigen::Isometry3d> poses = link_poses(g, Eigen::VectorXd::Zero(g.dof()));
  const Eigen::Isometry3d to_hand = poses[static_cast<std::size_t>(hand)].inverse();

  if (palm.collisions.size() != 1) {
    fail(g, link_element(palm), "the palm (the root link) needs one box collision; it has " + std::to_string(palm.collisions.size()));
  }
  if (!palm.inertial || palm.inertial->mass_kg <= 0) fail(g, link_element(palm), "the palm needs an <inertial> mass above 0");
  const HandBox palm_box = box_in_hand(g, palm, palm.collisions[0], to_hand * poses[0], "the palm");
  if (palm_box.center.x() * palm_box.center.x() + palm_box.center.z() * palm_box.center.z() > kTolM * kTolM) {
    fail(g, link_element(palm), "the palm box must be centred on the hand's y axis (the fingers' direction)");
  }
  out.palm_size_m = to_nm(palm_box.extent);
  out.palm_mass_kg = palm.inertial->mass_kg;

  std::vector<const Joint*> slides;
  for (const Joint& j : g.joints) {
    if (j.type == JointType::kPrismatic && j.parent == 0) slides.push_back(&j);
  }
  if (slides.size() != 2) {
    fail(g, "<robot name=\"" + g.name + "\">", "a parallel gripper has two prismatic jaw joints on the palm; this file has " +
                                                  std::to_string(slides.size()));
  }
  const Joint* leader = slides[0]->mimic ? slides[1] : slides[0];
  const Joint* follower = leader == slides[0] ? slides[1] : slides[0];
  const int leader_index = static_cast<int>(leader - g.joints.data());
  if (leader->mimic || !follower->mimic || follower->mimic->leader != leader_index ||
      follower->mimic->multiplier != 1.0 || follower->mimic->offset != 0.0) {
    fail(g, joint_element(*follower), "one jaw joint must mimic the other with multiplier 1 and offset 0 (the jaws' coupling)");
  }
  // Pad 0's jaw slides along -z, pad 1's along +z (the closing axis points from pad 0 to pad 1).
  const Eigen::Vector3d leader_axis = to_hand.linear() * poses[static_cast<std::size_t>(leader->child)].linear() * leader->axis;
  const Joint& j0 = leader_axis.z() < 0 ? *leader : *follower;
  const Joint& j1 = &j0 == leader ? *follower : *leader;
  const Jaw jaw0 = read_jaw(g, j0, poses, to_hand, -1.0);
  const Jaw jaw1 = read_jaw(g, j1, poses, to_hand, 1.0);
  if (j0.upper != j1.upper || j0.upper <= 0) {
    fail(g, joint_element(j1), "both jaws need the same upper limit above 0 (each pad surface's largest distance from the grasp centre)");
  }
  if (j0.damping != j1.damping) fail(g, joint_element(j1), "both jaws need the same <dynamics damping>");
  const Link& link0 = g.links[static_cast<std::size_t>(j0.child)];
  const Link& link1 = g.links[static_cast<std::size_t>(j1.child)];
  if (link0.inertial->mass_kg != link1.inertial->mass_kg) fail(g, link_element(link1), "both jaws need the same mass");
  if ((jaw0.foam.extent - jaw1.foam.extent).norm() > kTolM || std::abs(jaw0.backing.extent.z() - jaw1.backing.extent.z()) > kTolM) {
    fail(g, link_element(link1), "both jaws need the same foam box and backing thickness");
  }
  const Eigen::Vector3d mid = 0.5 * (jaw0.pad_in_hand.translation() + jaw1.pad_in_hand.translation());
  if (mid.head<2>().norm() > kTolM) {
    fail(g, link_element(g.links[static_cast<std::size_t>(jaw1.pad_link)]),
         "the two pad frames must lie symmetric about the hand's origin in the hand plane");
  }
  const Eigen::Vector3d foam = to_nm(jaw0.foam.extent);
  out.pad_size_x_m = foam.x();
  out.pad_size_y_m = foam.y();
  out.foam_thickness_m = foam.z();
  out.backing_thickness_m = to_nm(jaw0.backing.extent.z());
  const Eigen::Vector3d shift = to_nm(Eigen::Vector3d(jaw1.pad_in_hand.translation() - jaw0.pad_in_hand.translation()));
  out.pad_shift_m = shift.head<2>();
  out.jaw_mass_kg = link0.inertial->mass_kg;
  out.max_opening_m = to_nm(2.0 * j0.upper);
  out.jaw_damping_ns_per_m = j0.damping;
  out.palm_gap_m = to_nm(-palm_box.center.y() - 0.5 * out.pad_size_y_m - 0.5 * out.palm_size_m.y());
  if (out.palm_gap_m <= 0) {
    fail(g, link_element(palm), "the palm must sit beyond the pads' upper edge (towards -y of the hand), not over the pads");
  }
  return out;
}

}  // namespace tactus::robot
