#include "config/robot_loader.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "config/robot_file.hpp"
#include "kinematics/euler.hpp"
#include "kinematics/inertia.hpp"

#ifndef JOINTD_INSTALL_ROBOTS_DIR
#define JOINTD_INSTALL_ROBOTS_DIR ""
#endif
#ifndef JOINTD_SOURCE_ROBOTS_DIR
#define JOINTD_SOURCE_ROBOTS_DIR ""
#endif

namespace jointd::config {

double read_rate_limit(const YamlNode& n, bool revolute) {
  const double out = revolute ? n.angle() : n.number();
  if (n.is_scalar() && !(out > 0.0)) n.problem("a positive limit", n.describe());
  return out;
}

namespace {

// Keys at the top level that other readers own (transmission, drives: later stages).
constexpr const char* kForeignTopLevelKeys[] = {"transmission", "drives",     "canopen", "rig",
                                                "buses",        "controller", "safety",  "daemon"};

Eigen::Vector3d vec3(const YamlNode& n) {
  const auto a = n.fixed_numbers<3>();
  return Eigen::Vector3d(a[0], a[1], a[2]);
}

// A pose's keys xyz, rpy (ROS / URDF: R = Rz(yaw)·Ry(pitch)·Rx(roll)) of a map that may hold more.
Pose read_pose_keys(MapReader& m) {
  Pose pose;
  if (auto xyz = m.optional("xyz")) pose.p = vec3(*xyz);
  if (auto rpy = m.optional("rpy")) {
    const std::vector<double> a = rpy->angles(3);
    pose.R = kin::rotation_from_rpy(kin::RollPitchYaw{a[2], a[1], a[0]});
  }
  return pose;
}

kin::LinkInertia read_link(const YamlNode& node) {
  kin::LinkInertia link;
  MapReader m(node);
  const YamlNode mass_node = m.required("mass");
  link.mass = mass_node.non_negative();
  if (auto com = m.optional("com")) link.com = vec3(*com);

  const bool has_inertia = m.has("inertia");
  const bool has_box = m.has("box");
  const bool has_cylinder = m.has("cylinder");
  if (int(has_inertia) + int(has_box) + int(has_cylinder) > 1)
    node.problem("one of 'inertia', 'box', 'cylinder'", "more than one");

  if (auto in = m.optional("inertia")) {
    if (in->is_sequence()) {
      const auto d = in->fixed_numbers<3>();
      link.inertia = Eigen::Vector3d(d[0], d[1], d[2]).asDiagonal();
    } else {
      MapReader im(*in);
      const double ixx = im.required("ixx").number();
      const double iyy = im.required("iyy").number();
      const double izz = im.required("izz").number();
      const double ixy = im.optional("ixy") ? im.optional("ixy")->number() : 0.0;
      const double ixz = im.optional("ixz") ? im.optional("ixz")->number() : 0.0;
      const double iyz = im.optional("iyz") ? im.optional("iyz")->number() : 0.0;
      // (3-38): the tensor holds the negated products of inertia.
      link.inertia << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
    }
  } else if (auto box = m.optional("box")) {
    MapReader bm(*box);
    link.inertia = kin::box_inertia(link.mass, bm.required("x").positive(),
                                    bm.required("y").positive(), bm.required("z").positive());
  } else if (auto cyl = m.optional("cylinder")) {
    MapReader cm(*cyl);
    const double r = cm.required("radius").positive();
    const double l = cm.required("length").positive();
    std::size_t axis = 2;
    if (auto a = cm.optional("axis")) axis = a->choice({"x", "y", "z"});
    link.inertia = kin::cylinder_inertia(link.mass, r, l, static_cast<int>(axis));
  } else if (link.mass > 0.0) {
    node.problem("'inertia', 'box' or 'cylinder' for a link with mass", "none");
  }

  // A massless link may carry only inertia about its joint axis (a rotor-like body, such as the
  // PUMA 560's link 1); everything else must be a physical rigid body.
  if (mass_node.is_scalar() && link.mass == 0.0) {
    Eigen::Matrix3d off_axis = link.inertia;
    off_axis(2, 2) = 0.0;
    if (off_axis.cwiseAbs().maxCoeff() > 0.0 || link.com.norm() > 0.0 || link.inertia(2, 2) < 0.0)
      mass_node.problem(
          "a positive mass (a link with mass 0 may carry only inertia about its joint axis z, "
          "and no centre of mass)",
          mass_node.describe());
  } else if (link.mass > 0.0) {
    const std::string why = kin::inertia_problem(link.inertia);
    // A published data set may violate the triangle inequality; accepting it takes a stated
    // reason (never for an indefinite tensor, which breaks the dynamics).
    const std::optional<YamlNode> excuse = m.optional("nonphysical_inertia_ok");
    const bool excused =
        excuse && !excuse->string().empty() && why.find("triangle inequality") != std::string::npos;
    if (!why.empty() && !excused) {
      std::ostringstream os;
      os.precision(6);
      os << "[" << link.inertia.row(0) << "; " << link.inertia.row(1) << "; " << link.inertia.row(2)
         << "]";
      node.problem("an inertia tensor with " + why +
                       (why.find("triangle") != std::string::npos
                            ? " (or 'nonphysical_inertia_ok: <reason>' to accept published data)"
                            : ""),
                   os.str());
    }
  }
  return link;
}

kin::JointLimits read_limits(const YamlNode& node, kin::JointType type) {
  kin::JointLimits lim;
  MapReader m(node);
  const bool revolute = type == kin::JointType::kRevolute;
  auto value = [&](const YamlNode& n) { return revolute ? n.angle() : n.number(); };
  const YamlNode min_node = m.required("min");
  const YamlNode max_node = m.required("max");
  lim.position_min = value(min_node);
  lim.position_max = value(max_node);
  if (min_node.is_scalar() && max_node.is_scalar() && lim.position_min > lim.position_max)
    max_node.problem("max >= min (" + min_node.raw().Scalar() + ")", max_node.describe());
  auto positive = [&](const char* key, double& out) {
    out = read_rate_limit(m.required(key), revolute);
  };
  positive("velocity", lim.velocity);
  positive("acceleration", lim.acceleration);
  positive("jerk", lim.jerk);
  const YamlNode effort = m.required("effort");
  lim.effort = effort.positive();
  return lim;
}

kin::Joint read_joint(const YamlNode& node) {
  kin::Joint j;
  MapReader m(node);
  j.name = m.required("name").string();
  if (auto t = m.optional("type"))
    j.type = t->choice({"revolute", "prismatic"}) == 0 ? kin::JointType::kRevolute
                                                       : kin::JointType::kPrismatic;
  j.dh.alpha = m.required("alpha").angle();
  j.dh.a = m.required("a").number();
  if (auto d = m.optional("d")) j.dh.d = d->number();
  if (auto th = m.optional("theta")) j.dh.theta = th->angle();
  if (auto off = m.optional("offset"))
    j.offset = j.type == kin::JointType::kRevolute ? off->angle() : off->number();
  j.limits = read_limits(m.required("limits"), j.type);
  if (auto link = m.optional("link")) {
    j.link = read_link(*link);
  }
  return j;
}

}  // namespace

Pose read_pose(const YamlNode& node) {
  MapReader m(node);
  return read_pose_keys(m);
}

namespace {

// tool: {xyz, rpy, limits: {speed, acceleration, jerk, angular_speed, angular_acceleration,
// angular_jerk}} — each limit optional (kin::ToolLimits' default), positive.
void read_tool(const YamlNode& node, kin::Model& model) {
  MapReader m(node);
  if (!m.valid()) return;
  model.tool = read_pose_keys(m);
  auto l = m.optional("limits");
  if (!l) return;
  MapReader lm(*l);
  if (!lm.valid()) return;
  kin::ToolLimits& t = model.tool_limits;
  const struct {
    const char* key;
    double* value;
    bool angular;
  } keys[] = {{"speed", &t.speed, false},
              {"acceleration", &t.acceleration, false},
              {"jerk", &t.jerk, false},
              {"angular_speed", &t.angular_speed, true},
              {"angular_acceleration", &t.angular_acceleration, true},
              {"angular_jerk", &t.angular_jerk, true}};
  for (const auto& k : keys)
    if (auto v = lm.optional(k.key)) *k.value = read_rate_limit(*v, k.angular);
}

}  // namespace

kin::Model read_robot_model(const YamlNode& root) {
  kin::Model model;
  MapReader m(root);
  if (!m.valid()) return model;
  model.name = m.required("name").string();
  m.allow("description");
  for (const char* key : kForeignTopLevelKeys) m.allow(key);
  if (auto g = m.optional("gravity")) model.gravity = vec3(*g);
  if (auto b = m.optional("base")) model.base = read_pose(*b);
  if (auto t = m.optional("tool")) read_tool(*t, model);

  const YamlNode joints = m.required("joints");
  const std::vector<YamlNode> joint_nodes = joints.elements();
  if (joints.is_sequence() && (joint_nodes.empty() || joint_nodes.size() > kMaxJoints)) {
    joints.problem("between 1 and " + std::to_string(kMaxJoints) + " joints",
                   std::to_string(joint_nodes.size()));
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < joint_nodes.size() && i < kMaxJoints; ++i) {
    model.joints.push_back(read_joint(joint_nodes[i]));
    const std::string& name = model.joints.back().name;
    if (!name.empty() && !names.insert(name).second)
      joint_nodes[i].problem("a unique joint name", "'" + name + "' again");
  }
  model.finalize();

  auto joint_index = [&](const YamlNode& n) -> int {
    const std::string name = n.string();
    for (int i = 0; i < model.nq; ++i)
      if (model.joints[static_cast<std::size_t>(i)].name == name) return i;
    if (n.is_scalar()) n.problem("the name of a joint", n.describe());
    return -1;
  };

  if (auto cl = m.optional("coupled_limits")) {
    for (const YamlNode& c : cl->elements()) {
      MapReader cm(c);
      kin::CoupledLimit lim;
      lim.name = cm.required("name").string();
      const YamlNode coef = cm.required("coefficients");
      const std::vector<double> v = coef.numbers(static_cast<std::size_t>(model.nq));
      lim.coefficients = VectorJ::Zero(model.nq);
      for (int i = 0; i < model.nq && static_cast<std::size_t>(i) < v.size(); ++i)
        lim.coefficients[i] = v[static_cast<std::size_t>(i)];
      const YamlNode min_node = cm.required("min");
      const YamlNode max_node = cm.required("max");
      lim.min = min_node.angle();
      lim.max = max_node.angle();
      if (lim.min > lim.max) max_node.problem("max >= min", max_node.describe());
      model.coupled_limits.push_back(lim);
    }
  }

  if (auto b = m.optional("balancer")) {
    MapReader bm(*b);
    kin::SpringBalancer bal;
    bal.joint = joint_index(bm.required("joint"));
    bal.stiffness = bm.required("stiffness").positive();
    bal.free_length = bm.required("free_length").positive();
    bal.h1 = bm.required("h1").positive();
    bal.h2 = bm.required("h2").non_negative();
    bal.l2 = bm.required("l2").positive();
    if (auto off = bm.optional("angle_offset")) bal.angle_offset = off->angle();
    if (bal.l2 <= bal.h2) bm.required("h2").problem("h2 < l2", std::to_string(bal.h2));
    if (bal.joint >= 0) model.balancer = bal;
  }
  return model;
}

namespace {
kin::Model read_or_throw(const RobotFile& f) {
  kin::Model model;
  if (f.parsed()) model = read_robot_model(f.root());
  f.throw_if_any();
  return model;
}
}  // namespace

kin::Model load_robot_model_from_string(const std::string& text, const std::string& name) {
  return read_or_throw(RobotFile::from_string(text, name));
}

kin::Model load_robot_model(const std::string& file) {
  return read_or_throw(RobotFile::open(file));
}

namespace {
// Where a robot's name is looked for, in order.
std::vector<std::string> robot_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("JOINTD_ROBOTS")) dirs.emplace_back(env);
  dirs.emplace_back(JOINTD_INSTALL_ROBOTS_DIR);
  dirs.emplace_back(JOINTD_SOURCE_ROBOTS_DIR);
  return dirs;
}
}  // namespace

std::string resolve_robot_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml") ||
      name_or_path.ends_with(".yml"))
    return name_or_path;
  for (const std::string& d : robot_dirs()) {
    if (d.empty()) continue;
    const fs::path p = fs::path(d) / (name_or_path + ".yaml");
    std::error_code ec;
    if (fs::exists(p, ec)) return p.string();
  }
  return name_or_path;
}

std::vector<std::string> shipped_robot_names() {
  namespace fs = std::filesystem;
  std::set<std::string> names;
  for (const std::string& d : robot_dirs()) {
    std::error_code ec;
    if (d.empty() || !fs::is_directory(d, ec)) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(d, ec))
      if (e.path().extension() == ".yaml") names.insert(e.path().stem().string());
  }
  return {names.begin(), names.end()};
}

}  // namespace jointd::config
