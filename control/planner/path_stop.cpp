#include "control/planner/path_stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointd::control::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The path is evaluated where each cycle ends, so the limits hold on the cycle grid up to the
// linearisation in s̈ (three rounds converge to rounding): a margin of rounding size only, as
// the path itself runs on its limits and a larger one would brake it off them.
constexpr double kMargin = 1.0 - 1e-9;
// The policies a cycle tries, strongest braking first: s̈ aimed at λ times the strongest the
// limits allow this cycle (λ = 0: hold ṡ, the path's own motion slowed, always within them).
constexpr double kPolicies[] = {1.0, 0.75, 0.5, 0.25, 0.0};

struct Interval {
  double lo = -kInf, hi = kInf;
  bool empty() const { return lo > hi; }
};

// Narrows r to the x with −limit ≤ c0 + c1·x ≤ limit. A constraint x cannot change (c1 ≈ 0) is
// left to the terms that caused it.
void narrow(double c0, double c1, double limit, Interval& r) {
  if (std::abs(c1) < 1e-12) return;
  double a = (-limit - c0) / c1, b = (limit - c0) / c1;
  if (a > b) std::swap(a, b);
  r.lo = std::max(r.lo, a);
  r.hi = std::min(r.hi, b);
}

// The point of [lo, hi] nearest to the wanted interval's lower end (the strongest braking the
// wanted constraints still allow), assuming lo <= hi.
double nearest_low(const Interval& allowed, const Interval& wanted) {
  if (wanted.lo > allowed.hi) return allowed.hi;
  if (wanted.hi < allowed.lo) return allowed.lo;
  return std::max(allowed.lo, wanted.lo);
}

// The scaling at one cycle boundary, with where on the path it is and the joints' q̈ there.
struct Scaled {
  double tau = 0.0, sdot = 1.0, sddot = 0.0;
  JointArray acc{}, d1{};  // q̈, and p' (for the rest jerk k)
};

// One cycle with s̈ going linearly from s̈₀ to x (s⃛ constant): Δτ and ṡ at its end.
double cycle_time_step(const Scaled& s, double x, double dt) {
  return dt * s.sdot + dt * dt * (2.0 * s.sddot + x) / 6.0;
}
double cycle_sdot(const Scaled& s, double x, double dt) {
  return s.sdot + 0.5 * dt * (s.sddot + x);
}

// Half the time-scaling jerk the joints allow as ṡ → 0 (k = min J/|p'|; the other half is
// room for the p''' and p'' terms of the jerk while s̈ returns to 0); ∞: the path is at rest.
double rest_jerk(const PathStopLimits& l, const JointArray& d1) {
  double k = kInf;
  for (int i = 0; i < l.dofs; ++i) {
    const double v = std::abs(d1[static_cast<std::size_t>(i)]);
    if (v > 1e-12) k = std::min(k, l.max_jerk[static_cast<std::size_t>(i)] / v);
  }
  return 0.5 * k;
}

struct Choice {
  double x = 0.0;              // s̈ at the cycle's end
  bool feasible = false;       // every constraint holds for it (the clean end too)
  bool within_limits = false;  // the joints' acceleration and jerk limits hold for it
  JointArray d1{}, d2{};       // p', p'' where the cycle ends
};

// The end-of-cycle s̈ under policy λ. The joints' acceleration at the cycle's end,
// q̈₁ = p''₁·ṡ₁² + p'₁·x, is held inside ±A and its change from q̈₀ inside ±J·dt; ṡ₁ and the
// path's p'₁, p''₁ depend on x through where the cycle ends, so three rounds make them agree.
template <class Path>
Choice choose(const PathStopLimits& l, const Path& path, const Scaled& s, double dt,
              double lambda) {
  const double k = rest_jerk(l, s.d1);
  Choice c;
  double x = s.sddot;
  JointArray p{}, j{};
  for (int round = 0; round < 3; ++round) {
    path.at_time(s.tau + cycle_time_step(s, x, dt), p, c.d1, c.d2, j);
    const double se = std::max(0.0, cycle_sdot(s, x, dt));
    Interval acc, jerk;
    for (int i = 0; i < l.dofs; ++i) {
      const auto n = static_cast<std::size_t>(i);
      // q̈₁(x) linearised about this round's x (dṡ₁/dx = dt/2).
      const double slope = c.d1[n] + c.d2[n] * se * dt;
      const double c0 = c.d2[n] * se * se - c.d2[n] * se * dt * x;
      narrow(c0, slope, kMargin * l.max_acceleration[n], acc);
      narrow((c0 - s.acc[n]) / dt, slope / dt, kMargin * l.max_jerk[n], jerk);
    }
    // Braking must end with s̈ back at 0 when ṡ reaches 0 (else the last cycle's drop of q̈
    // to 0 is a jerk of its own), and time never runs faster.
    const Interval floor{-std::sqrt(2.0 * k * se), 0.0};
    const Interval all{std::max({acc.lo, jerk.lo, floor.lo}),
                       std::min({acc.hi, jerk.hi, floor.hi})};
    c.feasible = !all.empty();
    if (c.feasible) {
      x = nearest_low(all, {lambda * std::max(acc.lo, floor.lo), kInf});
    } else {
      // Not every constraint can hold: acceleration first, then the clean end, then jerk.
      const Interval no_jerk{std::max(acc.lo, floor.lo), std::min(acc.hi, floor.hi)};
      const Interval wanted = jerk.empty() ? Interval{s.sddot, s.sddot} : jerk;
      if (!no_jerk.empty())
        x = nearest_low(no_jerk, wanted);
      else if (!acc.empty())
        x = std::min(0.0, nearest_low(acc, floor));
      else
        x = std::clamp(s.sddot, floor.lo, 0.0);
    }
  }
  // The joints' q̈ at the cycle's end for the x taken, against their limits (to rounding).
  const double se = std::max(0.0, cycle_sdot(s, x, dt));
  c.within_limits = true;
  for (int i = 0; i < l.dofs; ++i) {
    const auto n = static_cast<std::size_t>(i);
    const double a1 = c.d2[n] * se * se + c.d1[n] * x;
    c.within_limits = c.within_limits && std::abs(a1) <= (1 + 1e-6) * l.max_acceleration[n] &&
                      std::abs(a1 - s.acc[n]) <= (1 + 1e-6) * l.max_jerk[n] * dt;
  }
  c.x = x;
  return c;
}

Scaled advance(const Scaled& s, const Choice& c, double dt) {
  Scaled next;
  next.tau = s.tau + cycle_time_step(s, c.x, dt);
  next.sdot = cycle_sdot(s, c.x, dt);
  next.sddot = c.x;
  next.d1 = c.d1;
  for (std::size_t n = 0; n < next.acc.size(); ++n)
    next.acc[n] = c.d2[n] * next.sdot * next.sdot + c.d1[n] * c.x;
  return next;
}

// Whether policy λ, followed from s for `cycles` cycles (or to rest), keeps every limit.
template <class Path>
bool stays_feasible(const PathStopLimits& l, const Path& path, Scaled s, double dt, double lambda,
                    int cycles) {
  for (int n = 0; n < cycles; ++n) {
    if (s.sdot <= 0.0 || !(rest_jerk(l, s.d1) < kInf)) return true;
    const Choice c = choose(l, path, s, dt, lambda);
    if (!c.feasible) return false;
    s = advance(s, c, dt);
  }
  return true;
}

}  // namespace

template <class Path>
PathStopStep path_stop_step(const PathStopLimits& l, const PathAhead<Path>& path, double dt,
                            PathStopState& state) noexcept {
  PathStopStep step;
  if (state.done) return step;
  const Path& trajectory = *path.trajectory;
  Scaled now;
  now.tau = path.time;
  now.sdot = state.sdot;
  now.sddot = state.sddot;
  JointArray p{}, d2{}, j{};
  trajectory.at_time(path.time, p, now.d1, d2, j);
  for (int i = 0; i < l.dofs; ++i) {
    const auto n = static_cast<std::size_t>(i);
    now.acc[n] = d2[n] * now.sdot * now.sdot + now.d1[n] * now.sddot;
  }
  // At rest on the path (the trajectory ended, or stands still here): nothing left to stop.
  const double k = rest_jerk(l, now.d1);
  if (!(k < kInf) || !(state.sdot > 0.0)) {
    state = {0.0, 0.0, true, false};
    return step;
  }
  if (state.sdot == 1.0 && state.sddot == 0.0 && path.time_to_rest <= std::sqrt(2.0 / k))
    state.to_the_end = true;  // decided at the start only: later it would be a jerk of its own
  if (state.to_the_end) {
    step.time_step = dt;
    return step;
  }

  const int horizon = static_cast<int>(std::ceil(kPathStopHorizon / dt));
  Choice c;
  for (const double lambda : kPolicies) {
    c = choose(l, trajectory, now, dt, lambda);
    step.policy = lambda;
    // No s̈ keeps every limit this cycle: the same for every policy.
    if (!c.feasible) break;
    if (stays_feasible(l, trajectory, advance(now, c, dt), dt, lambda, horizon)) break;
  }
  step.within_limits = c.within_limits;

  const double sdot1 = cycle_sdot(now, c.x, dt);
  if (sdot1 <= 0.0) {
    // ṡ reaches 0 inside this cycle: advance to (about) where it does, then stand still.
    step.time_step = std::max(0.0, 0.5 * dt * state.sdot);
    state = {0.0, 0.0, true, false};
    return step;
  }
  step.time_step = cycle_time_step(now, c.x, dt);
  state.sdot = sdot1;
  state.sddot = c.x;
  return step;
}

template PathStopStep path_stop_step(const PathStopLimits&, const PathAhead<Trajectory>&, double,
                                     PathStopState&) noexcept;
template PathStopStep path_stop_step(const PathStopLimits&, const PathAhead<ZonedProfile>&, double,
                                     PathStopState&) noexcept;

void scaled_motion(const PathStopState& s, int dofs, const JointArray& d1, const JointArray& d2,
                   JointArray& velocity, JointArray& acceleration) noexcept {
  for (int i = 0; i < dofs; ++i) {
    const auto j = static_cast<std::size_t>(i);
    velocity[j] = d1[j] * s.sdot;
    acceleration[j] = d2[j] * s.sdot * s.sdot + d1[j] * s.sddot;
  }
}

}  // namespace jointd::control::planner
