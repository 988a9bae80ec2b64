// Step 2's second family: four full-jerk ramps that alternate, up-down-up-down (or mirrored),
// with each of the three turning accelerations either passed through or held at its limit
// (the peaks at a_max, the valley at a_min). It takes the durations where the cruise family
// has none: the acceleration turns in the middle without coming back to zero (a valley above
// zero, or one held at the limit), e.g. between t_min and a blocked interval.
//
// For a duration T the unknowns are three of {a1, a2, a3, h1, h2, h3} (turning accelerations
// and holds); the duration and the end velocity fix two of them in closed form (a quadratic),
// which leaves a one-parameter curve on which the end position is solved by sampling for sign
// changes and regula falsi.
#pragma once

#include "control/planner/joint_limits.hpp"
#include "control/planner/profile.hpp"

namespace jointd::control::planner {

// Profiles of main duration T from the state after base's brake (phases kept from base) to
// target, every one within the limits and reaching the target; at most `capacity` are written.
// Returns how many. Allocation-free, bounded work (26 curves, a fixed number of samples each).
int four_ramp_profiles(const Profile& base, const JointState& target, const JointLimits& limits,
                       double T, Profile* out, int capacity);

}  // namespace jointd::control::planner
