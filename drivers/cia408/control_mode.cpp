#include "drivers/cia408/control_mode.hpp"

namespace jointd::cia408 {

std::string_view to_string(ControlMode m) {
  switch (m) {
    case ControlMode::kNone:
      return "none";
    case ControlMode::kSpoolOpenLoop:
      return kModeNames[0];
    case ControlMode::kSpoolClosedLoop:
      return kModeNames[1];
    case ControlMode::kPressureFlow:
      return "pressure_flow";
    case ControlMode::kAxisVelocity:
      return "axis_velocity";
    case ControlMode::kAxisPosition:
      return kModeNames[2];
    case ControlMode::kFlow:
      return "flow";
  }
  return "?";
}

std::optional<ControlMode> mode_from_name(std::string_view name) {
  if (name == kModeNames[0]) return ControlMode::kSpoolOpenLoop;
  if (name == kModeNames[1]) return ControlMode::kSpoolClosedLoop;
  if (name == kModeNames[2]) return ControlMode::kAxisPosition;
  return std::nullopt;
}

}  // namespace jointd::cia408
