#include "engine/robot/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include "algorithms/common/error.hpp"

namespace tactus::robot {

namespace {

// urdfdom reports why it refused a file only through console_bridge's log; this collects the
// messages so they reach the user inside the InputError instead of on stderr. console_bridge's
// handler is process-wide, hence the lock.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

std::mutex& parser_mutex() {
  static std::mutex m;
  return m;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

struct Context {
  std::string file;  // for messages
  std::filesystem::path folder;
  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw InputError(file + ": " + element + ": " + what);
  }
};

std::string resolve_mesh(const Context& ctx, const std::string& element, const std::string& uri) {
  std::string path = uri;
  if (path.rfind("file://", 0) == 0) {
    path = path.substr(7);
  } else if (path.find("://") != std::string::npos) {
    ctx.fail(element, "mesh filename '" + uri +
                          "' uses a URI scheme Tactus does not resolve; allowed: a path relative to the URDF's "
                          "folder, an absolute path or file://PATH");
  }
  std::filesystem::path p(path);
  if (p.is_relative()) p = ctx.folder / p;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    ctx.fail(element, "mesh file '" + uri + "' not found (looked for " + p.string() +
                          "); allowed: an existing file, relative to the URDF's folder or absolute");
  }
  return p.string();
}

Geometry convert_geometry(const Context& ctx, const std::string& element, const urdf::Geometry& g,
                          const urdf::Pose& origin) {
  Geometry out;
  out.origin = to_isometry(origin);
  auto positive = [&](double v, const std::string& what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      ctx.fail(element, what + " " + std::to_string(v) + "; allowed: a finite value > 0 (metres)");
    }
  };
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      out.type = GeometryType::kBox;
      out.box_size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      for (int i = 0; i < 3; ++i) positive(out.box_size_m[i], "<box size>");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.type = GeometryType::kCylinder;
      out.radius_m = c.radius;
      out.length_m = c.length;
      positive(c.radius, "<cylinder radius>");
      positive(c.length, "<cylinder length>");
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      out.type = GeometryType::kSphere;
      out.radius_m = s.radius;
      positive(s.radius, "<sphere radius>");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      out.type = GeometryType::kMesh;
      out.mesh_file = resolve_mesh(ctx, element + " <mesh filename>", m.filename);
      out.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      break;
    }
    default:
      ctx.fail(element, "unknown geometry; allowed: box, cylinder, sphere, mesh");
  }
  return out;
}

Link convert_link(const Context& ctx, const urdf::Link& l) {
  Link out;
  out.name = l.name;
  const std::string where = "<link name=\"" + l.name + "\">";
  if (l.inertial) {
    const urdf::Inertial& in = *l.inertial;
    if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
      ctx.fail(where + " <inertial><mass value>", std::to_string(in.mass) + " kg; allowed: a finite mass >= 0");
    }
    Inertial inertial;
    inertial.mass_kg = in.mass;
    inertial.origin = to_isometry(in.origin);
    inertial.inertia_kg_m2 << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    for (const auto& [name, v] : {std::pair<const char*, double>{"ixx", in.ixx}, {"iyy", in.iyy}, {"izz", in.izz}}) {
      if (!(v >= 0.0) || !std::isfinite(v)) {
        ctx.fail(where + " <inertial><inertia " + name + ">",
                 std::to_string(v) + " kg m^2; allowed: a finite moment >= 0");
      }
    }
    out.inertial = inertial;
  }
  for (std::size_t i = 0; i < l.collision_array.size(); ++i) {
    const auto& c = l.collision_array[i];
    if (!c->geometry) ctx.fail(where + " <collision>", "no <geometry>; allowed: box, cylinder, sphere, mesh");
    out.collisions.push_back(
        convert_geometry(ctx, where + " <collision> #" + std::to_string(i + 1), *c->geometry, c->origin));
  }
  for (std::size_t i = 0; i < l.visual_array.size(); ++i) {
    const auto& v = l.visual_array[i];
    if (!v->geometry) ctx.fail(where + " <visual>", "no <geometry>; allowed: box, cylinder, sphere, mesh");
    Geometry g = convert_geometry(ctx, where + " <visual> #" + std::to_string(i + 1), *v->geometry, v->origin);
    if (v->material) {
      const urdf::Color& c = v->material->color;
      g.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
    }
    out.visuals.push_back(std::move(g));
  }
  return out;
}

// urdfdom 3.0 links parents and children before it checks that they form a tree: a loop either
// fails after the links hold each other (a leak on every such file) or, with a root elsewhere,
// comes back as a model whose walk never ends. So the joints' parent/child names are checked here
// first. Files that are not well-formed XML are left to urdfdom, whose message names the problem.
void check_joints_form_a_tree(const Context& ctx, const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return;
  std::map<std::string, std::string> parent_of;       // child link -> parent link
  std::map<std::string, std::string> joint_of_child;  // child link -> the joint naming it
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    const char* parent = p != nullptr ? p->Attribute("link") : nullptr;
    const char* child = c != nullptr ? c->Attribute("link") : nullptr;
    if (name == nullptr || parent == nullptr || child == nullptr) continue;  // urdfdom names what is missing
    const std::string where = std::string("<joint name=\"") + name + "\">";
    if (std::string(parent) == child) {
      ctx.fail(where, std::string("link \"") + child + "\" is its own parent; allowed: a joint joins two different links");
    }
    const auto [it, inserted] = joint_of_child.emplace(child, name);
    if (!inserted) {
      ctx.fail(where, std::string("link \"") + child + "\" is already the child of joint \"" + it->second +
                          "\"; allowed: one parent joint per link (the links form a tree)");
    }
    parent_of.emplace(child, parent);
  }
  // With one parent per link, a loop is a walk up the parents that comes back to where it began.
  for (const auto& [start, unused] : parent_of) {
    std::string link = start;
    for (std::size_t steps = 0; steps <= parent_of.size(); ++steps) {
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second;
      if (link == start) {
        ctx.fail("<joint name=\"" + joint_of_child.at(start) + "\">",
                 "joins link \"" + start + "\" into a loop of joints; allowed: links joined into one tree (no loops)");
      }
    }
  }
}

void convert_joint(const Context& ctx, const urdf::Joint& j, Joint& out) {
  const std::string where = "<joint name=\"" + j.name + "\">";
  out.name = j.name;
  out.origin = to_isometry(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED: out.type = JointType::kFixed; break;
    case urdf::Joint::REVOLUTE: out.type = JointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: out.type = JointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: out.type = JointType::kPrismatic; break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
    default:
      ctx.fail(where + " type", std::string(j.type == urdf::Joint::FLOATING ? "floating" : "planar") +
                                    " joints are not supported; allowed: fixed, revolute, continuous, prismatic");
  }
  if (!out.moves()) return;
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!(axis.norm() > 1e-9)) ctx.fail(where + " <axis xyz>", "zero vector; allowed: a non-zero direction");
  out.axis = axis.normalized();
  out.lower = -std::numeric_limits<double>::infinity();
  out.upper = std::numeric_limits<double>::infinity();
  if (j.limits) {
    out.effort = j.limits->effort;
    out.velocity = j.limits->velocity;
    if (out.type != JointType::kContinuous) {
      out.lower = j.limits->lower;
      out.upper = j.limits->upper;
      if (!(out.lower <= out.upper)) {
        ctx.fail(where + " <limit>", "lower " + std::to_string(out.lower) + " > upper " + std::to_string(out.upper) +
                                         "; allowed: lower <= upper");
      }
    }
  } else if (out.type != JointType::kContinuous) {
    ctx.fail(where + " <limit>", "missing; allowed: revolute and prismatic joints need <limit lower upper effort velocity>");
  }
  if (j.dynamics) {
    out.damping = j.dynamics->damping;
    out.friction = j.dynamics->friction;
    if (!(out.damping >= 0.0) || !(out.friction >= 0.0)) {
      ctx.fail(where + " <dynamics>", "damping " + std::to_string(out.damping) + ", friction " +
                                          std::to_string(out.friction) + "; allowed: values >= 0");
    }
  }
}

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::filesystem::path& source) {
  const Context ctx{source.string(), source.parent_path()};
  check_joints_form_a_tree(ctx, xml);
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> messages;
  {
    const std::lock_guard<std::mutex> lock(parser_mutex());
    CollectingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages.emplace_back(e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    messages = std::move(handler.messages);
  }
  if (!model) {
    std::string why;
    for (const auto& m : messages) why += (why.empty() ? "" : "; ") + m;
    if (why.empty()) why = "urdfdom refused it without a reason";
    throw InputError(ctx.file + ": not a valid URDF: " + why +
                     " (a <robot> of <link>s joined into one tree by <joint>s of type fixed, revolute, continuous "
                     "or prismatic)");
  }
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw InputError(ctx.file + ": <robot>: no links; allowed: one or more <link> elements");

  RobotModel robot;
  robot.name = model->getName();
  robot.source = ctx.file;
  // Depth-first from the root, the joints leaving a link in name order (urdfdom keeps no file
  // order), so q's order does not depend on how the file lists its joints.
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& l, int parent_joint) {
    const int index = static_cast<int>(robot.links.size());
    robot.links.push_back(convert_link(ctx, l));
    robot.links.back().parent_joint = parent_joint;
    std::vector<urdf::JointSharedPtr> children = l.child_joints;
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& cj : children) {
      Joint j;
      convert_joint(ctx, *cj, j);
      j.parent = index;
      const int joint_index = static_cast<int>(robot.joints.size());
      robot.joints.push_back(std::move(j));
      const urdf::LinkConstSharedPtr child = model->getLink(cj->child_link_name);
      robot.joints[static_cast<std::size_t>(joint_index)].child = static_cast<int>(robot.links.size());
      visit(*child, joint_index);
    }
  };
  visit(*root, -1);

  // Mimic joints, then q's indices.
  std::vector<urdf::JointConstSharedPtr> sources;
  for (Joint& j : robot.joints) {
    const urdf::JointConstSharedPtr uj = model->getJoint(j.name);
    if (!uj->mimic) continue;
    const std::string where = "<joint name=\"" + j.name + "\"> <mimic joint>";
    if (!j.moves()) ctx.fail(where, "a fixed joint cannot mimic; allowed: mimic on revolute, continuous, prismatic joints");
    const int leader = robot.joint_index(uj->mimic->joint_name);
    if (leader < 0) ctx.fail(where, "'" + uj->mimic->joint_name + "' is not a joint of this robot");
    const urdf::JointConstSharedPtr ul = model->getJoint(uj->mimic->joint_name);
    if (ul->mimic || !robot.joints[static_cast<std::size_t>(leader)].moves()) {
      ctx.fail(where, "'" + uj->mimic->joint_name + "' is " + (ul->mimic ? "a mimic joint itself" : "fixed") +
                          "; allowed: a movable joint that mimics no other");
    }
    j.mimic = Mimic{leader, uj->mimic->multiplier, uj->mimic->offset};
  }
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    Joint& j = robot.joints[i];
    if (j.moves() && !j.mimic) {
      j.q_index = static_cast<int>(robot.movable.size());
      robot.movable.push_back(static_cast<int>(i));
    }
  }
  return robot;
}

RobotModel load_urdf(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec)) {
    throw InputError(file.string() + ": not a regular file; allowed: a URDF file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the URDF file (missing or not readable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(file.string() + ": read error");
  return parse_urdf(text.str(), file);
}

}  // namespace tactus::robot
