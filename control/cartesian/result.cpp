#include "control/cartesian/result.hpp"

#include <cstdio>

namespace jointd::control::cartesian {

const char* to_string(Result r) {
  switch (r) {
    case Result::kOk: return "ok";
    case Result::kInvalidInput: return "invalid_input";
    case Result::kUnreachable: return "unreachable";
    case Result::kSingularity: return "singularity";
    case Result::kWristSingularity: return "wrist_singularity";
    case Result::kJointLimit: return "joint_limit";
    case Result::kCoupledLimit: return "coupled_limit";
    case Result::kBranchChange: return "branch_change";
    case Result::kPlannerRefused: return "planner_refused";
    case Result::kToolLimit: return "tool_limit";
    case Result::kPositionOnly: return "position_only";
  }
  return "unknown";
}

Refusal tool_limit_refusal(ToolLimitKey key, double asked, double limit) {
  Refusal r;
  r.result = Result::kToolLimit;
  r.joint = key;
  r.value = asked;
  r.limit = limit;
  return r;
}

const char* describe(const Refusal& r, const char* const* joint_names, int joint_count, char* buf,
                     std::size_t size) {
  if (size == 0) return buf;
  char where[112];
  if (r.point < 0)
    std::snprintf(where, sizeof where, "the path");
  else if (r.point == 0)
    std::snprintf(where, sizeof where, "the start pose (%.4g, %.4g, %.4g) m", r.position.x(),
                  r.position.y(), r.position.z());
  else if (r.point + 1 == r.points)
    std::snprintf(where, sizeof where, "the end pose (%.4g, %.4g, %.4g) m", r.position.x(),
                  r.position.y(), r.position.z());
  else
    std::snprintf(where, sizeof where, "point %d of %d on the path, (%.4g, %.4g, %.4g) m",
                  r.point + 1, r.points, r.position.x(), r.position.y(), r.position.z());
  char joint[64] = "a joint";
  if (r.joint >= 0 && r.joint < joint_count) {
    if (joint_names && joint_names[r.joint])
      std::snprintf(joint, sizeof joint, "joint %d (%s)", r.joint + 1, joint_names[r.joint]);
    else
      std::snprintf(joint, sizeof joint, "joint %d", r.joint + 1);
  }
  switch (r.result) {
    case Result::kOk:
      std::snprintf(buf, size, "ok");
      break;
    case Result::kInvalidInput:
      std::snprintf(buf, size, "the path is not defined: %s", where);
      break;
    case Result::kUnreachable:
      std::snprintf(buf, size, "%s is out of reach", where);
      break;
    case Result::kSingularity:
      std::snprintf(buf, size,
                    "the path crosses the base axis singularity (the wrist centre on joint 1's "
                    "axis) at %s",
                    where);
      break;
    case Result::kWristSingularity:
      std::snprintf(buf, size,
                    "the path runs through a wrist singularity at %s: %s cannot follow it",
                    where, joint);
      break;
    case Result::kJointLimit:
      std::snprintf(buf, size, "%s leaves its range at %s", joint, where);
      break;
    case Result::kCoupledLimit:
      std::snprintf(buf, size, "coupled limit %d is left at %s", r.joint + 1, where);
      break;
    case Result::kBranchChange:
      std::snprintf(buf, size,
                    "the path needs a branch change (an arm, elbow or wrist flip) at %s", where);
      break;
    case Result::kPlannerRefused:
      std::snprintf(buf, size, "the path parameter's profile could not be planned (%s)", where);
      break;
    case Result::kToolLimit: {
      // Indexed by ToolLimitKey: what the command asked, its unit, the robot file's key.
      static constexpr const char* kAsked[] = {"max_speed", "max_acceleration", "max_jerk",
                                               "jog speed", "jog angular speed"};
      static constexpr const char* kUnits[] = {"m/s", "m/s^2", "m/s^3", "m/s", "rad/s"};
      static constexpr const char* kKeys[] = {"speed", "acceleration", "jerk", "speed",
                                              "angular_speed"};
      const int k = r.joint >= 0 && r.joint <= 4 ? r.joint : 0;
      std::snprintf(buf, size,
                    "the command's %s %.4g %s is above the tool's limit %.4g %s (tool.limits.%s "
                    "in the robot file)",
                    kAsked[k], r.value, kUnits[k], r.limit, kUnits[k], kKeys[k]);
      break;
    }
    case Result::kPositionOnly:
      std::snprintf(buf, size,
                    "this arm moves the tool point only (fewer than 6 joints): the jog's angular "
                    "velocity must be 0");
      break;
  }
  return buf;
}

}  // namespace jointd::control::cartesian
