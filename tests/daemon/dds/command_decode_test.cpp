// daemon/dds/command_decode: a command off the wire becomes the controller's command, or a
// refusal with a reason (every malformed one refused, never handed to the controller).
#include "daemon/dds/command_decode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "protocol/dds/convert.hpp"
#include "tests/protocol/test_values.hpp"

namespace jointd::dds {
namespace {

using protocol::AckCode;
using protocol::CommandKind;
using test::three_joint_info;

TEST(CommandDecode, MoveRoundTripsThroughTheWire) {
  const protocol::ControllerInfo info = three_joint_info();
  protocol::Command c;
  c.id = 42;
  c.kind = CommandKind::kMoveJoints;
  c.dofs = 3;
  c.positions = {0.1, -0.2, 0.3};
  c.speed_scale = 0.5;
  c.synchronization = protocol::SyncMode::kPhase;
  c.waypoint_count = 2;
  c.waypoints[0] = {0.5, 0.5, 0.5};
  c.waypoints[1] = {-0.5, 0, 1};
  const DecodedCommand d = from_msg(to_msg(c), info);
  ASSERT_TRUE(d.command) << d.reason;
  EXPECT_EQ(d.command->id, 42u);
  EXPECT_EQ(d.command->kind, CommandKind::kMoveJoints);
  EXPECT_EQ(d.command->dofs, 3);
  EXPECT_EQ(d.command->positions, c.positions);
  EXPECT_FALSE(d.command->has_velocities);
  EXPECT_EQ(d.command->speed_scale, 0.5);
  EXPECT_EQ(d.command->synchronization, protocol::SyncMode::kPhase);
  ASSERT_EQ(d.command->waypoint_count, 2);
  EXPECT_EQ(d.command->waypoints[1], c.waypoints[1]);
}

jointd_msgs::Command wire(CommandKind k, std::vector<double> q = {}, std::vector<double> v = {}) {
  jointd_msgs::Command m;
  m.id(9);
  m.kind(static_cast<std::uint8_t>(k));
  m.positions(std::move(q));
  m.velocities(std::move(v));
  m.speed_scale(1.0);
  return m;
}

void expect_refused(const jointd_msgs::Command& m, const std::string& reason_part,
                    AckCode code = AckCode::kBadShape) {
  const DecodedCommand d = from_msg(m, three_joint_info());
  ASSERT_FALSE(d.command) << "accepted, expected: " << reason_part;
  EXPECT_EQ(d.refusal.id, m.id());
  EXPECT_EQ(d.refusal.code, code);
  EXPECT_NE(d.reason.find(reason_part), std::string::npos) << d.reason;
}

TEST(CommandDecode, MalformedCommandsAreRefusedWithAReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  jointd_msgs::Command unknown = wire(CommandKind::kStop);
  unknown.kind(17);
  expect_refused(unknown, "unknown command kind 17");
  expect_refused(wire(CommandKind::kMoveJoints, {0.1, 0.2}),
                 "expected 3 values (one per joint), got 2");
  expect_refused(wire(CommandKind::kMoveJoints, {0, 0, 0, 0, 0, 0, 0, 0, 0, 0}), "got 10");
  expect_refused(wire(CommandKind::kMoveJoints, {0, 0, 0}, {1}), "velocities (or none)");
  expect_refused(wire(CommandKind::kMoveJoints, {0, nan, 0}),
                 "joint 2 (shoulder): target position nan is not a finite number");
  expect_refused(wire(CommandKind::kMoveJoints, {0, 0, 3.0}), "joint 3 (elbow): target position 3",
                 AckCode::kOutsideLimits);
  expect_refused(wire(CommandKind::kJog, {}, {0.1, 0.1}), "jog velocities: expected 3");
  expect_refused(wire(CommandKind::kJog, {1, 2, 3}, {0.1, 0.1, 0.1}), "jog takes velocities only");
  expect_refused(wire(CommandKind::kJog, {}, {0.1, INFINITY, 0.1}), "velocity inf is not a finite");
  expect_refused(wire(CommandKind::kEnable, {1, 2, 3}), "enable takes no joint values");

  jointd_msgs::Command sync = wire(CommandKind::kMoveJoints, {0, 0, 0});
  sync.synchronization(5);
  expect_refused(sync, "unknown synchronization 5");
  jointd_msgs::Command scale = wire(CommandKind::kMoveJoints, {0, 0, 0});
  scale.speed_scale(nan);
  expect_refused(scale, "speed_scale nan outside (0, 1]");
  jointd_msgs::Command wp = wire(CommandKind::kMoveJoints, {0, 0, 0});
  jointd_msgs::Waypoint short_wp;
  short_wp.positions({1, 2});
  wp.waypoints().push_back(short_wp);
  expect_refused(wp, "waypoint 1: expected 3 values");
  jointd_msgs::Command many = wire(CommandKind::kMoveJoints, {0, 0, 0});
  many.waypoints().resize(protocol::kMaxWaypoints + 1);
  expect_refused(many, "17 waypoints: at most 16");
}

TEST(CommandDecode, CartesianJogRoundTripsAndABadFrameOrTwistIsRefused) {
  const protocol::ControllerInfo info = three_joint_info();
  protocol::Command c;
  c.id = 12;
  c.kind = CommandKind::kJogCartesian;
  c.speed_scale = 0.5;
  c.cartesian.twist = {0.1, -0.2, 0.03, 0.0, 0.4, -0.5};
  c.cartesian.frame = protocol::CartesianFrame::kTool;
  const DecodedCommand d = from_msg(to_msg(c), info);
  ASSERT_TRUE(d.command) << d.reason;
  EXPECT_EQ(d.command->kind, CommandKind::kJogCartesian);
  EXPECT_EQ(d.command->cartesian, c.cartesian);
  EXPECT_EQ(d.command->speed_scale, 0.5);
  jointd_msgs::Command frame = to_msg(c);
  frame.cartesian().frame(2);
  expect_refused(frame, "unknown Cartesian frame 2 (known: 0 base, 1 tool)");
  jointd_msgs::Command twist = to_msg(c);
  twist.cartesian().twist()[4] = std::numeric_limits<double>::infinity();
  expect_refused(twist, "Cartesian target: twist has a value that is not a finite number (inf)");
  jointd_msgs::Command joints = to_msg(c);
  joints.velocities({1, 2, 3});
  expect_refused(joints, "jog_cartesian takes no joint values");
}

TEST(CommandDecode, PlainCommandsNeedNoJoints) {
  for (CommandKind k : {CommandKind::kEnable, CommandKind::kDisable, CommandKind::kStop,
                        CommandKind::kQuickStop, CommandKind::kResetFault}) {
    const DecodedCommand d = from_msg(wire(k), three_joint_info());
    ASSERT_TRUE(d.command) << protocol::to_string(k) << ": " << d.reason;
    EXPECT_EQ(d.command->kind, k);
  }
}

}  // namespace
}  // namespace jointd::dds
