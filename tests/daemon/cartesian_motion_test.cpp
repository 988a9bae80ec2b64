// A Cartesian command's segment: rpy as in ROS / URDF, the start orientation kept without rpy,
// the arc's two forms; and CartesianMotion planning from the joints and following to the end.
#include "daemon/cartesian_motion.hpp"

#include <gtest/gtest.h>

#include "config/robot_loader.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

namespace cart = control::cartesian;

kin::Model puma() {
  return config::load_robot_model(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml");
}

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double a) {
  return Eigen::AngleAxisd(a, axis).toRotationMatrix();
}

TEST(CartesianMotion, RpyIsRollAboutXThenPitchThenYawInTheBaseFrame) {
  const kin::Model m = puma();
  Command c;
  c.kind = CommandKind::kMoveLinear;
  c.cartesian.xyz = {0.4, 0.1, 0.2};
  c.cartesian.rpy = {0.3, -0.2, 1.1};
  c.cartesian.has_rpy = true;
  Pose start;
  start.p = {0.5, 0.0, 0.0};
  cart::Segment g;
  ASSERT_EQ(cartesian_segment(m, c, start, g), cart::Result::kOk);
  const Eigen::Matrix3d R = rot(Eigen::Vector3d::UnitZ(), 1.1) * rot(Eigen::Vector3d::UnitY(), -0.2) *
                            rot(Eigen::Vector3d::UnitX(), 0.3);
  EXPECT_LT((g.end.R - R).norm(), 1e-12);
  EXPECT_LT((g.end.p - Eigen::Vector3d(0.4, 0.1, 0.2)).norm(), 1e-15);
  c.cartesian.has_rpy = false;  // kept
  start.R = R.transpose();
  ASSERT_EQ(cartesian_segment(m, c, start, g), cart::Result::kOk);
  EXPECT_LT((g.end.R - start.R).norm(), 1e-15);
  EXPECT_EQ(g.rotation_angle, 0.0);
}

// --frame tool: the numbers are in the tool's frame where the move starts.
TEST(CartesianMotion, ToolFrameTargetsAreTakenFromTheStartPose) {
  const kin::Model m = puma();
  Pose start;
  start.p = {0.5, 0.1, 0.2};
  start.R = rot(Eigen::Vector3d(1, 2, 3).normalized(), 0.7);
  Command c;
  c.kind = CommandKind::kMoveLinear;
  c.cartesian.frame = CartesianFrame::kTool;
  c.cartesian.xyz = {0, 0, 0.05};  // 5 cm along the tool's own z
  c.cartesian.rpy = {0, 0, 0.4};
  c.cartesian.has_rpy = true;
  cart::Segment g;
  ASSERT_EQ(cartesian_segment(m, c, start, g), cart::Result::kOk);
  EXPECT_LT((g.end.p - (start.p + 0.05 * start.R.col(2))).norm(), 1e-15);
  EXPECT_LT((g.end.R - start.R * rot(Eigen::Vector3d::UnitZ(), 0.4)).norm(), 1e-12);
  c.kind = CommandKind::kMoveCircular;  // about the tool's x through a centre 0.1 m along its y
  c.cartesian.has_rpy = false;
  c.cartesian.has_centre = true;
  c.cartesian.centre = {0, 0.1, 0};
  c.cartesian.axis = {1, 0, 0};
  c.cartesian.angle = M_PI / 2;
  ASSERT_EQ(cartesian_segment(m, c, start, g), cart::Result::kOk);
  EXPECT_LT((g.centre - (start.p + 0.1 * start.R.col(1))).norm(), 1e-12);
  EXPECT_LT((g.normal - start.R.col(0)).norm(), 1e-12);
}

TEST(CartesianMotion, ArcsThroughAViaPointOrAboutACentre) {
  const kin::Model m = puma();
  Pose start;
  start.p = {0.5, 0.0, 0.1};
  Command c;
  c.kind = CommandKind::kMoveCircular;
  c.cartesian.has_via = true;
  c.cartesian.via = {0.4, 0.1, 0.1};
  c.cartesian.xyz = {0.3, 0.0, 0.1};
  cart::Segment g;
  ASSERT_EQ(cartesian_segment(m, c, start, g), cart::Result::kOk);
  EXPECT_NEAR(g.radius, 0.1, 1e-12);
  EXPECT_NEAR(g.angle, M_PI, 1e-12);
  c.cartesian.has_via = false;
  c.cartesian.has_centre = true;
  c.cartesian.centre = {0.4, 0.0, 0.0};
  c.cartesian.angle = M_PI / 2;
  ASSERT_EQ(cartesian_segment(m, c, start, g), cart::Result::kOk);
  EXPECT_LT((g.end.p - Eigen::Vector3d(0.4, 0.1, 0.1)).norm(), 1e-12);
  c.cartesian.via = c.cartesian.xyz;  // via = end: no circle
  c.cartesian.has_via = true;
  c.cartesian.has_centre = false;
  EXPECT_EQ(cartesian_segment(m, c, start, g), cart::Result::kInvalidInput);
}

TEST(CartesianMotion, PlansFromTheJointsAndFollowsToTheEnd) {
  const kin::Model m = puma();
  CartesianMotion motion(m);
  VectorJ q(6);
  q << 0.2, -0.5, 0.6, 0.1, 0.7, 0.2;
  kin::Data d(m);
  const Pose a = kin::tool_pose(m, d, q);
  Command c;
  c.kind = CommandKind::kMoveLinear;
  c.cartesian.xyz = {a.p.x() + 0.1, a.p.y(), a.p.z() - 0.05};
  ASSERT_TRUE(motion.start(c, q, 1.0).ok());
  EXPECT_TRUE(motion.active());
  cart::FollowOutput o;
  cart::FollowResult r = cart::FollowResult::kMoving;
  int cycles = 0;
  for (; cycles < 5000 && r == cart::FollowResult::kMoving; ++cycles) r = motion.step(0.004, o);
  EXPECT_EQ(r, cart::FollowResult::kFinished);
  const Pose b = kin::tool_pose(m, d, o.q);
  EXPECT_LT((b.p - Eigen::Vector3d(c.cartesian.xyz[0], c.cartesian.xyz[1], c.cartesian.xyz[2])).norm(),
            1e-9);
  EXPECT_LT((b.R - a.R).norm(), 1e-9);
}

}  // namespace
}  // namespace jointd::daemon
