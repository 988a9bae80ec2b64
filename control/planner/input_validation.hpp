// Checks a planning request before any calculation: every reason a request can be refused,
// as a Result code (and the offending joint, for messages).
#pragma once

#include "control/planner/input_parameter.hpp"
#include "control/planner/joint_limits.hpp"
#include "control/planner/result.hpp"

namespace jointd::control::planner {

struct ValidationError {
  Result result = Result::kWorking;
  int joint = -1;  // -1: not joint specific
};

ValidationError validate_input(const InputParameter& in);

// The planner's view of joint i's limits (lower limits default to the negated upper ones).
JointLimits joint_limits(const InputParameter& in, int i);
// Joint i's current state and target state from the request.
JointState start_of(const InputParameter& in, int i);
JointState target_of(const InputParameter& in, int i);

}  // namespace jointd::control::planner
