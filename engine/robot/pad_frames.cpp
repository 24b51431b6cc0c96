#include "engine/robot/pad_frames.hpp"

namespace tactus::robot {

std::vector<int> pad_frame_links(const RobotModel& robot) {
  std::vector<int> out;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    if (robot.links[i].name.rfind("pad", 0) == 0) out.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace tactus::robot
