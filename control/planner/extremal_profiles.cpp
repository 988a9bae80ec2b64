#include "control/planner/extremal_profiles.hpp"

#include <algorithm>
#include <cmath>

#include "control/planner/brake.hpp"
#include "control/planner/polynomial_roots.hpp"
#include "control/planner/velocity_change.hpp"

namespace jointd::control::planner {

void set_main_phases(Profile& profile, const double* main_t, double jerk_sign, double J) {
  static constexpr double kPattern[7] = {1, 0, -1, 0, -1, 0, 1};
  for (int k = 0; k < 7; ++k) {
    profile.t[Profile::kBrakePhases + k] = std::max(main_t[k], 0.0);
    profile.j[Profile::kBrakePhases + k] = jerk_sign * kPattern[k] * J;
  }
}

void brake_only_profile(const JointState& start, const JointLimits& lim, Profile& out) {
  const Brake brake = brake_profile(start.velocity, start.acceleration, lim);
  out.t.fill(0.0);
  out.j.fill(0.0);
  for (int k = 0; k < 2; ++k) {
    out.t[k] = brake.t[k];
    out.j[k] = brake.j[k];
  }
  out.limits = ReachedLimits::kNone;
  out.direction = Direction::kUp;
  out.finalize(start.position, start.velocity, start.acceleration);  // p, v, a and duration
}

namespace {

// Everything one UDDU solve needs; the "down" solve uses the mirrored problem.
struct Problem {
  double v0, a0, vf, af, D;  // D = pf - p0 (after the brake)
  double V, Vmin, A, B, J;   // B = -min_acceleration > 0
};

// The main phases of one candidate integrated from the brake's end state: the end-position
// residual, the states at each phase's end (exactly what Profile::finalize computes for them:
// the same operations on the same numbers), and what the slope and the tolerances need.
struct Integrated {
  double residual = 0.0;
  double path = 0.0;  // the main phases' sum of |v| t
  double t[7], p_end[7], v_end[7], a_end[7];
};

class CandidateSink {
 public:
  CandidateSink(const Profile& brake_template, const JointState& target, const JointLimits& lim,
                ExtremalProfiles& out, bool first_only)
      : base_(brake_template),
        target_(target),
        lim_(lim),
        inv_jerk_(1.0 / lim.max_jerk),
        out_(out),
        first_only_(first_only) {}

  // The one profile that exists has been found: the remaining cases need not run.
  bool done() const { return first_only_ && out_.candidate_count > 0; }

  // main_t: 7 phase times of the UDDU pattern (mirrored by sign), integrated without building
  // a profile; offer() builds the profile from these states if it accepts the candidate.
  void integrate(const double* main_t, double sign, Integrated& out) const {
    const int b = Profile::kBrakePhases;
    double p = base_.p[b], v = base_.v[b], a = base_.a[b];
    const double J = sign * lim_.max_jerk;
    double sp = 0.0;
    for (int k = 0; k < 7; ++k) {
      const double t = std::max(main_t[k], 0.0), j = kPattern[k] * J, a_start = a;
      out.t[k] = t;
      sp += std::fabs(v) * t;
      if (t != 0.0) {  // an empty phase leaves the state as it is
        integrate_phase(t, j, p, v, a);
        // The same snap of a ramp's rounding residue as Profile::finalize.
        if (std::fabs(a) <= 1e-13 * (std::fabs(a_start) + std::fabs(j) * t)) a = 0.0;
      }
      out.p_end[k] = p;
      out.v_end[k] = v;
      out.a_end[k] = a;
    }
    out.path = sp;
    out.residual = p - target_.position;
  }

  // The end position's slope d/dx at the integrated point, with times_h the phase times at
  // x + h: lengthening phase k by dt (its jerk j_k) moves the end position by
  // (v_k + a_k R_k + j_k R_k^2 / 2) dt, with (v_k, a_k) the state at the phase's end and R_k
  // the time after it; the phase times' own slopes come from the cheap difference quotient.
  // Asked only when a Newton step will use it.
  double slope(const Integrated& at, const double* times_h, double h, double sign) const {
    const double J = sign * lim_.max_jerk;
    double d = 0.0, rest = 0.0;
    for (int k = 6; k >= 0; --k) {
      const double dt = std::max(times_h[k], 0.0) - at.t[k];
      if (dt != 0.0)
        d += (at.v_end[k] + rest * (at.a_end[k] + 0.5 * kPattern[k] * J * rest)) * (dt / h);
      rest += at.t[k];
    }
    return d;
  }

  // Cheap screen before polishing: a root whose phase times are clearly negative (or not
  // finite) cannot become a valid profile by a few Newton steps; most roots end here.
  bool plausible(const double* main_t) const {
    // One pass: the sum of magnitudes is finite exactly when every time is, short of an
    // overflow of the sum (asked again one by one then).
    double sum = 0.0, least = INFINITY;
    for (int k = 0; k < 7; ++k) {
      sum += std::fabs(main_t[k]);
      least = std::min(least, main_t[k]);
    }
    if (!std::isfinite(sum)) {
      for (int k = 0; k < 7; ++k)
        if (!std::isfinite(main_t[k])) return false;
    }
    return !(least < -1e-8 * (sum + inv_jerk_));
  }

  // True if v (a velocity in the solve's own direction, V its limit there) is beyond the limit
  // by far more than polishing moves a closed-form root (~1e-8 of a near-double root, where
  // the 1e-6 here is a hundredfold margin) and more than profile_within_limits' tolerance: the
  // profile would be rejected there, so it need not be polished and built.
  bool clearly_beyond_velocity_limit(double v, double V) const {
    const double brake_v = std::fabs(base_.v[0]) + std::fabs(base_.v[1]);
    return v > V + 1e-6 * (1.0 + lim_.max_velocity - lim_.min_velocity) + 1e-13 * brake_v;
  }

  // Residual small enough that polishing cannot improve the acceptance (profile_reaches
  // allows 1e-9 + 1e-12 of the path).
  double settle_tolerance() const {
    return 1e-14 * (1.0 + std::fabs(target_.position) + std::fabs(base_.p[Profile::kBrakePhases]));
  }

  // False if the residual is clearly beyond profile_reaches' position tolerance (twice it, far
  // above any rounding difference between the two integrations): such a candidate cannot be
  // accepted, so its profile is not built.
  bool could_reach(const Integrated& at) const {
    return !(std::fabs(at.residual) > reach_tolerance(at.path));
  }

  // Twice profile_reaches' position tolerance, for main phases travelling main_path (the sum
  // of |v| t; an upper bound of it gives an upper bound of the tolerance).
  double reach_tolerance(double main_path) const {
    const int b = Profile::kBrakePhases;
    double sp = std::fabs(target_.position) + std::fabs(base_.p[0]) + main_path;
    for (int k = 0; k < b; ++k) sp += std::fabs(base_.v[k]) * base_.t[k];
    return 2.0 * reach_position_tolerance(sp);
  }

  // The scale of the positions the integration rounds (start and target).
  double position_scale() const {
    return std::fabs(target_.position) + std::fabs(base_.p[Profile::kBrakePhases]);
  }

  // at: main_t integrated (integrate()). The profile is built in the next free slot from the
  // brake's template and at's states, so it is the one finalize() would give, bit for bit,
  // without integrating it again.
  void offer(const double* main_t, double sign, ReachedLimits limits, const Integrated& at) {
    if (!could_reach(at)) return;
    const double scale = 1e-12 * (1.0 + base_.duration);
    for (int k = 0; k < 7; ++k)
      if (!(main_t[k] >= -scale) || !std::isfinite(main_t[k])) return;
    if (out_.candidate_count >= ExtremalProfiles::kMaxCandidates) return;
    // Built in the next free slot (kept only by counting it).
    Profile& p = out_.candidates[out_.candidate_count];
    const int b = Profile::kBrakePhases;
    for (int k = 0; k < b; ++k) {
      p.t[k] = base_.t[k];
      p.j[k] = base_.j[k];
    }
    for (int k = 0; k <= b; ++k) {
      p.p[k] = base_.p[k];
      p.v[k] = base_.v[k];
      p.a[k] = base_.a[k];
    }
    set_main_phases(p, main_t, sign, lim_.max_jerk);
    double duration = 0.0;  // summed in finalize()'s order
    for (int k = 0; k < Profile::kPhases; ++k) duration += p.t[k];
    for (int k = 0; k < 7; ++k) {
      p.p[b + k + 1] = at.p_end[k];
      p.v[b + k + 1] = at.v_end[k];
      p.a[b + k + 1] = at.a_end[k];
    }
    p.duration = duration;
    p.limits = limits;
    p.direction = sign > 0 ? Direction::kUp : Direction::kDown;
    if (!profile_within_limits(p, lim_)) return;
    if (!profile_reaches(p, target_.position, target_.velocity, target_.acceleration)) return;
    // Same boundary profile found by two neighbouring cases: keep one.
    for (int i = 0; i < out_.candidate_count; ++i)
      if (std::fabs(out_.candidates[i].duration - p.duration) <= 1e-12 * (1.0 + p.duration)) return;
    ++out_.candidate_count;
  }

 private:
  static constexpr double kPattern[7] = {1, 0, -1, 0, -1, 0, 1};
  const Profile& base_;
  const JointState& target_;
  const JointLimits& lim_;
  double inv_jerk_;  // every root's screen needs it: one division per solve
  ExtremalProfiles& out_;
  bool first_only_;
};

// Refines x with secant-Newton steps on the exact (integrated) end-position residual; at is
// left with the integration of the final x. Roots whose times are clearly negative are not
// polished (returns false).
//
// seed_reach > 0 (the NONE case's degenerate seeds only): a seed is there for a root at the
// degenerate point itself, which the quartic does not isolate. If its first Newton step is
// longer than seed_reach while its residual is still beyond acceptance, the root it heads
// for lies elsewhere: an isolated root that the quartic finds and polishes to convergence,
// where the seed's four steps got only ~1e-10 (such a copy was accepted beside the precise
// one: an even count to merge, or a spurious blocked interval 1e-10 wide). It returns false.
template <class Times>
bool polish(double& x, double step_scale, const Times& times, const CandidateSink& sink,
            double sign, Integrated& at, double seed_reach = 0.0) {
  double t[7], th[7];
  times(x, t);
  if (!sink.plausible(t)) return false;
  const double settled = sink.settle_tolerance();
  auto step = [&](double y) { return 1e-7 * (std::fabs(y) + step_scale); };
  sink.integrate(t, sign, at);
  double r = at.residual;
  if (!(std::fabs(r) > settled)) return true;
  double h = step(x);
  times(x + h, th);
  double d = sink.slope(at, th, h, sign);
  if (seed_reach > 0.0 && !(std::fabs(r) <= seed_reach * std::fabs(d)) && !sink.could_reach(at))
    return false;
  Integrated next;
  for (int it = 0; it < 4 && std::fabs(r) > settled; ++it) {
    if (d == 0.0 || !std::isfinite(d)) break;
    const double xn = x - r / d;
    times(xn, t);
    sink.integrate(t, sign, next);
    const double rn = next.residual;
    if (!(std::fabs(rn) < std::fabs(r))) break;
    x = xn;
    r = rn;
    at = next;
    // The slope only where the loop goes on to use it.
    if (it + 1 < 4 && std::fabs(r) > settled) {
      h = step(xn);
      times(xn + h, th);
      d = sink.slope(at, th, h, sign);
    }
  }
  return true;
}

// Narrows the bracket [lo, hi] to where x^2 >= s2 (a hold time >= 0, up to rounding): at most
// two pieces, kept as the whole bracket when both exist. Returns false if nothing is left, so
// the case needs no polynomial at all.
bool restrict_to_square_at_least(double s2, double s2_scale, double& lo, double& hi) {
  s2 -= 1e-9 * s2_scale;
  if (!(s2 > 0.0)) return lo <= hi;
  const double s = std::sqrt(s2);
  const bool below = lo <= std::min(hi, -s), above = std::max(lo, s) <= hi;
  if (below && !above) hi = std::min(hi, -s);
  if (above && !below) lo = std::max(lo, s);
  return below || above;
}

// One direction's UDDU problem with the terms its cases share (computed once per direction).
// The cases below are named for the limits their profiles reach (ReachedLimits, the paper's
// names); each profile's phase times follow the pattern +J, hold, -J, cruise, -J, hold, +J, and
// control/planner/README.md ("Step 1: the UDDU cases") derives each case's polynomial.
struct Uddu {
  const Problem& q;
  double sign;  // +1 up, -1 down (the problem is then the mirrored one)
  CandidateSink& sink;
  // Reciprocals once: the phase-time lambdas run for every root and polishing step.
  double iJ, iAJ, iBJ;
  double A2, B2, a02, af2;
  // The part of ACC0's and ACC1's constant coefficient that is free of A, B and D.
  double X;
  // Widening of a root bracket beyond the case's acceleration range (rounding).
  double bracket;

  Uddu(const Problem& problem, double direction, CandidateSink& candidates)
      : q(problem), sign(direction), sink(candidates) {
    const double v0 = q.v0, a0 = q.a0, vf = q.vf, af = q.af, A = q.A, B = q.B, J = q.J;
    iJ = 1.0 / J;
    iAJ = 1.0 / (A * J);
    iBJ = 1.0 / (B * J);
    A2 = A * A;
    B2 = B * B;
    a02 = a0 * a0;
    af2 = af * af;
    X = 12 * J * J * v0 * v0 - 12 * J * J * vf * vf - 12 * J * a02 * v0 + 12 * J * af2 * vf +
        3 * a02 * a02 - 3 * af2 * af2;
    bracket = 1e-9 * (A + B);
  }
};

// ACC0_ACC1_VEL, ACC1_VEL, ACC0_VEL, VEL: cruise at V between the time-optimal velocity
// changes to (V, 0) and from it; the cruise time closes the position.
void profiles_vel(const Uddu& c) {
  const Problem& q = c.q;
  const double V = q.V, J = q.J;
  if (!(V > 0.0)) return;
  const JointLimits lim{V, q.Vmin, q.A, -q.B, J};
  const VelocityChange f = time_optimal_velocity_change(q.v0, q.a0, V, 0.0, lim, c.iJ);
  const VelocityChange l = time_optimal_velocity_change(V, 0.0, q.vf, q.af, lim, c.iJ);
  if (!((f.j[0] >= 0.0 || f.duration == 0.0) && (l.j[0] <= 0.0 || l.duration == 0.0))) return;
  auto times = [&](double tc, double* t) {
    const double tt[7] = {f.t[0], f.t[1], f.t[2], tc, l.t[0], l.t[1], l.t[2]};
    for (int k = 0; k < 7; ++k) t[k] = tt[k];
  };
  // Polishing the cruise absorbs the rounding of the ramps' velocity over a long cruise.
  double tc = (q.D - f.displacement - l.displacement) / V;
  Integrated at;
  if (!polish(tc, 1.0 / J, times, c.sink, c.sign, at)) return;
  double t[7];
  times(tc, t);
  const bool acc0 = f.t[1] > 0.0, acc1 = l.t[1] > 0.0;
  c.sink.offer(t, c.sign,
               acc0 && acc1 ? ReachedLimits::kAcc0Acc1Vel
               : acc1       ? ReachedLimits::kAcc1Vel
               : acc0       ? ReachedLimits::kAcc0Vel
                            : ReachedLimits::kVel,
               at);
}

// ACC0_ACC1's velocity peak, where the ramp A -> -B crosses zero acceleration: the ramp a0 -> A
// gains (A^2 - a0^2) / 2J, the hold A h1, the ramp's first part A -> 0 another A^2 / 2J.
double acc0_acc1_velocity_peak(const Uddu& c, double h1) {
  const Problem& q = c.q;
  return q.v0 + q.A * h1 + (2.0 * c.A2 - c.a02) * (0.5 * c.iJ);
}

// ACC0_ACC1: a0 -> A, hold h1, A -> -B, hold h2, -B -> af. Quadratic in h1.
void profiles_acc0_acc1(const Uddu& c) {
  const Problem& q = c.q;
  const double v0 = q.v0, a0 = q.a0, vf = q.vf, af = q.af, D = q.D, A = q.A, B = q.B, J = q.J;
  const double iJ = c.iJ, iBJ = c.iBJ;
  auto times = [&](double h1, double* t) {
    const double h2 =
        (A * A - B * B + J * (A * h1 + v0 - vf) - 0.5 * a0 * a0 + 0.5 * af * af) * iBJ;
    t[0] = (A - a0) * iJ;
    t[1] = h1;
    t[2] = (A + B) * iJ;
    t[3] = 0.0;
    t[4] = 0.0;
    t[5] = h2;
    t[6] = (af + B) * iJ;
  };
  const double c2 = 0.5 * A * J * J * (A + B);
  const double c1 = 0.5 * J * (A + B) * (2 * A * A + A * B + 2 * J * v0 - a0 * a0);
  const double A2 = c.A2, B2 = c.B2, a02 = c.a02, af2 = c.af2;
  const double c0 =
      (12 * A2 * A2 + 24 * A2 * A * B + 12 * A2 * B2 + 24 * A2 * J * v0 - 12 * A2 * a02 +
       48 * A * B * J * v0 - 24 * A * B * a02 + 12 * B2 * J * v0 + 12 * B2 * J * vf - 6 * B2 * a02 -
       6 * B2 * af2 - 24 * B * D * J * J - 24 * B * J * a0 * v0 + 24 * B * J * af * vf +
       8 * B * a02 * a0 - 8 * B * af2 * af + 12 * J * J * v0 * v0 - 12 * J * J * vf * vf -
       12 * J * a02 * v0 + 12 * J * af2 * vf + 3 * a02 * a02 - 3 * af2 * af2) /
      24.0;
  const double disc = c1 * c1 - 4 * c2 * c0;
  if (!(disc >= 0.0)) return;
  const double sq = std::sqrt(disc);
  const double qq = -0.5 * (c1 + std::copysign(sq, c1));
  const double roots[2] = {qq / c2, qq != 0.0 ? c0 / qq : 0.0};
  for (double h1 : roots) {
    if (!std::isfinite(h1) || h1 < -1e-9 * (A + B) / J) continue;
    h1 = std::max(h1, 0.0);
    // 40 % of the roots pass the velocity limit (the *_VEL profiles hold it instead): a
    // closed-form test spares their polishing and limit check.
    if (c.sink.clearly_beyond_velocity_limit(acc0_acc1_velocity_peak(c, h1), q.V)) continue;
    Integrated at;
    if (!polish(h1, A / J, times, c.sink, c.sign, at)) continue;
    double t[7];
    times(h1, t);
    c.sink.offer(t, c.sign, ReachedLimits::kAcc0Acc1, at);
    if (c.sink.done()) return;
  }
}

// Polishes and offers each root x of a one-parameter case (times(x, t) gives its phase times).
template <class Times>
void offer_roots(const Uddu& c, const double* roots, int n, const Times& times,
                 ReachedLimits limits) {
  const double step_scale = c.q.A + c.q.B;
  for (int i = 0; i < n; ++i) {
    double x = roots[i];
    Integrated at;
    if (!polish(x, step_scale, times, c.sink, c.sign, at)) continue;
    double t[7];
    times(x, t);
    c.sink.offer(t, c.sign, limits, at);
    if (c.sink.done()) return;
  }
}

// ACC0: a0 -> A, hold h1, A -> w, w -> af. Quartic in the turning acceleration w.
void profiles_acc0(const Uddu& c) {
  const Problem& q = c.q;
  const double v0 = q.v0, a0 = q.a0, vf = q.vf, af = q.af, D = q.D, A = q.A, B = q.B, J = q.J;
  const double iJ = c.iJ, iAJ = c.iAJ, A2 = c.A2, a02 = c.a02, af2 = c.af2;
  auto times = [&](double w, double* t) {
    t[0] = (A - a0) * iJ;
    t[1] = (-A2 - J * (v0 - vf) + 0.5 * a02 - 0.5 * af2 + w * w) * iAJ;
    t[2] = (A - w) * iJ;
    t[3] = t[4] = t[5] = 0.0;
    t[6] = (af - w) * iJ;
  };
  const double c0 =
      -(-12 * A2 * J * v0 - 12 * A2 * J * vf + 6 * A2 * a02 + 6 * A2 * af2 + 24 * A * D * J * J +
        24 * A * J * a0 * v0 - 24 * A * J * af * vf - 8 * A * a02 * a0 + 8 * A * af2 * af + c.X) /
      12.0;
  const double coef[5] = {c0, -2 * A * (2 * J * vf - af2), A2 + 2 * J * vf - af2, -2 * A, 1.0};
  double roots[4];
  // The hold t[1] >= 0 needs w^2 >= A^2 + J (v0 - vf) - a0^2/2 + af^2/2.
  double lo = -B - c.bracket, hi = std::min(A, af) + c.bracket;
  const int n = restrict_to_square_at_least(A2 + J * (v0 - vf) - 0.5 * a02 + 0.5 * af2,
                                            A2 + std::fabs(J * (v0 - vf)) + a02 + af2, lo, hi)
                    ? real_roots_in(coef, 4, lo, hi, roots)
                    : 0;
  offer_roots(c, roots, n, times, ReachedLimits::kAcc0);
}

// ACC1: a0 -> u, u -> -B, hold h2, -B -> af. Quartic in the turning acceleration u.
// The mirror of ACC0 (the deceleration limit held instead of the acceleration limit; A and B,
// v0 and vf trade places). Kept as its own function on purpose, as each closed-form case is
// here: one function per set of limits reached, so a failing case names itself.
void profiles_acc1(const Uddu& c) {
  const Problem& q = c.q;
  const double v0 = q.v0, a0 = q.a0, vf = q.vf, af = q.af, D = q.D, A = q.A, B = q.B, J = q.J;
  const double iJ = c.iJ, iBJ = c.iBJ, B2 = c.B2, a02 = c.a02, af2 = c.af2;
  auto times = [&](double u, double* t) {
    t[0] = (u - a0) * iJ;
    t[1] = 0.0;
    t[2] = (u + B) * iJ;
    t[3] = t[4] = 0.0;
    t[5] = (-B2 + J * (v0 - vf) - 0.5 * a02 + 0.5 * af2 + u * u) * iBJ;
    t[6] = (af + B) * iJ;
  };
  const double c0 =
      (12 * B2 * J * v0 + 12 * B2 * J * vf - 6 * B2 * a02 - 6 * B2 * af2 - 24 * B * D * J * J -
       24 * B * J * a0 * v0 + 24 * B * J * af * vf + 8 * B * a02 * a0 - 8 * B * af2 * af + c.X) /
      12.0;
  const double coef[5] = {c0, 2 * B * (2 * J * v0 - a02), B2 + 2 * J * v0 - a02, 2 * B, 1.0};
  double roots[4];
  // The hold t[5] >= 0 needs u^2 >= B^2 - J (v0 - vf) + a0^2/2 - af^2/2.
  double lo = std::max(a0, -B) - c.bracket, hi = A + c.bracket;
  const int n = restrict_to_square_at_least(B2 - J * (v0 - vf) + 0.5 * a02 - 0.5 * af2,
                                            B2 + std::fabs(J * (v0 - vf)) + a02 + af2, lo, hi)
                    ? real_roots_in(coef, 4, lo, hi, roots)
                    : 0;
  offer_roots(c, roots, n, times, ReachedLimits::kAcc1);
}

// NONE's end-position residual as a polynomial on the curve u^2 - w^2 = K (README):
// J^2 (p_end - pf) = P(u) + w Q(u), P = u^3 + p1 u + p0, Q = -(u^2 + q0).
struct NoneResidual {
  double K, p1, q0, p0;
  double times_j2(double u, double w) const { return u * u * u + p1 * u + p0 - w * (u * u + q0); }
};

// NONE's curve parametrized by the larger of |u|, |w| at the root or seed, so the other
// follows smoothly from u^2 - w^2 = K (with the sign it has there).
struct NoneCurve {
  double K;
  bool by_u;
  double su, sw;  // signs of u and w
  void point(double x, double& u, double& w) const {
    if (by_u) {
      u = x;
      w = sw * std::sqrt(std::max(u * u - K, 0.0));
    } else {
      w = x;
      u = su * std::sqrt(std::max(w * w + K, 0.0));
    }
  }
};

// NONE's velocity peak where the ramp u -> w crosses zero acceleration (u > 0 > w): the ramp
// a0 -> u gains (u^2 - a0^2) / 2J, the ramp's first part u -> 0 another u^2 / 2J. Without that
// crossing the velocity is monotone inside each phase (no interior peak): -infinity.
double none_velocity_peak(const Uddu& c, double u, double w) {
  if (!(u > 0.0 && w < 0.0)) return -INFINITY;
  return c.q.v0 + (2.0 * u * u - c.a02) * (0.5 * c.iJ);
}

// True if a degenerate NONE seed at x (phase times t) is clearly not at a root, decided in
// closed form where polish() would integrate twice: its residual beyond acceptance and its
// first Newton step longer than seed_reach, each with a margin over the rounding of both
// evaluations. polish() would then return false for it; almost every seed ends here (their
// residuals are ~1, 1e-9 is accepted).
//
// The bound of polish()'s slope d = sum_k c_k (t_k(x + h) - t_k(x)) / h (CandidateSink::slope):
// |c_k| = |v_k + R_k (a_k + j R_k / 2)| <= C = |v0| + 2 a_max T + J T^2 / 2 over the main
// duration T, a_max bounding |a| (a0, u, w, af); the times t0 = (u - a0)/J, t2 = (u - w)/J,
// t6 = (af - w)/J move by (|du| + |du - dw| + |dw|)/J <= 2 h (1 + M)/J, where the
// parameter moves by h and the other coordinate by at most M h: the square root's
// |sqrt(a) - sqrt(b)| <= sqrt(|a - b|) and <= |a - b| / sqrt(b) give M = sqrt(|2x + h| / h)
// or |2x + h| / |other|, whichever is smaller.
bool none_seed_clearly_off(const Uddu& c, const NoneResidual& n, const NoneCurve& curve, double x,
                           const double* t, double step_scale, double seed_reach) {
  const Problem& q = c.q;
  double u, w;
  curve.point(x, u, w);
  double T = 0.0, negative = 0.0;  // main duration (as integrated) and clamped negative times
  for (int k = 0; k < 7; ++k) {
    T += std::max(t[k], 0.0);
    negative += std::max(-t[k], 0.0);
  }
  const double a_max =
      std::max(std::max(std::fabs(q.a0), std::fabs(q.af)), std::max(std::fabs(u), std::fabs(w))) +
      q.J * negative;
  const double C = std::fabs(q.v0) + 2.0 * a_max * T + 0.5 * q.J * T * T;
  const double h = 1e-7 * (std::fabs(x) + step_scale);  // polish()'s step
  const double spread = std::fabs(2.0 * x + h), other = curve.by_u ? w : u;
  const double M =
      (other * other < spread * h ? std::sqrt(spread / h) : spread / std::fabs(other)) +
      1e-3;  // + rounding of the times at x + h
  const double slope_max = 2.02 * C * (1.0 + M) * c.iJ;
  const double path_max = (std::fabs(q.v0) + a_max * T) * T;
  // Rounding of either residual (the closed form's terms are bounded by these magnitudes) and
  // the times polish() clamps at zero.
  const double err = 1e-10 * (1.0 + c.sink.position_scale() + std::fabs(q.D) + path_max +
                              (std::fabs(q.v0) + std::fabs(q.vf)) * a_max * c.iJ +
                              a_max * a_max * a_max * c.iJ * c.iJ) +
                     2.0 * negative * C;
  const double r = std::fabs(n.times_j2(u, w)) * c.iJ * c.iJ - err;
  return r > seed_reach * slope_max && r > c.sink.reach_tolerance(path_max);
}

// NONE: a0 -> u (+J), u -> w (-J), w -> af (+J), no limit held, with u^2 - w^2 = K.
void profiles_none(const Uddu& c) {
  const Problem& q = c.q;
  const double v0 = q.v0, a0 = q.a0, vf = q.vf, af = q.af, D = q.D, A = q.A, J = q.J;
  const double iJ = c.iJ, a02 = c.a02, af2 = c.af2;
  const double K = J * (vf - v0) + 0.5 * (a02 - af2);
  const double p1 = 2 * J * v0 - a02;
  const double q0 = p1 + K;
  const double p0 = -(6 * D * J * J + 6 * J * a0 * v0 - 6 * J * af * v0 - 6 * K * af -
                      2 * a02 * a0 + 3 * a02 * af - af2 * af) /
                    6.0;
  const NoneResidual residual{K, p1, q0, p0};
  // End position residual zero: P(u) + w Q(u) = 0 with P = u^3 + p1 u + p0, Q = -(u^2 + q0);
  // eliminating w with w^2 = u^2 - K gives a quartic in u.
  const double coef[5] = {p0 * p0 + K * q0 * q0, 2 * p1 * p0, K * K, 2 * p0, -K};
  double roots[6];
  // w is real only where u^2 >= K.
  double lo = a0 - c.bracket, hi = A + c.bracket;
  const int n_poly = restrict_to_square_at_least(K, std::fabs(J * (vf - v0)) + a02 + af2, lo, hi)
                         ? real_roots_in(coef, 4, lo, hi, roots)
                         : 0;
  int n = n_poly;
  // How far a degenerate seed's first Newton step may go (polish()).
  const double seed_reach = 1e-6 * (q.A + q.B);
  const double step_scale = q.A + q.B;
  // Degenerate single-ramp profiles (u = a0 or w = u) are not isolated roots; add them.
  roots[n++] = a0;
  if (af > a0) roots[n++] = af;  // af == a0 would be the same seed again
  for (int i = 0; i < n; ++i) {
    const double u0 = roots[i];
    const double den = u0 * u0 + q0;
    double w_candidates[3];
    int nw = 0;
    const double w2 = u0 * u0 - K;
    if (i < n_poly && std::fabs(den) > 1e-9 * (u0 * u0 + std::fabs(q0))) {
      w_candidates[nw++] = (u0 * u0 * u0 + p1 * u0 + p0) / den;
    } else if (w2 >= -1e-12 * (u0 * u0 + std::fabs(K))) {
      w_candidates[nw++] = std::sqrt(std::max(w2, 0.0));
      if (w2 > 0.0) w_candidates[nw++] = -w_candidates[0];  // w = 0 only once
    }
    const bool seed = i >= n_poly;
    for (int k = 0; k < nw; ++k) {
      const double ws = w_candidates[k];
      // A root past the velocity limit is rejected by the limit check in any case.
      if (!seed && c.sink.clearly_beyond_velocity_limit(none_velocity_peak(c, u0, ws), q.V))
        continue;
      const NoneCurve curve{K, std::fabs(u0) >= std::fabs(ws), u0 >= 0 ? 1.0 : -1.0,
                            ws >= 0 ? 1.0 : -1.0};
      auto times = [&](double x, double* t) {
        double u, w;
        curve.point(x, u, w);
        t[0] = (u - a0) * iJ;
        t[1] = 0.0;
        t[2] = (u - w) * iJ;
        t[3] = t[4] = t[5] = 0.0;
        t[6] = (af - w) * iJ;
      };
      double x = curve.by_u ? u0 : ws;
      if (seed) {
        double t[7];
        times(x, t);
        if (!c.sink.plausible(t) ||
            none_seed_clearly_off(c, residual, curve, x, t, step_scale, seed_reach))
          continue;
      }
      Integrated at;
      if (!polish(x, step_scale, times, c.sink, c.sign, at, seed ? seed_reach : 0.0)) continue;
      double t[7];
      times(x, t);
      c.sink.offer(t, c.sign, ReachedLimits::kNone, at);
      if (c.sink.done()) return;
    }
  }
}

// Every extremal UDDU profile of one direction, the cases in the order of their limits; a
// target at rest stops at the first profile found (sink.done(), asked after each case).
void solve_uddu(const Problem& q, double sign, CandidateSink& sink) {
  const Uddu c(q, sign, sink);
  profiles_vel(c);
  for (void (*solve_case)(const Uddu&) :
       {profiles_acc0_acc1, profiles_acc0, profiles_acc1, profiles_none}) {
    if (sink.done()) return;
    solve_case(c);
  }
}

}  // namespace

bool extremal_profiles(const JointState& start, const JointState& target, const JointLimits& lim,
                       ExtremalProfiles& out, Enumeration enumeration) {
  out.candidate_count = 0;
  out.blocked_count = 0;
  brake_only_profile(start, lim, out.brake);
  const Profile& base = out.brake;
  const int bend = Profile::kBrakePhases;
  const double p0 = base.p[bend], v0 = base.v[bend], a0 = base.a[bend];

  const bool first_only =
      enumeration == Enumeration::kAuto && target.velocity == 0.0 && target.acceleration == 0.0;
  CandidateSink sink(base, target, lim, out, first_only);
  // Already there (after the brake): the empty profile.
  {
    const double t[7] = {0, 0, 0, 0, 0, 0, 0};
    Integrated at;
    sink.integrate(t, 1.0, at);
    sink.offer(t, 1.0, ReachedLimits::kNone, at);
  }
  const Problem up{v0,
                   a0,
                   target.velocity,
                   target.acceleration,
                   target.position - p0,
                   lim.max_velocity,
                   lim.min_velocity,
                   lim.max_acceleration,
                   -lim.min_acceleration,
                   lim.max_jerk};
  // For a target at rest, the direction it lies in beyond the stopping point first.
  const bool down_first =
      first_only &&
      target.position - p0 < time_optimal_velocity_change(v0, a0, 0.0, 0.0, lim).displacement;
  if (!down_first) solve_uddu(up, 1.0, sink);
  const JointLimits m = lim.mirrored();
  const Problem down{-v0,
                     -a0,
                     -target.velocity,
                     -target.acceleration,
                     p0 - target.position,
                     m.max_velocity,
                     m.min_velocity,
                     m.max_acceleration,
                     -m.min_acceleration,
                     m.max_jerk};
  if (!sink.done()) solve_uddu(down, -1.0, sink);
  if (down_first && !sink.done()) solve_uddu(up, 1.0, sink);

  int n = out.candidate_count;
  if (n == 0) return false;
  std::sort(out.candidates.begin(), out.candidates.begin() + n,
            [](const Profile& x, const Profile& y) { return x.duration < y.duration; });
  // The extremal durations alternate feasible / blocked from the minimum on, so their count is
  // odd. An even count means one profile was found twice: at a near-tangent (double) root the
  // polished times agree only to ~sqrt(eps), beyond the duplicate test. Merge the closest pair.
  if (n % 2 == 0 && n >= 2) {
    int closest = -1;
    double gap = 1e-8;
    for (int i = 0; i + 1 < n; ++i) {
      const double d = (out.candidates[i + 1].duration - out.candidates[i].duration) /
                       (1.0 + out.candidates[i + 1].duration);
      if (d <= gap) {
        gap = d;
        closest = i;
      }
    }
    if (closest >= 0) {
      for (int i = closest + 1; i + 1 < n; ++i) out.candidates[i] = out.candidates[i + 1];
      out.candidate_count = --n;
    }
  }
  out.optimal = out.candidates[0];
  // Sorted extremal durations s0 < s1 < s2 ...: feasible [s0, s1] u [s2, s3] u ... u [s_last, inf).
  if (n >= 3) {
    out.blocked[0] = BlockedInterval{out.candidates[1].duration, out.candidates[2].duration};
    out.upper_profiles[0] = out.candidates[2];
    out.blocked_count = 1;
  }
  if (n >= 5) {
    out.blocked[1] = BlockedInterval{out.candidates[3].duration, out.candidates[4].duration};
    out.upper_profiles[1] = out.candidates[4];
    out.blocked_count = 2;
  }
  return true;
}

}  // namespace jointd::control::planner
