#include "daemon/api/controller_state.hpp"

namespace jointd::daemon {

std::string_view to_string(ControllerState s) {
  switch (s) {
    case ControllerState::kUnconfigured:
      return "unconfigured";
    case ControllerState::kBooting:
      return "booting";
    case ControllerState::kInactive:
      return "inactive";
    case ControllerState::kEnabling:
      return "enabling";
    case ControllerState::kActive:
      return "active";
    case ControllerState::kStopping:
      return "stopping";
    case ControllerState::kFault:
      return "fault";
    case ControllerState::kShutdown:
      return "shutdown";
  }
  return "unknown";
}

std::string_view to_string(MotionState s) {
  switch (s) {
    case MotionState::kIdle:
      return "idle";
    case MotionState::kMoving:
      return "moving";
    case MotionState::kJogging:
      return "jogging";
    case MotionState::kStopping:
      return "stopping";
  }
  return "unknown";
}

std::string_view to_string(FaultKind f) {
  switch (f) {
    case FaultKind::kNone:
      return "none";
    case FaultKind::kFollowingError:
      return "following_error";
    case FaultKind::kPositionLimit:
      return "position_limit";
    case FaultKind::kVelocityLimit:
      return "velocity_limit";
    case FaultKind::kDriveFault:
      return "drive_fault";
    case FaultKind::kCommunication:
      return "communication";
    case FaultKind::kEmergency:
      return "emergency";
    case FaultKind::kTransmission:
      return "transmission";
    case FaultKind::kOverrun:
      return "overrun";
    case FaultKind::kEnableTimeout:
      return "enable_timeout";
    case FaultKind::kQuickStop:
      return "quick_stop";
  }
  return "unknown";
}

}  // namespace jointd::daemon
