#include "control/planner/stop_distance.hpp"

#include <gtest/gtest.h>

namespace jointd::control::planner {
namespace {

// The time-optimal jerk-limited stop from (v, a), integrated finely: jerk −J (acceleration
// floored at −A) until the acceleration must ramp back up to reach v = 0 with a = 0, then +J.
double simulated_stop(double v, double a, double A, double J) {
  const double dt = 1e-6;
  double x = 0;
  for (int k = 0; k < 100000000 && (v > 0 || a > 0); ++k) {
    const bool ramp_up = a < 0 && v <= a * a / (2 * J);
    const double jerk = ramp_up ? J : -J;
    a = std::max(-A, a + jerk * dt);
    if (ramp_up && a > 0) a = 0;
    v += a * dt;
    if (v < 0) v = 0;
    x += v * dt;
  }
  return x;
}

TEST(StopDistance, BoundsTheJerkLimitedStopFromAnyAccelerationAndIsNotFarAbove) {
  const double A = 5, J = 50;
  for (double v : {0.0, 0.05, 0.3, 1.0, 2.5})
    for (double a : {-5.0, -2.0, 0.0, 2.0, 5.0}) {
      const double exact = simulated_stop(v, a, A, J);
      const double bound = stop_distance(v, a, A, J);
      if (v == 0 && a <= 0) continue;  // at rest or moving back: no stop ahead this way
      EXPECT_GE(bound, exact) << "v " << v << " a " << a;
      EXPECT_LT(bound, 3.0 * exact + 0.01) << "v " << v << " a " << a;
      EXPECT_DOUBLE_EQ(stop_distance(-v, -a, A, J), -bound);  // the mirror image
    }
  EXPECT_DOUBLE_EQ(stop_distance(1.0, 0.0, A, J), 1.0 / (2 * A) + A / J);
  EXPECT_GE(stop_distance(0.0, 3.0, A, J), simulated_stop(0.0, 3.0, A, J));  // from rest, pushed
  EXPECT_GT(stop_distance(0.0, 3.0, A, J), 0.0);
  EXPECT_EQ(stop_distance(0.0, 0.0, A, J), 0.0);
}

}  // namespace
}  // namespace jointd::control::planner
