#include "control/planner/trajectory_calculator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/planner/brake.hpp"
#include "control/planner/fixed_duration_profile.hpp"
#include "control/planner/input_validation.hpp"
#include "control/planner/velocity_change.hpp"

namespace jointd::control::planner {

namespace {

bool within_position_limits(const InputParameter& in, const Trajectory& traj, int i) {
  if (!in.has_position_limits) return true;
  const PositionExtrema e = traj.position_extrema(i);
  const double tol = 1e-12 * (1.0 + in.position_max[i] - in.position_min[i]);
  return e.min >= in.position_min[i] - tol && e.max <= in.position_max[i] + tol;
}

bool all_within_position_limits(const InputParameter& in, const Trajectory& traj) {
  for (int i = 0; i < in.dofs; ++i)
    if (!within_position_limits(in, traj, i)) return false;
  return true;
}

// Copies the joints in use (the rest of out is not read: every query stops at dofs).
void copy_used(const Trajectory& from, Trajectory& to) {
  to.dofs = from.dofs;
  to.duration = from.duration;
  for (int i = 0; i < from.dofs; ++i) to.profiles[i] = from.profiles[i];
}

bool same_duration(double a, double b) {
  return std::fabs(a - b) <= 1e-12 * (1.0 + a);
}

}  // namespace

Result TrajectoryCalculator::calculate(const InputParameter& in, Trajectory& out) {
  failed_joint_ = -1;
  const ValidationError v = validate_input(in);
  if (v.result != Result::kWorking) {
    failed_joint_ = v.joint;
    return v.result;
  }
  Result r = in.control_interface == ControlInterface::kPosition ? calculate_position(in, out)
                                                                 : calculate_velocity(in, out);
  if (r == Result::kWorking && !(out.duration <= kMaxDuration)) r = Result::kErrorDurationOverflow;
  return r;
}

Result TrajectoryCalculator::calculate_position(const InputParameter& in, Trajectory& out) {
  const int n = in.dofs;
  // The workspace trajectory (not a local: no zeroing of every joint's profile per call); out
  // gets the joints in use once the plan is complete.
  Trajectory& traj = work_;
  traj.dofs = n;
  // Step 1 per joint; with position limits, the fastest extremal profile that stays inside.
  std::array<double, kMaxDofs> t_min{};
  for (int i = 0; i < n; ++i) {
    ExtremalProfiles& ep = step1_[i];
    if (!extremal_profiles(start_of(in, i), target_of(in, i), joint_limits(in, i), ep)) {
      failed_joint_ = i;
      return Result::kErrorCalculation;
    }
    if (in.has_position_limits) {
      int chosen = -1;
      for (int c = 0; c < ep.candidate_count && chosen < 0; ++c) {
        traj.profiles[i] = ep.candidates[c];
        traj.duration = ep.candidates[c].duration;
        if (within_position_limits(in, traj, i)) chosen = c;
      }
      if (chosen < 0) {
        failed_joint_ = i;
        return Result::kErrorPositionLimits;
      }
      if (chosen > 0) {
        // Durations below the chosen profile are ruled out by the limits.
        ep.optimal = ep.candidates[chosen];
        ep.blocked_count = 0;
      }
    }
    t_min[i] = ep.optimal.duration;
    traj.profiles[i] = ep.optimal;
  }
  if (in.synchronization == Synchronization::kNone || n == 1) {
    traj.duration = *std::max_element(t_min.begin(), t_min.begin() + n);
    copy_used(traj, out);
    return Result::kWorking;
  }
  // Phase synchronization where the joints' requests are collinear and the scaled profiles stay
  // inside the position limits; time synchronization otherwise.
  if (in.synchronization == Synchronization::kPhase && phase_synchronize(in, traj) &&
      all_within_position_limits(in, traj)) {
    copy_used(traj, out);
    return Result::kWorking;
  }
  return time_synchronize(in, t_min, out);
}

// The smallest duration >= every joint's minimum that no joint blocks; candidates are the
// minima and the upper ends of blocked intervals, then longer durations where a joint's step 2
// missed (narrow blocked intervals that step 1 does not see) or a profile left the position
// limits.
Result TrajectoryCalculator::time_synchronize(const InputParameter& in,
                                              const std::array<double, kMaxDofs>& t_min,
                                              Trajectory& out) {
  const int n = in.dofs;
  Trajectory& traj = work_;
  // Past a step-2 miss the next duration is longer by 1e-6 * 2^attempt (relative): a hair at
  // first (the bands step 1 misses are ~0.2 % of t_min wide), doubling so that a band of any
  // width is crossed in a few tries. 64 attempts hold the at most 3 kMaxDofs candidates and
  // the growth: its factors multiply to 1e13 by attempt 30 (a microsecond grown past
  // kMaxDuration), so the budget ends only a search that no duration can satisfy.
  constexpr int kAttempts = 64;
  // Past a position-limit violation the k-th retry is 10 k % longer than the one before (the
  // profile must change visibly: a longer duration cruises slower and may stay inside). 8
  // retries reach about 18 times the first duration; a joint still outside then is taken as
  // not kept inside by waiting longer.
  constexpr int kPositionRetries = 8;
  const double t_lower = *std::max_element(t_min.begin(), t_min.begin() + n);
  double floor = t_lower;
  bool strict = false;
  int position_retries = 0;
  bool last_outside = false;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    double best = INFINITY;
    auto try_candidate = [&](double T) {
      if (T < floor || (strict && T <= floor) || T >= best) return;
      for (int i = 0; i < n; ++i)
        if (step1_[i].blocks(T)) return;
      best = T;
    };
    for (int i = 0; i < n; ++i) {
      try_candidate(t_min[i]);
      for (int b = 0; b < step1_[i].blocked_count; ++b) try_candidate(step1_[i].blocked[b].upper);
    }
    if (strict)
      try_candidate(floor * (1.0 + (last_outside ? 0.1 * position_retries
                                                 : 1e-6 * std::ldexp(1.0, attempt))) +
                    1e-12);
    if (!std::isfinite(best)) continue;
    traj.duration = best;
    int failed = -1;
    for (int i = 0; i < n && failed < 0; ++i) {
      const ExtremalProfiles& ep = step1_[i];
      if (same_duration(ep.optimal.duration, best)) {
        traj.profiles[i] = ep.optimal;
        continue;
      }
      bool done = false;
      for (int b = 0; b < ep.blocked_count && !done; ++b)
        if (same_duration(ep.blocked[b].upper, best)) {
          traj.profiles[i] = ep.upper_profiles[b];
          done = true;
        }
      if (done) continue;
      if (!fixed_duration_profile(start_of(in, i), target_of(in, i), joint_limits(in, i), best,
                                  traj.profiles[i], nullptr, &ep.brake)) {
        failed = i;
      } else if (!within_position_limits(in, traj, i)) {
        // Another solution of this duration may stay inside (left as it is otherwise: the
        // check below reports it).
        const PositionRange range{in.position_min[i], in.position_max[i]};
        Profile inside;
        if (fixed_duration_profile(start_of(in, i), target_of(in, i), joint_limits(in, i), best,
                                   inside, &range, &ep.brake))
          traj.profiles[i] = inside;
      }
    }
    if (failed >= 0) {
      floor = best;
      strict = true;
      last_outside = false;
      failed_joint_ = failed;
      continue;
    }
    // A synchronized joint's profile must stay inside its position limits too. One that
    // leaves them at this duration may not at a longer one (its cruise is slower): a few
    // longer durations are tried before the target is declared unreachable within them.
    int outside = -1;
    for (int i = 0; i < n && outside < 0; ++i)
      if (!within_position_limits(in, traj, i)) outside = i;
    if (outside >= 0) {
      failed_joint_ = outside;
      if (++position_retries > kPositionRetries) return Result::kErrorPositionLimits;
      floor = best;
      strict = true;
      last_outside = true;
      continue;
    }
    failed_joint_ = -1;
    copy_used(traj, out);
    return Result::kWorking;
  }
  return position_retries > 0 ? Result::kErrorPositionLimits : Result::kErrorSynchronization;
}

// Collinear (dp, v0, a0, vf, af) across joints: one reference profile scaled per joint keeps the
// path a straight line in joint space. The reference's limits are the tightest scaled limits.
bool TrajectoryCalculator::phase_synchronize(const InputParameter& in, Trajectory& traj) {
  const int n = in.dofs;
  std::array<std::array<double, 5>, kMaxDofs> x{};
  int ref = -1;
  double ref_norm = 0.0;
  for (int i = 0; i < n; ++i) {
    const JointLimits l = joint_limits(in, i);
    if (!state_inside_limits(in.current_velocity[i], in.current_acceleration[i], l)) return false;
    x[i] = {in.target_position[i] - in.current_position[i], in.current_velocity[i],
            in.current_acceleration[i], in.target_velocity[i], in.target_acceleration[i]};
    double norm = 0.0;
    for (double c : x[i]) norm = std::max(norm, std::fabs(c));
    if (norm > ref_norm) {
      ref_norm = norm;
      ref = i;
    }
  }
  if (ref < 0) return false;
  std::array<double, kMaxDofs> k{};
  double dot_rr = 0.0;
  for (double c : x[ref]) dot_rr += c * c;
  JointLimits rl{INFINITY, -INFINITY, INFINITY, -INFINITY, INFINITY};
  for (int i = 0; i < n; ++i) {
    double dot = 0.0;
    for (int c = 0; c < 5; ++c) dot += x[i][c] * x[ref][c];
    k[i] = dot / dot_rr;
    for (int c = 0; c < 5; ++c)
      if (std::fabs(x[i][c] - k[i] * x[ref][c]) > 1e-12 * (1.0 + ref_norm)) return false;
    if (k[i] == 0.0) continue;
    const JointLimits l = joint_limits(in, i);
    const double vhi = k[i] > 0 ? l.max_velocity / k[i] : l.min_velocity / k[i];
    const double vlo = k[i] > 0 ? l.min_velocity / k[i] : l.max_velocity / k[i];
    const double ahi = k[i] > 0 ? l.max_acceleration / k[i] : l.min_acceleration / k[i];
    const double alo = k[i] > 0 ? l.min_acceleration / k[i] : l.max_acceleration / k[i];
    rl.max_velocity = std::min(rl.max_velocity, vhi);
    rl.min_velocity = std::max(rl.min_velocity, vlo);
    rl.max_acceleration = std::min(rl.max_acceleration, ahi);
    rl.min_acceleration = std::max(rl.min_acceleration, alo);
    rl.max_jerk = std::min(rl.max_jerk, l.max_jerk / std::fabs(k[i]));
  }
  // The reference (k = 1 for joint ref) under the combined limits.
  const JointState s{0.0, x[ref][1], x[ref][2]};
  const JointState t{x[ref][0], x[ref][3], x[ref][4]};
  if (!state_inside_limits(s.velocity, s.acceleration, rl)) return false;
  ExtremalProfiles& ep = step1_[ref];
  ExtremalProfiles saved_ref = ep;  // keep the time-sync data in case we fall back
  if (!extremal_profiles(s, t, rl, ep)) {
    ep = saved_ref;
    return false;
  }
  const Profile reference = ep.optimal;
  ep = saved_ref;
  Trajectory trial = traj;
  for (int i = 0; i < n; ++i) {
    Profile p = reference;
    for (int q = 0; q < Profile::kPhases; ++q) p.j[q] = reference.j[q] * k[i];
    p.finalize(in.current_position[i], in.current_velocity[i], in.current_acceleration[i]);
    if (!profile_within_limits(p, joint_limits(in, i)) ||
        !profile_reaches(p, in.target_position[i], in.target_velocity[i],
                         in.target_acceleration[i]))
      return false;
    trial.profiles[i] = p;
  }
  trial.duration = reference.duration;
  traj = trial;
  return true;
}

Result TrajectoryCalculator::calculate_velocity(const InputParameter& in, Trajectory& out) {
  const int n = in.dofs;
  Trajectory traj;
  traj.dofs = n;
  std::array<Brake, kMaxDofs> brakes{};
  std::array<Profile, kMaxDofs> base{};
  double t_sync = 0.0;
  for (int i = 0; i < n; ++i) {
    const JointLimits l = joint_limits(in, i);
    brakes[i] = brake_profile(in.current_velocity[i], in.current_acceleration[i], l);
    Profile& p = base[i];
    p = Profile{};
    for (int b = 0; b < 2; ++b) {
      p.t[b] = brakes[i].t[b];
      p.j[b] = brakes[i].j[b];
    }
    p.finalize(in.current_position[i], in.current_velocity[i], in.current_acceleration[i]);
    const int e = Profile::kBrakePhases;
    const VelocityChange c = time_optimal_velocity_change(p.v[e], p.a[e], in.target_velocity[i],
                                                          in.target_acceleration[i], l);
    Profile q = p;
    for (int k = 0; k < 3; ++k) {
      q.t[e + k] = c.t[k];
      q.j[e + k] = c.j[k];
    }
    q.finalize(in.current_position[i], in.current_velocity[i], in.current_acceleration[i]);
    q.limits = ReachedLimits::kNone;
    traj.profiles[i] = q;
    t_sync = std::max(t_sync, q.duration);
  }
  if (in.synchronization != Synchronization::kNone) {
    // Smallest common duration that no joint blocks (candidates: the slowest minimum and the
    // blocked intervals' upper ends, all shifted by each joint's brake).
    std::array<double, kMaxDofs> lower{}, upper{};
    std::array<bool, kMaxDofs> blocked{};
    const int e = Profile::kBrakePhases;
    for (int i = 0; i < n; ++i) {
      const Profile& p = base[i];
      blocked[i] = velocity_change_blocked_interval(p.v[e], p.a[e], in.target_velocity[i],
                                                    in.target_acceleration[i], joint_limits(in, i),
                                                    lower[i], upper[i]);
      lower[i] += brakes[i].duration();
      upper[i] += brakes[i].duration();
    }
    auto free_for_all = [&](double T) {
      for (int i = 0; i < n; ++i)
        if (blocked[i] && T > lower[i] && T < upper[i]) return false;
      return true;
    };
    double best = free_for_all(t_sync) ? t_sync : std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
      if (blocked[i] && upper[i] >= t_sync && upper[i] < best && free_for_all(upper[i]))
        best = upper[i];
    if (std::isfinite(best)) t_sync = best;
  }
  traj.duration = t_sync;
  if (in.synchronization != Synchronization::kNone) {
    for (int i = 0; i < n; ++i) {
      if (same_duration(traj.profiles[i].duration, t_sync)) continue;
      const JointLimits l = joint_limits(in, i);
      const int e = Profile::kBrakePhases;
      const Profile& p = base[i];
      VelocityChange c;
      if (!velocity_change_in_duration(p.v[e], p.a[e], in.target_velocity[i],
                                       in.target_acceleration[i], t_sync - brakes[i].duration(), l,
                                       c)) {
        // Not expected outside the blocked intervals (rounding at their ends): this joint
        // arrives early (counted by the tests).
        continue;
      }
      Profile q = p;
      for (int k = 0; k < 3; ++k) {
        q.t[e + k] = c.t[k];
        q.j[e + k] = c.j[k];
      }
      q.finalize(in.current_position[i], in.current_velocity[i], in.current_acceleration[i]);
      q.limits = ReachedLimits::kFixedDuration;
      traj.profiles[i] = q;
    }
  }
  out = traj;
  return Result::kWorking;
}

}  // namespace jointd::control::planner
