// Shared helpers for the planner tests: seeded random requests spanning orders of magnitude,
// and an independent check of a finished trajectory (limits, continuity, end state).
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "control/planner/input_parameter.hpp"
#include "control/planner/input_validation.hpp"
#include "control/planner/trajectory.hpp"

namespace jointd::control::planner::test {

struct Rng {
  std::mt19937_64 gen;
  explicit Rng(std::uint64_t seed) : gen(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  double log_uniform(double lo_exp, double hi_exp) { return std::pow(10.0, uniform(lo_exp, hi_exp)); }
  bool coin() { return uniform(0, 1) < 0.5; }
};

// Six joints with different limits and a target for each (the online planner's and the path
// stop's tests).
inline InputParameter six_axis() {
  InputParameter in;
  in.dofs = 6;
  for (int i = 0; i < 6; ++i) {
    in.max_velocity[i] = 1.0 + 0.2 * i;
    in.max_acceleration[i] = 3.0 - 0.3 * i;
    in.max_jerk[i] = 20.0 + 5 * i;
    in.target_position[i] = 0.5 * (i + 1) * (i % 2 ? -1 : 1);
  }
  return in;
}

// A random request: limits log-uniform over `decades` (centred on 1), asymmetric lower limits
// sometimes, a start state inside the limits (sometimes needing a brake), target at rest or
// moving.
inline InputParameter random_request(Rng& rng, int dofs, bool moving_target, double decades = 1.5) {
  InputParameter in;
  in.dofs = dofs;
  in.has_min_velocity = rng.coin();
  in.has_min_acceleration = rng.coin();
  for (int i = 0; i < dofs; ++i) {
    const double v = rng.log_uniform(-decades, decades);
    const double a = rng.log_uniform(-decades, decades);
    const double j = rng.log_uniform(-decades, decades);
    in.max_velocity[i] = v;
    in.max_acceleration[i] = a;
    in.max_jerk[i] = j;
    in.min_velocity[i] = -v * rng.uniform(0.3, 1.5);
    in.min_acceleration[i] = -a * rng.uniform(0.3, 1.5);
    const JointLimits l = joint_limits(in, i);
    // Keep the natural time scale bounded: positions a few "cruise lengths".
    const double T = rng.uniform(0.1, 3.0) * (v / a + a / j + 1.0);
    in.current_position[i] = rng.uniform(-1, 1) * v * T;
    in.target_position[i] = rng.uniform(-1, 1) * v * T;
    in.current_velocity[i] = rng.coin() ? rng.uniform(l.min_velocity, l.max_velocity) : 0.0;
    in.current_acceleration[i] =
        rng.coin() ? rng.uniform(l.min_acceleration, l.max_acceleration) : 0.0;
    // Bound the unavoidable velocity overshoot of a brake (a^2/2J) to a few velocity ranges,
    // so brakes stay physically sensible across the decades of limits.
    const double a_cap = std::sqrt(2.0 * j * 2.0 * (l.max_velocity - l.min_velocity));
    in.current_acceleration[i] = std::clamp(in.current_acceleration[i], -a_cap, a_cap);
    if (moving_target) {
      double vf = rng.uniform(l.min_velocity, l.max_velocity);
      double af = rng.coin() ? rng.uniform(l.min_acceleration, l.max_acceleration) : 0.0;
      if (af > 0.0 && vf - af * af / (2 * j) < l.min_velocity) af = 0.0;
      if (af < 0.0 && vf + af * af / (2 * j) > l.max_velocity) af = 0.0;
      in.target_velocity[i] = vf;
      in.target_acceleration[i] = af;
    }
  }
  return in;
}

// Checks a trajectory against the request. Exact per-phase extrema for the limits; if
// sample_dt > 0 also samples (at that step) for continuity and limits. Returns "" if fine.
inline std::string check_trajectory(const InputParameter& in, const Trajectory& traj,
                                    double sample_dt, double limit_tol = 1e-9,
                                    double end_tol = 1e-8) {
  for (int i = 0; i < in.dofs; ++i) {
    const Profile& p = traj.profiles[i];
    const JointLimits l = joint_limits(in, i);
    // Limits apply once the brake (if any) has ended.
    const double tol_v = limit_tol * std::max(1.0, l.max_velocity - l.min_velocity);
    const double tol_a = limit_tol * std::max(1.0, l.max_acceleration - l.min_acceleration);
    for (int k = Profile::kBrakePhases; k < Profile::kPhases; ++k) {
      if (p.t[k] < 0) return "negative phase duration";
      if (std::fabs(p.j[k]) > l.max_jerk * (1 + 1e-12)) return "jerk above limit";
      for (double a : {p.a[k], p.a[k + 1]})
        if (a > l.max_acceleration + tol_a || a < l.min_acceleration - tol_a)
          return "acceleration limit, joint " + std::to_string(i);
      double vs[3] = {p.v[k], p.v[k + 1], p.v[k]};
      if (p.j[k] != 0.0) {
        const double tz = -p.a[k] / p.j[k];
        if (tz > 0 && tz < p.t[k]) vs[2] = p.v[k] + p.a[k] * tz + 0.5 * p.j[k] * tz * tz;
      }
      for (double v : vs)
        if (v > l.max_velocity + tol_v || v < l.min_velocity - tol_v)
          return "velocity limit, joint " + std::to_string(i) + " v=" + std::to_string(v);
    }
    if (in.control_interface == ControlInterface::kPosition) {
      const double e = Profile::kPhases;
      if (std::fabs(p.p[static_cast<int>(e)] - in.target_position[i]) > end_tol)
        return "end position off by " +
               std::to_string(p.p[Profile::kPhases] - in.target_position[i]);
    }
    if (std::fabs(p.v[Profile::kPhases] - in.target_velocity[i]) > end_tol)
      return "end velocity off";
    if (std::fabs(p.a[Profile::kPhases] - in.target_acceleration[i]) > end_tol)
      return "end acceleration off";
    if (in.synchronization != Synchronization::kNone &&
        std::fabs(p.duration - traj.duration) > 1e-9 * (1 + traj.duration))
      return "joint " + std::to_string(i) + " not synchronized";
  }
  if (sample_dt > 0.0) {
    JointArray pos{}, vel{}, acc{}, jerk{}, ppos{}, pvel{}, pacc{};
    traj.at_time(0.0, ppos, pvel, pacc, jerk);
    double brake_end = 0.0;
    for (int i = 0; i < in.dofs; ++i)
      brake_end = std::max(brake_end, traj.profiles[i].brake_duration());
    const int steps = static_cast<int>(std::ceil(traj.duration / sample_dt));
    for (int s = 1; s <= steps; ++s) {
      const double t = std::min(s * sample_dt, traj.duration);
      traj.at_time(t, pos, vel, acc, jerk);
      for (int i = 0; i < in.dofs; ++i) {
        const JointLimits l = joint_limits(in, i);
        const double dt = sample_dt;
        // Continuity: a step can change the state only as far as bounded jerk allows.
        const double amax = std::max({l.max_acceleration, -l.min_acceleration,
                                      std::fabs(in.current_acceleration[i])});
        if (std::fabs(acc[i] - pacc[i]) > l.max_jerk * dt * (1 + 1e-9) + 1e-12)
          return "acceleration jump at t=" + std::to_string(t);
        if (std::fabs(vel[i] - pvel[i]) > (amax + l.max_jerk * dt) * dt * (1 + 1e-9) + 1e-12)
          return "velocity jump at t=" + std::to_string(t);
        // Without synchronization a joint that is done keeps moving at zero jerk; its limits
        // are its own business from then on.
        const bool own_part = in.synchronization != Synchronization::kNone ||
                              t <= traj.profiles[i].duration;
        if (own_part && t >= traj.profiles[i].brake_duration()) {
          const double tol_v = limit_tol * std::max(1.0, l.max_velocity - l.min_velocity);
          const double tol_a = limit_tol * std::max(1.0, l.max_acceleration - l.min_acceleration);
          if (vel[i] > l.max_velocity + tol_v || vel[i] < l.min_velocity - tol_v)
            return "sampled velocity limit at t=" + std::to_string(t);
          if (acc[i] > l.max_acceleration + tol_a || acc[i] < l.min_acceleration - tol_a)
            return "sampled acceleration limit at t=" + std::to_string(t);
        }
      }
      ppos = pos;
      pvel = vel;
      pacc = acc;
    }
  }
  return "";
}

inline std::string describe(const InputParameter& in) {
  std::string s;
  char buf[512];
  for (int i = 0; i < in.dofs; ++i) {
    const JointLimits l = joint_limits(in, i);
    std::snprintf(buf, sizeof buf,
                  "[j%d p %.17g v %.17g a %.17g -> p %.17g v %.17g a %.17g | v %.17g..%.17g a "
                  "%.17g..%.17g j %.17g] ",
                  i, in.current_position[i], in.current_velocity[i], in.current_acceleration[i],
                  in.target_position[i], in.target_velocity[i], in.target_acceleration[i],
                  l.min_velocity, l.max_velocity, l.min_acceleration, l.max_acceleration,
                  l.max_jerk);
    s += buf;
  }
  return s;
}

}  // namespace jointd::control::planner::test
