// Time-optimal change of (velocity, acceleration) under acceleration and jerk limits, ignoring
// position: two jerk ramps with an optional hold at an acceleration limit between them. It is
// the two halves of every profile that cruises, the whole of the velocity interface, and the
// building block of the fixed-duration (step 2) search.
#pragma once

#include <algorithm>
#include <cmath>

#include "control/planner/joint_limits.hpp"

namespace jointd::control::planner {

struct VelocityChange {
  double t[3] = {0.0, 0.0, 0.0};  // ramp, hold, ramp
  double j[3] = {0.0, 0.0, 0.0};
  double duration = 0.0;
  double displacement = 0.0;  // position travelled, from velocity v
};

// From (v, a) to (vf, af); always succeeds for a, af within the acceleration limits. (Inline,
// below: step 2 evaluates it in its inner loop.)
inline VelocityChange time_optimal_velocity_change(double v, double a, double vf, double af,
                                                   const JointLimits& limits);

// Its duration only (bit-identical to time_optimal_velocity_change(...).duration), for searches
// that need the time but not the displacement.
inline double time_optimal_velocity_change_duration(double v, double a, double vf, double af,
                                                    const JointLimits& lim);

// Both with the jerk limit's reciprocal given (1.0 / max_jerk, the same number): the searches
// that evaluate them in a loop divide once instead of at every evaluation.
inline VelocityChange time_optimal_velocity_change(double v, double a, double vf, double af,
                                                   const JointLimits& limits, double inv_jerk);
inline double time_optimal_velocity_change_duration(double v, double a, double vf, double af,
                                                    const JointLimits& lim, double inv_jerk);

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

namespace detail {

inline void finish(VelocityChange& c, double v, double a) {
  double p = 0.0;
  c.duration = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double t = c.t[k], j = c.j[k];
    if (t == 0.0) continue;  // leaves the state as it is
    p += t * (v + t * (0.5 * a + t * j * (1.0 / 6.0)));
    v += t * (a + 0.5 * j * t);
    a += j * t;
    c.duration += t;
  }
  c.displacement = p;
}

// Phase times and jerks of the time-optimal change (duration and displacement left to finish).
inline void optimal_change_phases(double v, double a, double vf, double af, const JointLimits& lim,
                                  double inv_j, VelocityChange& c) {
  const double J = lim.max_jerk;
  // Velocity reached by ramping straight from a to af: above it we must go up first.
  const double v_direct = v + std::fabs(af - a) * (a + af) * (0.5 * inv_j);
  if (vf >= v_direct) {
    // Up: a -> peak (+J), hold, peak -> af (-J).  dv = (2 peak^2 - a^2 - af^2) / 2J.
    const double peak2 = J * (vf - v) + 0.5 * (a * a + af * af);
    double peak = std::sqrt(std::max(peak2, 0.0));
    peak = std::max(peak, std::max(a, af));
    double hold = 0.0;
    if (peak > lim.max_acceleration) {
      peak = lim.max_acceleration;
      hold = (vf - v - (2.0 * peak * peak - a * a - af * af) * (0.5 * inv_j)) / peak;
      hold = std::max(hold, 0.0);
    }
    c.t[0] = std::max((peak - a) * inv_j, 0.0);
    c.t[1] = hold;
    c.t[2] = std::max((peak - af) * inv_j, 0.0);
    c.j[0] = J;
    c.j[2] = -J;
  } else {
    const double peak2 = J * (v - vf) + 0.5 * (a * a + af * af);
    double peak = -std::sqrt(std::max(peak2, 0.0));
    peak = std::min(peak, std::min(a, af));
    double hold = 0.0;
    if (peak < lim.min_acceleration) {
      peak = lim.min_acceleration;
      hold = (vf - v + (2.0 * peak * peak - a * a - af * af) * (0.5 * inv_j)) / peak;
      hold = std::max(hold, 0.0);
    }
    c.t[0] = std::max((a - peak) * inv_j, 0.0);
    c.t[1] = hold;
    c.t[2] = std::max((af - peak) * inv_j, 0.0);
    c.j[0] = -J;
    c.j[2] = J;
  }
}

}  // namespace detail

inline VelocityChange time_optimal_velocity_change(double v, double a, double vf, double af,
                                                   const JointLimits& lim, double inv_jerk) {
  VelocityChange c;
  detail::optimal_change_phases(v, a, vf, af, lim, inv_jerk, c);
  detail::finish(c, v, a);
  return c;
}

inline VelocityChange time_optimal_velocity_change(double v, double a, double vf, double af,
                                                   const JointLimits& lim) {
  return time_optimal_velocity_change(v, a, vf, af, lim, 1.0 / lim.max_jerk);
}

inline double time_optimal_velocity_change_duration(double v, double a, double vf, double af,
                                                    const JointLimits& lim, double inv_jerk) {
  VelocityChange c;
  detail::optimal_change_phases(v, a, vf, af, lim, inv_jerk, c);
  // Summed in the same order as finish(), so it equals time_optimal_velocity_change().duration.
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d += c.t[k];
  return d;
}

inline double time_optimal_velocity_change_duration(double v, double a, double vf, double af,
                                                    const JointLimits& lim) {
  return time_optimal_velocity_change_duration(v, a, vf, af, lim, 1.0 / lim.max_jerk);
}

}  // namespace jointd::control::planner
