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

namespace jointd::daemon {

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
};
std::string_view to_string(MotionState s);

// Why the supervisor faulted the controller (the first cause; later ones are events).
enum class FaultKind : std::uint8_t {
  kNone,
  kFollowingError,  // |q_d − q| above the joint's limit
  kPositionLimit,   // measured joint position outside [min, max] (+ margin)
  kVelocityLimit,   // measured joint velocity above its limit (+ margin)
  kDriveFault,      // a drive reports CiA 402 fault / fault reaction active
  kCommunication,   // heartbeat lost, TPDOs stale, node rebooted, bus off
  kEmergency,       // an EMCY (other than "error reset") from a drive
  kTransmission,    // motor → joint map failed (encoder not referenced, outside its range)
  kOverrun,         // the cycle missed its deadline too many times in a row
  kEnableTimeout,   // a drive did not reach "operation enabled" in time
  kQuickStop,       // an operator quick stop (quick stop is a fault state: reset to go on)
};
std::string_view to_string(FaultKind f);

}  // namespace jointd::daemon
