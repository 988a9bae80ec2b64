#include "control/planner/path_stop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointd::control::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The limits are met on the cycle grid with the path's derivatives extrapolated over the
// cycle; a small margin covers what the extrapolation misses.
constexpr double kMargin = 0.97;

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

}  // namespace

PathStopStep path_stop_step(const PathStopLimits& l, const PathDerivatives& at, double dt,
                            PathStopState& s) noexcept {
  PathStopStep step;
  if (s.done) return step;
  // At rest on the path (the trajectory ended, or stands still here): nothing left to stop.
  double k = kInf;  // time-scaling jerk the joints allow when ṡ → 0
  for (int i = 0; i < l.dofs; ++i) {
    const double v = std::abs(at.d1[static_cast<std::size_t>(i)]);
    if (v > 1e-12) k = std::min(k, l.max_jerk[static_cast<std::size_t>(i)] / v);
  }
  if (!(k < kInf) || !(s.sdot > 0.0)) {
    s = {0.0, 0.0, true, false};
    return step;
  }
  if (s.sdot == 1.0 && s.sddot == 0.0 && at.time_to_rest <= 2.0 / std::sqrt(k))
    s.to_the_end = true;  // decided at the start only: later it would be a jerk of its own
  if (s.to_the_end) {
    step.time_step = dt;
    return step;
  }
  k *= 0.5;  // room for the p''' and p'' terms of the jerk while s̈ returns to 0

  // The joints' acceleration at the end of the cycle, q̈₁ = p''₁·ṡ₁² + p'₁·x, is held inside
  // ±A and its change from q̈₀ over the cycle inside ±J·dt. ṡ₁ = ṡ₀ + dt·(s̈₀ + x)/2 depends
  // on x itself: a few Newton rounds make the two agree.
  const double dtau = dt * s.sdot;  // about this cycle's Δτ
  double x = s.sddot;
  Interval acc, jerk, floor;
  for (int round = 0; round < 4; ++round) {
    const double se = std::max(0.0, s.sdot + 0.5 * dt * (s.sddot + x));
    acc = {};
    jerk = {};
    for (int i = 0; i < l.dofs; ++i) {
      const auto j = static_cast<std::size_t>(i);
      // The path's derivatives where this cycle ends (p''' is constant within a jerk phase).
      const double d1 = at.d1[j] + dtau * (at.d2[j] + 0.5 * dtau * at.d3[j]);
      const double d2 = at.d2[j] + dtau * at.d3[j];
      const double a0 = at.d2[j] * s.sdot * s.sdot + at.d1[j] * s.sddot;
      // q̈₁(x) linearised about this round's x (ṡ₁ moves with x: dṡ₁/dx = dt/2).
      const double slope = d1 + d2 * se * dt;
      const double c0 = d2 * se * se + d1 * x - slope * x;
      narrow(c0, slope, kMargin * l.max_acceleration[j], acc);
      narrow((c0 - a0) / dt, slope / dt, kMargin * l.max_jerk[j], jerk);
    }
    // Braking must end with s̈ back at 0 when ṡ reaches 0, and time never runs faster.
    floor = {-std::sqrt(2.0 * k * se), 0.0};
    const Interval all{std::max({acc.lo, jerk.lo, floor.lo}),
                       std::min({acc.hi, jerk.hi, floor.hi})};
    if (!all.empty()) {
      x = all.lo;
    } else {
      // Not every limit can hold: acceleration first, then the clean end, then jerk.
      const Interval no_jerk{std::max(acc.lo, floor.lo), std::min(acc.hi, floor.hi)};
      // Joints whose jerk cannot all hold (the path's own jerk turning): change the scaling
      // least, s̈ kept.
      const Interval wanted = jerk.empty() ? Interval{s.sddot, s.sddot} : jerk;
      if (!no_jerk.empty())
        x = nearest_low(no_jerk, wanted);
      else if (!acc.empty())
        x = std::min(0.0, nearest_low(acc, floor));
      else
        x = std::clamp(s.sddot, floor.lo, 0.0);
    }
  }

  const double sdot1 = s.sdot + 0.5 * dt * (s.sddot + x);
  if (sdot1 <= 0.0) {
    // ṡ reaches 0 inside this cycle: advance to (about) where it does, then stand still.
    step.time_step = std::max(0.0, 0.5 * dt * s.sdot);
    s = {0.0, 0.0, true, false};
    return step;
  }
  step.time_step = dt * s.sdot + dt * dt * (2.0 * s.sddot + x) / 6.0;
  s.sdot = sdot1;
  s.sddot = x;
  return step;
}

void scaled_motion(const PathStopState& s, int dofs, const JointArray& d1, const JointArray& d2,
                   JointArray& velocity, JointArray& acceleration) noexcept {
  for (int i = 0; i < dofs; ++i) {
    const auto j = static_cast<std::size_t>(i);
    velocity[j] = d1[j] * s.sdot;
    acceleration[j] = d2[j] * s.sdot * s.sdot + d1[j] * s.sddot;
  }
}

}  // namespace jointd::control::planner
