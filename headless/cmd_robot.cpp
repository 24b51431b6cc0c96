#include <cmath>
#include <string>

#include "algorithms/common/error.hpp"
#include "engine/robot/pad_frames.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "headless/commands.hpp"

namespace tactus::cli {

namespace {

// JSON has no infinity: a continuous joint's open limits print as null.
Json limit_json(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json vector_json(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json geometry_json(const robot::Geometry& g) {
  Json out;
  out["type"] = robot::geometry_type_name(g.type);
  switch (g.type) {
    case robot::GeometryType::kBox: out["size_m"] = vector_json(g.box_size_m); break;
    case robot::GeometryType::kCylinder:
      out["radius_m"] = g.radius_m;
      out["length_m"] = g.length_m;
      break;
    case robot::GeometryType::kSphere: out["radius_m"] = g.radius_m; break;
    case robot::GeometryType::kMesh:
      out["file"] = g.mesh_file;
      out["scale"] = vector_json(g.mesh_scale);
      break;
  }
  return out;
}

}  // namespace

Command robot_info_command() {
  CommandSpec spec{
      "robot info",
      "links, joints (types, limits), degrees of freedom and pad frames of a URDF robot",
      "The joints are listed depth-first from the base link, the joints leaving a link in name order;\n"
      "the movable ones (revolute, continuous, prismatic; not mimic joints) in that order are the\n"
      "values `robot fk --q` takes. Limits in radians (revolute) or metres (prismatic); a continuous\n"
      "joint's are null. Pad frames: links whose name starts with \"pad\" (docs/robots.md).",
      {{"--urdf", "FILE", "the robot's URDF file"}, {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const robot::RobotModel model = robot::load_urdf(args.text("--urdf"));
            Json out;
            out["name"] = model.name;
            out["dof"] = model.dof();
            Json joints = Json::array();
            for (const robot::Joint& j : model.joints) {
              Json o;
              o["name"] = j.name;
              o["type"] = robot::joint_type_name(j.type);
              o["parent"] = model.links[static_cast<std::size_t>(j.parent)].name;
              o["child"] = model.links[static_cast<std::size_t>(j.child)].name;
              o["lower"] = j.moves() ? limit_json(j.lower) : Json(nullptr);
              o["upper"] = j.moves() ? limit_json(j.upper) : Json(nullptr);
              o["q_index"] = j.q_index >= 0 ? Json(j.q_index) : Json(nullptr);
              if (j.moves()) {
                o["axis"] = vector_json(j.axis);
                o["effort"] = j.effort;
                o["velocity"] = j.velocity;
                o["damping"] = j.damping;
                o["friction"] = j.friction;
              }
              if (j.mimic) {
                o["mimic"] = {{"joint", model.joints[static_cast<std::size_t>(j.mimic->leader)].name},
                              {"multiplier", j.mimic->multiplier},
                              {"offset", j.mimic->offset}};
              }
              joints.push_back(o);
            }
            out["joints"] = joints;
            Json links = Json::array();
            for (const robot::Link& l : model.links) {
              Json o;
              o["name"] = l.name;
              o["mass_kg"] = l.inertial ? l.inertial->mass_kg : 0.0;
              Json collisions = Json::array();
              for (const auto& g : l.collisions) collisions.push_back(geometry_json(g));
              o["collision"] = collisions;
              Json visuals = Json::array();
              for (const auto& g : l.visuals) visuals.push_back(geometry_json(g));
              o["visual"] = visuals;
              links.push_back(o);
            }
            out["links"] = links;
            out["total_mass_kg"] = model.total_mass_kg();
            Json pads = Json::array();
            for (int p : robot::pad_frame_links(model)) pads.push_back(model.links[static_cast<std::size_t>(p)].name);
            out["pads"] = pads;
            print_result(out, args.has("--json"));
            return 0;
          }};
}

Command robot_fk_command() {
  CommandSpec spec{
      "robot fk",
      "forward kinematics: a link's pose in the robot's base frame at joint values q",
      "--q gives one value per movable joint, in the order `robot info` lists them (radians for\n"
      "revolute and continuous joints, metres for prismatic ones); mimic joints follow their leader.\n"
      "Values outside a joint's limits are refused. Output: position in metres and the orientation\n"
      "as a unit quaternion (w, x, y, z, with w >= 0).",
      {{"--urdf", "FILE", "the robot's URDF file"},
       {"--q", "Q1,Q2,...", "joint values, as many as the robot's degrees of freedom (none for a rigid robot: give \"\")"},
       {"--link", "NAME", "the link (default: the last in `robot info`'s order)"},
       {"--json", "", "print one JSON object"}}};
  return {spec, [](const Args& args) {
            const robot::RobotModel model = robot::load_urdf(args.text("--urdf"));
            std::vector<double> values;
            if (!(model.dof() == 0 && args.text("--q").empty())) values = args.numbers("--q");
            if (static_cast<int>(values.size()) != model.dof()) {
              throw InputError(args.prefix() + ": --q: " + std::to_string(values.size()) + " values given; " +
                               model.source + " has " + std::to_string(model.dof()) +
                               " movable joints (see robot info)");
            }
            Eigen::VectorXd q(model.dof());
            for (int i = 0; i < model.dof(); ++i) {
              const robot::Joint& j = model.joints[static_cast<std::size_t>(model.movable[static_cast<std::size_t>(i)])];
              q[i] = values[static_cast<std::size_t>(i)];
              if (q[i] < j.lower - 1e-12 || q[i] > j.upper + 1e-12) {
                throw InputError(args.prefix() + ": --q: value " + std::to_string(i + 1) + " (" + j.name + ") is " +
                                 std::to_string(q[i]) + "; allowed: " + std::to_string(j.lower) + " .. " +
                                 std::to_string(j.upper));
              }
            }
            int link = static_cast<int>(model.links.size()) - 1;
            if (args.has("--link")) {
              link = model.link_index(args.text("--link"));
              if (link < 0) {
                std::string names;
                for (const auto& l : model.links) names += (names.empty() ? "" : ", ") + l.name;
                throw InputError(args.prefix() + ": --link: '" + args.text("--link") + "' is not a link of " +
                                 model.source + "; allowed: " + names);
              }
            }
            const Eigen::Isometry3d pose = robot::link_pose(model, q, link);
            Eigen::Quaterniond quat(pose.linear());
            quat.normalize();
            if (quat.w() < 0) quat.coeffs() = -quat.coeffs();
            Json out;
            out["link"] = model.links[static_cast<std::size_t>(link)].name;
            out["position_m"] = vector_json(pose.translation());
            out["quat_wxyz"] = Json::array({quat.w(), quat.x(), quat.y(), quat.z()});
            print_result(out, args.has("--json"));
            return 0;
          }};
}

}  // namespace tactus::cli
