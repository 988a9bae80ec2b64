#include "control/planner/trajectory.hpp"

#include <cmath>

namespace jointd::control::planner {

void Trajectory::at_time(double t, JointArray& pos, JointArray& vel, JointArray& acc,
                         JointArray& jerk) const {
  for (int i = 0; i < dofs; ++i) {
    const Profile& p = profiles[i];
    if (t > p.duration) {
      double pp = p.p[Profile::kPhases], vv = p.v[Profile::kPhases], aa = p.a[Profile::kPhases];
      integrate_phase(t - p.duration, 0.0, pp, vv, aa);
      pos[i] = pp;
      vel[i] = vv;
      acc[i] = aa;
      jerk[i] = 0.0;
    } else {
      p.state_at(t, pos[i], vel[i], acc[i], jerk[i]);
    }
  }
}

PositionExtrema Trajectory::position_extrema(int joint) const {
  return profile_position_extrema(profiles[joint], duration);
}

PositionExtrema profile_position_extrema(const Profile& p, double duration) {
  PositionExtrema e{p.p[0], 0.0, p.p[0], 0.0};
  auto consider = [&](double x, double t) {
    if (x < e.min) {
      e.min = x;
      e.time_of_min = t;
    }
    if (x > e.max) {
      e.max = x;
      e.time_of_max = t;
    }
  };
  double start = 0.0;
  for (int k = 0; k < Profile::kPhases; ++k) {
    const double T = p.t[k];
    if (T <= 0.0) continue;
    const double v = p.v[k], a = p.a[k], j = p.j[k];
    // v + a t + j t^2 / 2 = 0 inside the phase: a position extremum.
    double roots[2];
    int n = 0;
    if (j != 0.0) {
      const double disc = a * a - 2.0 * j * v;
      if (disc >= 0.0) {
        const double sq = std::sqrt(disc);
        roots[n++] = (-a - sq) / j;
        roots[n++] = (-a + sq) / j;
      }
    } else if (a != 0.0) {
      roots[n++] = -v / a;
    }
    for (int r = 0; r < n; ++r) {
      const double tr = roots[r];
      if (tr > 0.0 && tr < T) {
        double pp = p.p[k], vv = v, aa = a;
        integrate_phase(tr, j, pp, vv, aa);
        consider(pp, start + tr);
      }
    }
    start += T;
    consider(p.p[k + 1], start);
  }
  // A joint that finishes early keeps moving (zero jerk) until the common end.
  if (duration > p.duration) {
    const double v = p.v[Profile::kPhases], a = p.a[Profile::kPhases];
    const double rest = duration - p.duration;
    if (a != 0.0) {
      const double tr = -v / a;
      if (tr > 0.0 && tr < rest) {
        double pp = p.p[Profile::kPhases], vv = v, aa = a;
        integrate_phase(tr, 0.0, pp, vv, aa);
        consider(pp, p.duration + tr);
      }
    }
    double pp = p.p[Profile::kPhases], vv = v, aa = a;
    integrate_phase(rest, 0.0, pp, vv, aa);
    consider(pp, duration);
  }
  return e;
}

}  // namespace jointd::control::planner
