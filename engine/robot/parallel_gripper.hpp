#pragma once
// A parallel gripper described in URDF, read into the numbers of Tactus's simulated gripper
// (scene::GripperGeometry): the built-in gripper model (grip force control, jaws coupled like a
// rack and pinion, soft foam contacts, the tactile pads) then takes its shape from the file, so a
// scene can name any two-jaw gripper (`[gripper] urdf = "..."`, docs/robots.md).
//
// What the file must hold (each violation is an InputError naming the file, the element and what
// is allowed):
//   - the root link (the palm) with one box collision, axis-aligned with the hand frame and
//     centred on the hand's y axis, and a mass;
//   - a link "hand" fixed to the root: the grasp centre (x along the pad columns, y towards the
//     fingertips, z the closing axis from pad 0 to pad 1);
//   - two prismatic joints on the root, the second a mimic of the first (multiplier 1, offset 0),
//     moving along -z and +z of the hand (q = each pad surface's distance from the grasp centre),
//     with equal jaw masses;
//   - on each jaw a fixed child link named pad* (the pad frame on the undeformed foam surface, the
//     hand's axes, in the hand plane at q = 0, the two symmetric about the hand's origin), and two
//     box collisions: the foam (the box against the pad frame) and the backing plate behind it.
#include "engine/robot/robot_model.hpp"
#include "engine/scene/scene_spec.hpp"

namespace tactus::robot {

scene::GripperGeometry parallel_gripper_geometry(const RobotModel& gripper);

}  // namespace tactus::robot
