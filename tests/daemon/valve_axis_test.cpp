// The valve as an axis drive (daemon/valve_axis.hpp): state and request mapping, unit by unit,
// and then hydraulic2 driven by the controller on the in-process rig — its two CiA 408 valves
// in spool closed loop, jointd's PID on the piston transducers — measured in the rig's TRUE
// piston positions.
#include "daemon/valve_axis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "daemon/command_check.hpp"
#include "tests/daemon/support/arm.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

using cia402::DriveRequest;
using cia402::PowerState;
using cia408::DeviceState;
using cia408::ValveRequest;

TEST(ValveAxis, DeviceStatesReadAsThePowerStatesTheLifecycleWaitsFor) {
  EXPECT_EQ(power_state(DeviceState::kActive), PowerState::kOperationEnabled);
  EXPECT_EQ(power_state(DeviceState::kHold), PowerState::kSwitchedOn);
  EXPECT_EQ(power_state(DeviceState::kDisabled), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(power_state(DeviceState::kInit), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(power_state(DeviceState::kNotReady), PowerState::kNotReadyToSwitchOn);
  EXPECT_EQ(power_state(DeviceState::kFaultDisabled), PowerState::kFault);
  EXPECT_EQ(power_state(DeviceState::kFaultHold), PowerState::kFault);
  EXPECT_EQ(power_state(DeviceState::kFaultReaction), PowerState::kFaultReactionActive);
}

TEST(ValveAxis, AQuickStopIsHoldAndTheEffortIsTheSpool) {
  EXPECT_EQ(valve_request(DriveRequest::kOperationEnabled), ValveRequest::kActive);
  EXPECT_EQ(valve_request(DriveRequest::kQuickStop), ValveRequest::kHold);
  EXPECT_EQ(valve_request(DriveRequest::kSwitchedOn), ValveRequest::kHold);
  EXPECT_EQ(valve_request(DriveRequest::kDisabled), ValveRequest::kDisabled);
  cia402::DriveCommand dc;
  dc.request = DriveRequest::kOperationEnabled;
  dc.torque = -0.4;
  dc.position = 0.12;
  const cia408::ValveCommand v = as_valve_command(dc);
  EXPECT_EQ(v.request, ValveRequest::kActive);
  EXPECT_EQ(v.spool, -0.4);
  EXPECT_EQ(v.position, 0.12);
  cia408::ValveFeedback f;
  f.state = DeviceState::kActive;
  f.position = 0.031;
  f.spool = 0.25;
  const cia402::DriveFeedback d = as_drive_feedback(f);
  EXPECT_EQ(d.state, PowerState::kOperationEnabled);
  EXPECT_EQ(d.position, 0.031);
  EXPECT_EQ(d.torque, 0.25);
}

struct HydraulicMove {
  VectorJ end_error;                // true piston positions − target, m
  double worst_following = 0;       // |setpoint − measured| during the move, m (reported)
  double worst_past_limit = -INFINITY;  // true q − the limit it moves toward, m
  bool finished = false, faulted = false;
};

// Through a waypoint to a target, at speed_scale 0.6 (the valves' flow at full spool, 0.32 and
// 0.42 m/s, is below the file's 0.4 / 0.5 m/s limits: a hydraulic axis is as fast as its oil).
HydraulicMove move_hydraulic(const std::string& robot, const VectorJ& waypoint,
                             const VectorJ& target) {
  Arm arm(robot);
  HydraulicMove out;
  if (!arm.boot()) {
    ADD_FAILURE() << arm.controller.boot_report();
    return out;
  }
  if (!arm.enable()) {
    ADD_FAILURE() << "not active";
    return out;
  }
  const auto& cfg = arm.controller.config();
  const int n = cfg.robot.nq;
  Command c = arm.move_to(target, 0.6);
  c.waypoint_count = 1;
  for (int j = 0; j < n; ++j) c.waypoints[0][static_cast<std::size_t>(j)] = waypoint[j];
  const CommandAck a = arm.send(c);
  EXPECT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  // The true joint positions: the coupled hydraulic arm's pistons, or each node's own plant
  // (the rig's nodes in the file's order; no transmission: the motor is the joint).
  const auto* h = arm.rig.rig().hydraulic_arm();
  const auto truth = [&] {
    if (h) return VectorJ(h->state().q);
    VectorJ q(n);
    for (int j = 0; j < n; ++j) {
      const DriveBinding& d = cfg.drives[static_cast<std::size_t>(j)];
      q[j] = arm.rig.rig().rig(d.bus).plant(d.node).measure().position;
    }
    return q;
  };
  for (int k = 0; k < 5000; ++k) {
    arm.cycle();
    const Status& s = arm.controller.status();
    for (int j = 0; j < n; ++j) {
      const auto u = static_cast<std::size_t>(j);
      out.worst_following = std::max(out.worst_following, std::abs(s.joints[u].following_error));
      const auto& l = cfg.robot.joints[u].limits;
      const double q = truth()[j];
      out.worst_past_limit =
          std::max({out.worst_past_limit, q - l.position_max, l.position_min - q});
    }
    if (s.state == ControllerState::kFault) {
      out.faulted = true;
      ADD_FAILURE() << "fault " << to_string(s.fault);
      break;
    }
    for (const Event& e : arm.events)
      if (e.kind == EventKind::kMotionFinished) out.finished = true;
    if (out.finished) break;
  }
  // Settle: the piston on its target within the transducer's resolution after the move.
  arm.run_until([] { return false; }, 250);
  out.end_error = truth() - target;
  return out;
}

TEST(ValveAxis, Hydraulic2MovesThroughAWaypointAndEndsOnTargetInTheTruePistonPositions) {
  VectorJ waypoint(2), target(2);
  waypoint << 0.15, -0.2;
  target << -0.1, 0.22;
  const HydraulicMove m = move_hydraulic("hydraulic2", waypoint, target);
  EXPECT_TRUE(m.finished);
  EXPECT_FALSE(m.faulted);
  for (int j = 0; j < 2; ++j) EXPECT_LT(std::abs(m.end_error[j]), 0.5e-3) << j;
  EXPECT_LT(m.worst_past_limit, 0.0) << "a piston passed its limit";
  std::printf("hydraulic2: end error %.3f / %.3f mm (true pistons), worst following error %.2f mm\n",
              m.end_error[0] * 1e3, m.end_error[1] * 1e3, m.worst_following * 1e3);
}

// The mixed arm: a hydraulic lift and reach (the reach's piston read by a CiA 406 encoder node)
// with an electric wrist (CiA 402, csp), one file, one bus, one cycle, one supervisor.
TEST(ValveAxis, TheMixedArmMovesThroughAWaypointAndEndsOnTargetInTheTrueJointPositions) {
  VectorJ waypoint(3), target(3);
  waypoint << 0.1, 0.15, 1.0;
  target << -0.12, -0.2, -0.8;
  const HydraulicMove m = move_hydraulic("mixed3", waypoint, target);
  EXPECT_TRUE(m.finished);
  EXPECT_FALSE(m.faulted);
  EXPECT_LT(std::abs(m.end_error[0]), 0.5e-3);
  EXPECT_LT(std::abs(m.end_error[1]), 0.5e-3);
  EXPECT_LT(std::abs(m.end_error[2]), 1e-3) << "the electric wrist, rad";
  EXPECT_LT(m.worst_past_limit, 0.0) << "a joint passed its limit";
  std::printf("mixed3: end error %.3f / %.3f mm, %.3f mrad (true joints), worst following error "
              "%.2f mm or mrad\n",
              m.end_error[0] * 1e3, m.end_error[1] * 1e3, m.end_error[2] * 1e3,
              m.worst_following * 1e3);
}

// A valve fault mid-move on hydraulic2 (the lift's valve, node 1): the fault named, and both
// pistons at rest afterwards in the rig's true positions.
struct ValveFaultOutcome {
  FaultKind fault = FaultKind::kNone;
  std::string text;            // the fault event as the journal prints it
  double speed_after = INFINITY;  // the true pistons' fastest speed 1 s after the fault, m/s
};

ValveFaultOutcome valve_fault_mid_move(const std::string& spec,
                                       const std::string& robot = "hydraulic2") {
  Arm arm(robot);
  ValveFaultOutcome out;
  if (!arm.boot() || !arm.enable()) {
    ADD_FAILURE() << "no start";
    return out;
  }
  const int n = arm.controller.config().robot.nq;
  VectorJ target = VectorJ::Zero(n);
  target[0] = 0.2;
  target[1] = 0.25;
  EXPECT_TRUE(arm.send(arm.move_to(target, 0.6)).accepted());
  arm.run_until([&] { return arm.controller.status().trajectory_time > 0.4; }, 2000);
  std::string why;
  auto f = rig::parse_fault(spec, &why);
  if (!f) {
    ADD_FAILURE() << why;
    return out;
  }
  f->t = static_cast<double>(arm.rig.now_ns()) * 1e-9;
  arm.rig.rig().rig(0).add_fault(*f);
  arm.events.clear();
  arm.run_until([&] { return arm.controller.state() == ControllerState::kFault; }, 500);
  arm.run_until([] { return false; }, 500);  // 1 s
  out.fault = arm.controller.status().fault;
  for (const Event& e : arm.events)
    if (e.kind == EventKind::kFault && out.text.empty()) out.text = describe(e, arm.controller.info());
  const auto* h = arm.rig.rig().hydraulic_arm();
  out.speed_after = 0.0;
  for (int j = 0; j < 2; ++j) {
    const DriveBinding& d = arm.controller.config().drives[static_cast<std::size_t>(j)];
    out.speed_after =
        std::max(out.speed_after,
                 std::abs(h ? h->state().qd[j]
                            : arm.rig.rig().rig(d.bus).plant(d.node).measure().velocity));
  }
  return out;
}

TEST(ValveAxis, EachValveFaultStopsTheArmWithItsCauseNamed) {
  struct Case {
    const char* spec;
    FaultKind kind;
    const char* named;  // in the fault's text
  };
  for (const Case& c :
       {Case{"supply_loss:node=1", FaultKind::kPressureLoss, "0xFF01 (device specific (0xFFxx): supply pressure low)"},
        Case{"valve_stuck:node=1", FaultKind::kDriveFault, "spool stuck"},
        Case{"transducer_failure:node=1", FaultKind::kDriveFault, "position transducer failure"},
        Case{"silent:node=1", FaultKind::kCommunication, "communication on joint 1 (lift)"}}) {
    const ValveFaultOutcome o = valve_fault_mid_move(c.spec);
    EXPECT_EQ(o.fault, c.kind) << c.spec << ": " << o.text;
    EXPECT_NE(o.text.find(c.named), std::string::npos) << c.spec << ": " << o.text;
    EXPECT_LT(o.speed_after, 1e-3) << c.spec << ": the pistons still move";
    std::printf("%-28s %s; pistons at %.2g m/s 1 s later\n", c.spec, o.text.c_str(),
                o.speed_after);
  }
}

// mixed3's reach is read by a CiA 406 encoder node (node 12): its failure or silence is the
// reach's fault, though the reach's valve stays ACTIVE on the frozen reading.
TEST(ValveAxis, TheEncoderNodeOfAPistonIsSupervisedAsItsAxis) {
  const ValveFaultOutcome failed = valve_fault_mid_move("transducer_failure:node=12", "mixed3");
  EXPECT_EQ(failed.fault, FaultKind::kDriveFault) << failed.text;
  EXPECT_NE(failed.text.find("on joint 2 (reach): code 0x7300"), std::string::npos) << failed.text;
  EXPECT_LT(failed.speed_after, 1e-3);
  const ValveFaultOutcome silent = valve_fault_mid_move("silent:node=12", "mixed3");
  EXPECT_EQ(silent.fault, FaultKind::kCommunication) << silent.text;
  EXPECT_NE(silent.text.find("on joint 2 (reach)"), std::string::npos) << silent.text;
  EXPECT_LT(silent.speed_after, 1e-3);
  std::printf("%s\n%s\n", failed.text.c_str(), silent.text.c_str());
}

}  // namespace
}  // namespace jointd::daemon
