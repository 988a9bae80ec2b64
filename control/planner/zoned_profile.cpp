#include "control/planner/zoned_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "control/planner/profile.hpp"

namespace jointd::control::planner {
namespace {

constexpr int kBisections = 80;

double ramp_time(double dv, double A, double J) {
  dv = std::abs(dv);
  return dv >= A * A / J ? dv / A + A / J : 2.0 * std::sqrt(dv / J);
}

// The highest x in [lo, hi] with f(x) ≤ length, f increasing and f(lo) ≤ length.
template <class F>
double highest_within(double lo, double hi, double length, F f) {
  if (f(hi) <= length) return hi;
  for (int k = 0; k < kBisections && hi - lo > 1e-15 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) <= length ? lo : hi) = mid;
  }
  return lo;
}

struct Builder {
  ZonedProfile& out;
  bool overflow = false;

  void phase(double duration, double jerk) {
    if (!(duration > 0.0)) return;
    if (out.phases >= ZonedProfile::kMaxPhases) {
      overflow = true;
      return;
    }
    const auto k = static_cast<std::size_t>(out.phases);
    out.j[k] = jerk;
    out.t[k + 1] = out.t[k] + duration;
    out.p[k + 1] = out.p[k];
    out.v[k + 1] = out.v[k];
    out.a[k + 1] = out.a[k];
    integrate_phase(duration, jerk, out.p[k + 1], out.v[k + 1], out.a[k + 1]);
    ++out.phases;
  }

  void ramp(double u, double w, double A, double J) {
    const double dv = std::abs(w - u), sign = w > u ? 1.0 : -1.0;
    if (dv <= 0.0) return;
    if (dv >= A * A / J) {
      phase(A / J, sign * J);
      phase(dv / A - A / J, 0.0);
      phase(A / J, -sign * J);
    } else {
      const double tj = std::sqrt(dv / J);
      phase(tj, sign * J);
      phase(tj, -sign * J);
    }
    // The ramp ends at w with zero acceleration; integration leaves rounding only.
    const auto k = static_cast<std::size_t>(out.phases);
    out.v[k] = w;
    out.a[k] = 0.0;
  }
};

}  // namespace

double ramp_length(double u, double w, double acceleration, double jerk) noexcept {
  return 0.5 * (u + w) * ramp_time(w - u, acceleration, jerk);
}

Result plan_zoned(const SpeedZones& zones, ZonedProfile& out) noexcept {
  out = {};
  const int n = zones.count;
  if (n < 1 || n > kMaxSpeedZones) return Result::kErrorInvalidInput;
  double start = 0.0;
  for (int k = 0; k < n; ++k) {
    const SpeedZone& z = zones.zone[static_cast<std::size_t>(k)];
    for (double x : {z.end, z.speed, z.acceleration, z.jerk})
      if (!std::isfinite(x)) return Result::kErrorNaN;
    if (!(z.end > start) || !(z.speed > 0) || !(z.acceleration > 0) || !(z.jerk > 0))
      return Result::kErrorNonPositiveLimit;
    start = z.end;
  }

  // Border speeds: u[k] where zone k starts, u[n] = 0 at the end.
  std::array<double, kMaxSpeedZones + 1> u{};
  std::array<double, kMaxSpeedZones> length{};
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    length[i] = zones.zone[i].end - (k > 0 ? zones.zone[i - 1].end : 0.0);
    if (k > 0) u[i] = std::min(zones.zone[i - 1].speed, zones.zone[i].speed);
  }
  for (int k = 0; k < n; ++k) {  // forward: speeding up within the zone
    const auto i = static_cast<std::size_t>(k);
    const SpeedZone& z = zones.zone[i];
    if (u[i + 1] > u[i])
      u[i + 1] = highest_within(u[i], u[i + 1], length[i], [&](double w) {
        return ramp_length(u[i], w, z.acceleration, z.jerk);
      });
  }
  for (int k = n - 1; k >= 0; --k) {  // backward: slowing down within the zone
    const auto i = static_cast<std::size_t>(k);
    const SpeedZone& z = zones.zone[i];
    if (u[i] > u[i + 1])
      u[i] = highest_within(u[i + 1], u[i], length[i], [&](double x) {
        return ramp_length(x, u[i + 1], z.acceleration, z.jerk);
      });
  }

  Builder b{out};
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const SpeedZone& z = zones.zone[i];
    const double A = z.acceleration, J = z.jerk;
    const auto both = [&](double peak) {
      return ramp_length(u[i], peak, A, J) + ramp_length(peak, u[i + 1], A, J);
    };
    const double peak = highest_within(std::max(u[i], u[i + 1]), z.speed, length[i], both);
    b.ramp(u[i], peak, A, J);
    // The rest of the zone at the peak: the cruise, or the bisection's remainder.
    const double cruise = std::max(0.0, length[i] - both(peak));
    if (peak > 0.0) b.phase(cruise / peak, 0.0);
    b.ramp(peak, u[i + 1], A, J);
    // The zone ends where it ends: rounding is not carried into the next.
    const auto e = static_cast<std::size_t>(out.phases);
    if (out.phases > 0 && std::abs(out.p[e] - z.end) < 1e-9 * length[i] + 1e-12)
      out.p[e] = z.end;
    out.top_speed = std::max(out.top_speed, peak);
  }
  if (b.overflow) return Result::kErrorCalculation;
  const auto e = static_cast<std::size_t>(out.phases);
  out.v[e] = out.a[e] = 0.0;
  out.duration = out.t[e];
  return Result::kWorking;
}

void ZonedProfile::state_at(double time, double& pos, double& vel, double& acc,
                            double& jerk) const noexcept {
  const auto end = static_cast<std::size_t>(phases);
  if (!(time > 0.0) || phases == 0) {
    pos = p[0];
    vel = v[0];
    acc = a[0];
    jerk = phases > 0 && time == 0.0 ? j[0] : 0.0;
    return;
  }
  if (time >= t[end]) {
    pos = p[end];
    vel = v[end];
    acc = a[end];
    jerk = 0.0;
    return;
  }
  // The phase holding `time`: the last start at or before it.
  const auto first = t.begin() + 1, last = t.begin() + static_cast<std::ptrdiff_t>(end);
  const auto k = static_cast<std::size_t>(std::upper_bound(first, last, time) - first);
  pos = p[k];
  vel = v[k];
  acc = a[k];
  jerk = j[k];
  integrate_phase(time - t[k], jerk, pos, vel, acc);
}

void ZonedProfile::at_time(double time, JointArray& pos, JointArray& vel, JointArray& acc,
                           JointArray& jerk) const noexcept {
  state_at(time, pos[0], vel[0], acc[0], jerk[0]);
}

ZoneLimits limits_between(const SpeedZones& zones, double from, double to) noexcept {
  ZoneLimits l{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double start = 0.0;
  for (int k = 0; k < zones.count; ++k) {
    const SpeedZone& z = zones.zone[static_cast<std::size_t>(k)];
    if (z.end >= from && start <= to) {
      l.acceleration = std::min(l.acceleration, z.acceleration);
      l.jerk = std::min(l.jerk, z.jerk);
    }
    start = z.end;
  }
  return l;
}

}  // namespace jointd::control::planner
