// The controller against the rig the robot file describes, in virtual time, lock-step: boot,
// enable, move, stop, faults and their reset, what clients are told, and that the cycle
// allocates nothing.
#include "daemon/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include "daemon/command_check.hpp"
#include "daemon/in_process_rig.hpp"
#include "drivers/can/loopback_bus.hpp"
#include "tests/daemon/support/arm.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

TEST(Controller, BootsEveryDriveAndWaitsInactive) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  EXPECT_EQ(arm.controller.state(), ControllerState::kInactive);
  for (int k = 0; k < 20; ++k) arm.cycle();
  const Status& s = arm.controller.status();
  EXPECT_EQ(s.state, ControllerState::kInactive);
  EXPECT_EQ(s.dofs, 6);
  for (int j = 0; j < 6; ++j)
    EXPECT_EQ(s.motors[static_cast<std::size_t>(j)].drive_state,
              static_cast<std::uint8_t>(cia402::PowerState::kSwitchOnDisabled))
        << j;
  EXPECT_TRUE(arm.saw(EventKind::kStateChanged, ControllerState::kInactive));
}

// Through a real drive train (reducers with negative ratios on the PUMA, ball screws and a
// parallelogram coupling on YG-1): the arm's TRUE joint angles in the rig end on the target,
// so no sign or ratio is wrong anywhere between the planner and the plant.
class MovesShippedArm : public ::testing::TestWithParam<std::string> {};

TEST_P(MovesShippedArm, EnablesMovesAndEndsOnTheTargetInTheRig) {
  Arm arm(GetParam());
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  ASSERT_TRUE(arm.enable());
  const int n = arm.controller.config().robot.nq;
  VectorJ target = arm.measured();
  for (int j = 0; j < n; ++j) {
    const auto& l = arm.controller.config().robot.joints[static_cast<std::size_t>(j)].limits;
    target[j] += (j % 2 == 0 ? 0.3 : -0.2) * std::min(1.0, 0.5 * (l.position_max - l.position_min));
    target[j] = std::clamp(target[j], l.position_min + 0.05, l.position_max - 0.05);
  }
  const CommandAck a = arm.send(arm.move_to(target, 0.5));
  ASSERT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  double worst_following = 0;
  const bool done = arm.run_until(
      [&] {
        for (int j = 0; j < n; ++j)
          worst_following = std::max(
              worst_following,
              std::abs(
                  arm.controller.status().joints[static_cast<std::size_t>(j)].following_error));
        return arm.saw(EventKind::kMotionFinished);
      },
      5000);
  ASSERT_TRUE(done) << "state " << to_string(arm.controller.state());
  for (int k = 0; k < 250; ++k) arm.cycle();  // settle (1 s)
  EXPECT_EQ(arm.controller.state(), ControllerState::kActive);
  const VectorJ q = arm.measured();
  const VectorJ truth = arm.rig.rig().arm()->state().q;
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(q[j], target[j], 5e-3) << "joint " << j << " (measured through the transmission)";
    EXPECT_NEAR(truth[j], target[j], 5e-3) << "joint " << j << " (the rig's true angle)";
  }
  EXPECT_LT(worst_following, 0.1);
  EXPECT_FALSE(arm.saw(EventKind::kFault));
}

INSTANTIATE_TEST_SUITE_P(Robots, MovesShippedArm, ::testing::Values("puma560", "yg1"));

TEST(Controller, RefusesWhatItCannotDoAndSaysWhy) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  // Not enabled yet.
  CommandAck a = arm.send(arm.move_to(VectorJ::Zero(6)));
  EXPECT_EQ(a.code, AckCode::kWrongState);
  EXPECT_EQ(describe(a, arm.controller.info()),
            "move_joints is not possible in state inactive (enable it first: jointctl enable)");
  // Outside the joint's range: refused before it reaches the loop.
  VectorJ far = VectorJ::Zero(6);
  far[2] = 4.0;
  a = arm.send(arm.move_to(far));
  EXPECT_EQ(a.code, AckCode::kOutsideLimits);
  EXPECT_EQ(a.joint, 2);
  EXPECT_NE(describe(a, arm.controller.info()).find("joint 3 (j3): target position 4 outside"),
            std::string::npos)
      << describe(a, arm.controller.info());
  // Wrong joint count, NaN, speed scale.
  Command c = arm.move_to(VectorJ::Zero(6));
  c.dofs = 5;
  EXPECT_EQ(arm.send(c).code, AckCode::kBadShape);
  c = arm.move_to(VectorJ::Zero(6));
  c.positions[1] = std::nan("");
  EXPECT_EQ(arm.send(c).code, AckCode::kBadShape);
  c = arm.move_to(VectorJ::Zero(6), 0.0);
  EXPECT_EQ(arm.send(c).code, AckCode::kBadShape);
  EXPECT_EQ(arm.send(arm.kind(CommandKind::kResetFault)).code, AckCode::kWrongState);
  EXPECT_EQ(arm.controller.state(), ControllerState::kInactive);  // nothing half-applied
}

TEST(Controller, StopBrakesToRestAndStaysActive) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  const VectorJ start = arm.measured();
  VectorJ target = start;
  target[0] += 1.5;
  ASSERT_TRUE(arm.send(arm.move_to(target, 0.2)).accepted());
  for (int k = 0; k < 150; ++k) arm.cycle();  // 0.6 s into the move
  ASSERT_EQ(arm.controller.status().motion, MotionState::kMoving);
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kStop)).accepted());
  ASSERT_TRUE(
      arm.run_until([&] { return arm.controller.status().motion == MotionState::kIdle; }, 2000));
  for (int k = 0; k < 100; ++k) arm.cycle();
  const Status& s = arm.controller.status();
  EXPECT_EQ(s.state, ControllerState::kActive);
  EXPECT_GT(s.joints[0].position, start[0] + 0.05);
  EXPECT_LT(s.joints[0].position, target[0] - 0.05);
  EXPECT_EQ(s.joints[0].setpoint_velocity, 0.0);
  EXPECT_FALSE(arm.saw(EventKind::kMotionFinished));  // a stopped move did not finish
  // Disable from rest: inactive, drives switched off.
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kDisable)).accepted());
  EXPECT_TRUE(arm.run_until(
      [&] {
        return arm.controller.status().motors[0].drive_state ==
               static_cast<std::uint8_t>(cia402::PowerState::kSwitchOnDisabled);
      },
      100));
  EXPECT_EQ(arm.controller.state(), ControllerState::kInactive);
}

// The PUMA with a rig fault scheduled at t = 3 s, enabled and cycled until the controller faults.
std::unique_ptr<Arm> faulted_puma(const std::string& fault) {
  std::string why;
  const auto f = rig::parse_fault(fault, &why);
  EXPECT_TRUE(f) << why;
  auto arm = std::make_unique<Arm>("puma560", std::vector<rig::FaultSpec>{*f});
  EXPECT_TRUE(arm->boot());
  EXPECT_TRUE(arm->enable());
  EXPECT_TRUE(
      arm->run_until([&] { return arm->controller.state() == ControllerState::kFault; }, 1500));
  return arm;
}

TEST(Controller, DriveFaultStopsEveryAxisAndResetRecovers) {
  const auto owner = faulted_puma("drive_fault:node=2:t=3:code=0x2310:for=0.1");
  Arm& arm = *owner;
  ASSERT_EQ(arm.controller.state(), ControllerState::kFault);
  const Status& s = arm.controller.status();
  // The drive's EMCY usually arrives before the statusword that shows the fault: both are
  // its drive fault, with the EMCY's code.
  EXPECT_EQ(s.fault, FaultKind::kDriveFault) << to_string(s.fault);
  EXPECT_EQ(s.fault_joint, 1);
  EXPECT_EQ(s.fault_value, 0x2310);
  bool fault_event = false;
  for (const Event& e : arm.events)
    if (e.kind == EventKind::kFault) {
      fault_event = true;
      EXPECT_EQ(e.joint, 1);
      const std::string text = describe(e, arm.controller.info());
      EXPECT_NE(text.find("drive_fault on joint 2 (j2): code 0x2310 (current (0x2xxx))"),
                std::string::npos)
          << text;
    }
  EXPECT_TRUE(fault_event);
  // Every other drive was told to quick-stop: none is left enabled.
  for (int k = 0; k < 50; ++k) arm.cycle();
  for (int j = 0; j < 6; ++j)
    EXPECT_NE(arm.controller.status().motors[static_cast<std::size_t>(j)].drive_state,
              static_cast<std::uint8_t>(cia402::PowerState::kOperationEnabled))
        << j;
  // Moving is refused while faulted; reset clears it once the drive's fault is reset.
  EXPECT_EQ(arm.send(arm.move_to(VectorJ::Zero(6))).code, AckCode::kWrongState);
  const CommandAck reset = arm.send(arm.kind(CommandKind::kResetFault));
  ASSERT_TRUE(reset.accepted()) << describe(reset, arm.controller.info());
  EXPECT_TRUE(
      arm.run_until([&] { return arm.controller.state() == ControllerState::kInactive; }, 200));
  EXPECT_TRUE(arm.saw(EventKind::kFaultCleared));
  EXPECT_TRUE(arm.enable());
}

TEST(Controller, SilentNodeIsACommunicationFault) {
  const auto owner = faulted_puma("silent:node=4:t=3");
  Arm& arm = *owner;
  ASSERT_EQ(arm.controller.state(), ControllerState::kFault);
  EXPECT_EQ(arm.controller.status().fault, FaultKind::kCommunication);
  EXPECT_EQ(arm.controller.status().fault_joint, 3);
  // The node stays silent: the reset re-boots it, which fails at its boot-up timeout (2 s); the
  // reset is answered with what still holds and the boot's own words, and the fault stays.
  const CommandAck reset = arm.send(arm.kind(CommandKind::kResetFault), 1000);
  EXPECT_EQ(reset.code, AckCode::kFaultActive);
  EXPECT_EQ(describe(reset, arm.controller.info()),
            "the fault is still present (communication) on joint 4 (j4): bus can0 node 4 (j4): "
            "failed at wait for boot-up: no boot-up message (0x704) within 2 s after NMT reset "
            "communication");
  for (int k = 0; k < 200; ++k) arm.cycle();
  EXPECT_EQ(arm.controller.state(), ControllerState::kFault);
}

// A drive whose TPDOs stalled for a moment (30 ms: 7 SYNCs unanswered at 250 Hz, its heartbeat
// never lost) is a communication fault; once it answers again, the operator's reset clears it.
TEST(Controller, TpdoStallIsResetOnceTheDriveAnswersAgain) {
  const auto owner = faulted_puma("silent:node=4:t=3:for=0.03");
  Arm& arm = *owner;
  ASSERT_EQ(arm.controller.state(), ControllerState::kFault);
  EXPECT_EQ(arm.controller.status().fault, FaultKind::kCommunication);
  EXPECT_EQ(arm.controller.status().fault_joint, 3);
  EXPECT_TRUE(arm.controller.status().motors[3].comm_fault);
  // Still latched a while later: only a reset forgives it.
  for (int k = 0; k < 50; ++k) arm.cycle();
  EXPECT_EQ(arm.controller.state(), ControllerState::kFault);
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kResetFault)).accepted());
  EXPECT_TRUE(
      arm.run_until([&] { return arm.controller.state() == ControllerState::kInactive; }, 200));
  EXPECT_FALSE(arm.controller.status().motors[3].comm_fault);
  EXPECT_TRUE(arm.enable());
}

TEST(Controller, QuickStopIsAFaultUntilReset) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kQuickStop)).accepted());
  EXPECT_EQ(arm.controller.state(), ControllerState::kFault);
  EXPECT_EQ(arm.controller.status().fault, FaultKind::kQuickStop);
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kResetFault)).accepted());
  EXPECT_TRUE(
      arm.run_until([&] { return arm.controller.state() == ControllerState::kInactive; }, 200));
}

TEST(Controller, CycleAllocatesNothingWhileMoving) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  Arm arm("yg1");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  VectorJ target = arm.measured();
  target[0] += 0.5;
  target[1] += 0.1;
  Command c = arm.move_to(target);
  c.id = 99;
  ASSERT_FALSE(arm.controller.submit(c).has_value());
  std::size_t allocations = 0;
  for (int k = 0; k < 500; ++k) {
    {
      test::AllocationCounter counter;
      arm.controller.cycle(arm.rig.now_ns());
      allocations += counter.count();
    }
    arm.rig.step(arm.controller.period());
    arm.drain();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(arm.saw(EventKind::kMotionFinished));
}

// Identical inputs, identical outputs: two runs of the same script agree bit for bit.
TEST(Controller, IsDeterministic) {
  const auto run = [] {
    Arm arm("puma560");
    EXPECT_TRUE(arm.boot());
    EXPECT_TRUE(arm.enable());
    VectorJ target = VectorJ::Zero(6);
    target << 0.4, -0.3, 0.2, 0.5, -0.4, 0.3;
    EXPECT_TRUE(arm.send(arm.move_to(target)).accepted());
    std::vector<double> trace;
    for (int k = 0; k < 400; ++k) {
      arm.cycle();
      for (int j = 0; j < 6; ++j)
        trace.push_back(arm.controller.status().joints[static_cast<std::size_t>(j)].position);
    }
    return trace;
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// YG-1's parallelogram limits α = θ2 + θ3: a target outside is refused by the check, and a path
// that would cut across the limit on the way (each joint on its own schedule) is refused by the
// planner's probe — the same move as a straight line (phase synchronization) is accepted.
TEST(Controller, RespectsCoupledLimitsOnTheTargetAndOnTheWay) {
  Arm arm("yg1");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  VectorJ q = VectorJ::Zero(5);
  q[1] = 0.6;
  q[2] = 0.6;  // α = 1.2 rad > 40°
  CommandAck a = arm.send(arm.move_to(q));
  EXPECT_EQ(a.code, AckCode::kOutsideLimits);
  EXPECT_NE(
      describe(a, arm.controller.info()).find("violates the coupled limit upper_arm_to_horizontal"),
      std::string::npos)
      << describe(a, arm.controller.info());
  q << 0, 0.39, 0.3, 0, 0;  // α = 0.69 rad, just inside 40° = 0.698
  ASSERT_TRUE(arm.send(arm.move_to(q)).accepted());
  ASSERT_TRUE(arm.run_until([&] { return arm.saw(EventKind::kMotionFinished); }, 3000));
  q << 0, 0.09, 0.6, 0, 0;  // α = 0.69 again; θ3 alone is faster than θ2 alone
  Command c = arm.move_to(q);
  c.synchronization = SyncMode::kNone;
  a = arm.send(c);
  EXPECT_EQ(a.code, AckCode::kPathOutsideLimits) << describe(a, arm.controller.info());
  EXPECT_NE(describe(a, arm.controller.info()).find("--sync phase"), std::string::npos);
  c.synchronization = SyncMode::kPhase;
  a = arm.send(c);
  EXPECT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  double worst = 0;
  ASSERT_TRUE(arm.run_until(
      [&] {
        const Status& s = arm.controller.status();
        worst = std::max(worst, s.joints[1].setpoint_position + s.joints[2].setpoint_position);
        return s.motion == MotionState::kIdle;
      },
      3000));
  EXPECT_LE(worst, 40.0 * M_PI / 180.0);
  EXPECT_FALSE(arm.saw(EventKind::kFault));
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// An arm parked outside a joint's range (here: the PUMA's joint 1 range moved to [0.1, 2] while
// the rig starts at 0) can be enabled without a fault or a jump, and moved back inside; once
// inside, the joint's own limits hold again.
TEST(Controller, ArmParkedOutsideItsRangeIsEnabledAndMovedBack) {
  std::string yaml = file_text(robot_file("puma560"));
  const std::string from = "limits: {min: -160 deg, max: 160 deg,";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "limits: {min: 0.1, max: 2.0,");
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/parked-outside.yaml";
  std::ofstream(path) << yaml;
  Arm arm(path);
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  Controller& c = arm.controller;
  InProcessRig& rig = arm.rig;
  std::vector<CommandAck> acks;
  bool finished = false, faulted = false;
  const auto cycles = [&](int k) {
    for (; k > 0; --k) {
      c.cycle(rig.now_ns());
      rig.step(c.period());
      Event e;
      while (c.pop_event(e)) {
        finished = finished || e.kind == EventKind::kMotionFinished;
        faulted = faulted || e.kind == EventKind::kFault;
      }
      CommandAck a;
      while (c.pop_ack(a)) acks.push_back(a);
    }
  };
  Command cmd;
  cmd.id = 1;
  cmd.kind = CommandKind::kEnable;
  ASSERT_FALSE(c.submit(cmd));
  cycles(100);
  ASSERT_EQ(c.state(), ControllerState::kActive)
      << to_string(c.status().fault) << " joint " << c.status().fault_joint << " value "
      << c.status().fault_value;
  const double start = c.status().joints[0].position;
  EXPECT_LT(start, 0.1);
  EXPECT_NEAR(c.status().joints[0].setpoint_position, start, 1e-3);  // no jump
  cmd.id = 2;
  cmd.kind = CommandKind::kMoveJoints;
  cmd.dofs = 6;
  cmd.positions = {0.5, 0, 0, 0, 0, 0};
  ASSERT_FALSE(c.submit(cmd));
  cycles(1500);
  EXPECT_TRUE(finished);
  EXPECT_FALSE(faulted);
  EXPECT_NEAR(c.status().joints[0].position, 0.5, 5e-3);
  cmd.id = 3;
  cmd.positions = {0.05, 0, 0, 0, 0, 0};
  const auto refused = c.submit(cmd);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->code, AckCode::kOutsideLimits);
  for (const CommandAck& a : acks) EXPECT_TRUE(a.accepted()) << a.id;
  std::remove(path.c_str());
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

struct StopOutcome {
  bool faulted = false;
  double worst_past_limit = -INFINITY;  // max over joints of (true q − max), rad
  double worst_coupled_past = -INFINITY;
  double path_deviation = 0;  // true positions during the stop vs the planned path
  int cycles_to_rest = 0;
  FaultKind fault = FaultKind::kNone;
  // The setpoints during the stop, on the cycle grid, as fractions of the joints' own limits:
  // acceleration, and jerk as the cycle's change of acceleration.
  double worst_acceleration = 0, worst_jerk = 0;
};

// A fast move of every joint toward its upper limit (0.09 rad short of it) and, at `fraction`
// of the move, an operator quick stop: everything measured in the rig's TRUE joint angles.
StopOutcome quick_stop_at(const std::string& robot, double fraction) {
  Arm arm(robot);
  StopOutcome out;
  if (!arm.boot() || !arm.enable()) return out;
  const auto& cfg = arm.controller.config();
  const int n = cfg.robot.nq;
  VectorJ target(n);
  for (int j = 0; j < n; ++j) {
    const auto& l = cfg.robot.joints[static_cast<std::size_t>(j)].limits;
    target[j] = l.position_max - 0.09;
  }
  // The YG-1's coupled limits: keep the target inside them (θ2 + θ3 ≤ 40°, 90° + θ3 ≤ 130°).
  if (robot == "yg1") target << 1.0, 0.2, 0.45, 1.0, 1.0;
  const CommandAck a = arm.send(arm.move_to(target, 0.9));
  if (!a.accepted()) {
    ADD_FAILURE() << describe(a, arm.controller.info());
    return out;
  }
  const double duration = arm.controller.status().trajectory_duration;
  std::vector<VectorJ> path;
  const auto setpoint = [&] {
    const Status& s = arm.controller.status();
    VectorJ q(n);
    for (int j = 0; j < n; ++j) q[j] = s.joints[static_cast<std::size_t>(j)].setpoint_position;
    return q;
  };
  while (arm.controller.status().trajectory_time < fraction * duration &&
         arm.controller.status().motion == MotionState::kMoving) {
    arm.cycle();
    path.push_back(setpoint());
  }
  Command qs = arm.kind(CommandKind::kQuickStop);
  qs.id = ++arm.next_id;
  arm.controller.submit(qs);
  const auto& m = cfg.supervisor;
  std::vector<double> acc_before(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    acc_before[static_cast<std::size_t>(j)] =
        arm.controller.status().joints[static_cast<std::size_t>(j)].setpoint_acceleration;
  for (int k = 0; k < 3000; ++k) {
    arm.cycle();
    const Status& s = arm.controller.status();
    path.push_back(setpoint());
    for (int j = 0; j < n && s.motion != MotionState::kIdle; ++j) {
      const auto u = static_cast<std::size_t>(j);
      const auto& l = cfg.robot.joints[u].limits;
      const double acc = s.joints[u].setpoint_acceleration;
      out.worst_acceleration = std::max(out.worst_acceleration, std::abs(acc) / l.acceleration);
      out.worst_jerk =
          std::max(out.worst_jerk, std::abs(acc - acc_before[u]) / cfg.period / l.jerk);
      acc_before[u] = acc;
    }
    const VectorJ truth = arm.rig.rig().arm()->state().q;
    for (int j = 0; j < n; ++j)
      out.worst_past_limit =
          std::max(out.worst_past_limit,
                   truth[j] - cfg.robot.joints[static_cast<std::size_t>(j)].limits.position_max);
    for (int c = 0; c < m.coupled_count; ++c)
      out.worst_coupled_past = std::max(
          {out.worst_coupled_past,
           control::safety::coupled_value(m, c, truth) - m.coupled_max[static_cast<std::size_t>(c)],
           m.coupled_min[static_cast<std::size_t>(c)] -
               control::safety::coupled_value(m, c, truth)});
    out.path_deviation = std::max(out.path_deviation, distance_to_path(path, truth));
    if (s.state == ControllerState::kFault) {
      out.faulted = true;
      out.fault = s.fault;
    }
    if (s.state == ControllerState::kFault && s.motion == MotionState::kIdle) {
      out.cycles_to_rest = k;
      break;
    }
  }
  return out;
}

// The finding: j6 moving to 4.55 rad (limit 4.643) at speed, a quick stop at 82 % of the move
// carried it to 4.885–4.942 rad. Stopping on the path, no joint passes its limit, whenever the
// stop comes (every 5 % of the move), on the PUMA 560 and on the YG-1 (parallelogram coupling:
// its coupled limits hold too), and the true joints stay within 1 mrad... of the path.
class StopsOnThePath : public ::testing::TestWithParam<std::string> {};

TEST_P(StopsOnThePath, AQuickStopAtAnyPointOfAFastMoveEndsInsideEveryLimit) {
  double worst_past = -INFINITY, worst_coupled = -INFINITY, worst_dev = 0, worst_acc = 0,
         worst_jerk = 0;
  for (int pct = 5; pct <= 95; pct += 5) {
    const StopOutcome o = quick_stop_at(GetParam(), pct / 100.0);
    ASSERT_TRUE(o.faulted) << pct;
    EXPECT_EQ(o.fault, FaultKind::kQuickStop);
    EXPECT_GT(o.cycles_to_rest, 0) << pct;
    EXPECT_LE(o.worst_past_limit, 0.0) << pct << " %: a joint passed its limit";
    EXPECT_LE(o.worst_coupled_past, 1e-6) << pct << " %: a coupled limit crossed";
    worst_past = std::max(worst_past, o.worst_past_limit);
    worst_coupled = std::max(worst_coupled, o.worst_coupled_past);
    worst_dev = std::max(worst_dev, o.path_deviation);
    worst_acc = std::max(worst_acc, o.worst_acceleration);
    worst_jerk = std::max(worst_jerk, o.worst_jerk);
  }
  std::printf(
      "%s: closest to a limit %.4f rad, coupled %.4f, path deviation %.3f mrad, setpoints' "
      "acceleration %.6f and jerk %.6f of the limits\n",
      GetParam().c_str(), worst_past, worst_coupled, worst_dev * 1e3, worst_acc, worst_jerk);
  EXPECT_LT(worst_dev, 1e-3);  // the goal (wound-up springs, torque feed-forward)
  // The stop keeps every joint's own acceleration and jerk limits (to rounding).
  EXPECT_LE(worst_acc, 1.0 + 1e-6);
  EXPECT_LE(worst_jerk, 1.0 + 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Robots, StopsOnThePath, ::testing::Values("puma560", "yg1"));

// The finding: a --sync none move refused for leaving upper_arm_to_horizontal was accepted
// with the target as a waypoint. Every waypoint segment's path is checked now.
TEST(Controller, AWaypointDoesNotBypassTheCoupledPathCheck) {
  Arm arm("yg1");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  VectorJ q = VectorJ::Zero(5);
  q << 0, 0.39, 0.3, 0, 0;
  ASSERT_TRUE(arm.send(arm.move_to(q)).accepted());
  ASSERT_TRUE(arm.run_until([&] { return arm.saw(EventKind::kMotionFinished); }, 3000));
  q << 0, 0.09, 0.6, 0, 0;
  Command c = arm.move_to(q);
  c.synchronization = SyncMode::kNone;
  EXPECT_EQ(arm.send(c).code, AckCode::kPathOutsideLimits);
  c.waypoint_count = 1;
  for (int j = 0; j < 5; ++j) c.waypoints[0][static_cast<std::size_t>(j)] = q[j];
  const CommandAck a = arm.send(c);
  EXPECT_EQ(a.code, AckCode::kPathOutsideLimits) << describe(a, arm.controller.info());
}

// A jog not renewed within controller.jog_timeout (0.2 s) stops by itself, on its path, and
// the controller stays active; renewing keeps it going.
TEST(Controller, AJogThatIsNotRenewedStops) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  Command jog = arm.kind(CommandKind::kJog);
  jog.velocities[0] = 0.2;
  ASSERT_TRUE(arm.send(jog).accepted());
  for (int k = 0; k < 100; ++k) {  // 0.4 s, renewed every 20 ms
    if (k % 5 == 0) {
      ASSERT_TRUE(arm.send(jog).accepted());
    }
    arm.cycle();
  }
  EXPECT_EQ(arm.controller.status().motion, MotionState::kJogging);
  EXPECT_NEAR(arm.controller.status().joints[0].setpoint_velocity, 0.2, 1e-9);
  // The client goes away: within the timeout plus the stop the arm is at rest, still active.
  ASSERT_TRUE(arm.run_until(
      [&] {
        return arm.controller.status().motion == MotionState::kIdle &&
               arm.controller.state() == ControllerState::kActive;
      },
      static_cast<int>((0.2 + 0.5) / arm.controller.period())));
  EXPECT_EQ(arm.controller.status().joints[0].setpoint_velocity, 0.0);
  EXPECT_FALSE(arm.saw(EventKind::kFault));
}

// A service stop (SIGTERM) mid-move: a controlled stop on the path, then disable — not
// controlword 0 at speed.
TEST(Controller, ShutdownMidMoveStopsOnThePathFirst) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  VectorJ q = VectorJ::Zero(6);
  q[5] = 3.0;
  ASSERT_TRUE(arm.send(arm.move_to(q, 0.9)).accepted());
  for (int k = 0; k < 150; ++k) arm.cycle();
  const double speed = std::abs(arm.controller.status().joints[5].setpoint_velocity);
  ASSERT_GT(speed, 1.0);
  arm.controller.shutdown();
  arm.cycle();
  EXPECT_EQ(arm.controller.state(), ControllerState::kStopping);
  for (int j = 0; j < 6; ++j)
    EXPECT_EQ(arm.controller.status().motors[static_cast<std::size_t>(j)].drive_state,
              static_cast<std::uint8_t>(cia402::PowerState::kOperationEnabled));
  double previous = speed;
  ASSERT_TRUE(arm.run_until(
      [&] {
        const double v = std::abs(arm.controller.status().joints[5].setpoint_velocity);
        EXPECT_LE(v, previous + 0.1);  // decelerating, no jump
        previous = v;
        return arm.controller.state() == ControllerState::kShutdown;
      },
      1000));
  EXPECT_LT(std::abs(arm.rig.rig().arm()->state().qd[5]), 0.05);
  EXPECT_TRUE(arm.saw(EventKind::kStateChanged, ControllerState::kStopping));
}

// --- recovery without a restart (reset_fault re-boots nodes; daemon/node_recovery.hpp) --------

// One encoder count of every motor, carried to each joint: Σ_m |∂q_j/∂φ_m| / counts_per_rad_m.
VectorJ one_count_at_the_joints(Arm& arm) {
  const ControllerConfig& cfg = arm.controller.config();
  const int n = cfg.robot.nq;
  VectorJ phi(n);
  for (int m = 0; m < n; ++m)
    phi[m] = arm.controller.status().motors[static_cast<std::size_t>(m)].position;
  MatrixJ dq_dphi(n, n);
  EXPECT_EQ(transmission::jacobian(cfg.drive_train, phi, dq_dphi), transmission::Result::kOk);
  VectorJ count = VectorJ::Zero(n);
  for (int m = 0; m < n; ++m) {
    const DriveBinding& d = cfg.drives[static_cast<std::size_t>(m)];
    const double per_count = 1.0 / cfg.canopen.drives[d.bus][d.node].scaling.counts_per_rad;
    for (int j = 0; j < n; ++j) count[j] += std::abs(dq_dphi(j, m)) * per_count;
  }
  return count;
}

struct RecoveryCase {
  const char* name;
  const char* fault;  // the rig's (t=3)
  double fault_end;   // s: when the cause is over
  int reboots;        // nodes the reset boots again
  // jointd's own controller bus-off for this long from t=3 (0: none): a bus-off of the whole bus.
  double bus_off_here = 0.0;
};

class RecoversWithoutRestart : public ::testing::TestWithParam<RecoveryCase> {};

// The fault → comm fault → one reset_fault (the nodes that rebooted or lost their heartbeat
// re-booted in the loop, the others cycling on) → inactive → enable → active, no restart. In the
// rig's true joint angles the recovery moves nothing (within one encoder count from the reset to
// inactive, and from before the fault unless the drives had to stop on their own), and so says
// the measured position (no reading lost or offset by the re-boot).
TEST_P(RecoversWithoutRestart, OneResetAndEnableBringBackActive) {
  const RecoveryCase& rc = GetParam();
  std::string why;
  const auto f = rig::parse_fault(rc.fault, &why);
  ASSERT_TRUE(f) << why;
  Arm arm("puma560", {*f});
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  ASSERT_TRUE(arm.enable());
  while (arm.rig.now_ns() < 2'990'000'000) arm.cycle();
  ASSERT_EQ(arm.controller.state(), ControllerState::kActive);
  const VectorJ before = arm.rig.rig().arm()->state().q, measured_before = arm.measured();
  // One encoder count at each joint (a reading moved by exactly one count is within it).
  const VectorJ count = one_count_at_the_joints(arm) * (1 + 1e-9);
  auto* bus = static_cast<can::LoopbackBus*>(arm.rig.controller_buses()[0]);
  can::CanFrame e;
  e.len = 8;
  if (rc.bus_off_here > 0) {
    while (arm.rig.now_ns() < 3'000'000'000) arm.cycle();
    e.id = can::err::kBusOff;
    bus->inject_error_frame(e);
  }
  ASSERT_TRUE(
      arm.run_until([&] { return arm.controller.state() == ControllerState::kFault; }, 500));
  EXPECT_EQ(arm.controller.status().fault, FaultKind::kCommunication);
  if (rc.bus_off_here > 0) {
    while (arm.rig.now_ns() < 3'000'000'000 + static_cast<std::int64_t>(rc.bus_off_here * 1e9))
      arm.cycle();
    EXPECT_EQ(bus->state(), can::BusState::kBusOff);
    e.id = can::err::kRestarted;
    bus->inject_error_frame(e);
  }
  // The cause is over; the fault stays latched until the operator's reset.
  while (arm.rig.now_ns() < static_cast<std::int64_t>((rc.fault_end + 0.1) * 1e9)) arm.cycle();
  ASSERT_EQ(arm.controller.state(), ControllerState::kFault);
  const VectorJ at_reset = arm.rig.rig().arm()->state().q, measured_at_reset = arm.measured();
  Command reset = arm.kind(CommandKind::kResetFault);
  reset.id = ++arm.next_id;
  ASSERT_FALSE(arm.controller.submit(reset).has_value());
  int cycles = 0;
  for (; cycles < 1500 && arm.controller.state() == ControllerState::kFault; ++cycles) arm.cycle();
  ASSERT_EQ(arm.controller.state(), ControllerState::kInactive)
      << rc.name << ": " << cycles << " cycles";
  bool answered = false;
  for (const CommandAck& a : arm.acks)
    if (a.id == reset.id) {
      answered = true;
      EXPECT_TRUE(a.accepted()) << describe(a, arm.controller.info());
    }
  EXPECT_TRUE(answered);
  EXPECT_TRUE(arm.saw(EventKind::kFaultCleared));
  int rebooted = 0;
  for (const Event& ev : arm.events)
    if (ev.kind == EventKind::kNodeRebooted) {
      ++rebooted;
      const std::string text = describe(ev, arm.controller.info());
      EXPECT_NE(text.find(": node " + std::to_string(ev.joint + 1) + " booted again, operational"),
                std::string::npos)
          << text;  // node id = joint number on the PUMA
    }
  EXPECT_EQ(rebooted, rc.reboots) << rc.name;
  std::printf("%s: reset → inactive in %d cycles (%.3f s)\n", rc.name, cycles,
              cycles * arm.controller.period());
  const VectorJ recovered = arm.rig.rig().arm()->state().q, measured_recovered = arm.measured();
  for (int j = 0; j < 6; ++j) {
    EXPECT_LE(std::abs(recovered[j] - at_reset[j]), count[j])
        << rc.name << " joint " << j + 1 << " moved during the recovery";
    EXPECT_LE(std::abs(measured_recovered[j] - measured_at_reset[j]), count[j])
        << rc.name << " joint " << j + 1 << ": the reading moved during the recovery";
    // A long bus-off: the drives lost the master and stopped on their own (0x605E ramp, under
    // gravity) before the bus came back; otherwise the brakes held from the fault on.
    if (rc.bus_off_here < 0.2) {
      EXPECT_LE(std::abs(recovered[j] - before[j]), count[j])
          << rc.name << " joint " << j + 1 << ": " << recovered[j] - before[j]
          << " rad since before the fault, a count is " << count[j];
      EXPECT_LE(std::abs(measured_recovered[j] - measured_before[j]), count[j])
          << rc.name << " joint " << j + 1 << " (measured)";
    }
  }
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 250; ++k) arm.cycle();  // 1 s holding
  EXPECT_EQ(arm.controller.state(), ControllerState::kActive);
  const VectorJ after = arm.rig.rig().arm()->state().q;
  double sag = 0;
  for (int j = 0; j < 6; ++j) {
    EXPECT_FALSE(arm.controller.status().motors[static_cast<std::size_t>(j)].comm_fault) << j;
    sag = std::max(sag, std::abs(after[j] - recovered[j]) / count[j]);
  }
  std::printf(
      "%s: largest change from before the fault to inactive %.2f counts; enabled and "
      "holding: %.1f counts from where the brakes held\n",
      rc.name, (recovered - before).cwiseAbs().cwiseQuotient(count).maxCoeff(), sag);
  // And it moves again.
  VectorJ target = arm.measured();
  target[0] += 0.1;
  ASSERT_TRUE(arm.send(arm.move_to(target, 0.5)).accepted());
  EXPECT_TRUE(arm.run_until([&] { return arm.saw(EventKind::kMotionFinished); }, 1000));
}

INSTANTIATE_TEST_SUITE_P(
    Faults, RecoversWithoutRestart,
    ::testing::Values(RecoveryCase{"reboot", "reboot:node=2:t=3", 3.0, 1},
                      RecoveryCase{"heartbeat_loss", "silent:node=4:t=3:for=0.5", 3.5, 1},
                      RecoveryCase{"bus_off_short", "bus_off:t=3:for=0.1", 3.1, 0, 0.1},
                      RecoveryCase{"bus_off_long", "bus_off:t=3:for=0.5", 3.5, 6, 0.5}),
    [](const ::testing::TestParamInfo<RecoveryCase>& i) { return std::string(i.param.name); });

// The recovery runs in the loop: every cycle of it, from the reset to inactive, allocates nothing.
TEST(Controller, CycleAllocatesNothingThroughARecovery) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const auto owner = faulted_puma("reboot:node=2:t=3");
  Arm& arm = *owner;
  ASSERT_EQ(arm.controller.state(), ControllerState::kFault);
  for (int k = 0; k < 25; ++k) arm.cycle();
  Command c = arm.kind(CommandKind::kResetFault);
  c.id = 77;
  ASSERT_FALSE(arm.controller.submit(c).has_value());
  std::size_t allocations = 0;
  int cycles = 0;
  for (; cycles < 1000 && arm.controller.state() != ControllerState::kInactive; ++cycles) {
    {
      test::AllocationCounter counter;
      arm.controller.cycle(arm.rig.now_ns());
      allocations += counter.count();
    }
    arm.rig.step(arm.controller.period());
    arm.drain();
  }
  ASSERT_EQ(arm.controller.state(), ControllerState::kInactive) << cycles;
  EXPECT_GT(cycles, 5) << "a re-boot took place";
  EXPECT_EQ(allocations, 0u);
  EXPECT_TRUE(arm.enable());
}

// ... and neither does one that fails: the answer is worded into the ack without allocating.
TEST(Controller, CycleAllocatesNothingWhenARebootFails) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const auto owner = faulted_puma("silent:node=4:t=3");
  Arm& arm = *owner;
  Command c = arm.kind(CommandKind::kResetFault);
  c.id = 78;
  ASSERT_FALSE(arm.controller.submit(c).has_value());
  std::size_t allocations = 0;
  CommandAck answer;
  for (int k = 0; k < 1000 && answer.id != 78; ++k) {
    {
      test::AllocationCounter counter;
      arm.controller.cycle(arm.rig.now_ns());
      allocations += counter.count();
    }
    arm.rig.step(arm.controller.period());
    CommandAck a;
    while (arm.controller.pop_ack(a))
      if (a.id == 78) answer = a;
  }
  ASSERT_EQ(answer.id, 78u);
  EXPECT_EQ(answer.code, AckCode::kFaultActive);
  EXPECT_NE(std::string(answer.text.data()).find("failed at wait for boot-up"), std::string::npos);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// The finding: a 100–150 ms freeze of jointd was no fault (the drives froze on their last
// setpoint, then the path resumed). The loop is judged by the time since its last cycle.
TEST(Controller, AFrozenLoopIsAnOverrunFault) {
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  VectorJ q = VectorJ::Zero(6);
  q[0] = 1.0;
  ASSERT_TRUE(arm.send(arm.move_to(q, 0.5)).accepted());
  for (int k = 0; k < 100; ++k) arm.cycle();
  arm.rig.step(0.12);  // 120 ms without a cycle: one late wake-up
  CycleTiming late;
  late.overrun = true;
  arm.controller.cycle(arm.rig.now_ns(), late);
  arm.drain();
  EXPECT_EQ(arm.controller.state(), ControllerState::kFault);
  EXPECT_EQ(arm.controller.status().fault, FaultKind::kOverrun);
  EXPECT_NEAR(arm.controller.status().fault_value, 0.124, 1e-3);
}

}  // namespace
}  // namespace jointd::daemon
namespace jointd::daemon {
namespace {

// The finding: an encoder jump of 1 000 counts made the arm move 0.025 rad at the next enable.
// A step between two samples that no motion can make is a transmission fault (the position is
// in doubt: category 0), named with its joint, also while the power is off; and a drive whose
// encoder jumped holds where its shaft is (its loop closes on the same encoder).
TEST(Controller, AnEncoderJumpIsAFaultAndMovesNothing) {
  for (const char* robot : {"puma560", "yg1"}) {
    std::string why;
    const auto f = rig::parse_fault("encoder_jump:node=1:t=0.5:counts=1000", &why);
    ASSERT_TRUE(f) << why;
    Arm arm(robot, {*f});
    ASSERT_TRUE(arm.boot());
    ASSERT_TRUE(
        arm.run_until([&] { return arm.controller.state() == ControllerState::kFault; }, 500))
        << robot;
    EXPECT_EQ(arm.controller.status().fault, FaultKind::kTransmission) << robot;
    EXPECT_EQ(arm.controller.status().fault_joint, 0) << robot;
    const VectorJ before = arm.rig.rig().arm()->state().q;
    ASSERT_TRUE(arm.send(arm.kind(CommandKind::kResetFault)).accepted()) << robot;
    ASSERT_TRUE(arm.enable()) << robot;
    for (int k = 0; k < 250; ++k) arm.cycle();
    const VectorJ after = arm.rig.rig().arm()->state().q;
    EXPECT_LT((after - before).cwiseAbs().maxCoeff(), 1e-3) << robot;
  }
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// The PUMA 560 with its incremental encoders unreferenced at power-on (the rig offsets each by
// an unknown amount) and CiA 402 homing on the index pulse for every drive.
std::string unreferenced_puma(const std::string& dir) {
  std::string s = file_text(robot_file("puma560"));
  const std::string mode = "mode: csp\n";
  for (std::size_t at = s.find(mode); at != std::string::npos; at = s.find(mode, at + 1)) {
    const std::size_t line = s.rfind('\n', at) + 1;
    const std::string indent(at - line, ' ');
    s.insert(at + mode.size(), indent + "homing: {method: 34, speed: 6, acceleration: 60}\n");
  }
  // Homing switches the drive's mode (0x6060) and reads it back (0x6061) in the cycle (in the
  // torque offset's place: the three would not fit one frame).
  const std::string rpdo = "map: [controlword, target_position, torque_offset]}";
  for (std::size_t at = s.find(rpdo); at != std::string::npos; at = s.find(rpdo, at + 1))
    s.replace(at, rpdo.size(), "map: [controlword, target_position, mode]}");
  const std::string tpdo = "map: [statusword, position_actual, torque_actual]}\n";
  for (std::size_t at = s.find(tpdo); at != std::string::npos; at = s.find(tpdo, at + 1)) {
    const std::size_t line = s.rfind('\n', at) + 1;
    const std::size_t dash = s.find('-', line);
    const std::string indent(dash - line, ' ');
    s.insert(at + tpdo.size(),
             indent + "- {number: 2, transmission_type: 1, map: [mode_display]}\n");
  }
  // The index pulse half a radian ahead of the motors' zero: a search in the positive
  // direction from the parked pose finds that mark first (an index repeats every revolution;
  // which one is home is the installer's choice, here the first one ahead).
  const std::string home = "home_position: 0}";
  for (std::size_t at = s.find(home); at != std::string::npos; at = s.find(home, at + 1))
    s.replace(at, home.size(), "home_position: 0.5}");
  const std::string plants = "\n  plants:\n";
  s.insert(s.find(plants) + plants.size(), "    incremental_encoders: unreferenced\n");
  const std::string file = dir + "/puma_unreferenced.yaml";
  std::ofstream(file) << s;
  return file;
}

TEST(Controller, IncrementalEncodersAreHomedBeforeAnyMove) {
  const std::string file = unreferenced_puma(::testing::TempDir());
  Arm arm(file);
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  Controller& controller = arm.controller;
  InProcessRig& rig = arm.rig;
  const std::vector<Event>& events = arm.events;
  const auto cycle = [&] { arm.cycle(); };
  const auto send = [&](const Command& c) { return arm.send(c); };
  ASSERT_TRUE(arm.enable());
  Command c = arm.kind(CommandKind::kEnable);
  const VectorJ truth0 = rig.rig().arm()->state().q;
  // Unreferenced: the measured joints are far from the truth, and moves are refused.
  EXPECT_GT(std::abs(controller.status().joints[0].position - truth0[0]), 1e-2);
  Command move = arm.kind(CommandKind::kMoveJoints);
  move.positions[0] = 0.2;
  CommandAck a = send(move);
  EXPECT_EQ(a.code, AckCode::kNotHomed);
  EXPECT_EQ(describe(a, controller.info()),
            "joint 1 (j1) not homed (its encoder is incremental): run jointctl home first");
  // Home: one drive after another, each to its index pulse.
  c.kind = CommandKind::kHome;
  ASSERT_TRUE(send(c).accepted());
  EXPECT_EQ(controller.status().motion, MotionState::kHoming);
  bool finished = false;
  for (int k = 0; k < 30000 && !finished; ++k) {
    cycle();

    for (const Event& e : events) finished = finished || e.kind == EventKind::kMotionFinished;
    ASSERT_NE(controller.state(), ControllerState::kFault)
        << describe(events.back(), controller.info());
  }
  ASSERT_TRUE(finished);
  // Referenced: measured = true within an encoder count (1000 counts/rev at the motor).
  const VectorJ truth = rig.rig().arm()->state().q;
  for (int j = 0; j < 6; ++j)
    EXPECT_NEAR(controller.status().joints[static_cast<std::size_t>(j)].position, truth[j], 2e-3)
        << j;
  // Each joint moved only a little (less than a motor revolution through its reducer).
  EXPECT_LT((truth - truth0).cwiseAbs().maxCoeff(), 0.2);
  // And now it moves, ending on the target in the rig's true angles.
  a = send(move);
  ASSERT_TRUE(a.accepted()) << describe(a, controller.info());
  for (int k = 0; k < 3000 && controller.status().motion != MotionState::kIdle; ++k) cycle();
  EXPECT_NEAR(rig.rig().arm()->state().q[0], 0.2, 5e-3);
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// The PUMA 560 with its holding brakes set by jointd (0x60FE:1 bit 0 in an RPDO of its own).
std::string braked_puma(const std::string& dir) {
  std::string s = file_text(robot_file("puma560"));
  const std::string rpdo = "map: [controlword, target_position, torque_offset]}\n";
  for (std::size_t at = s.find(rpdo); at != std::string::npos; at = s.find(rpdo, at + 1)) {
    const std::size_t line = s.rfind('\n', at) + 1;
    const std::string indent(s.find('-', line) - line, ' ');
    s.insert(at + rpdo.size(),
             indent + "- {number: 2, transmission_type: 1, map: [digital_outputs]}\n");
  }
  s += "controller:\n  brakes: {control: controller, release_delay: 0.05, engage_delay: 0.05}\n";
  const std::string file = dir + "/puma_braked.yaml";
  std::ofstream(file) << s;
  return file;
}

// Brakes open only once every drive holds torque, and moves wait release_delay for them; on
// disable they close while the drives still hold, engage_delay before the power goes: the
// arm never hangs on neither brake nor motor.
TEST(Controller, BrakesOpenAfterTheDrivesHoldAndCloseBeforeThePowerGoes) {
  const std::string file = braked_puma(::testing::TempDir());
  Arm arm(file);
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  const rig::ArmAxes& axes = *arm.rig.rig().arm();
  for (int j = 0; j < 6; ++j) ASSERT_TRUE(axes.brake_engaged(j));
  const VectorJ q0 = axes.state().q;
  Command c = arm.kind(CommandKind::kEnable);
  ASSERT_TRUE(arm.send(c).accepted());
  const auto enabled = [&] {
    for (int j = 0; j < 6; ++j)
      if (arm.controller.status().motors[static_cast<std::size_t>(j)].drive_state !=
          static_cast<std::uint8_t>(cia402::PowerState::kOperationEnabled))
        return false;
    return true;
  };
  ASSERT_TRUE(arm.run_until(enabled, 500));
  // The drives hold torque: the brakes open now, and only then the move may start.
  EXPECT_EQ(arm.controller.state(), ControllerState::kEnabling);
  ASSERT_TRUE(arm.run_until([&] { return !axes.brake_engaged(1); }, 5));
  const std::int64_t released = arm.rig.now_ns();
  ASSERT_TRUE(
      arm.run_until([&] { return arm.controller.state() == ControllerState::kActive; }, 100));
  EXPECT_GE(arm.rig.now_ns() - released, 50'000'000 - 4'000'000);
  // Disable at rest: the brakes close first, the drives keep holding for engage_delay.
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kDisable)).accepted());
  ASSERT_TRUE(arm.run_until([&] { return axes.brake_engaged(1); }, 5));
  const std::int64_t engaged = arm.rig.now_ns();
  EXPECT_TRUE(enabled());
  ASSERT_TRUE(arm.run_until([&] { return !enabled(); }, 100));
  EXPECT_GE(arm.rig.now_ns() - engaged, 50'000'000 - 4'000'000);
  for (int k = 0; k < 100; ++k) arm.cycle();
  // The arm never hung on neither brake nor motor: what it sags is the drive's position loop
  // taking the weight over from the brake (4.8 mrad here against 1.0 mrad when the drive opens
  // its brake with the power: it starts its loop on the weight at once; a drive that preloads
  // the holding torque before opening would close the gap — not modelled yet).
  Arm plain("puma560");
  ASSERT_TRUE(plain.boot());
  ASSERT_TRUE(plain.enable());
  for (int k = 0; k < 20; ++k) plain.cycle();
  ASSERT_TRUE(plain.send(plain.kind(CommandKind::kDisable)).accepted());
  for (int k = 0; k < 100; ++k) plain.cycle();
  const double sag_plain = (plain.rig.rig().arm()->state().q - q0).cwiseAbs().maxCoeff();
  const double sag = (axes.state().q - q0).cwiseAbs().maxCoeff();
  std::printf("sag: controller-managed brakes %.2f mrad, drive-managed %.2f mrad\n", sag * 1e3,
              sag_plain * 1e3);
  EXPECT_LT(sag, 1e-2);
  EXPECT_LT(sag_plain, 2e-3);
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// The PUMA of `file` enabled, rig fault `spec` injected, until it faulted and 50 cycles on: the
// first fault event, and whether drive 1 still holds power (category 2) or not.
struct FaultOutcome {
  bool seen = false;
  Event event;
  bool held = false;
};
FaultOutcome run_into_fault(const std::string& file, const std::string& spec) {
  FaultOutcome o;
  std::string why;
  const auto f = rig::parse_fault(spec, &why);
  EXPECT_TRUE(f) << why;
  if (!f) return o;
  Arm arm(file, {*f});
  if (!arm.boot() || !arm.enable() ||
      !arm.run_until([&] { return arm.controller.state() == ControllerState::kFault; }, 1500))
    return o;
  for (int k = 0; k < 50; ++k) arm.cycle();
  for (const Event& e : arm.events)
    if (e.kind == EventKind::kFault && !o.seen) {
      o.seen = true;
      o.event = e;
    }
  o.held = arm.controller.status().motors[0].drive_state ==
           static_cast<std::uint8_t>(cia402::PowerState::kOperationEnabled);
  return o;
}

// A drive fault's reaction may depend on its EMCY class: an over-temperature stops on the path
// and holds (category 2), while an over-current keeps the default (category 1: power off).
TEST(Controller, ADriveFaultReactsByItsEmcyClass) {
  const std::string text = file_text(robot_file("puma560"));
  const std::string file = ::testing::TempDir() + "/puma_emcy_classes.yaml";
  std::ofstream(file) << text
                      << "safety:\n  reactions:\n    drive_fault:\n      category: 1\n"
                         "      emcy_classes: {temperature: {category: 2, path: true}}\n";
  for (const auto& [code, category] : {std::pair{"0x4310", 2}, std::pair{"0x2310", 1}}) {
    const FaultOutcome o =
        run_into_fault(file, std::string("drive_fault:node=2:t=3:for=5:code=") + code);
    ASSERT_TRUE(o.seen) << code;
    EXPECT_EQ(o.event.category, category) << code;
    // Category 2 keeps the other drives powered, holding; category 1 powers them off.
    EXPECT_EQ(o.held, category == 2) << code;
  }
}

TEST(ControllerConfig, AnUnknownEmcyClassIsNamedWithAHint) {
  const std::string text = file_text(robot_file("puma560"));
  const std::string file = ::testing::TempDir() + "/puma_bad_class.yaml";
  std::ofstream(file) << text
                      << "safety:\n  reactions:\n    drive_fault:\n"
                         "      emcy_classes: {temprature: {category: 2}}\n";
  try {
    (void)load_controller_config(file);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'temperature'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// A reaction per node: the wrist's drive (j4) going silent holds the arm (category 2: the others
// stop on the path and stay powered), while the shoulder's (j2) keeps the default (category 1).
TEST(Controller, ACommunicationFaultReactsByItsDrive) {
  const std::string file = ::testing::TempDir() + "/puma_comm_by_drive.yaml";
  std::ofstream(file) << file_text(robot_file("puma560"))
                      << "safety:\n  reactions:\n    communication:\n      category: 1\n"
                         "      drives: {j4: {category: 2, path: true}}\n";
  ASSERT_TRUE(load_controller_config(file)
                  .reaction_by_drive[static_cast<std::size_t>(FaultKind::kCommunication)][3]);
  for (const auto& [node, category] : {std::pair{4, 2}, std::pair{2, 1}}) {
    const FaultOutcome o = run_into_fault(file, "silent:node=" + std::to_string(node) + ":t=3");
    ASSERT_TRUE(o.seen) << "node " << node;
    EXPECT_EQ(o.event.fault, FaultKind::kCommunication);
    EXPECT_EQ(o.event.joint, node - 1);
    EXPECT_EQ(o.event.category, category) << "node " << node;
    EXPECT_EQ(o.held, category == 2) << "node " << node;
  }
}

TEST(ControllerConfig, AReactionForADriveThatIsNotThereIsNamedWithAHint) {
  const std::string file = ::testing::TempDir() + "/puma_bad_drive_reaction.yaml";
  std::ofstream(file) << file_text(robot_file("puma560"))
                      << "safety:\n  reactions:\n    communication:\n"
                         "      drives: {j44: {category: 2}}\n";
  try {
    (void)load_controller_config(file);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("safety.reactions.communication.drives"), std::string::npos) << what;
    EXPECT_NE(what.find("j44"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'j4'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jointd::daemon

namespace jointd::daemon {
namespace {

// The finding: with jointsim --realtime at full speed, velocity_limit faults out of nothing —
// a drive samples its position on its own clock, so the time between two samples the loop sees
// is the period ± a drive step, and a raw difference read 0.75–1.34× the true speed (over the
// 25 % margin). Here the rig runs 3 ms, then 5 ms, ... between cycles (the same period on
// average): a full-speed move of every joint ends on target with no fault (the supervisor judges
// the slope over 8 cycles, not one sample's difference).
TEST_P(MovesShippedArm, AFullSpeedMoveSampledOffTheCycleGridIsNoOverspeed) {
  Arm arm(GetParam());
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  ASSERT_TRUE(arm.enable());
  const auto& cfg = arm.controller.config();
  const int n = cfg.robot.nq;
  VectorJ target(n);
  for (int j = 0; j < n; ++j) {
    const auto& l = cfg.robot.joints[static_cast<std::size_t>(j)].limits;
    target[j] = l.position_max - 0.1;  // far: every joint reaches its top speed
  }
  if (GetParam() == "yg1") target << 1.0, 0.2, 0.45, 1.0, 1.0;  // inside the coupled limits
  const CommandAck a = arm.send(arm.move_to(target, 1.0));
  ASSERT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  double top = 0;  // the rig's true joint speed over the joint's limit
  bool done = false;
  for (int k = 0; k < 5000 && !done; ++k) {
    arm.controller.cycle(arm.rig.now_ns());
    arm.rig.step(cfg.period + (k % 2 == 0 ? -0.001 : 0.001));
    arm.drain();
    for (int j = 0; j < n; ++j)
      top = std::max(top, std::abs(arm.truth_velocity()[j]) /
                              cfg.robot.joints[static_cast<std::size_t>(j)].limits.velocity);
    done = arm.saw(EventKind::kMotionFinished) || arm.saw(EventKind::kFault);
  }
  EXPECT_FALSE(arm.saw(EventKind::kFault)) << "state " << to_string(arm.controller.state());
  EXPECT_TRUE(arm.saw(EventKind::kMotionFinished));
  EXPECT_GT(top, 0.9);  // it did run at full speed
  std::printf("%s: top true speed %.2f of the limit, sampled 3 / 5 ms apart\n", GetParam().c_str(),
              top);
}

}  // namespace
}  // namespace jointd::daemon
