#include "control/planner/result.hpp"

namespace jointd::control::planner {

const char* to_string(Result result) {
  switch (result) {
    case Result::kWorking: return "working";
    case Result::kFinished: return "finished";
    case Result::kErrorInvalidInput: return "invalid_input";
    case Result::kErrorNaN: return "nan_input";
    case Result::kErrorNonPositiveLimit: return "non_positive_limit";
    case Result::kErrorTargetVelocity: return "target_velocity_outside_limits";
    case Result::kErrorTargetAcceleration: return "target_acceleration_outside_limits";
    case Result::kErrorPositionLimits: return "position_limits";
    case Result::kErrorDurationOverflow: return "duration_overflow";
    case Result::kErrorSynchronization: return "synchronization_failed";
    case Result::kErrorCalculation: return "calculation_failed";
  }
  return "unknown";
}

const char* explain(Result result) {
  switch (result) {
    case Result::kWorking: return "the trajectory is running";
    case Result::kFinished: return "the target is reached";
    case Result::kErrorInvalidInput:
      return "invalid input: the number of joints or of waypoints is out of range";
    case Result::kErrorNaN: return "a value is not a finite number";
    case Result::kErrorNonPositiveLimit:
      return "a limit is not positive (max_* must be > 0, min_* < 0, position min < max)";
    case Result::kErrorTargetVelocity:
      return "the target velocity is outside [min_velocity, max_velocity]";
    case Result::kErrorTargetAcceleration:
      return "the target acceleration is outside the limits, or cannot be reached together "
             "with the target velocity";
    case Result::kErrorPositionLimits:
      return "the current or target position is outside the position limits, or the target "
             "cannot be reached within them";
    case Result::kErrorDurationOverflow: return "the trajectory would be longer than supported";
    case Result::kErrorSynchronization: return "no common duration for the joints was found";
    case Result::kErrorCalculation: return "no valid profile was found";
  }
  return "unknown planner result";
}

}  // namespace jointd::control::planner
