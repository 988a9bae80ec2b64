#include "controller_config/param_table.hpp"

#include <tuple>
#include <utility>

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
      t.push_back({"controller.pid." + drive + "." + k.name, K::kPid, m, &k, "", false,
                   {"controller", "pid", drive, k.name}});
  }
  t.push_back({"controller.feedforward", K::kFeedforward, -1, nullptr, "", false,
               {"controller", "feedforward"}});
  t.push_back({"controller.speed_override", K::kSpeedOverride, -1, nullptr, "", false,
               {"controller", "speed_override"}});
  for (int j = 0; j < n; ++j) {
    const kin::Joint& joint = c.robot.joints[static_cast<std::size_t>(j)];
    const std::string u = joint.type == kin::JointType::kRevolute ? "rad" : "m";
    for (const auto& [key, kind] : {std::pair{"following_error", K::kFollowingError},
                                    std::pair{"min_following_error", K::kMinFollowingError}})
      t.push_back({std::string("safety.") + key + "." + joint.name, kind, j, nullptr, u, true,
                   {"safety", key}, true});
    for (const auto& [key, kind, unit] :
         {std::tuple{"velocity", K::kVelocity, "/s"}, std::tuple{"acceleration", K::kAcceleration, "/s^2"},
          std::tuple{"jerk", K::kJerk, "/s^3"}})
      t.push_back({"joints." + joint.name + ".limits." + key, kind, j, nullptr, u + unit, true,
                   {"joints", "[name=" + joint.name + "]", "limits", key}});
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
      return read_pid_value(*p.pid, node);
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
