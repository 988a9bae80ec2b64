// protocol/dds/convert: status and joint states out, commands in (and every malformed command
// refused with a reason, never handed to the controller).
#include "protocol/dds/convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "daemon/dds/command_decode.hpp"
#include "tests/daemon/dds/fake_port.hpp"

namespace jointd::dds {
namespace {

using daemon::AckCode;
using daemon::CommandKind;
using test::numbered_status;
using test::three_joint_info;

TEST(DdsConvert, StatusCarriesEveryJointMotorAndLoopField) {
  const daemon::ControllerInfo info = three_joint_info();
  daemon::Status s = numbered_status(7);
  s.fault = daemon::FaultKind::kFollowingError;
  s.fault_joint = 1;
  s.fault_value = 0.25;
  s.motors[2].comm_fault = true;
  s.motors[2].error_code = 0x8130;
  jointd_msgs::Status m;
  to_msg(s, info, m);
  EXPECT_EQ(m.sequence_number(), 7u);
  EXPECT_EQ(m.stamp_ns(), s.stamp_ns);
  EXPECT_EQ(m.state(), static_cast<std::uint8_t>(daemon::ControllerState::kActive));
  EXPECT_EQ(m.fault(), static_cast<std::uint8_t>(daemon::FaultKind::kFollowingError));
  EXPECT_EQ(m.fault_joint(), 1);
  ASSERT_EQ(m.joints().size(), 3u);
  ASSERT_EQ(m.motors().size(), 3u);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(m.joints()[j].position(), s.joints[j].position);
    EXPECT_DOUBLE_EQ(m.joints()[j].velocity(), s.joints[j].velocity);
    EXPECT_DOUBLE_EQ(m.joints()[j].effort(), s.joints[j].effort);
    EXPECT_DOUBLE_EQ(m.joints()[j].following_error(), s.joints[j].following_error);
    EXPECT_DOUBLE_EQ(m.motors()[j].position(), s.motors[j].position);
    EXPECT_EQ(m.motors()[j].statusword(), 0x0237);
  }
  EXPECT_TRUE(m.motors()[2].comm_fault());
  EXPECT_EQ(m.motors()[2].error_code(), 0x8130);
  EXPECT_EQ(m.loop().max_latency_ns(), 12345);
  // Reused with fewer joints: the sequences shrink.
  to_msg(numbered_status(8, 2), info, m);
  EXPECT_EQ(m.joints().size(), 2u);
}

TEST(DdsConvert, JointStateHasNamesAndWallClockStamp) {
  const daemon::ControllerInfo info = three_joint_info();
  daemon::Status s = numbered_status(3);
  s.stamp_ns = 5'250'000'000;
  sensor_msgs::msg::dds_::JointState_ m;
  to_joint_state(s, info, 1'700'000'000'000'000'000LL, m);
  EXPECT_EQ(m.name(), info.joint_names);
  EXPECT_EQ(m.header().stamp().sec(), 1'700'000'005);
  EXPECT_EQ(m.header().stamp().nanosec(), 250'000'000u);
  ASSERT_EQ(m.position().size(), 3u);
  EXPECT_DOUBLE_EQ(m.position()[2], s.joints[2].position);
  EXPECT_DOUBLE_EQ(m.velocity()[1], s.joints[1].velocity);
  EXPECT_DOUBLE_EQ(m.effort()[2], s.joints[2].effort);
}

TEST(DdsConvert, EventCarriesTheGivenText) {
  daemon::Event e;
  e.kind = daemon::EventKind::kStateChanged;
  e.from = daemon::ControllerState::kInactive;
  e.to = daemon::ControllerState::kEnabling;
  const jointd_msgs::Event m = to_msg(e, "the text");
  EXPECT_EQ(m.text(), "the text");
  const daemon::Event back = from_msg(m);
  EXPECT_EQ(back.to, daemon::ControllerState::kEnabling);
}

TEST(DdsConvert, MoveRoundTripsThroughTheWire) {
  const daemon::ControllerInfo info = three_joint_info();
  daemon::Command c;
  c.id = 42;
  c.kind = CommandKind::kMoveJoints;
  c.dofs = 3;
  c.positions = {0.1, -0.2, 0.3};
  c.speed_scale = 0.5;
  c.synchronization = daemon::SyncMode::kPhase;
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
  EXPECT_EQ(d.command->synchronization, daemon::SyncMode::kPhase);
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

TEST(DdsConvert, MalformedCommandsAreRefusedWithAReason) {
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
  many.waypoints().resize(daemon::kMaxWaypoints + 1);
  expect_refused(many, "17 waypoints: at most 16");
}

TEST(DdsConvert, CartesianJogRoundTripsAndABadFrameOrTwistIsRefused) {
  const daemon::ControllerInfo info = three_joint_info();
  daemon::Command c;
  c.id = 12;
  c.kind = CommandKind::kJogCartesian;
  c.speed_scale = 0.5;
  c.cartesian.twist = {0.1, -0.2, 0.03, 0.0, 0.4, -0.5};
  c.cartesian.frame = daemon::CartesianFrame::kTool;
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

TEST(DdsConvert, PlainCommandsNeedNoJoints) {
  for (CommandKind k : {CommandKind::kEnable, CommandKind::kDisable, CommandKind::kStop,
                        CommandKind::kQuickStop, CommandKind::kResetFault}) {
    const DecodedCommand d = from_msg(wire(k), three_joint_info());
    ASSERT_TRUE(d.command) << daemon::to_string(k) << ": " << d.reason;
    EXPECT_EQ(d.command->kind, k);
  }
}

TEST(DdsConvert, AckCarriesItsReason) {
  daemon::CommandAck a;
  a.id = 5;
  a.code = AckCode::kWrongState;
  a.joint = -1;
  const jointd_msgs::CommandAck m = to_msg(a, "move_joints is not possible in state inactive");
  EXPECT_EQ(m.id(), 5u);
  EXPECT_FALSE(m.accepted());
  EXPECT_EQ(m.code(), static_cast<std::uint8_t>(AckCode::kWrongState));
  EXPECT_EQ(m.reason(), "move_joints is not possible in state inactive");
}

}  // namespace
}  // namespace jointd::dds
