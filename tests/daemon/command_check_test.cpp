#include "daemon/command_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace jointd::daemon {

using namespace protocol;

namespace {

ControllerInfo two_joints() {
  ControllerInfo i;
  i.robot = "test";
  i.joint_names = {"shoulder", "elbow"};
  i.position_min = {-1.0, -2.0};
  i.position_max = {1.0, 2.0};
  i.max_velocity = {1.0, 2.0};
  i.max_acceleration = {5, 5};
  i.max_jerk = {50, 50};
  i.coupled_limits = {{"sum", {1.0, 1.0}, -1.5, 1.5}};
  return i;
}

Command move(double a, double b) {
  Command c;
  c.id = 7;
  c.kind = CommandKind::kMoveJoints;
  c.dofs = 2;
  c.positions[0] = a;
  c.positions[1] = b;
  return c;
}

std::string why(const Command& c) {
  const ControllerInfo info = two_joints();
  const auto r = check_command(c, info);
  return r ? describe(*r, info) : "ok";
}

TEST(CommandCheck, AcceptsWhatFitsAndStateCommandsWithoutJoints) {
  EXPECT_EQ(why(move(0.5, -1.5)), "ok");
  Command c;
  c.kind = CommandKind::kEnable;  // dofs 0: not about joints
  EXPECT_EQ(why(c), "ok");
}

TEST(CommandCheck, NamesTheJointTheValueAndTheLimit) {
  EXPECT_EQ(why(move(0.5, 2.5)), "joint 2 (elbow): target position 2.5 outside [-2, 2]");
  EXPECT_EQ(why(move(NAN, 0)), "joint 1 (shoulder): target position nan is not a finite number");
  Command c = move(0, 0);
  c.dofs = 3;
  EXPECT_EQ(why(c), "expected 2 joint values, got 3");
  c = move(0, 0);
  c.speed_scale = 1.5;
  EXPECT_EQ(why(c), "speed_scale 1.5 outside (0, 1]");
  c = move(0, 0);
  c.waypoint_count = 17;
  EXPECT_EQ(why(c), "17 waypoints: at most 16");
  c = move(0, 0);
  c.waypoint_count = 2;
  c.waypoints[1][0] = -1.2;
  EXPECT_EQ(why(c), "joint 1 (shoulder): waypoint 2 position -1.2 outside [-1, 1]");
  c = move(0, 0);
  c.has_velocities = true;
  c.velocities[1] = 2.5;
  EXPECT_EQ(why(c), "joint 2 (elbow): velocity 2.5 above the limit 2 (x speed_scale)");
  Command jog;
  jog.kind = CommandKind::kJog;
  jog.dofs = 2;
  jog.speed_scale = 0.5;
  jog.velocities[0] = 0.6;
  EXPECT_EQ(why(jog), "joint 1 (shoulder): velocity 0.6 above the limit 1 (x speed_scale)");
}

// A reset that did not take says what still holds; after a failed re-boot also the boot's words.
TEST(CommandCheck, FaultStillPresentWithTheRebootThatFailed) {
  const ControllerInfo info = two_joints();
  CommandAck a;
  a.code = AckCode::kFaultActive;
  a.joint = 1;
  a.detail = static_cast<std::uint8_t>(FaultKind::kCommunication);
  EXPECT_EQ(describe(a, info), "the fault is still present (communication) on joint 2 (elbow)");
  const std::string line = "bus can0 node 2 (elbow): failed at wait for boot-up: no boot-up";
  std::copy(line.begin(), line.end(), a.text.begin());
  EXPECT_EQ(describe(a, info),
            "the fault is still present (communication) on joint 2 (elbow): " + line);
  a.text.fill('x');  // not terminated: read no further than the array
  EXPECT_EQ(describe(a, info).size(),
            std::string("the fault is still present (communication) on joint 2 (elbow): ").size() +
                a.text.size());
}

// A command the state refuses says what to do first, where that is one thing.
TEST(CommandCheck, AWrongStateSaysWhatComesFirst) {
  const ControllerInfo info = two_joints();
  CommandAck a;
  a.code = AckCode::kWrongState;
  const auto said = [&](CommandKind k, ControllerState s) {
    a.detail = static_cast<std::uint8_t>(k);
    a.state = static_cast<std::uint8_t>(s);
    return describe(a, info);
  };
  EXPECT_EQ(said(CommandKind::kMoveLinear, ControllerState::kInactive),
            "move_linear is not possible in state inactive (enable it first: jointctl enable)");
  EXPECT_EQ(said(CommandKind::kEnable, ControllerState::kFault),
            "enable is not possible in state fault (jointctl reset-fault first, then enable)");
  EXPECT_EQ(said(CommandKind::kResetFault, ControllerState::kActive),
            "reset_fault is not possible in state active");
  EXPECT_EQ(said(CommandKind::kMoveJoints, ControllerState::kBooting),
            "move_joints is not possible in state booting");
}

TEST(CommandCheck, CoupledLimitsOnTargetsAndWaypoints) {
  EXPECT_EQ(why(move(0.9, 0.8)), "target violates the coupled limit sum: 1.7 outside [-1.5, 1.5]");
  Command c = move(0, 0);
  c.waypoint_count = 1;
  c.waypoints[0] = {-0.9, -0.9};
  EXPECT_EQ(why(c), "waypoint 1 violates the coupled limit sum: -1.8 outside [-1.5, 1.5]");
}

}  // namespace
}  // namespace jointd::daemon
