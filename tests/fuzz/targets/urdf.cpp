// URDF files (engine/robot/urdf_loader.hpp parse_urdf, through urdfdom): XML text -> RobotModel.
// Accepted robots must be usable: forward kinematics at q = 0 gives finite poses.
#include <cmath>

#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-robot.urdf";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const tactus::robot::RobotModel r = tactus::robot::parse_urdf(text, source);
    tactus::fuzz::check(!r.links.empty(), "a robot without links");
    tactus::fuzz::check(r.joints.size() + 1 == r.links.size(), "links and joints do not form a tree");
    for (const auto& pose : tactus::robot::link_poses(r, Eigen::VectorXd::Zero(r.dof()))) {
      tactus::fuzz::check(pose.matrix().allFinite(), "a non-finite link pose at q = 0");
    }
  });
  return 0;
}
