#include "protocol/controller_state.hpp"

namespace jointd::protocol {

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
    case MotionState::kHoming:
      return "homing";
    case MotionState::kStepping:
      return "stepping";
  }
  return "unknown";
}

}  // namespace jointd::protocol
