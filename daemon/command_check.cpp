#include "daemon/command_check.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "control/cartesian/result.hpp"
#include "control/planner/result.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

CommandAck refuse(const Command& c, AckCode code, int joint = -1, double value = 0,
                  std::uint8_t detail = 0) {
  CommandAck a;
  a.id = c.id;
  a.code = code;
  a.joint = joint;
  a.value = value;
  a.detail = detail;
  return a;
}

// detail for kBadShape / kOutsideLimits: which quantity was wrong.
enum Quantity : std::uint8_t {
  kJointCount = 1,
  kPosition,
  kVelocity,
  kSpeedScale,
  kWaypointCount,
  kWaypoint,
  kCoupledTarget,    // joint = the coupled limit's index
  kCoupledWaypoint,  // joint = the coupled limit's index, state = the waypoint
  kStepJoint,        // value = the joint number given (from 1)
  kStepAmplitude,
  kStepMode,
  kStepDuration,
  kCartesianNumber,  // joint = the field (kCartesianFields), value = the number
  kCircleForm,       // move_circular without exactly one of via / centre
  kCartesianLimit,   // a negative Cartesian limit (value)
  kCartesianFrame,   // an unknown frame (value)
};

// The Cartesian target's fields, in kCartesianNumber's joint.
constexpr const char* kCartesianFields[] = {"xyz", "rpy", "via", "centre", "axis", "angle", "twist"};

std::optional<CommandAck> check_cartesian(const Command& c) {
  const CartesianTarget& t = c.cartesian;
  const std::array<const std::array<double, 3>*, 5> triples{&t.xyz, &t.rpy, &t.via, &t.centre,
                                                            &t.axis};
  for (std::size_t f = 0; f < triples.size(); ++f)
    for (double v : *triples[f])
      if (!std::isfinite(v))
        return refuse(c, AckCode::kBadShape, static_cast<int>(f), v, kCartesianNumber);
  if (!std::isfinite(t.angle)) return refuse(c, AckCode::kBadShape, 5, t.angle, kCartesianNumber);
  for (double v : t.twist)
    if (!std::isfinite(v)) return refuse(c, AckCode::kBadShape, 6, v, kCartesianNumber);
  if (t.frame > CartesianFrame::kTool)
    return refuse(c, AckCode::kBadShape, -1, static_cast<double>(t.frame), kCartesianFrame);
  for (double v : {t.max_speed, t.max_acceleration, t.max_jerk, t.blend_radius})
    if (!(v >= 0.0) || !std::isfinite(v))
      return refuse(c, AckCode::kBadShape, -1, v, kCartesianLimit);
  if (c.kind == CommandKind::kMoveCircular && t.has_via == t.has_centre)
    return refuse(c, AckCode::kBadShape, -1, 0, kCircleForm);
  return std::nullopt;
}

std::optional<CommandAck> check_coupled(const Command& c, const JointArray& q,
                                        const ControllerInfo& info, std::uint8_t what) {
  for (std::size_t k = 0; k < info.coupled_limits.size(); ++k) {
    const CoupledLimitInfo& l = info.coupled_limits[k];
    const double v = coupled_value(l, q);
    if (!(v >= l.min && v <= l.max))
      return refuse(c, AckCode::kOutsideLimits, static_cast<int>(k), v, what);
  }
  return std::nullopt;
}

std::optional<CommandAck> check_positions(const Command& c, const JointArray& q,
                                          const ControllerInfo& info, std::uint8_t what) {
  for (int j = 0; j < c.dofs; ++j) {
    if (!std::isfinite(q[j])) return refuse(c, AckCode::kBadShape, j, q[j], what);
    if (q[j] < info.position_min[j] || q[j] > info.position_max[j])
      return refuse(c, AckCode::kOutsideLimits, j, q[j], what);
  }
  return std::nullopt;
}

const char* cartesian_reason(std::uint8_t detail) {
  return control::cartesian::to_string(static_cast<control::cartesian::Result>(detail));
}

}  // namespace

double step_bound(const ControllerInfo& info, int j, StepMode mode) {
  const auto k = static_cast<std::size_t>(j);
  if (mode == StepMode::kVelocity) return kStepFraction * info.max_velocity.at(k);
  return kStepFraction * (k < info.min_following_error.size() ? info.min_following_error[k] : 0.0);
}

namespace {

std::optional<CommandAck> check_step(const Command& c, const ControllerInfo& info) {
  const int n = static_cast<int>(info.joint_names.size());
  if (c.step_joint < 0 || c.step_joint >= n)
    return refuse(c, AckCode::kBadShape, -1, c.step_joint + 1, kStepJoint);
  if (c.step_mode != StepMode::kPosition && c.step_mode != StepMode::kVelocity)
    return refuse(c, AckCode::kBadShape, c.step_joint, static_cast<double>(c.step_mode),
                  kStepMode);
  if (!std::isfinite(c.step_amplitude) || c.step_amplitude == 0.0)
    return refuse(c, AckCode::kBadShape, c.step_joint, c.step_amplitude, kStepAmplitude);
  if (!(c.step_duration > 0.0 && c.step_duration <= kMaxStepDuration))
    return refuse(c, AckCode::kBadShape, c.step_joint, c.step_duration, kStepDuration);
  if (std::abs(c.step_amplitude) > step_bound(info, c.step_joint, c.step_mode))
    return refuse(c, AckCode::kStepTooLarge, c.step_joint, c.step_amplitude,
                  static_cast<std::uint8_t>(c.step_mode));
  return std::nullopt;
}

}  // namespace

std::optional<CommandAck> check_command(const Command& c, const ControllerInfo& info) {
  if (c.kind == CommandKind::kStep) return check_step(c, info);
  if (c.kind == CommandKind::kMoveLinear || c.kind == CommandKind::kMoveCircular ||
      c.kind == CommandKind::kJogCartesian) {
    if (!(c.speed_scale > 0.0 && c.speed_scale <= 1.0))
      return refuse(c, AckCode::kBadShape, -1, c.speed_scale, kSpeedScale);
    return check_cartesian(c);
  }
  const bool needs_joints = c.kind == CommandKind::kMoveJoints || c.kind == CommandKind::kJog;
  if (!needs_joints) return std::nullopt;
  const int n = static_cast<int>(info.joint_names.size());
  if (c.dofs != n) return refuse(c, AckCode::kBadShape, -1, c.dofs, kJointCount);
  if (!(c.speed_scale > 0.0 && c.speed_scale <= 1.0))
    return refuse(c, AckCode::kBadShape, -1, c.speed_scale, kSpeedScale);
  if (c.kind == CommandKind::kMoveJoints) {
    if (c.waypoint_count < 0 || c.waypoint_count > kMaxWaypoints)
      return refuse(c, AckCode::kBadShape, -1, c.waypoint_count, kWaypointCount);
    for (int w = 0; w < c.waypoint_count; ++w)
      if (auto r =
              check_positions(c, c.waypoints[w], info, kWaypoint)) {  // waypoint number in `state`
        r->state = static_cast<std::uint8_t>(w);
        return r;
      }
    if (auto r = check_positions(c, c.positions, info, kPosition)) return r;
    for (int w = 0; w < c.waypoint_count; ++w)
      if (auto r = check_coupled(c, c.waypoints[w], info, kCoupledWaypoint)) {
        r->state = static_cast<std::uint8_t>(w);
        return r;
      }
    if (auto r = check_coupled(c, c.positions, info, kCoupledTarget)) return r;
  }
  if (c.kind == CommandKind::kJog || c.has_velocities) {
    for (int j = 0; j < n; ++j) {
      const double v = c.velocities[j];
      if (!std::isfinite(v)) return refuse(c, AckCode::kBadShape, j, v, kVelocity);
      if (std::abs(v) > info.max_velocity[j] * c.speed_scale)
        return refuse(c, AckCode::kOutsideLimits, j, v, kVelocity);
    }
  }
  return std::nullopt;
}

namespace {

// What the operator does first, where it is one thing: a motion asked of an arm not enabled,
// anything but a reset asked of one in fault.
const char* next_step(CommandKind kind, ControllerState state) {
  const bool motion = kind == CommandKind::kMoveJoints || kind == CommandKind::kJog ||
                      kind == CommandKind::kHome || kind == CommandKind::kStep ||
                      kind == CommandKind::kMoveLinear || kind == CommandKind::kMoveCircular ||
                      kind == CommandKind::kJogCartesian;
  if (state == ControllerState::kInactive && motion) return " (enable it first: jointctl enable)";
  if (state == ControllerState::kFault && kind != CommandKind::kResetFault &&
      kind != CommandKind::kDisable)
    return " (jointctl reset-fault first, then enable)";
  return "";
}

}  // namespace

std::string describe(const CommandAck& a, const ControllerInfo& info) {
  char buf[256];
  const auto joint = [&](int j) {
    std::string s = "joint " + std::to_string(j + 1);
    if (j >= 0 && j < static_cast<int>(info.joint_names.size()))
      s += " (" + info.joint_names[j] + ")";
    return s;
  };
  const bool has_joint = a.joint >= 0 && a.joint < static_cast<int>(info.joint_names.size());
  switch (a.code) {
    case AckCode::kAccepted: {
      // A note of the loop's own on how it took the command (a Cartesian move queued).
      const std::size_t len = strnlen(a.text.data(), a.text.size());
      return len > 0 ? std::string(a.text.data(), len) : std::string("accepted");
    }
    case AckCode::kBusy:
      return "command queue full: try again";
    case AckCode::kWrongState: {
      const auto kind = static_cast<CommandKind>(a.detail);
      const auto state = static_cast<ControllerState>(a.state);
      std::snprintf(buf, sizeof buf, "%s is not possible in state %s",
                    std::string(to_string(kind)).c_str(), std::string(to_string(state)).c_str());
      return buf + std::string(next_step(kind, state));
    }
    case AckCode::kFaultActive:
      std::snprintf(buf, sizeof buf, "the fault is still present (%s)",
                    std::string(to_string(static_cast<FaultKind>(a.detail))).c_str());
      {
        std::string text =
            has_joint ? std::string(buf) + " on " + joint(a.joint) : std::string(buf);
        const std::size_t len = strnlen(a.text.data(), a.text.size());
        if (len > 0) text += ": " + std::string(a.text.data(), len);
        return text;
      }
    case AckCode::kStillStopping:
      return "the arm is still stopping on its path: reset once it is at rest";
    case AckCode::kInvalidParameter:
      return std::string(a.text.data(), strnlen(a.text.data(), a.text.size()));
    case AckCode::kMoving:
      return (a.value >= 0 && a.value < static_cast<double>(info.param_names.size())
                  ? info.param_names[static_cast<std::size_t>(a.value)]
                  : std::string("this parameter")) +
             " may change only at rest (the motion under way was planned and is supervised "
             "with the old value): stop first";
    case AckCode::kNotHomed:
      return (has_joint ? joint(a.joint) : std::string("a joint")) +
             " not homed (its encoder is incremental): run jointctl home first";
    case AckCode::kPlannerRefused:
      std::snprintf(
          buf, sizeof buf, "the planner refused the move: %s",
          std::string(control::planner::to_string(static_cast<control::planner::Result>(a.detail)))
              .c_str());
      return has_joint ? std::string(buf) + " (" + joint(a.joint) + ")" : std::string(buf);
    case AckCode::kPathOutsideLimits:
      if (a.joint >= 0 && a.joint < static_cast<int>(info.coupled_limits.size())) {
        const CoupledLimitInfo& l = info.coupled_limits[static_cast<std::size_t>(a.joint)];
        std::snprintf(buf, sizeof buf,
                      "the joints' path to the target leaves the coupled limit %s [%.6g, %.6g] "
                      "on the way (try --sync phase for a straight line, or a waypoint)",
                      l.name.c_str(), l.min, l.max);
        return buf;
      }
      return "the planned path leaves a coupled limit";
    case AckCode::kNotAtRest:
      if (!has_joint) return "the arm is moving: a step starts from rest (wait, or stop first)";
      std::snprintf(buf, sizeof buf,
                    "%s still moves (%.3g per s): a step starts from rest (wait, or stop first)",
                    joint(a.joint).c_str(), a.value);
      return buf;
    case AckCode::kStepTooLarge: {
      const auto mode = static_cast<StepMode>(a.detail);
      if (!has_joint) return std::string(to_string(a.code));
      if (mode == StepMode::kVelocity)
        std::snprintf(buf, sizeof buf,
                      "%s: velocity step %.6g above %.6g, half the joint's velocity limit %.6g",
                      joint(a.joint).c_str(), a.value, step_bound(info, a.joint, mode),
                      info.max_velocity[a.joint]);
      else
        std::snprintf(buf, sizeof buf,
                      "%s: step %.6g above %.6g, half the following-error limit at rest %.6g "
                      "(safety: min_following_error)",
                      joint(a.joint).c_str(), a.value, step_bound(info, a.joint, mode),
                      2.0 * step_bound(info, a.joint, mode));
      return buf;
    }
    case AckCode::kStepOutsideLimits:
      if (!has_joint) return std::string(to_string(a.code));
      std::snprintf(buf, sizeof buf, "%s: the step would end at %.6g, outside [%.6g, %.6g]",
                    joint(a.joint).c_str(), a.value, info.position_min[a.joint],
                    info.position_max[a.joint]);
      return buf;
    case AckCode::kCartesianRefused: {
      const std::size_t len = strnlen(a.text.data(), a.text.size());
      return "the Cartesian move is refused: " +
             (len > 0 ? std::string(a.text.data(), len)
                      : std::string(cartesian_reason(a.detail)));
    }
    case AckCode::kBadShape:
    case AckCode::kOutsideLimits:
      break;
  }
  const bool bad = a.code == AckCode::kBadShape;
  switch (a.detail) {
    case kJointCount:
      std::snprintf(buf, sizeof buf, "expected %zu joint values, got %.0f", info.joint_names.size(),
                    a.value);
      return buf;
    case kSpeedScale:
      std::snprintf(buf, sizeof buf, "speed_scale %.6g outside (0, 1]", a.value);
      return buf;
    case kWaypointCount:
      std::snprintf(buf, sizeof buf, "%.0f waypoints: at most %d", a.value, kMaxWaypoints);
      return buf;
    case kPosition:
    case kWaypoint: {
      const std::string what = a.detail == kWaypoint
                                   ? "waypoint " + std::to_string(a.state + 1) + " position"
                                   : std::string("target position");
      if (bad || !has_joint)
        std::snprintf(buf, sizeof buf, "%s: %s %.6g is not a finite number", joint(a.joint).c_str(),
                      what.c_str(), a.value);
      else
        std::snprintf(buf, sizeof buf, "%s: %s %.6g outside [%.6g, %.6g]", joint(a.joint).c_str(),
                      what.c_str(), a.value, info.position_min[a.joint],
                      info.position_max[a.joint]);
      return buf;
    }
    case kVelocity:
      if (bad || !has_joint)
        std::snprintf(buf, sizeof buf, "%s: velocity %.6g is not a finite number",
                      joint(a.joint).c_str(), a.value);
      else
        std::snprintf(buf, sizeof buf, "%s: velocity %.6g above the limit %.6g (x speed_scale)",
                      joint(a.joint).c_str(), a.value, info.max_velocity[a.joint]);
      return buf;
    case kCoupledTarget:
    case kCoupledWaypoint: {
      if (a.joint < 0 || a.joint >= static_cast<int>(info.coupled_limits.size())) break;
      const CoupledLimitInfo& l = info.coupled_limits[static_cast<std::size_t>(a.joint)];
      const std::string what = a.detail == kCoupledWaypoint
                                   ? "waypoint " + std::to_string(a.state + 1)
                                   : std::string("target");
      std::snprintf(buf, sizeof buf, "%s violates the coupled limit %s: %.6g outside [%.6g, %.6g]",
                    what.c_str(), l.name.c_str(), a.value, l.min, l.max);
      return buf;
    }
    case kStepJoint:
      std::snprintf(buf, sizeof buf, "step: joint %.0f outside 1..%zu", a.value,
                    info.joint_names.size());
      return buf;
    case kStepAmplitude:
      std::snprintf(buf, sizeof buf, "%s: step amplitude %.6g: expected a finite number, not 0",
                    joint(a.joint).c_str(), a.value);
      return buf;
    case kStepMode:
      std::snprintf(buf, sizeof buf, "step mode %.0f unknown (known: 0 position, 1 velocity)",
                    a.value);
      return buf;
    case kStepDuration:
      std::snprintf(buf, sizeof buf, "step duration %.6g s outside (0, %.6g]", a.value,
                    kMaxStepDuration);
      return buf;
    case kCartesianNumber:
      std::snprintf(buf, sizeof buf, "Cartesian target: %s has a value that is not a finite number (%g)",
                    a.joint >= 0 && a.joint < 7 ? kCartesianFields[a.joint] : "a field", a.value);
      return buf;
    case kCircleForm:
      return "move_circular needs either a via point or a centre (with an angle), not both";
    case kCartesianLimit:
      std::snprintf(buf, sizeof buf, "a Cartesian limit or blend radius must be a positive number (or 0: the default, no blend), got %g",
                    a.value);
      return buf;
    case kCartesianFrame:
      std::snprintf(buf, sizeof buf, "Cartesian frame %.0f unknown (known: 0 base, 1 tool)", a.value);
      return buf;
    default:
      break;
  }
  return std::string(to_string(a.code));
}

}  // namespace jointd::daemon
