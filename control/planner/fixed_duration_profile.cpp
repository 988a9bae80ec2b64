#include "control/planner/fixed_duration_profile.hpp"

#include <algorithm>
#include <cmath>

#include "control/planner/brake.hpp"
#include "control/planner/extremal_profiles.hpp"
#include "control/planner/four_ramp_family.hpp"
#include "control/planner/regula_falsi.hpp"
#include "control/planner/trajectory.hpp"
#include "control/planner/velocity_change.hpp"

namespace jointd::control::planner {

namespace {

struct CruiseEval {
  bool feasible = false;
  double slack = 0.0;     // cruise time, negative if the two changes alone take too long
  double residual = 0.0;  // end position error
  VelocityChange f, l;
};

struct CruiseFamily {
  double v0, a0, vf, af, D, T;
  const JointLimits& lim;
  double inv_jerk;  // 1 / lim.max_jerk, once per search

  CruiseEval eval(double vc) const {
    CruiseEval e;
    e.f = time_optimal_velocity_change(v0, a0, vc, 0.0, lim, inv_jerk);
    e.l = time_optimal_velocity_change(vc, 0.0, vf, af, lim, inv_jerk);
    e.slack = T - e.f.duration - e.l.duration;
    e.feasible = e.slack >= 0.0;
    const double tc = std::max(e.slack, 0.0);
    e.residual = e.f.displacement + vc * tc + e.l.displacement - D;
    return e;
  }
  // The end position's second derivative at e, for the Halley step below. Each change's
  // duration and the ramp the first derivative uses move with v_c in closed form: a change
  // without a hold has its peak |a_p| = sqrt(J |v_c - v| + a^2 / 2) (the other end's a^2),
  // so both ramps next to v_c and the duration move by 1/(2 |a_p|) and 1/|a_p| per unit of v_c;
  // with a hold only the hold moves, by 1/|a_lim|. The signs are those of the change's
  // direction (the first change's jerk sign; the last change's, mirrored). With the cruise
  // time clamped at zero it does not move. Not finite where a peak is zero (the caller then
  // takes the Newton step).
  double curvature(const CruiseEval& e) const {
    double f_duration, f_ramp, l_duration, l_ramp;
    change_slopes(e.f, 1.0, e.f.t[2], f_duration, f_ramp);
    change_slopes(e.l, -1.0, e.l.t[0], l_duration, l_ramp);
    return (e.slack > 0.0 ? -(f_duration + l_duration) : 0.0) + 0.5 * (f_ramp + l_ramp);
  }
  // d duration / d v_c and d (ramp next to v_c) / d v_c of one change: `side` +1 for the first
  // change (v_c its end), -1 for the last (v_c its start); ramp_t is that ramp's time,
  // |a_p| / J.
  void change_slopes(const VelocityChange& c, double side, double ramp_t, double& duration,
                     double& ramp) const {
    const bool up = c.j[0] > 0.0;
    const double sign = (up ? 1.0 : -1.0) * side;
    if (c.t[1] > 0.0) {
      duration = sign / (up ? lim.max_acceleration : -lim.min_acceleration);
      ramp = 0.0;
    } else {
      duration = sign * inv_jerk / ramp_t;
      ramp = 0.5 * duration;
    }
  }
  // eval(vc).slack without the displacements (the feasibility searches need only times).
  double slack(double vc) const {
    return T - time_optimal_velocity_change_duration(v0, a0, vc, 0.0, lim, inv_jerk) -
           time_optimal_velocity_change_duration(vc, 0.0, vf, af, lim, inv_jerk);
  }
};

bool inside(const Profile& p, const PositionRange* range) {
  if (range == nullptr) return true;
  const PositionExtrema e = profile_position_extrema(p, p.duration);
  const double tol = 1e-12 * (1.0 + range->max - range->min);
  return e.min >= range->min - tol && e.max <= range->max + tol;
}

bool build(const Profile& base, const CruiseEval& e, double T, const JointState& target,
           const JointLimits& lim, const PositionRange* range, Profile& out) {
  // The two changes must fit in T: a point past the feasible interval's end (where a root
  // search can stop) would give a longer profile than asked for.
  if (!(e.slack >= -1e-12 * T)) return false;
  // Built in place (out is unspecified when this fails): the brake phases from base, then the
  // family's seven.
  Profile& p = out;
  for (int k = 0; k < Profile::kBrakePhases; ++k) {
    p.t[k] = base.t[k];
    p.j[k] = base.j[k];
  }
  p.direction = base.direction;
  const double tc = std::max(e.slack, 0.0);
  const double t[7] = {e.f.t[0], e.f.t[1], e.f.t[2], tc, e.l.t[0], e.l.t[1], e.l.t[2]};
  const double j[7] = {e.f.j[0], 0.0, e.f.j[2], 0.0, e.l.j[0], 0.0, e.l.j[2]};
  for (int k = 0; k < 7; ++k) {
    p.t[Profile::kBrakePhases + k] = t[k];
    p.j[Profile::kBrakePhases + k] = j[k];
  }
  p.finalize(base.p[0], base.v[0], base.a[0]);
  p.limits = ReachedLimits::kFixedDuration;
  if (!profile_within_limits(p, lim)) return false;
  if (!profile_reaches(p, target.position, target.velocity, target.acceleration)) return false;
  return inside(p, range);
}

// The cruise velocity in [x0, x1] (end-position errors e0, e1 of opposite signs) where the end
// position is the target, by Newton steps kept inside the shrinking bracket (regula falsi
// where a step would leave it). The derivative is exact and cheap: raising v_c stretches the
// first change's last ramp and the last change's first ramp (both at full jerk, or their holds),
// and the end position grows by the time between those two ramps' midpoints,
// d/dv_c = t_cruise + (first change's last ramp + last change's first ramp) / 2.
CruiseEval end_position_root(const CruiseFamily& fam, double x0, const CruiseEval& e0, double x1,
                             const CruiseEval& e1, double xtol, double ftol) {
  double lo = x0, hi = x1, flo = e0.residual, fhi = e1.residual;
  double x = (lo * fhi - hi * flo) / (fhi - flo);
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  CruiseEval e = fam.eval(x);
  for (int it = 0; it < 60; ++it) {
    const double f = e.residual;
    if (f == 0.0 || std::fabs(f) <= ftol) break;
    if ((f < 0.0) == (flo < 0.0)) {
      lo = x;
      flo = f;
    } else {
      hi = x;
      fhi = f;
    }
    if (hi - lo <= xtol + 4e-16 * (std::fabs(lo) + std::fabs(hi))) break;
    const double d = std::max(e.slack, 0.0) + 0.5 * (e.f.t[2] + e.l.t[0]);
    double next = d > 0.0 ? x - f / d : lo - 1.0;
    if (!(next > lo && next < hi)) {
      next = (lo * fhi - hi * flo) / (fhi - flo);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    }
    if (next == x) break;
    x = next;
    e = fam.eval(x);
  }
  return e;
}

// The cruise family: time-optimal change to (v_c, 0), cruise, time-optimal change to the
// target. Its duration G(v_c) = ramps' time is V-shaped around the two "direct" velocities and
// concave between breakpoints (each ramp time grows like the square root of the velocity
// change, then linearly once the acceleration limit is held), so the feasible set {G <= T}
// is at most a few intervals found from closed-form breakpoints and monotone crossings. On it
// the end position grows monotonically with v_c (the velocity curve rises pointwise), so the
// root of the end-position residual is bracketed by interval ends.
bool cruise_family(const Profile& base, const JointState& target, const JointLimits& lim, double T,
                   const PositionRange* range, Profile& out) {
  const int b = Profile::kBrakePhases;
  const CruiseFamily fam{
      base.v[b], base.a[b], target.velocity,   target.acceleration, target.position - base.p[b],
      T,         lim,       1.0 / lim.max_jerk};
  const double J = lim.max_jerk;
  const double lo = lim.min_velocity, hi = lim.max_velocity;
  // Ramp directions switch at these cruise velocities.
  const double v_first = std::clamp(fam.v0 + fam.a0 * std::fabs(fam.a0) / (2.0 * J), lo, hi);
  const double v_last = std::clamp(fam.vf - fam.af * std::fabs(fam.af) / (2.0 * J), lo, hi);
  // End-position error small enough to stop: a hundredth of what build() accepts.
  const double ftol =
      1e-14 * (1.0 + std::fabs(target.position) + std::fabs(base.p[b]) + (hi - lo) * T);
  // Usually Halley's iteration from the mean velocity converges straight to a cruise velocity
  // that is feasible (the two changes fit in T): any such root is a solution, and the feasible
  // intervals below are not needed. Infeasible iterates (cruise time clamped at zero) keep a
  // positive slope, so the iteration goes on through them. Halley's step (Newton's divided by
  // 1 - L/2, L = r r'' / r'^2) converges cubically: 3.5 evaluations per search instead of
  // Newton's 4.5 on the bench's requests. Where |L| >= 1 (far from a root, or next to a zero
  // peak, where r'' is unbounded) it is Newton's step.
  {
    double x = std::clamp(fam.D / T, lo, hi);
    for (int it = 0; it < 8; ++it) {
      const CruiseEval e = fam.eval(x);
      if (std::fabs(e.residual) <= ftol) {
        if (e.slack >= 0.0 && build(base, e, T, target, lim, range, out)) return true;
        break;
      }
      const double d = std::max(e.slack, 0.0) + 0.5 * (e.f.t[2] + e.l.t[0]);
      if (!(d > 0.0)) break;
      double step = e.residual / d;
      const double L = e.residual * fam.curvature(e) / (d * d);
      if (std::fabs(L) < 1.0) step /= 1.0 - 0.5 * L;
      const double next = std::clamp(x - step, lo, hi);
      if (next == x) break;
      x = next;
    }
  }
  auto slack = [&](double vc) { return fam.slack(vc); };  // T - G(vc)
  const double xtol = 1e-16 * (hi - lo);
  double knots[4] = {lo, std::min(v_first, v_last), std::max(v_first, v_last), hi};
  // Feasible intervals, ascending.
  double iv[6][2];
  int n_iv = 0;
  auto add = [&](double a, double c) {
    if (n_iv > 0 && iv[n_iv - 1][1] >= a) {
      iv[n_iv - 1][1] = std::max(iv[n_iv - 1][1], c);
    } else if (n_iv < 6) {
      iv[n_iv][0] = a;
      iv[n_iv][1] = c;
      ++n_iv;
    }
  };
  double s_prev = slack(knots[0]);
  for (int k = 0; k < 3; ++k) {
    const double x0 = knots[k], x1 = knots[k + 1];
    if (!(x1 > x0)) {
      if (k == 0 && s_prev >= 0.0) add(x0, x0);
      continue;
    }
    const double s0 = s_prev, s1 = slack(x1);
    s_prev = s1;
    const double mid = 0.5 * (x0 + x1);
    const bool first_up = mid > v_first, last_up = mid < v_last;
    if (first_up == last_up) {
      // Concave G: its maximum (minimum slack) where the two peaks are equal.
      const double m = std::clamp(
          first_up ? 0.5 * (fam.v0 + fam.vf) + (fam.af * fam.af - fam.a0 * fam.a0) / (4.0 * J)
                   : 0.5 * (fam.v0 + fam.vf) + (fam.a0 * fam.a0 - fam.af * fam.af) / (4.0 * J),
          x0, x1);
      const double sm = slack(m);
      if (sm >= 0.0) {
        add(x0, x1);
        continue;
      }
      if (s0 >= 0.0) add(x0, s0 == 0.0 ? x0 : regula_falsi(slack, x0, s0, m, sm, xtol));
      if (s1 >= 0.0) add(s1 == 0.0 ? x1 : regula_falsi(slack, m, sm, x1, s1, xtol), x1);
    } else {
      // Monotone G on this piece.
      if (s0 >= 0.0 && s1 >= 0.0) {
        add(x0, x1);
      } else if (s0 >= 0.0) {
        add(x0, regula_falsi(slack, x0, s0, x1, s1, xtol));
      } else if (s1 >= 0.0) {
        add(regula_falsi(slack, x0, s0, x1, s1, xtol), x1);
      }
    }
  }
  for (int i = 0; i < n_iv; ++i) {
    const double x0 = iv[i][0], x1 = iv[i][1];
    CruiseEval e0 = fam.eval(x0), e1 = fam.eval(x1);
    if (e0.residual == 0.0 && build(base, e0, T, target, lim, range, out)) return true;
    if (e1.residual == 0.0 && build(base, e1, T, target, lim, range, out)) return true;
    if ((e0.residual < 0.0) == (e1.residual < 0.0)) continue;
    if (build(base, end_position_root(fam, x0, e0, x1, e1, xtol, ftol), T, target, lim, range, out))
      return true;
  }
  return false;
}

// Which limit a fallback lowers: the jerk, or both acceleration limits together.
enum class Lowered { kJerk, kAcceleration };

// Near the minimum duration: lower a limit (by the factor e^x, x <= 0) until the time-optimal
// profile takes T. The minimum duration falls monotonically with the limit; the root is
// bracketed by halving and then found by Illinois steps on x (a handful of step-1 solves).
// Lowering the jerk keeps every shape that never passes through zero acceleration; lowering
// the accelerations turns a profile with free peaks into one that holds them, for the profiles
// that do pass through zero (the cruise family misses those shapes next to t_min).
bool reduced_limit(const JointState& start, const JointState& target, const JointLimits& lim,
                   double T, Lowered which, Profile& out) {
  ExtremalProfiles ep;
  JointLimits l = lim;
  auto excess = [&](double x) -> double {  // t_min(lowered limit) - T, NaN if step 1 fails
    const double f = std::exp(x);
    if (which == Lowered::kJerk) {
      l.max_jerk = lim.max_jerk * f;
    } else {
      l.max_acceleration = lim.max_acceleration * f;
      l.min_acceleration = lim.min_acceleration * f;
    }
    if (!extremal_profiles(start, target, l, ep)) return NAN;
    // A brake into the lowered limits is not a profile under the real ones.
    if (ep.optimal.brake_duration() > 0.0 && lim.max_acceleration != l.max_acceleration) return NAN;
    return ep.min_duration() - T;
  };
  Profile best;
  double best_err = INFINITY;
  auto keep = [&](double f) {
    if (std::fabs(f) < best_err) {
      best_err = std::fabs(f);
      best = ep.optimal;
    }
  };
  const double tol = 1e-13 * T;
  double x1 = 0.0;  // excess <= 0 at the full limit
  double f1 = excess(x1);
  if (!std::isfinite(f1) || f1 > 0.0) return false;  // shorter than this joint's minimum
  keep(f1);
  // The accelerations cannot go below the start's and the target's own (that would need a
  // brake): the bracket search stops at that floor.
  double x_floor = -INFINITY;
  if (which == Lowered::kAcceleration) {
    double need = 0.0;
    for (double a : {start.acceleration, target.acceleration})
      need = std::max(need, a > 0.0 ? a / lim.max_acceleration : a / lim.min_acceleration);
    if (need > 0.0) x_floor = std::log(need) + 1e-12;
  }
  double x0 = x1, f0 = f1;
  for (int k = 0; f0 < 0.0; ++k) {
    if (k == 40 || x0 <= x_floor) return false;
    x1 = x0;
    f1 = f0;
    x0 = std::max(x0 - std::log(2.0), x_floor);
    f0 = excess(x0);
    if (!std::isfinite(f0)) return false;
    keep(f0);
  }
  int side = 0;
  for (int it = 0; it < 100 && best_err > tol; ++it) {
    double x = (x0 * f1 - x1 * f0) / (f1 - f0);
    if (!(x > std::min(x0, x1) && x < std::max(x0, x1))) x = 0.5 * (x0 + x1);
    if (x == x0 || x == x1) break;
    const double f = excess(x);
    if (!std::isfinite(f)) return false;
    keep(f);
    if ((f < 0.0) == (f0 < 0.0)) {
      x0 = x;
      f0 = f;
      if (side == -1) f1 *= 0.5;
      side = -1;
    } else {
      x1 = x;
      f1 = f;
      if (side == 1) f0 *= 0.5;
      side = 1;
    }
  }
  if (!(best_err <= 1e-10 * (1.0 + T))) return false;
  if (!profile_within_limits(best, lim)) return false;
  best.limits = ReachedLimits::kFixedDuration;
  out = best;
  return true;
}

}  // namespace

bool fixed_duration_profile(const JointState& start, const JointState& target,
                            const JointLimits& lim, double duration, Profile& out,
                            const PositionRange* range, const Profile* brake) {
  if (brake == nullptr) {  // built here only when the caller has none (no zeroed copy per call)
    Profile own;
    brake_only_profile(start, lim, own);
    return fixed_duration_profile(start, target, lim, duration, out, range, &own);
  }
  const Profile& base = *brake;
  const double T = duration - base.brake_duration();
  if (!(T >= 0.0)) return false;
  if (cruise_family(base, target, lim, T, range, out)) return true;
  {
    // Without a position range the first profile found will do.
    constexpr int kMax = 4;
    Profile ramps[kMax];
    const int n = four_ramp_profiles(base, target, lim, T, ramps, range ? kMax : 1);
    for (int i = 0; i < n; ++i) {
      if (inside(ramps[i], range)) {
        out = ramps[i];
        return true;
      }
    }
  }
  if (reduced_limit(start, target, lim, duration, Lowered::kJerk, out) && inside(out, range))
    return true;
  // Lowered accelerations after the brake (the brake itself is that of the real limits).
  const int b = Profile::kBrakePhases;
  Profile main;
  if (!reduced_limit({base.p[b], base.v[b], base.a[b]}, target, lim, T, Lowered::kAcceleration,
                     main))
    return false;
  for (int k = 0; k < b; ++k) {
    main.t[k] = base.t[k];
    main.j[k] = base.j[k];
  }
  main.finalize(start.position, start.velocity, start.acceleration);
  if (!profile_within_limits(main, lim) ||
      !profile_reaches(main, target.position, target.velocity, target.acceleration) ||
      !inside(main, range))
    return false;
  out = main;
  return true;
}

}  // namespace jointd::control::planner
