// Time-optimal change of (velocity, acceleration) under acceleration and jerk limits, ignoring
// position: two jerk ramps with an optional hold at an acceleration limit between them. It is
// the two halves of every profile that cruises, the whole of the velocity interface, and the
// building block of the fixed-duration (step 2) search.
#pragma once

#include "control/planner/joint_limits.hpp"

namespace jointd::control::planner {

struct VelocityChange {
  double t[3] = {0.0, 0.0, 0.0};  // ramp, hold, ramp
  double j[3] = {0.0, 0.0, 0.0};
  double duration = 0.0;
  double displacement = 0.0;  // position travelled, from velocity v
};

// From (v, a) to (vf, af); always succeeds for a, af within the acceleration limits.
VelocityChange time_optimal_velocity_change(double v, double a, double vf, double af,
                                            const JointLimits& limits);

// Its duration only (bit-identical to time_optimal_velocity_change(...).duration), for searches
// that need the time but not the displacement.
double time_optimal_velocity_change_duration(double v, double a, double vf, double af,
                                             const JointLimits& lim);

// From (v, a) to (vf, af) in exactly duration T (ramp, hold at a peak below the limit, ramp).
// Returns false if no such two-ramp profile exists.
bool velocity_change_in_duration(double v, double a, double vf, double af, double T,
                                 const JointLimits& limits, VelocityChange& out);

// Durations for which no change from (v, a) to (vf, af) exists: with a and af of one sign the
// velocity gained in time T is at least (at most, mirrored) that of ramping towards the other
// sign and back, and that least gain first grows with T (the ramps get longer) before the hold
// beyond zero acceleration makes it fall. Writes the open interval (lower, upper) and returns
// true if there is one. Exact: the bound is the pointwise envelope max(a - J t, af - J (T - t),
// a_min) of every jerk-limited acceleration.
bool velocity_change_blocked_interval(double v, double a, double vf, double af,
                                      const JointLimits& limits, double& lower, double& upper);

}  // namespace jointd::control::planner
