#include "daemon/params/param_table.hpp"

#include "config/robot_loader.hpp"

namespace jointd::daemon {

std::vector<ParamSpec> param_table(const ControllerConfig& c) {
  using K = ParamSpec::Kind;
  std::vector<ParamSpec> t;
  const int n = c.robot.nq;
  for (int m = 0; m < n; ++m) {
    const auto mk = static_cast<std::size_t>(m);
    // A csp drive closes its own loop: jointd's PID is not used there (nor in the file).
    if (c.mode[mk] == control::servo::AxisMode::kPosition) continue;
    const DriveBinding& d = c.drives[mk];
    const std::string drive = c.canopen.buses[d.bus].nodes[d.node].name;
    for (const control::PidKey& k : control::kPidKeys)
      t.push_back({"controller.pid." + drive + "." + k.name, K::kPid, m, &k, "", false});
  }
  t.push_back({"controller.feedforward", K::kFeedforward, -1, nullptr, "", false});
  t.push_back({"controller.speed_override", K::kSpeedOverride, -1, nullptr, "", false});
  for (int j = 0; j < n; ++j) {
    const kin::Joint& joint = c.robot.joints[static_cast<std::size_t>(j)];
    const std::string u = joint.type == kin::JointType::kRevolute ? "rad" : "m";
    t.push_back({"safety.following_error." + joint.name, K::kFollowingError, j, nullptr, u, true});
    t.push_back(
        {"safety.min_following_error." + joint.name, K::kMinFollowingError, j, nullptr, u, true});
    const std::string limits = "joints." + joint.name + ".limits.";
    t.push_back({limits + "velocity", K::kVelocity, j, nullptr, u + "/s", true});
    t.push_back({limits + "acceleration", K::kAcceleration, j, nullptr, u + "/s^2", true});
    t.push_back({limits + "jerk", K::kJerk, j, nullptr, u + "/s^3", true});
  }
  return t;
}

double& slot(Tunables& t, const ParamSpec& p) {
  const auto k = static_cast<std::size_t>(p.index < 0 ? 0 : p.index);
  switch (p.kind) {
    case ParamSpec::Kind::kPid:
      return t.pid[k].*(p.pid->member);
    case ParamSpec::Kind::kFeedforward:
      return t.feedforward;
    case ParamSpec::Kind::kSpeedOverride:
      return t.speed_override;
    case ParamSpec::Kind::kFollowingError:
      return t.following_error[k];
    case ParamSpec::Kind::kMinFollowingError:
      return t.min_following_error[k];
    case ParamSpec::Kind::kVelocity:
      return t.velocity[k];
    case ParamSpec::Kind::kAcceleration:
      return t.acceleration[k];
    case ParamSpec::Kind::kJerk:
      break;
  }
  return t.jerk[k];
}

double value(const Tunables& t, const ParamSpec& p) {
  return slot(const_cast<Tunables&>(t), p);  // read only
}

double read_value(const ParamSpec& p, const config::YamlNode& node) {
  switch (p.kind) {
    case ParamSpec::Kind::kPid:
      return p.pid->non_negative ? node.non_negative() : node.number();
    case ParamSpec::Kind::kFeedforward:
      return node.number_in(0.0, 1.0);
    case ParamSpec::Kind::kSpeedOverride:
      return node.number_in(0.01, 1.0);
    case ParamSpec::Kind::kFollowingError:
    case ParamSpec::Kind::kMinFollowingError:
      return node.positive();  // as safety.following_error (read_per_joint)
    case ParamSpec::Kind::kVelocity:
    case ParamSpec::Kind::kAcceleration:
    case ParamSpec::Kind::kJerk:
      break;
  }
  return config::read_rate_limit(node, p.unit.rfind("rad", 0) == 0);
}

}  // namespace jointd::daemon
