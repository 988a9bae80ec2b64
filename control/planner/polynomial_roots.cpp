#include "control/planner/polynomial_roots.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace jointd::control::planner {

double polynomial_value(const double* c, int degree, double x) {
  double y = c[degree];
  for (int i = degree - 1; i >= 0; --i) y = y * x + c[i];
  return y;
}

namespace {

// Magnitude scale of the terms at x, to judge whether a value is zero up to rounding.
double term_scale(const double* c, int degree, double x) {
  double s = 0.0, xp = 1.0;
  const double ax = std::fabs(x);
  for (int i = 0; i <= degree; ++i) {
    s += std::fabs(c[i]) * xp;
    xp *= ax;
  }
  return s;
}

// One root of a polynomial monotone on [a, b] with p(a) = fa, p(b) = fb of opposite signs:
// Newton from the secant estimate, kept inside the shrinking bracket; where Newton leaves it
// (flat ends at critical points) an Illinois step on the bracket instead, so convergence stays
// superlinear. Done when the step or the bracket reaches the rounding level.
double monotone_root(const double* c, const double* dc, int degree, double a, double b, double fa,
                     double fb) {
  double x = a - fa * (b - a) / (fb - fa);
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  int side = 0;
  for (int it = 0; it < 60; ++it) {
    const double f = polynomial_value(c, degree, x);
    if (f == 0.0) return x;
    if ((f < 0.0) == (fa < 0.0)) {
      a = x;
      fa = f;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = x;
      fb = f;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    if (b - a <= 4e-16 * (std::fabs(a) + std::fabs(b)) || b - a <= 1e-300) return x;
    const double d = polynomial_value(dc, degree - 1, x);
    double next = (d != 0.0) ? x - f / d : a - 1.0;
    if (!(next > a && next < b)) {
      next = a - fa * (b - a) / (fb - fa);
      if (!(next > a && next < b)) next = 0.5 * (a + b);
    }
    // Newton converges quadratically: a step at the rounding level means x is done.
    if (std::fabs(next - x) <= 2e-16 * std::fabs(x)) return next;
    x = next;
  }
  return x;
}

// Degree 2 in closed form (the stable pair of formulas); a tangent (double) root is reported
// when the value at the vertex is zero up to rounding.
int quadratic_roots(const double* c, double lo, double hi, double* roots) {
  const double disc = c[1] * c[1] - 4.0 * c[2] * c[0];
  int n = 0;
  if (disc < 0.0) {
    const double xv = -c[1] / (2.0 * c[2]);
    if (xv >= lo && xv <= hi &&
        std::fabs(polynomial_value(c, 2, xv)) <= 1e-14 * term_scale(c, 2, xv))
      roots[n++] = xv;
    return n;
  }
  const double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
  double r0 = q / c[2], r1 = q != 0.0 ? c[0] / q : r0;
  if (r1 < r0) std::swap(r0, r1);
  if (r0 >= lo && r0 <= hi) roots[n++] = r0;
  if (r1 >= lo && r1 <= hi && (n == 0 || r1 != roots[0])) roots[n++] = r1;
  return n;
}

int roots_recursive(const double* c, int degree, double lo, double hi, double* roots) {
  // Strip vanishing leading coefficients relative to the others.
  double cmax = 0.0;
  for (int i = 0; i <= degree; ++i) cmax = std::max(cmax, std::fabs(c[i]));
  if (cmax == 0.0) return 0;
  while (degree > 0 && std::fabs(c[degree]) <= 1e-300) --degree;
  if (degree == 0) return 0;
  if (degree == 1) {
    const double x = -c[0] / c[1];
    if (x >= lo && x <= hi) {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  if (degree == 2) return quadratic_roots(c, lo, hi, roots);
  double dc[kMaxPolynomialDegree];
  for (int i = 1; i <= degree; ++i) dc[i - 1] = c[i] * i;
  double crit[kMaxPolynomialDegree];
  const int ncrit = roots_recursive(dc, degree - 1, lo, hi, crit);
  // Monotone pieces between lo, the critical points and hi.
  double knots[kMaxPolynomialDegree + 2];
  int nk = 0;
  knots[nk++] = lo;
  for (int i = 0; i < ncrit; ++i)
    if (crit[i] > knots[nk - 1]) knots[nk++] = crit[i];
  if (hi > knots[nk - 1]) knots[nk++] = hi;
  int n = 0;
  double fprev = polynomial_value(c, degree, knots[0]);
  if (std::fabs(fprev) <= 1e-14 * term_scale(c, degree, knots[0])) roots[n++] = knots[0];
  for (int k = 1; k < nk; ++k) {
    const double x = knots[k];
    const double f = polynomial_value(c, degree, x);
    const bool f_zero = std::fabs(f) <= 1e-14 * term_scale(c, degree, x);
    const bool prev_zero = n > 0 && roots[n - 1] == knots[k - 1];
    if (!prev_zero && !f_zero && ((fprev < 0.0) != (f < 0.0))) {
      roots[n++] = monotone_root(c, dc, degree, knots[k - 1], x, fprev, f);
    }
    if (f_zero && (n == 0 || roots[n - 1] != x)) roots[n++] = x;
    fprev = f;
    if (n >= degree) break;
  }
  return n;
}

// True if p provably has no root in [lo, hi]: on [0, 1] after x = lo + (hi - lo) s, p is a
// convex combination of its Bernstein coefficients, so coefficients all clearly of one sign
// (beyond rounding, and beyond the level at which the isolation below reports a touching root)
// exclude a root. Most of the planner's quartics have none in their bracket; this costs a
// Taylor shift and a few sums instead of the isolation.
bool no_root_in_quartic(const double* c, double lo, double hi) {
  // Taylor coefficients at lo (synthetic division repeated), times powers of the width.
  const double x = lo, w = hi - lo, t4 = c[4];
  double t0 = c[0], t1 = c[1], t2 = c[2], t3 = c[3];
  t3 += x * t4;
  t2 += x * t3;
  t1 += x * t2;
  t0 += x * t1;  // t0 = p(lo)
  t3 += x * t4;
  t2 += x * t3;
  t1 += x * t2;
  t3 += x * t4;
  t2 += x * t3;
  t3 += x * t4;
  const double w2 = w * w;
  const double a0 = t0, a1 = t1 * w, a2 = t2 * w2, a3 = t3 * (w2 * w), a4 = t4 * (w2 * w2);
  const double scale =
      std::fabs(a0) + std::fabs(a1) + std::fabs(a2) + std::fabs(a3) + std::fabs(a4);
  // term_scale grows with |x|: its value at the larger end bounds both ends'.
  const double tol =
      1e-12 * std::max(scale, term_scale(c, 4, std::max(std::fabs(lo), std::fabs(hi))));
  const double b1 = a0 + 0.25 * a1, b2 = a0 + 0.5 * a1 + a2 * (1.0 / 6.0),
               b3 = a0 + 0.75 * a1 + 0.5 * a2 + 0.25 * a3, b4 = a0 + a1 + a2 + a3 + a4;
  const bool pos = a0 > tol && b1 > tol && b2 > tol && b3 > tol && b4 > tol;
  const bool neg = a0 < -tol && b1 < -tol && b2 < -tol && b3 < -tol && b4 < -tol;
  return pos || neg;
}

bool no_root_in(const double* c, int degree, double lo, double hi) {
  if (degree == 4) return no_root_in_quartic(c, lo, hi);
  double t[kMaxPolynomialDegree + 1];
  for (int i = 0; i <= degree; ++i) t[i] = c[i];
  // Taylor coefficients at lo (repeated synthetic division).
  for (int k = 0; k < degree; ++k)
    for (int i = degree - 1; i >= k; --i) t[i] += lo * t[i + 1];
  const double w = hi - lo;
  double a[kMaxPolynomialDegree + 1], wk = 1.0, scale = 0.0;
  for (int i = 0; i <= degree; ++i) {
    a[i] = t[i] * wk;
    wk *= w;
    scale += std::fabs(a[i]);
  }
  const double tol =
      1e-12 * std::max(scale, std::max(term_scale(c, degree, lo), term_scale(c, degree, hi)));
  bool pos = true, neg = true;
  // b_i = sum_k C(i, k) / C(n, k) a_k.
  for (int i = 0; i <= degree && (pos || neg); ++i) {
    double b = 0.0, ratio = 1.0;  // C(i, k) / C(n, k), from k = 0
    for (int k = 0; k <= i; ++k) {
      b += ratio * a[k];
      ratio *= static_cast<double>(i - k) / static_cast<double>(degree - k);
    }
    pos = pos && b > tol;
    neg = neg && b < -tol;
  }
  return pos || neg;
}

}  // namespace

int real_roots_in(const double* c, int degree, double lo, double hi, double* roots) {
  if (!(lo <= hi)) return 0;
  if (degree >= 3 && std::isfinite(lo) && std::isfinite(hi) && no_root_in(c, degree, lo, hi))
    return 0;
  return roots_recursive(c, degree, lo, hi, roots);
}

}  // namespace jointd::control::planner
