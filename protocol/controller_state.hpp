// The controller's lifecycle as users see it (status, events, jointctl), after ros2_control's
// configure → activate → error, made concrete for a CANopen arm:
//   kUnconfigured → kBooting (NMT + SDO configuration of every drive) → kInactive (drives
//   operational on the bus, power stage off) → kEnabling (CiA 402 walk to operation enabled)
//   → kActive (holding or moving) → kStopping (jerk-limited stop, then kActive holding)
//   any state → kFault (the safety supervisor's reaction ran; reset_fault → kInactive)
//   → kShutdown (the daemon is leaving: drives disabled).
#pragma once

#include <cstdint>
#include <string_view>

#include "control/safety/fault_kind.hpp"

namespace jointd::protocol {

enum class ControllerState : std::uint8_t {
  kUnconfigured,
  kBooting,
  kInactive,
  kEnabling,
  kActive,
  kStopping,
  kFault,
  kShutdown,
};
std::string_view to_string(ControllerState s);

// What the arm is doing while kActive / kStopping.
enum class MotionState : std::uint8_t {
  kIdle,      // holding the last setpoint
  kMoving,    // following a planned trajectory
  kJogging,   // following a velocity target
  kStopping,  // braking to rest with the jerk limits
  kHoming,    // the drives that need it search their home, one after another
  kStepping,  // a step test: one joint's setpoint stepped past the planner (Command kStep)
};
std::string_view to_string(MotionState s);

// Why the supervisor faulted the controller (control/safety/fault_kind.hpp).
using control::safety::FaultKind;
using control::safety::to_string;

}  // namespace jointd::protocol
