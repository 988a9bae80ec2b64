// A segment of the tool's path in the base frame: a straight line or a circular arc of the tool
// point, the orientation interpolated by slerp (or, on an arc, turned with the arc). The path
// parameter s runs over [0, length]: the tool point's arc length in metres, or — for a rotation
// on the spot — the rotation angle in radians.
#pragma once

#include <cstdint>

#include "control/cartesian/result.hpp"
#include "kinematics/types.hpp"

namespace jointd::control::cartesian {

enum class SegmentKind : std::uint8_t { kLine, kArc };

enum class Orientation : std::uint8_t {
  kInterpolated,  // slerp from the start to the end orientation
  kFollowPath,    // arc only: the orientation turns with the arc (a torch keeps its angle to it)
};

struct Segment {
  SegmentKind kind = SegmentKind::kLine;
  Orientation orientation = Orientation::kInterpolated;
  Pose start, end;
  double length = 0.0;         // range of s
  bool rotation_only = false;  // the point stands still: s is the rotation angle (rad)
  // Slerp: R(s) = R0 · Rot(rotation_axis, rotation_angle · s / length), axis in the start frame.
  Eigen::Vector3d rotation_axis = Eigen::Vector3d::UnitZ();
  double rotation_angle = 0.0;  // ≥ 0
  // Arc: p(φ) = centre + radius (cos φ u + sin φ w), φ = angle · s / length, w = normal × u.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), w = Eigen::Vector3d::UnitY();
  double radius = 0.0;
  double angle = 0.0;  // > 0 about normal
};

// The path at s: the pose and its first two derivatives with respect to s, each as
// [point (3); rotation (3)] — the rotation's as the angular rate ω/ṡ and its derivative.
struct PathPoint {
  Pose pose;
  Vector6 d1 = Vector6::Zero();
  Vector6 d2 = Vector6::Zero();
};

// A straight line from start to end (the orientation by slerp). kInvalidInput: non-finite input.
Result make_line(const Pose& start, const Pose& end, Segment& out);
// An arc from start through the via point to the end point (the end orientation by slerp, or
// turned with the arc). kInvalidInput: the three points on one line or two of them the same.
Result make_arc_via(const Pose& start, const Eigen::Vector3d& via, const Pose& end,
                    Orientation orientation, Segment& out);
// An arc from start about centre by angle (rad, right-handed about axis); the end orientation
// end_R by slerp, or (kFollowPath) the start's turned with the arc. kInvalidInput: the start on
// the axis, a zero angle or axis.
Result make_arc_centre(const Pose& start, const Eigen::Vector3d& centre,
                       const Eigen::Vector3d& axis, double angle, const Eigen::Matrix3d& end_R,
                       Orientation orientation, Segment& out);

// Allocation-free; s is clamped into [0, length].
void evaluate(const Segment& segment, double s, PathPoint& out);

}  // namespace jointd::control::cartesian
