#include "control/cartesian/segment.hpp"

#include <algorithm>
#include <cmath>

namespace jointd::control::cartesian {
namespace {

constexpr double kMinLength = 1e-6;  // m: shorter is a rotation on the spot
constexpr double kPi = 3.14159265358979323846;

bool finite(const Pose& p) { return p.R.allFinite() && p.p.allFinite(); }

// The slerp part: the rotation from start to end as an axis in the start frame and an angle.
void set_rotation(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1, Segment& out) {
  const Eigen::AngleAxisd aa(R0.transpose() * R1);
  out.rotation_angle = std::abs(aa.angle());
  out.rotation_axis = out.rotation_angle > 1e-12 ? Eigen::Vector3d(aa.axis() * (aa.angle() < 0 ? -1.0 : 1.0))
                                                 : Eigen::Vector3d::UnitZ();
}

}  // namespace

Result make_line(const Pose& start, const Pose& end, Segment& out) {
  if (!finite(start) || !finite(end)) return Result::kInvalidInput;
  out = Segment{};
  out.kind = SegmentKind::kLine;
  out.start = start;
  out.end = end;
  set_rotation(start.R, end.R, out);
  const double d = (end.p - start.p).norm();
  out.rotation_only = d < kMinLength;
  out.length = out.rotation_only ? out.rotation_angle : d;
  return Result::kOk;
}

Result make_arc_via(const Pose& start, const Eigen::Vector3d& via, const Pose& end,
                    Orientation orientation, Segment& out) {
  if (!finite(start) || !finite(end) || !via.allFinite()) return Result::kInvalidInput;
  // The circle through three points: the centre in their plane, equidistant from all three.
  const Eigen::Vector3d a = via - start.p, b = end.p - start.p;
  const Eigen::Vector3d n = a.cross(b);
  const double n2 = n.squaredNorm();
  if (a.norm() < kMinLength || b.norm() < kMinLength || (end.p - via).norm() < kMinLength ||
      n2 < 1e-12 * a.squaredNorm() * b.squaredNorm())
    return Result::kInvalidInput;
  const Eigen::Vector3d c =
      start.p + (a.squaredNorm() * b.cross(n) + b.squaredNorm() * n.cross(a)) / (2.0 * n2);
  out = Segment{};
  out.kind = SegmentKind::kArc;
  out.orientation = orientation;
  out.start = start;
  out.centre = c;
  out.normal = n.normalized();  // start → via → end runs counter-clockwise about it
  out.radius = (start.p - c).norm();
  out.u = (start.p - c) / out.radius;
  out.w = out.normal.cross(out.u);
  const Eigen::Vector3d e = end.p - c;
  double phi = std::atan2(e.dot(out.w), e.dot(out.u));
  if (phi <= 0) phi += 2 * kPi;
  out.angle = phi;
  out.length = out.radius * phi;
  out.end = end;
  out.end.p = c + out.radius * (std::cos(phi) * out.u + std::sin(phi) * out.w);
  if (orientation == Orientation::kFollowPath)
    out.end.R = Eigen::AngleAxisd(phi, out.normal).toRotationMatrix() * start.R;
  set_rotation(start.R, out.end.R, out);
  return Result::kOk;
}

Result make_arc_centre(const Pose& start, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& axis, double angle, const Eigen::Matrix3d& end_R,
                       Orientation orientation, Segment& out) {
  if (!finite(start) || !centre.allFinite() || !axis.allFinite() || !std::isfinite(angle) ||
      !end_R.allFinite() || axis.norm() < 1e-12 || std::abs(angle) < 1e-9)
    return Result::kInvalidInput;
  Eigen::Vector3d n = axis.normalized() * (angle < 0 ? -1.0 : 1.0);
  // The circle's centre: the given point moved along the axis into the start point's plane.
  const Eigen::Vector3d c = centre + n * n.dot(start.p - centre);
  const double r = (start.p - c).norm();
  if (r < kMinLength) return Result::kInvalidInput;
  out = Segment{};
  out.kind = SegmentKind::kArc;
  out.orientation = orientation;
  out.start = start;
  out.centre = c;
  out.normal = n;
  out.radius = r;
  out.u = (start.p - c) / r;
  out.w = n.cross(out.u);
  out.angle = std::abs(angle);
  out.length = r * out.angle;
  out.end.p = c + r * (std::cos(out.angle) * out.u + std::sin(out.angle) * out.w);
  out.end.R = orientation == Orientation::kFollowPath
                  ? Eigen::Matrix3d(Eigen::AngleAxisd(out.angle, n).toRotationMatrix() * start.R)
                  : end_R;
  set_rotation(start.R, out.end.R, out);
  return Result::kOk;
}

void evaluate(const Segment& g, double s, PathPoint& out) {
  const double L = g.length;
  s = std::clamp(s, 0.0, L);
  const double f = L > 0 ? s / L : 0.0;
  out.d1.setZero();
  out.d2.setZero();
  if (g.kind == SegmentKind::kArc && g.orientation == Orientation::kFollowPath) {
    const double phi = g.angle * f;
    out.pose.R = Eigen::AngleAxisd(phi, g.normal).toRotationMatrix() * g.start.R;
    out.d1.tail<3>() = g.normal / g.radius;  // dφ/ds = 1/r
  } else {
    out.pose.R = g.start.R * Eigen::AngleAxisd(g.rotation_angle * f, g.rotation_axis).toRotationMatrix();
    // ω = R(s)·axis·θ/L = R0·axis·θ/L: a slerp turns about one fixed axis in the base frame.
    if (L > 0) out.d1.tail<3>() = g.start.R * g.rotation_axis * (g.rotation_angle / L);
  }
  if (g.kind == SegmentKind::kLine) {
    out.pose.p = g.start.p + (g.end.p - g.start.p) * (g.rotation_only ? 0.0 : f);
    if (!g.rotation_only && L > 0) out.d1.head<3>() = (g.end.p - g.start.p) / L;
    return;
  }
  const double phi = g.angle * f, c = std::cos(phi), sn = std::sin(phi);
  out.pose.p = g.centre + g.radius * (c * g.u + sn * g.w);
  out.d1.head<3>() = -sn * g.u + c * g.w;                   // unit tangent
  out.d2.head<3>() = -(c * g.u + sn * g.w) / g.radius;      // towards the centre, 1/r
}

}  // namespace jointd::control::cartesian
