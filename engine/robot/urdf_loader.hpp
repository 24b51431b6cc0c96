#pragma once
// URDF files into RobotModel, parsed by urdfdom (Debian's liburdfdom-dev), then checked for what
// urdfdom lets through and Tactus cannot use: negative masses or inertias, absent mesh files,
// joint types other than fixed / revolute / continuous / prismatic, mimic joints without a
// movable leader, inverted limits, zero axes or geometry sizes. Every failure is an InputError
// naming the file, the element and what is allowed.
#include <filesystem>
#include <string>

#include "engine/robot/robot_model.hpp"

namespace tactus::robot {

RobotModel load_urdf(const std::filesystem::path& file);
// `xml` as if read from `source` (mesh paths resolve against source's folder).
RobotModel parse_urdf(const std::string& xml, const std::filesystem::path& source);

}  // namespace tactus::robot
