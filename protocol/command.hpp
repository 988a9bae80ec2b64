// A command to the controller (jointd/command), as the real-time thread receives it: a plain
// fixed-size struct that travels through an SPSC ring. The bridge validates the shape (counts,
// finite numbers, limits) before the loop sees it; the loop checks what only it knows (state).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "kinematics/types.hpp"

namespace jointd::protocol {

// The protocol's own joint arrays and waypoint count (the planner's JointArray and kMaxWaypoints
// are the same type and number: daemon/command_check.hpp checks it), so a client needs no
// planner for them.
inline constexpr int kMaxWaypoints = 16;
using JointArray = std::array<double, kMaxJoints>;

enum class CommandKind : std::uint8_t {
  kEnable,      // kInactive → kEnabling → kActive (holding where the arm is)
  kDisable,     // kActive → kInactive (jerk-limited stop first if moving)
  kMoveJoints,  // plan to target positions (optionally through waypoints, to a moving target)
  kJog,         // reach joint velocities (velocity interface); zero velocities = stop
  kStop,        // jerk-limited stop, stay active
  kQuickStop,   // drives' quick stop (CiA 402), controller → kFault(kQuickStop)
  kResetFault,  // kFault → kInactive, when the cause is gone
  kHome,        // kActive at rest: home the drives that need it, one after another
  kSetParams,   // a live parameter change, checked off the loop (daemon/params), applied
                // between two cycles; queued by Controller::submit_change only
  kStep,        // kActive at rest: one joint's setpoint stepped past the planner (step test)
  kMoveLinear,    // at rest: the tool point on a straight line to a pose (docs/cartesian.md)
  kMoveCircular,  // at rest: the tool point on an arc (through a via point, or centre + angle)
  kJogCartesian,  // the tool at a twist (cartesian.twist, in cartesian.frame); renewed like kJog
};
std::string_view to_string(CommandKind k);

enum class SyncMode : std::uint8_t { kTime, kPhase, kNone };

// kStep: what steps — the joint's position setpoint (held there), or its velocity setpoint
// (held for step_duration, the position integrating it; then a jerk-limited stop).
enum class StepMode : std::uint8_t { kPosition, kVelocity };
// A step's bounds (kStep): a position step at most half the joint's following-error limit at
// rest (the step is that following error at first; the other half is the margin for its
// overshoot), a velocity step at most half the joint's velocity limit, held 0 < T <= 10 s
// (step_bound, daemon/command_check.hpp).
inline constexpr double kStepFraction = 0.5;
inline constexpr double kMaxStepDuration = 10.0;
// The frame a Cartesian command's numbers are in: the base (the robot file's world frame), or the
// tool's frame where the command starts (for a jog: the tool's frame as it turns).
enum class CartesianFrame : std::uint8_t { kBase, kTool };

// A Cartesian move's target (m and rad, in `frame`; rpy as in ROS/URDF: R = Rz(y)·Ry(p)·Rx(r)).
// Limits left at 0 take the robot file's (tool: limits:); speed_scale scales them and the joints'.
struct CartesianTarget {
  std::array<double, 3> xyz{};  // the end point (kMoveCircular with has_centre: unused)
  std::array<double, 3> rpy{};
  bool has_rpy = false;  // false: the orientation at the start is kept
  // kMoveCircular: through via (has_via), or about centre by angle around axis (right-handed).
  bool has_via = false, has_centre = false;
  std::array<double, 3> via{}, centre{}, axis{0.0, 0.0, 1.0};
  double angle = 0.0;
  bool orientation_follows_path = false;  // the orientation turns with the arc
  double max_speed = 0.0, max_acceleration = 0.0, max_jerk = 0.0;  // m/s, m/s², m/s³
  bool trapezoid = false;  // the speed profile's acceleration steps (comparison only)
  // kMoveLinear / kMoveCircular: a move sent while this one runs starts this far (m) before its
  // end and is blended into it without stopping (0: it starts from this one's end, at rest).
  double blend_radius = 0.0;
  // kJogCartesian: [vx, vy, vz] m/s of the tool point and [wx, wy, wz] rad/s about it.
  std::array<double, 6> twist{};
  CartesianFrame frame = CartesianFrame::kBase;
  bool operator==(const CartesianTarget&) const = default;
};

struct Command {
  std::uint64_t id = 0;  // chosen by the client; echoed in the ack
  CommandKind kind = CommandKind::kStop;
  int dofs = 0;             // entries used in the arrays (must equal the arm's joints)
  JointArray positions{};   // kMoveJoints: target q (rad / m)
  JointArray velocities{};  // kMoveJoints: target q̇ (optional), kJog: q̇ to reach
  bool has_velocities = false;
  double speed_scale = 1.0;  // (0, 1]: fraction of velocity, acceleration and jerk limits
  SyncMode synchronization = SyncMode::kTime;
  int waypoint_count = 0;  // kMoveJoints: passed through without stopping, in order
  std::array<JointArray, kMaxWaypoints> waypoints{};
  // kStep (jointctl step): every supervision stays on; the bridge bounds the amplitude
  // (command_check.hpp), the loop checks rest and the step's end against the limits.
  int step_joint = -1;            // index
  double step_amplitude = 0.0;    // rad (m), or rad/s (m/s) for StepMode::kVelocity
  StepMode step_mode = StepMode::kPosition;
  double step_duration = 0.0;     // s: the step's window (velocity: how long it is held)
  CartesianTarget cartesian;  // kMoveLinear / kMoveCircular / kJogCartesian
  // Set by Controller::submit only: the command port planned this Cartesian move before it was
  // queued (Controller::PlannedMove); never from outside.
  bool planned = false;
};

enum class AckCode : std::uint8_t {
  kAccepted,
  kBadShape,        // wrong joint count, NaN / inf, speed_scale outside (0, 1], too many waypoints
  kOutsideLimits,   // a target / waypoint position or velocity outside the joint's limits
  kWrongState,      // e.g. move while not active, enable while faulted
  kPlannerRefused,  // the planner returned an error for this request
  kPathOutsideLimits,  // the planned path leaves a coupled limit (joint = the limit's index)
  kBusy,               // the command ring was full
  kFaultActive,        // reset_fault while the cause is still present
  kStillStopping,      // reset_fault while the fault's stop is still bringing the arm to rest
  kNotHomed,           // a motion before the joint's incremental encoder was homed (joint)
  kInvalidParameter,   // a live parameter change refused by its checks (text: the sentence)
  kMoving,             // a parameter that may change only at rest, while the arm moves (value:
                       // the parameter's index, ControllerInfo.param_names)
  kNotAtRest,          // a step while a joint still moves (joint, value = its speed)
  kStepTooLarge,       // a step's amplitude above its bound (joint, value = the amplitude)
  kStepOutsideLimits,  // where the step ends is outside the joint's limits (joint, value)
  kCartesianRefused,   // a Cartesian path that cannot be done: detail = cartesian::Result, text
};
std::string_view to_string(AckCode c);

struct CommandAck {
  std::uint64_t id = 0;
  AckCode code = AckCode::kAccepted;
  int joint = -1;           // the joint the reason is about (−1: none)
  double value = 0.0;       // the offending value, if any
  std::uint8_t state = 0;   // ControllerState when the command was taken or refused
  std::uint8_t detail = 0;  // kPlannerRefused: control::planner::Result; kWrongState: CommandKind
  // kFaultActive after a node's re-boot failed: its report line ("bus can0 node 4 (j4): failed
  // at wait for boot-up: ..."), NUL-terminated; empty otherwise.
  std::array<char, 224> text{};
  bool accepted() const { return code == AckCode::kAccepted; }
};

}  // namespace jointd::protocol
