#include "control/planner/profile.hpp"

#include <cmath>

namespace jointd::control::planner {

const char* to_string(ReachedLimits limits) {
  switch (limits) {
    case ReachedLimits::kAcc0Acc1Vel:
      return "ACC0_ACC1_VEL";
    case ReachedLimits::kAcc1Vel:
      return "ACC1_VEL";
    case ReachedLimits::kAcc0Vel:
      return "ACC0_VEL";
    case ReachedLimits::kVel:
      return "VEL";
    case ReachedLimits::kAcc0Acc1:
      return "ACC0_ACC1";
    case ReachedLimits::kAcc1:
      return "ACC1";
    case ReachedLimits::kAcc0:
      return "ACC0";
    case ReachedLimits::kNone:
      return "NONE";
    case ReachedLimits::kFixedDuration:
      return "FIXED_DURATION";
  }
  return "?";
}

void Profile::finalize(double p0, double v0, double a0) {
  p[0] = p0;
  v[0] = v0;
  a[0] = a0;
  double sum = 0.0;
  double pp = p0, vv = v0, aa = a0;
  for (int k = 0; k < kPhases; ++k) {
    // An empty phase leaves the state exactly as it is (what integrating zero time gives).
    if (t[k] != 0.0) {
      const double a_start = aa;
      integrate_phase(t[k], j[k], pp, vv, aa);
      // A ramp meant to end at zero acceleration leaves a rounding residue that a long cruise
      // would integrate into velocity drift; snap it.
      if (std::fabs(aa) <= 1e-13 * (std::fabs(a_start) + std::fabs(j[k]) * t[k])) aa = 0.0;
    }
    p[k + 1] = pp;
    v[k + 1] = vv;
    a[k + 1] = aa;
    sum += t[k];
  }
  duration = sum;
}

double Profile::main_duration() const {
  double s = 0.0;
  for (int k = kBrakePhases; k < kPhases; ++k) s += t[k];
  return s;
}

void Profile::state_at(double time, double& pos, double& vel, double& acc, double& jerk) const {
  if (time <= 0.0) {
    pos = p[0];
    vel = v[0];
    acc = a[0];
    jerk = 0.0;
    for (int k = 0; k < kPhases; ++k)
      if (t[k] > 0.0) {
        jerk = j[k];
        break;
      }
    return;
  }
  double start = 0.0;
  for (int k = 0; k < kPhases; ++k) {
    if (t[k] <= 0.0) continue;
    if (time < start + t[k]) {
      const double dt = time - start;
      pos = p[k];
      vel = v[k];
      acc = a[k];
      integrate_phase(dt, j[k], pos, vel, acc);
      jerk = j[k];
      return;
    }
    start += t[k];
  }
  pos = p[kPhases];
  vel = v[kPhases];
  acc = a[kPhases];
  jerk = 0.0;
}

namespace {
constexpr double kLimitTolerance = 1e-12;
}

bool profile_within_limits(const Profile& profile, const JointLimits& lim) {
  // A long brake from far outside the limits carries its rounding into the main profile.
  const double brake_v = std::fabs(profile.v[0]) + std::fabs(profile.v[1]);
  const double brake_a = std::fabs(profile.a[0]) + std::fabs(profile.a[1]);
  const double vtol =
      kLimitTolerance * (1.0 + lim.max_velocity - lim.min_velocity) + 1e-13 * brake_v;
  const double atol =
      kLimitTolerance * (1.0 + lim.max_acceleration - lim.min_acceleration) + 1e-13 * brake_a;
  const double v_max = lim.max_velocity + vtol, v_min = lim.min_velocity - vtol;
  const double a_max = lim.max_acceleration + atol, a_min = lim.min_acceleration - atol;
  auto state_inside = [&](int k) {
    const double a = profile.a[k], v = profile.v[k];
    return !(a > a_max || a < a_min || v > v_max || v < v_min);
  };
  // The brake phases may start outside the limits: only their times are checked, and the
  // brake's own end.
  for (int k = 0; k < Profile::kBrakePhases; ++k)
    if (!(profile.t[k] >= 0.0)) return false;
  if (!state_inside(Profile::kBrakePhases)) return false;
  // An empty phase leaves the state exactly as it is (finalize), so only the ends of non-empty
  // phases need checking.
  for (int k = Profile::kBrakePhases; k < Profile::kPhases; ++k) {
    const double t = profile.t[k], j = profile.j[k], a = profile.a[k];
    if (!(t >= 0.0)) return false;
    if (t == 0.0) continue;
    if (!state_inside(k + 1)) return false;
    // Velocity extremum where the acceleration crosses zero inside the phase: a and j of
    // opposite signs and |a| < |j| t (tested before dividing).
    if (!((a > 0.0 && j < 0.0) || (a < 0.0 && j > 0.0)) || !(std::fabs(a) < std::fabs(j) * t))
      continue;
    const double tz = -a / j;
    if (tz > 0.0 && tz < t) {
      const double vz = profile.v[k] + a * tz + 0.5 * j * tz * tz;
      if (vz > v_max || vz < v_min) return false;
    }
  }
  return true;
}

bool profile_reaches(const Profile& profile, double pf, double vf, double af) {
  // Rounding grows with the magnitudes integrated along the way.
  double sp = std::fabs(pf) + std::fabs(profile.p[0]), sv = std::fabs(vf), sa = std::fabs(af);
  const int e = Profile::kPhases;
  auto within = [&] {
    return std::fabs(profile.p[e] - pf) <= reach_position_tolerance(sp) &&
           std::fabs(profile.v[e] - vf) <= 1e-10 + 1e-13 * sv &&
           std::fabs(profile.a[e] - af) <= 1e-10 + 1e-13 * sa;
  };
  // The sums below only grow (non-negative terms, rounded sums never fall), and so do the
  // tolerances: an end state within them before the sums is within them after. Almost every
  // profile ends here, its error at the rounding level.
  if (within()) return true;
  for (int k = 0; k < Profile::kPhases; ++k) {
    sp += std::fabs(profile.v[k]) * profile.t[k];
    sv += std::fabs(profile.a[k]) * profile.t[k];
    sa += std::fabs(profile.j[k]) * profile.t[k];
  }
  return within();
}

}  // namespace jointd::control::planner
