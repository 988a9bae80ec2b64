// Segments of the tool's path: ends, via points, radius, slerp, and the derivatives against
// finite differences of the pose.
#include "control/cartesian/segment.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jointd::control::cartesian {
namespace {

Pose pose(double x, double y, double z, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Pose p;
  p.p = {x, y, z};
  p.R = R;
  return p;
}

Eigen::Matrix3d rot(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// d1, d2 against central differences of the pose (position, and the rotation's angular rate).
void expect_derivatives(const Segment& g) {
  PathPoint a, b, c;
  const double h = 1e-5;
  for (double f : {0.1, 0.37, 0.5, 0.82}) {
    const double s = f * g.length;
    evaluate(g, s - h, a);
    evaluate(g, s, b);
    evaluate(g, s + h, c);
    const Eigen::Vector3d dp = (c.pose.p - a.pose.p) / (2 * h);
    const Eigen::Vector3d ddp = (c.pose.p - 2 * b.pose.p + a.pose.p) / (h * h);
    EXPECT_LT((dp - b.d1.head<3>()).norm(), 1e-6) << "s = " << s;
    EXPECT_LT((ddp - b.d2.head<3>()).norm(), 1e-3) << "s = " << s;
    // ω/ṡ: the rotation from a to c about the base frame's axes, per 2h.
    const Eigen::AngleAxisd w(c.pose.R * a.pose.R.transpose());
    EXPECT_LT((w.axis() * w.angle() / (2 * h) - b.d1.tail<3>()).norm(), 1e-5) << "s = " << s;
  }
}

TEST(Segment, LineRunsFromStartToEndWithSlerp) {
  Segment g;
  const Pose a = pose(0.4, 0.1, 0.2), b = pose(0.5, -0.2, 0.6, rot(0.8, {1, 2, 3}));
  ASSERT_EQ(make_line(a, b, g), Result::kOk);
  EXPECT_NEAR(g.length, (b.p - a.p).norm(), 1e-15);
  EXPECT_NEAR(g.rotation_angle, 0.8, 1e-12);
  PathPoint p;
  evaluate(g, 0, p);
  EXPECT_LT((p.pose.p - a.p).norm(), 1e-15);
  evaluate(g, g.length, p);
  EXPECT_LT((p.pose.p - b.p).norm(), 1e-12);
  EXPECT_LT((p.pose.R - b.R).norm(), 1e-12);
  evaluate(g, g.length / 2, p);  // halfway: half the rotation
  EXPECT_NEAR(Eigen::AngleAxisd(a.R.transpose() * p.pose.R).angle(), 0.4, 1e-12);
  expect_derivatives(g);
}

TEST(Segment, RotationOnTheSpotIsParameterisedByItsAngle) {
  Segment g;
  ASSERT_EQ(make_line(pose(0.4, 0, 0.3), pose(0.4, 0, 0.3, rot(1.2, {0, 0, 1})), g), Result::kOk);
  EXPECT_TRUE(g.rotation_only);
  EXPECT_NEAR(g.length, 1.2, 1e-12);
  PathPoint p;
  evaluate(g, 0.6, p);
  EXPECT_NEAR(p.d1.tail<3>().norm(), 1.0, 1e-12);  // rad per rad
  EXPECT_EQ(p.d1.head<3>().norm(), 0.0);
}

TEST(Segment, ArcThroughAViaPoint) {
  // The book's semicircle: centre (1.05, 0, 0.6), radius 0.3, from (0.75, 0, 0.6) to
  // (1.35, 0, 0.6) through (1.05, 0.3, 0.6).
  Segment g;
  ASSERT_EQ(make_arc_via(pose(0.75, 0, 0.6), {1.05, 0.3, 0.6}, pose(1.35, 0, 0.6),
                         Orientation::kInterpolated, g),
            Result::kOk);
  EXPECT_LT((g.centre - Eigen::Vector3d(1.05, 0, 0.6)).norm(), 1e-12);
  EXPECT_NEAR(g.radius, 0.3, 1e-12);
  EXPECT_NEAR(g.length, 0.3 * M_PI, 1e-12);
  PathPoint p;
  evaluate(g, g.length / 2, p);
  EXPECT_LT((p.pose.p - Eigen::Vector3d(1.05, 0.3, 0.6)).norm(), 1e-12);  // passes the via
  for (double f = 0; f <= 1.0; f += 0.125) {
    evaluate(g, f * g.length, p);
    EXPECT_NEAR((p.pose.p - g.centre).norm(), 0.3, 1e-12);
    EXPECT_NEAR(p.pose.p.z(), 0.6, 1e-12);
  }
  expect_derivatives(g);
}

TEST(Segment, ArcAboutACentreByAnAngleTurningWithThePath) {
  Segment g;
  const Pose a = pose(0.6, 0.0, 0.2, rot(0.3, {0, 1, 0}));
  ASSERT_EQ(
      make_arc_centre(a, {0.4, 0.0, 0.5}, {0, 0, 1}, -M_PI / 2, a.R, Orientation::kFollowPath, g),
      Result::kOk);
  EXPECT_NEAR(g.radius, 0.2, 1e-12);  // the centre moved along the axis into the start's plane
  PathPoint p;
  evaluate(g, g.length, p);
  EXPECT_LT((p.pose.p - Eigen::Vector3d(0.4, -0.2, 0.2)).norm(), 1e-12);  // clockwise about z
  EXPECT_LT((p.pose.R - rot(-M_PI / 2, {0, 0, 1}) * a.R).norm(), 1e-12);
  expect_derivatives(g);
}

TEST(Segment, DegenerateArcsAreRefused) {
  Segment g;
  EXPECT_EQ(make_arc_via(pose(0, 0, 0), {0.1, 0.1, 0.1}, pose(0.2, 0.2, 0.2),
                         Orientation::kInterpolated, g),
            Result::kInvalidInput);  // three points on a line
  EXPECT_EQ(
      make_arc_via(pose(0, 0, 0), {0, 0, 0}, pose(0.2, 0.1, 0), Orientation::kInterpolated, g),
      Result::kInvalidInput);
  EXPECT_EQ(make_arc_centre(pose(0, 0, 0.3), {0, 0, 0}, {0, 0, 1}, 1.0, Eigen::Matrix3d::Identity(),
                            Orientation::kInterpolated, g),
            Result::kInvalidInput);  // the start on the axis
  EXPECT_EQ(make_arc_centre(pose(0.3, 0, 0), {0, 0, 0}, {0, 0, 1}, 0.0, Eigen::Matrix3d::Identity(),
                            Orientation::kInterpolated, g),
            Result::kInvalidInput);
  EXPECT_EQ(make_line(pose(NAN, 0, 0), pose(0, 0, 0), g), Result::kInvalidInput);
}

}  // namespace
}  // namespace jointd::control::cartesian
