// Bracketed scalar root finding shared by step 2's families: regula falsi with the
// Anderson-Bjorck weighting of the retained end (superlinear, never leaves the bracket).
#pragma once

#include <algorithm>
#include <cmath>

namespace jointd::control::planner {

// Root of a function between x0 and x1 (values of opposite signs) by regula falsi with the
// Anderson-Bjorck weighting of the retained end (bracketed, superlinear): stops once the bracket
// is xtol wide, or, with ftol > 0, at the first point with |f| <= ftol (returned; otherwise the
// last point tried).
template <class Fn>
double regula_falsi(const Fn& f, double x0, double f0, double x1, double f1, double xtol,
                    double ftol = 0.0) {
  int side = 0;
  double x = x0;
  for (int it = 0; it < 60; ++it) {
    x = (x0 * f1 - x1 * f0) / (f1 - f0);
    if (!(x > std::min(x0, x1) && x < std::max(x0, x1))) x = 0.5 * (x0 + x1);
    // Adjacent doubles: no new point left to try.
    if (x == x0 || x == x1) break;
    const double fx = f(x);
    if (fx == 0.0 || std::fabs(fx) <= ftol ||
        std::fabs(x1 - x0) <= xtol + 4e-16 * (std::fabs(x0) + std::fabs(x1)))
      break;
    if ((fx < 0.0) == (f0 < 0.0)) {
      // x replaces x0; if x1 is kept a second time, scale its value down (Anderson-Bjorck:
      // by 1 - fx/f0, or half when that is not positive).
      if (side == -1) {
        const double m = 1.0 - fx / f0;
        f1 *= m > 0.0 ? m : 0.5;
      }
      x0 = x;
      f0 = fx;
      side = -1;
    } else {
      if (side == 1) {
        const double m = 1.0 - fx / f1;
        f0 *= m > 0.0 ? m : 0.5;
      }
      x1 = x;
      f1 = fx;
      side = 1;
    }
  }
  return x;
}

}  // namespace jointd::control::planner
