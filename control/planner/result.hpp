// Outcome of planning and of each online cycle. Errors carry the reason; the real-time
// cycle never throws.
#pragma once

namespace jointd::control::planner {

enum class Result {
  kWorking,   // trajectory running
  kFinished,  // target reached
  kErrorInvalidInput,          // degrees of freedom out of range, bad waypoint count
  kErrorNaN,                   // a non-finite number in the input
  kErrorNonPositiveLimit,      // max_* <= 0, min_* >= 0, or position min >= max
  kErrorTargetVelocity,        // target velocity outside [min_velocity, max_velocity]
  kErrorTargetAcceleration,    // target acceleration outside limits, or (v, a) not reachable
  kErrorPositionLimits,        // current/target outside, or target unreachable within them
  kErrorDurationOverflow,      // trajectory longer than the supported maximum
  kErrorSynchronization,       // no common duration found (should not happen)
  kErrorCalculation,           // no valid profile found (should not happen)
};

// Stable lower-case names used in logs and by `jointctl plan` ("ok" for success).
const char* to_string(Result result);
// The reason as a sentence for people ("the target velocity is outside [min_velocity,
// max_velocity]"), the text jointctl plan puts in its "error".
const char* explain(Result result);

inline bool is_error(Result r) { return r != Result::kWorking && r != Result::kFinished; }

}  // namespace jointd::control::planner
