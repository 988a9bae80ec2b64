#include "control/planner/velocity_change.hpp"

#include <algorithm>
#include <cmath>

namespace jointd::control::planner {

bool velocity_change_in_duration(double v, double a, double vf, double af, double T,
                                 const JointLimits& lim, VelocityChange& out) {
  const double J = lim.max_jerk;
  const double dv = vf - v;
  // Ramp a -> peak (sign s1), hold peak, ramp peak -> af (sign s2): the ramp times are linear in
  // the peak, so the velocity gained is a quadratic in it; all four sign pairs are tried.
  for (int combo = 0; combo < 4; ++combo) {
    const double s1 = (combo & 1) ? -1.0 : 1.0;
    const double s2 = (combo & 2) ? 1.0 : -1.0;
    auto gain = [&](double peak, VelocityChange& c) {
      c.t[0] = s1 * (peak - a) / J;
      c.t[2] = s2 * (af - peak) / J;
      c.t[1] = T - c.t[0] - c.t[2];
      c.j[0] = s1 * J;
      c.j[1] = 0.0;
      c.j[2] = s2 * J;
      return a * c.t[0] + 0.5 * c.j[0] * c.t[0] * c.t[0] + peak * (c.t[1] + c.t[2]) +
             0.5 * c.j[2] * c.t[2] * c.t[2];
    };
    const double S = std::max(lim.max_acceleration, -lim.min_acceleration);
    VelocityChange c;
    const double g0 = gain(0.0, c), gp = gain(S, c), gm = gain(-S, c);
    const double q2 = (gp + gm - 2.0 * g0) / (2.0 * S * S);
    const double q1 = (gp - gm) / (2.0 * S);
    const double q0 = g0 - dv;
    double roots[2];
    int n = 0;
    if (std::fabs(q2) <= 1e-14 * (std::fabs(q1) * S + std::fabs(q0))) {
      if (q1 != 0.0) roots[n++] = -q0 / q1;
    } else {
      double disc = q1 * q1 - 4.0 * q2 * q0;
      // At the end of a blocked interval the solution is a double root: a discriminant that
      // is negative by rounding only counts as zero.
      if (disc < 0.0) {
        if (disc < -1e-12 * (q1 * q1 + std::fabs(4.0 * q2 * q0))) continue;
        disc = 0.0;
      }
      const double sq = std::sqrt(disc);
      const double q = -0.5 * (q1 + std::copysign(sq, q1));
      roots[n++] = q / q2;
      if (q != 0.0) roots[n++] = q0 / q;
    }
    for (int r = 0; r < n; ++r) {
      const double peak = roots[r];
      if (!std::isfinite(peak)) continue;
      if (peak > lim.max_acceleration * (1 + 1e-12) || peak < lim.min_acceleration * (1 + 1e-12))
        continue;
      gain(peak, c);
      const double tol = 1e-12 * (T + 1e-300);
      if (c.t[0] < -tol || c.t[1] < -tol || c.t[2] < -tol) continue;
      for (double& t : c.t) t = std::max(t, 0.0);
      detail::finish(c, v, a);
      out = c;
      return true;
    }
  }
  return false;
}

namespace {

// The "gain at least" side: a, af > 0, acceleration may dip to a_min < 0.
bool blocked_below(double a, double af, double dv, double J, double a_min, double& lower,
                   double& upper) {
  const double lo_a = std::min(a, af);
  if (!(lo_a > 0.0)) return false;
  // Least gain with the dip to P (no hold) and duration T = (a + af - 2P) / J:
  // (a^2 + af^2 - 2 P^2) / 2J, largest at P = 0. Equal to dv at P = +-sqrt(Q).
  const double Q = 0.5 * (a * a + af * af) - J * dv;
  if (!(Q > 0.0)) return false;
  const double p_hi = std::sqrt(Q);
  // Shortest duration of this shape is P = min(a, af); below p_hi the least gain is above dv.
  lower = p_hi <= lo_a ? (a + af - 2.0 * p_hi) / J : std::fabs(a - af) / J;
  const double p_lo = -p_hi;
  if (p_lo >= a_min) {
    upper = (a + af - 2.0 * p_lo) / J;
  } else {
    // Dip held at a_min for h: gain (a^2 + af^2 - 2 a_min^2) / 2J + a_min h.
    const double h = (dv - (a * a + af * af - 2.0 * a_min * a_min) / (2.0 * J)) / a_min;
    upper = (a + af - 2.0 * a_min) / J + std::max(h, 0.0);
  }
  return upper > lower;
}

}  // namespace

bool velocity_change_blocked_interval(double v, double a, double vf, double af,
                                      const JointLimits& lim, double& lower, double& upper) {
  const double J = lim.max_jerk;
  if (blocked_below(a, af, vf - v, J, lim.min_acceleration, lower, upper)) return true;
  return blocked_below(-a, -af, v - vf, J, -lim.max_acceleration, lower, upper);
}

}  // namespace jointd::control::planner
