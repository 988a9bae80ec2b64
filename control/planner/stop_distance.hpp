// How far a jerk-limited stop from velocity v and acceleration a carries a joint (an upper
// bound, signed as v): first the acceleration is brought to zero at jerk J (t₁ = a⁺/J, the speed
// rising to v₁ = |v| + a⁺²/(2J), covering at most v₁t₁), then from (v₁, 0) the stop at A and J
// covers at most v₁²/(2A) + v₁A/J (the ramps counted whole). a⁺ is the acceleration along the
// motion; decelerating already counts as zero (the bound stays an upper one). Used to stop a
// jog in time before a joint's range ends, and to place a velocity step's end.
#pragma once

#include <algorithm>
#include <cmath>

namespace jointd::control::planner {

inline double stop_distance(double v, double a, double A, double J) {
  const double direction = v != 0.0 ? std::copysign(1.0, v) : a != 0.0 ? std::copysign(1.0, a) : 0.0;
  if (direction == 0.0) return 0.0;
  const double along = std::max(0.0, direction * a);
  const double v1 = std::abs(v) + along * along / (2.0 * J);
  const double d = v1 * along / J + v1 * v1 / (2.0 * A) + v1 * A / J;
  return direction * d;
}

}  // namespace jointd::control::planner
