#include "protocol/command.hpp"

namespace jointd::protocol {

std::string_view to_string(CommandKind k) {
  switch (k) {
    case CommandKind::kEnable:
      return "enable";
    case CommandKind::kDisable:
      return "disable";
    case CommandKind::kMoveJoints:
      return "move_joints";
    case CommandKind::kJog:
      return "jog";
    case CommandKind::kStop:
      return "stop";
    case CommandKind::kQuickStop:
      return "quick_stop";
    case CommandKind::kResetFault:
      return "reset_fault";
    case CommandKind::kHome:
      return "home";
    case CommandKind::kSetParams:
      return "set_param";
    case CommandKind::kStep:
      return "step";
    case CommandKind::kMoveLinear:
      return "move_linear";
    case CommandKind::kMoveCircular:
      return "move_circular";
    case CommandKind::kJogCartesian:
      return "jog_cartesian";
  }
  return "unknown";
}

std::string_view to_string(AckCode c) {
  switch (c) {
    case AckCode::kAccepted:
      return "accepted";
    case AckCode::kBadShape:
      return "bad_shape";
    case AckCode::kOutsideLimits:
      return "outside_limits";
    case AckCode::kWrongState:
      return "wrong_state";
    case AckCode::kPlannerRefused:
      return "planner_refused";
    case AckCode::kPathOutsideLimits:
      return "path_outside_limits";
    case AckCode::kBusy:
      return "busy";
    case AckCode::kFaultActive:
      return "fault_active";
    case AckCode::kStillStopping:
      return "still_stopping";
    case AckCode::kNotHomed:
      return "not_homed";
    case AckCode::kInvalidParameter:
      return "invalid_parameter";
    case AckCode::kMoving:
      return "moving";
    case AckCode::kNotAtRest:
      return "not_at_rest";
    case AckCode::kStepTooLarge:
      return "step_too_large";
    case AckCode::kStepOutsideLimits:
      return "step_outside_limits";
    case AckCode::kCartesianRefused:
      return "cartesian_refused";
  }
  return "unknown";
}

}  // namespace jointd::protocol
