// Step 2 for one joint: a profile that reaches the target in exactly a given duration T
// (T at least the joint's minimum and outside its blocked intervals), used by time
// synchronization. Primary family: time-optimal velocity change to a cruise velocity v_c, cruise,
// time-optimal change to the target. Its ramp time is concave between closed-form breakpoints
// in v_c and the end position grows monotonically with v_c, so the feasible v_c intervals and
// the root come from a few bracketed Illinois solves on closed-form evaluations (no grid).
// Fallback near the minimum duration (profiles that never pass through zero acceleration): the
// time-optimal profile under a reduced jerk limit, found by Illinois steps on log(jerk).
#pragma once

#include "control/planner/joint_limits.hpp"
#include "control/planner/profile.hpp"

namespace jointd::control::planner {

// Joint position limits a step-2 profile has to respect (all of it, not only its ends).
struct PositionRange {
  double min = 0.0, max = 0.0;
};

// With `range`, a profile leaving it is not returned: the next solution of the family is
// tried, and false means none of them stays inside. On false, out is unspecified.
// brake: the start's brake, finalized from start (ExtremalProfiles::brake, which step 1 has
// already computed for this joint); without it, it is computed here.
bool fixed_duration_profile(const JointState& start, const JointState& target,
                            const JointLimits& limits, double duration, Profile& out,
                            const PositionRange* range = nullptr, const Profile* brake = nullptr);

}  // namespace jointd::control::planner
