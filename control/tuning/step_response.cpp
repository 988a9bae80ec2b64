#include "control/tuning/step_response.hpp"

#include <algorithm>
#include <cstddef>
#include <cmath>

namespace jointd::control::tuning {

namespace {

// The time at which the line through (a, b) reaches level (linear interpolation).
double cross(const StepSample& a, const StepSample& b, double ya, double yb, double level) {
  if (yb == ya) return b.t;
  return a.t + (b.t - a.t) * (level - ya) / (yb - ya);
}

}  // namespace

double xi_from_overshoot(double m) {
  const double l = std::log(m);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

double omega0_from_period(double period, double xi) {
  return 2.0 * M_PI / (period * std::sqrt(1.0 - xi * xi));
}

std::optional<StepFigures> analyse_step(std::span<const StepSample> s, double initial,
                                        double target) {
  if (s.size() < 8 || target == initial) return std::nullopt;
  StepFigures f;
  f.initial = initial;
  f.target = target;
  const std::size_t tail = std::max<std::size_t>(1, s.size() / 10);
  double sum = 0.0;
  for (std::size_t i = s.size() - tail; i < s.size(); ++i) sum += s[i].y;
  f.final = sum / static_cast<double>(tail);
  f.steady_state_error = target - f.final;
  const double change = f.final - initial;
  if (change == 0.0) return f;
  // z: the response as a fraction of the change it made (0 → 1).
  std::vector<double> z(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) z[i] = (s[i].y - initial) / change;

  std::optional<double> t10;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (!t10 && z[i - 1] < 0.1 && z[i] >= 0.1) t10 = cross(s[i - 1], s[i], z[i - 1], z[i], 0.1);
    if (t10 && z[i - 1] < 0.9 && z[i] >= 0.9) {
      f.rise_time = cross(s[i - 1], s[i], z[i - 1], z[i], 0.9) - *t10;
      break;
    }
  }
  // The peak, refined by the parabola through it and its neighbours (a sampled record rarely
  // holds the top itself).
  std::size_t k = 0;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (z[i] > z[k]) k = i;
  double peak = z[k];
  f.peak_time = s[k].t;
  if (k > 0 && k + 1 < s.size()) {
    const double a = z[k - 1], b = z[k], c = z[k + 1];
    const double d = a - 2.0 * b + c;
    const double h = s[k + 1].t - s[k].t;
    if (d < 0.0 && std::abs(s[k].t - s[k - 1].t - h) < 1e-9 * std::max(1.0, h)) {
      const double x = 0.5 * (a - c) / d;  // in samples, within (−½, ½)
      peak = b - 0.25 * (a - c) * x;
      f.peak_time = s[k].t + x * h;
    }
  }
  f.overshoot = std::max(0.0, peak - 1.0);

  for (std::size_t i = s.size(); i-- > 0;) {
    if (std::abs(z[i] - 1.0) > 0.02) {
      if (i + 1 < s.size()) {
        const double level = z[i] > 1.0 ? 1.02 : 0.98;
        f.settling_time = cross(s[i], s[i + 1], z[i], z[i + 1], level);
      }
      break;
    }
    if (i == 0) f.settling_time = 0.0;
  }
  f.settled_in_record = true;
  for (std::size_t i = s.size() - tail; i < s.size(); ++i)
    f.settled_in_record = f.settled_in_record && std::abs(z[i] - 1.0) <= 0.02;

  // The period: crossings of the final value, each half a period after the previous one
  // (exactly so for (4-23)). Only while the swing is above 0.5 % of the change, so the
  // encoder's last count does not make crossings of its own.
  std::vector<double> at;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double a = z[i - 1] - 1.0, b = z[i] - 1.0;
    if ((a < 0.0) == (b < 0.0)) continue;
    // The swing around this crossing: the largest excursion until the next crossing.
    double swing = 0.0;
    for (std::size_t j = i; j < s.size() && ((z[j] - 1.0 < 0.0) == (b < 0.0)); ++j)
      swing = std::max(swing, std::abs(z[j] - 1.0));
    if (swing < 0.005) break;
    at.push_back(cross(s[i - 1], s[i], a, b, 0.0));
  }
  f.crossings = static_cast<int>(at.size());
  if (at.size() >= 2) f.period = 2.0 * (at.back() - at.front()) / static_cast<double>(at.size() - 1);
  if (f.period && f.overshoot > 0.0 && f.overshoot < 1.0) {
    f.xi = xi_from_overshoot(f.overshoot);
    f.omega0 = omega0_from_period(*f.period, *f.xi);
  }
  return f;
}

std::vector<StepSample> transfer_step(std::span<const double> num, std::span<const double> den,
                                      double duration, double dt) {
  std::vector<StepSample> out;
  const std::size_t n = den.size() - 1;  // order
  if (den.empty() || n == 0 || num.size() > n || den[0] == 0.0 || !(dt > 0.0)) return out;
  // Controllable canonical form of b(s)/a(s), a monic: x' = A x + B u, y = C x.
  std::vector<double> a(n), b(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) a[i] = den[i + 1] / den[0];  // a1..an
  for (std::size_t i = 0; i < num.size(); ++i) b[n - num.size() + i] = num[i] / den[0];
  // x = (x1..xn), x1' = x2, ..., xn' = u − a_n x1 − ... − a_1 xn; y = Σ b_{n−1−i} x_{i+1}.
  auto deriv = [&](const std::vector<double>& x, std::vector<double>& d) {
    for (std::size_t i = 0; i + 1 < n; ++i) d[i] = x[i + 1];
    double last = 1.0;  // unit step
    for (std::size_t i = 0; i < n; ++i) last -= a[n - 1 - i] * x[i];
    d[n - 1] = last;
  };
  auto output = [&](const std::vector<double>& x) {
    double y = 0.0;
    for (std::size_t i = 0; i < n; ++i) y += b[n - 1 - i] * x[i];
    return y;
  };
  std::vector<double> x(n, 0.0), k1(n), k2(n), k3(n), k4(n), t(n);
  const auto steps = static_cast<std::size_t>(std::llround(duration / dt));
  out.reserve(steps + 1);
  out.push_back({0.0, output(x)});
  for (std::size_t k = 1; k <= steps; ++k) {
    deriv(x, k1);
    for (std::size_t i = 0; i < n; ++i) t[i] = x[i] + 0.5 * dt * k1[i];
    deriv(t, k2);
    for (std::size_t i = 0; i < n; ++i) t[i] = x[i] + 0.5 * dt * k2[i];
    deriv(t, k3);
    for (std::size_t i = 0; i < n; ++i) t[i] = x[i] + dt * k3[i];
    deriv(t, k4);
    for (std::size_t i = 0; i < n; ++i)
      x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    out.push_back({static_cast<double>(k) * dt, output(x)});
  }
  return out;
}

std::vector<StepSample> dc_loop_step(double omega0, double xi, double tau_z, double duration,
                                     double dt) {
  const double w2 = omega0 * omega0;
  const double num[] = {tau_z * w2, w2};
  const double den[] = {1.0, 2.0 * xi * omega0, w2};
  return transfer_step(num, den, duration, dt);
}

std::vector<StepSample> hydraulic_loop_step(double omega_h, double zeta_h, double K_v,
                                            double duration, double dt) {
  const double w2 = omega_h * omega_h;
  const double num[] = {K_v * w2};
  const double den[] = {1.0, 2.0 * zeta_h * omega_h, w2, K_v * w2};
  return transfer_step(num, den, duration, dt);
}

}  // namespace jointd::control::tuning
