// protocol/dds/convert: status, joint states, events and acks onto the wire, and back where a
// client reads them.
#include "protocol/dds/convert.hpp"

#include <gtest/gtest.h>

#include "tests/protocol/test_values.hpp"

namespace jointd::dds {
namespace {

using protocol::AckCode;
using test::numbered_status;
using test::three_joint_info;

TEST(DdsConvert, StatusCarriesEveryJointMotorAndLoopField) {
  const protocol::ControllerInfo info = three_joint_info();
  protocol::Status s = numbered_status(7);
  s.fault = protocol::FaultKind::kFollowingError;
  s.fault_joint = 1;
  s.fault_value = 0.25;
  s.motors[2].comm_fault = true;
  s.motors[2].error_code = 0x8130;
  jointd_msgs::Status m;
  to_msg(s, info, m);
  EXPECT_EQ(m.sequence_number(), 7u);
  EXPECT_EQ(m.stamp_ns(), s.stamp_ns);
  EXPECT_EQ(m.state(), static_cast<std::uint8_t>(protocol::ControllerState::kActive));
  EXPECT_EQ(m.fault(), static_cast<std::uint8_t>(protocol::FaultKind::kFollowingError));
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
  const protocol::ControllerInfo info = three_joint_info();
  protocol::Status s = numbered_status(3);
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
  protocol::Event e;
  e.kind = protocol::EventKind::kStateChanged;
  e.from = protocol::ControllerState::kInactive;
  e.to = protocol::ControllerState::kEnabling;
  const jointd_msgs::Event m = to_msg(e, "the text");
  EXPECT_EQ(m.text(), "the text");
  const protocol::Event back = from_msg(m);
  EXPECT_EQ(back.to, protocol::ControllerState::kEnabling);
}

TEST(DdsConvert, AckCarriesItsReason) {
  protocol::CommandAck a;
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
