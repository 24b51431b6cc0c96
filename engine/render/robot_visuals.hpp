#pragma once
// A URDF robot's visual geometry as the renderer's parts, each fixed to a link: what the studio
// and `tactus-headless render` draw of an arm, whose links are not World bodies (robot::ArmSim adds
// its rigid bodies to the dynamics itself). No OpenGL: picking and tests use the same parts.
//
// Boxes, cylinders and spheres become parts of the same shape. A mesh visual is drawn as its file's
// triangles (scaled) when the file is an OBJ or STL that bounds a closed solid, the meshes Tactus
// already reads for objects; any other mesh file that can be read is drawn as the box of its
// bounds, and one that cannot be read is left out (counted, so a caller can say so).
#include <Eigen/Geometry>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/robot/arm_sim.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/scene/object_model.hpp"

namespace tactus::render {

struct LinkPart {
  int link = -1;
  scene::ObjectPart part;  // pose in the link frame; colour from the URDF material (grey without)
};

struct RobotVisuals {
  std::vector<LinkPart> parts;
  int meshes_as_triangles = 0;  // mesh visuals drawn as their file's triangles
  int meshes_as_boxes = 0;      // mesh visuals drawn as the box of their bounds
  int meshes_left_out = 0;      // mesh visuals whose file could not be read
};

// Reads the mesh files of mesh visuals (once: keep the result while the robot is drawn).
RobotVisuals robot_visuals(const robot::RobotModel& model);

// A part placed in the world: the link's world pose times the part's pose in the link.
struct PlacedPart {
  const scene::ObjectPart* part = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// `link_poses`: one world pose per link of the model the visuals came from (ArmSim::link_world_poses).
void place_parts(const RobotVisuals& visuals, const std::vector<Eigen::Isometry3d>& link_poses,
                 std::vector<PlacedPart>& out);

// Visuals by URDF file, each read once: a model's visuals depend on its file alone, and a reset or
// reload of a scene makes a new ArmSim of the same file.
class RobotVisualsCache {
 public:
  const RobotVisuals& get(const robot::RobotModel& model);
  // The arm's visuals at its links' current world poses (valid until the next call).
  const std::vector<PlacedPart>& place(const robot::ArmSim& arm);

 private:
  std::unordered_map<std::string, RobotVisuals> by_file_;
  std::vector<PlacedPart> placed_;
};

}  // namespace tactus::render
