#include "control/planner/four_ramp_family.hpp"

#include <algorithm>
#include <cmath>

#include "control/planner/regula_falsi.hpp"

namespace jointd::control::planner {

namespace {

// The request seen with the first ramp rising (mirrored for the down-up-down-up pattern).
struct Frame {
  double v0, a0, vf, af, D, T, J, amax, amin;
  // The limit a turning acceleration is held at: the peaks (0, 2) at a_max, the valley at a_min.
  double limit(int k) const { return k == 1 ? amin : amax; }
};

// Turning accelerations a1 (peak), a2 (valley), a3 (peak) and their holds.
struct Ramps {
  double a[3] = {0, 0, 0};
  double h[3] = {0, 0, 0};
};

// R = J * (total ramp time), Qd = 2J * (velocity gained on the ramps), for given a's.
double ramp_sum(const Frame& f, const double a[3]) {
  return 2.0 * a[0] - 2.0 * a[1] + 2.0 * a[2] - f.a0 - f.af;
}
double ramp_gain(const Frame& f, const double a[3]) {
  return 2.0 * a[0] * a[0] - 2.0 * a[1] * a[1] + 2.0 * a[2] * a[2] - f.a0 * f.a0 - f.af * f.af;
}

// The free turning acceleration y (slot k_y) that makes "held at L for the time the duration
// leaves" also give the end velocity: with h = T - R/J and L h = dv - Qd/2J, y solves
// y^2 - 2 L y + c = 0 (peaks and valley alike). branch picks the root. False if complex.
bool held_quadratic(const Frame& f, double a[3], int k_y, double L, int branch) {
  a[k_y] = 0.0;
  const double s = k_y == 1 ? -1.0 : 1.0;
  const double c = s * (0.5 * ramp_gain(f, a) - L * ramp_sum(f, a) + f.J * (L * f.T - (f.vf - f.v0)));
  const double disc = L * L - c;
  if (!(disc >= 0.0)) return false;
  a[k_y] = L + (branch == 0 ? std::sqrt(disc) : -std::sqrt(disc));
  return true;
}

// One point of curve (mask, branch) at parameter x: mask bit k = turning point k held at its
// limit. The parameter is a free turning acceleration, or (when the free unknowns are two
// holds of equal limit) the share of their common time given to the first.
bool curve_point(const Frame& f, int mask, int branch, double x, Ramps& r) {
  const double dv = f.vf - f.v0;
  r = Ramps{};
  for (int k = 0; k < 3; ++k)
    if (mask & (1 << k)) r.a[k] = f.limit(k);
  switch (mask) {
    case 0: {  // all free: a2 = x, a1 + a3 and a1^2 + a3^2 from T and dv
      const double u = 0.5 * (f.J * f.T + f.a0 + f.af) + x;
      const double q = 0.5 * (2.0 * f.J * dv + f.a0 * f.a0 + f.af * f.af);
      const double w2 = 2.0 * (q + x * x) - u * u;
      if (!(w2 >= 0.0)) return false;
      const double w = branch == 0 ? std::sqrt(w2) : -std::sqrt(w2);
      r.a[0] = 0.5 * (u + w);
      r.a[1] = x;
      r.a[2] = 0.5 * (u - w);
      break;
    }
    case 1:
    case 2:
    case 4: {  // one held (k), free x and y
      const int k = mask == 1 ? 0 : mask == 2 ? 1 : 2;
      const int kx = k == 0 ? 1 : 0, ky = k == 2 ? 1 : 2;
      r.a[kx] = x;
      if (!held_quadratic(f, r.a, ky, f.limit(k), branch)) return false;
      r.h[k] = f.T - ramp_sum(f, r.a) / f.J;
      break;
    }
    case 3:
    case 6: {  // two held at different limits, the third free: a linear system for the holds
      const int kx = mask == 3 ? 2 : 0, k = mask == 3 ? 0 : 1, m = mask == 3 ? 1 : 2;
      r.a[kx] = x;
      const double A = f.T - ramp_sum(f, r.a) / f.J;
      const double B = dv - ramp_gain(f, r.a) / (2.0 * f.J);
      r.h[k] = (B - f.limit(m) * A) / (f.limit(k) - f.limit(m));
      r.h[m] = A - r.h[k];
      break;
    }
    case 5: {  // both peaks held: the valley from the quadratic, x splits their time
      if (!held_quadratic(f, r.a, 1, f.amax, branch)) return false;
      const double A = f.T - ramp_sum(f, r.a) / f.J;
      r.h[0] = x * A;
      r.h[2] = A - r.h[0];
      break;
    }
    default: {  // all three held: the valley's hold from T and dv, x splits the peaks' time
      const double A = f.T - ramp_sum(f, r.a) / f.J;
      const double B = dv - ramp_gain(f, r.a) / (2.0 * f.J);
      r.h[1] = (B - f.amax * A) / (f.amin - f.amax);
      const double rest = A - r.h[1];
      r.h[0] = x * rest;
      r.h[2] = rest - r.h[0];
      break;
    }
  }
  return true;
}

// Phase times (ramp, hold, ramp, hold, ramp, hold, ramp); false if one is clearly negative or a
// turning acceleration is outside the limits. Rounding-level negatives become zero.
bool phase_times(const Frame& f, const Ramps& r, double t[7]) {
  t[0] = (r.a[0] - f.a0) / f.J;
  t[1] = r.h[0];
  t[2] = (r.a[0] - r.a[1]) / f.J;
  t[3] = r.h[1];
  t[4] = (r.a[2] - r.a[1]) / f.J;
  t[5] = r.h[2];
  t[6] = (r.a[2] - f.af) / f.J;
  const double tol = 1e-12 * f.T;
  for (int k = 0; k < 7; ++k) {
    if (!(t[k] >= -tol)) return false;
    t[k] = std::max(t[k], 0.0);
  }
  const double atol = 1e-12 * (f.amax - f.amin);
  for (double a : r.a)
    if (a > f.amax + atol || a < f.amin - atol) return false;
  return true;
}

constexpr double kJerkSign[7] = {1, 0, -1, 0, 1, 0, -1};

// End-position error of the curve's point at x; NaN where the point is not a profile.
double residual(const Frame& f, int mask, int branch, double x) {
  Ramps r;
  double t[7];
  if (!curve_point(f, mask, branch, x, r) || !phase_times(f, r, t)) return NAN;
  double p = 0.0, v = f.v0, a = f.a0;
  for (int k = 0; k < 7; ++k) integrate_phase(t[k], kJerkSign[k] * f.J, p, v, a);
  return p - f.D;
}

bool build(const Profile& base, const Frame& f, double sign, int mask, int branch, double x,
           const JointState& target, const JointLimits& lim, Profile& p) {
  Ramps r;
  double t[7];
  if (!curve_point(f, mask, branch, x, r) || !phase_times(f, r, t)) return false;
  for (int k = 0; k < Profile::kBrakePhases; ++k) {
    p.t[k] = base.t[k];
    p.j[k] = base.j[k];
  }
  for (int k = 0; k < 7; ++k) {
    p.t[Profile::kBrakePhases + k] = t[k];
    p.j[Profile::kBrakePhases + k] = sign * kJerkSign[k] * f.J;
  }
  p.direction = sign > 0.0 ? Direction::kUp : Direction::kDown;
  p.finalize(base.p[0], base.v[0], base.a[0]);
  p.limits = ReachedLimits::kFixedDuration;
  return profile_within_limits(p, lim) &&
         profile_reaches(p, target.position, target.velocity, target.acceleration);
}

}  // namespace

int four_ramp_profiles(const Profile& base, const JointState& target, const JointLimits& lim,
                       double T, Profile* out, int capacity) {
  if (capacity <= 0) return 0;
  const int b = Profile::kBrakePhases;
  const double ftol = 1e-14 * (1.0 + std::fabs(target.position) + std::fabs(base.p[b]) +
                               (lim.max_velocity - lim.min_velocity) * T);
  int found = 0;
  for (const double sign : {1.0, -1.0}) {
    const Frame f = sign > 0.0
                        ? Frame{base.v[b], base.a[b], target.velocity, target.acceleration,
                                target.position - base.p[b], T, lim.max_jerk,
                                lim.max_acceleration, lim.min_acceleration}
                        : Frame{-base.v[b], -base.a[b], -target.velocity, -target.acceleration,
                                -(target.position - base.p[b]), T, lim.max_jerk,
                                -lim.min_acceleration, -lim.max_acceleration};
    for (int mask = 0; mask < 8; ++mask) {
      const bool split = mask == 5 || mask == 7;
      const double lo = split ? 0.0 : f.amin, hi = split ? 1.0 : f.amax;
      const int branches = (mask == 3 || mask == 6 || mask == 7) ? 1 : 2;
      for (int branch = 0; branch < branches; ++branch) {
        auto res = [&](double x) { return residual(f, mask, branch, x); };
        // Samples along the curve, with the ends of each valid stretch located by bisection
        // (roots often sit next to where a ramp or a hold shrinks to zero).
        constexpr int kSamples = 33;
        double prev_x = lo, prev_r = res(lo);
        for (int i = 1; i < kSamples; ++i) {
          const double x = lo + (hi - lo) * i / (kSamples - 1);
          const double r = res(x);
          // The stretch [x0, x1] between this sample and the previous one, its invalid end
          // (if one is) moved by bisection to the edge of the valid side.
          double x0 = prev_x, r0 = prev_r, x1 = x, r1 = r;
          if (std::isnan(r0) != std::isnan(r1)) {
            const bool low_invalid = std::isnan(r0);
            double in = low_invalid ? x1 : x0, out_x = low_invalid ? x0 : x1;
            for (int it = 0; it < 32; ++it) {
              const double m = 0.5 * (in + out_x);
              if (std::isnan(res(m))) out_x = m; else in = m;
            }
            if (low_invalid) {
              x0 = in;
              r0 = res(in);
            } else {
              x1 = in;
              r1 = res(in);
            }
          }
          prev_x = x;
          prev_r = r;
          if (std::isnan(r0) || std::isnan(r1)) continue;
          if (r0 != 0.0 && (r0 < 0.0) == (r1 < 0.0)) continue;
          const double root =
              r0 == 0.0 ? x0 : regula_falsi(res, x0, r0, x1, r1, 1e-16 * (hi - lo), ftol);
          if (build(base, f, sign, mask, branch, root, target, lim, out[found]) &&
              ++found == capacity)
            return found;
        }
      }
    }
  }
  return found;
}

}  // namespace jointd::control::planner
