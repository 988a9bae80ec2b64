#include "control/cartesian/blend.hpp"

#include <algorithm>

namespace jointd::control::cartesian {

void path_motion(const Segment& segment, double s, double sd, double sdd, PathPoint& scratch,
                 PathMotion& out) {
  evaluate(segment, s, scratch);
  out.pose = scratch.pose;
  out.xd = scratch.d1 * sd;
  out.xdd = scratch.d2 * (sd * sd) + scratch.d1 * sdd;
}

void compose(const PathMotion& a, const PathMotion& b, const Pose& b0, PathMotion& out) {
  const Eigen::Matrix3d dR = b.pose.R * b0.R.transpose();
  out.pose.p = a.pose.p + (b.pose.p - b0.p);
  out.pose.R = dR * a.pose.R;
  out.xd.head<3>() = a.xd.head<3>() + b.xd.head<3>();
  out.xdd.head<3>() = a.xdd.head<3>() + b.xdd.head<3>();
  const Eigen::Vector3d wa = dR * a.xd.tail<3>();
  out.xd.tail<3>() = b.xd.tail<3>() + wa;
  out.xdd.tail<3>() = b.xdd.tail<3>() + dR * a.xdd.tail<3>() + b.xd.tail<3>().cross(wa);
}

double time_to_go(const PlannedPath& a, double radius) {
  const double target = a.segment.length - radius;
  if (target <= 0.0) return 0.0;
  // s(t) rises monotonically from rest to rest: bisection on the profile.
  double lo = 0.0, hi = a.duration;
  planner::JointArray p{}, v{}, acc{}, j{};
  for (int k = 0; k < 60 && hi - lo > 1e-9; ++k) {
    const double mid = 0.5 * (lo + hi);
    a.timing.at_time(mid, p, v, acc, j);
    (p[0] < target ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace jointd::control::cartesian
