#pragma once
// Which links of a URDF are tactile pad frames by default: those whose name starts with "pad"
// (pad_0, pad_1, ...). A scene may attach pads to any other link; this is what `robot info`
// lists and what a scene uses when it names no attachment.
#include <vector>

#include "engine/robot/robot_model.hpp"

namespace tactus::robot {

std::vector<int> pad_frame_links(const RobotModel& robot);

}  // namespace tactus::robot
