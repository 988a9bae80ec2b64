// The step test in the controller (CommandKind::kStep) against the rig, in virtual time: the
// rig's DC axis — the PUMA 560's waist at 1 kHz driven by jointd's PD through a cst drive, the
// book's loop (4-22) with the current loop cancelling the back-EMF — answers a position step
// with the overshoot and period (4-24)/(4-25) predict; a velocity step; stops during a step; and
// every refusal with its sentence, nothing changed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "control/tuning/dc_position_loop.hpp"
#include "control/tuning/step_response.hpp"
#include "controller_config/servo_gains.hpp"
#include "daemon/command_check.hpp"
#include "tests/daemon/support/arm.hpp"

namespace jointd::daemon {

using namespace protocol;

namespace {

namespace tuning = control::tuning;

// puma560_1khz with j1 closed by jointd's PD through a cst drive (target_torque in its RPDO):
// Pgain K (N·m/rad at the motor) and Dgain chosen for ω0 ≈ 7 rad/s, ξ ≈ 0.25 at the rest pose
// (J 1.01e-3 kg·m² at the motor) — slow against the drive train's spring (ω_mech ≈ 97 rad/s
// there) and against the loop's delay τ (the sample's age, the zero-order hold, the current
// loop: ≈ 2.5 ms measured), which takes ≈ ω0τ/2 off ξ: at ω0 9.2 the overshoot came out 4 %
// above (4-25)'s, at 7 rad/s less.
std::string dc_axis_file() {
  std::string text = file_text(robot_file("puma560_1khz"));
  const std::string j1 = "        - name: j1\n          node: 1\n          mode: csp\n";
  EXPECT_NE(text.find(j1), std::string::npos);
  text.replace(text.find(j1), j1.size(),
               "        - name: j1\n          node: 1\n          mode: cst\n");
  const std::string map = "map: [controlword, target_position]";
  text.replace(text.find(map), map.size(), "map: [controlword, target_torque]");
  text += "controller:\n  pid:\n    j1: {Pgain: 0.0495, Dgain: 0.00204}\n";
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/step_dc_axis.yaml";
  std::ofstream(path) << text;
  return path;
}

Command step(const Arm& arm, int joint, double amplitude, double duration,
             StepMode mode = StepMode::kPosition) {
  Command c = arm.kind(CommandKind::kStep);
  c.step_joint = joint;
  c.step_amplitude = amplitude;
  c.step_duration = duration;
  c.step_mode = mode;
  return c;
}

// Cycles through the step's window, recording joint j as jointctl step does (from the status
// the recorder copies): t from the cycle that took the step.
std::vector<tuning::StepSample> run_step(Arm& arm, int j, bool velocity = false) {
  std::vector<tuning::StepSample> s;
  const std::int64_t t0 = arm.controller.status().stamp_ns;
  while (arm.controller.status().motion == MotionState::kStepping) {
    const Status& st = arm.controller.status();
    const auto& js = st.joints[static_cast<std::size_t>(j)];
    s.push_back({static_cast<double>(st.stamp_ns - t0) * 1e-9,
                 velocity ? js.velocity : js.position});
    arm.cycle();
  }
  return s;
}

TEST(ControllerStep, TheDcAxisAnswersAsFourTwentyFourAndFive) {
  Arm arm(dc_axis_file());
  ASSERT_TRUE(arm.boot()) << arm.controller.boot_report();
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 500; ++k) arm.cycle();  // at rest (0.5 s)
  const VectorJ pose = arm.measured();
  const double from = arm.setpoint()[0];
  // The model at this pose: (4-24), (4-25) with K = Pgain, C = f + Dgain.
  const std::vector<AxisGains> rows = servo_gains(arm.controller.config(), &pose);
  ASSERT_EQ(rows[0].loop, AxisGains::Loop::kDcTorque);
  ASSERT_TRUE(rows[0].dc);
  const tuning::DcLoop loop = *rows[0].dc;
  const tuning::SecondOrderStep model = tuning::second_order_step(loop.omega0, loop.xi);

  const double amplitude = 0.02;  // rad; the bound is half of min_following_error
  const CommandAck a = arm.send(step(arm, 0, amplitude, 5.0));
  ASSERT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  ASSERT_EQ(arm.controller.status().motion, MotionState::kStepping);
  EXPECT_NEAR(arm.setpoint()[0], from + amplitude, 1e-12);  // past the planner: at once
  const std::vector<tuning::StepSample> s = run_step(arm, 0);
  const auto f = tuning::analyse_step(s, pose[0], from + amplitude);
  ASSERT_TRUE(f);
  ASSERT_TRUE(f->period && f->xi && f->omega0);
  std::printf(
      "DC axis (puma560_1khz j1, PD torque, J %.4g kg m2, K %.4g, C %.4g): measured overshoot "
      "%.4f period %.4f s rise %.4f s settling %.4f s sse %.3g rad omega0 %.3f xi %.4f; "
      "(4-24)/(4-25): overshoot %.4f period %.4f s omega0 %.3f xi %.4f\n",
      loop.J, loop.K, loop.C, f->overshoot, *f->period, f->rise_time.value_or(0),
      f->settling_time.value_or(0), f->steady_state_error, *f->omega0, *f->xi, model.overshoot,
      model.period, loop.omega0, loop.xi);
  EXPECT_NEAR(f->overshoot, model.overshoot, 0.05 * model.overshoot);
  EXPECT_NEAR(*f->period, model.period, 0.05 * model.period);
  EXPECT_NEAR(*f->omega0, loop.omega0, 0.05 * loop.omega0);
  EXPECT_NEAR(*f->xi, loop.xi, 0.1 * loop.xi);
  EXPECT_TRUE(f->settled_in_record);
  EXPECT_LT(std::abs(f->steady_state_error), 0.02 * amplitude);
  // The window closed: holding the step, active, no fault; the rig's true angle on it.
  EXPECT_EQ(arm.controller.state(), ControllerState::kActive);
  EXPECT_EQ(arm.controller.status().motion, MotionState::kIdle);
  EXPECT_TRUE(arm.saw(EventKind::kMotionFinished));
  EXPECT_FALSE(arm.saw(EventKind::kFault));
  EXPECT_NEAR(arm.truth()[0], from + amplitude, 0.02 * amplitude);
  // The next move plans from the step's setpoint: no jump.
  VectorJ back = arm.setpoint();
  back[0] = from;
  ASSERT_TRUE(arm.send(arm.move_to(back, 0.5)).accepted());
  EXPECT_TRUE(arm.run_until([&] { return arm.saw(EventKind::kMotionFinished); }, 5000));
  EXPECT_FALSE(arm.saw(EventKind::kFault));
}

TEST(ControllerStep, AStiffenedGainStepsFasterAsTheModelSays) {
  // Twice Pgain: ω0 × √2 (4-24), ξ / √2 (4-25) — the next step's response says so.
  std::string text = file_text(dc_axis_file());
  const std::string gains = "j1: {Pgain: 0.0495, Dgain: 0.00204}";
  text.replace(text.find(gains), gains.size(), "j1: {Pgain: 0.099, Dgain: 0.00204}");
  const std::string path = std::string(JOINTD_BINARY_DIR) + "/step_dc_axis_stiff.yaml";
  std::ofstream(path) << text;
  Arm arm(path);
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 500; ++k) arm.cycle();
  const VectorJ pose = arm.measured();
  const tuning::DcLoop loop = *servo_gains(arm.controller.config(), &pose)[0].dc;
  ASSERT_TRUE(arm.send(step(arm, 0, 0.02, 3.0)).accepted());
  const auto f = tuning::analyse_step(run_step(arm, 0), pose[0], arm.setpoint()[0]);
  ASSERT_TRUE(f && f->omega0 && f->xi);
  std::printf("stiffened: measured omega0 %.3f xi %.4f, model %.3f %.4f\n", *f->omega0, *f->xi,
              loop.omega0, loop.xi);
  EXPECT_NEAR(*f->omega0, loop.omega0, 0.05 * loop.omega0);
  EXPECT_NEAR(*f->xi, loop.xi, 0.15 * loop.xi);
}

TEST(ControllerStep, AVelocityStepHoldsTheSpeedThenStopsOnTheLimits) {
  Arm arm(dc_axis_file());
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 300; ++k) arm.cycle();
  const double from = arm.setpoint()[0];
  const CommandAck a = arm.send(step(arm, 0, 0.1, 3.0, StepMode::kVelocity));
  ASSERT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  const std::vector<tuning::StepSample> s = run_step(arm, 0, true);
  const auto f = tuning::analyse_step(s, 0.0, 0.1);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->final, 0.1, 0.005);  // the joint runs at the stepped speed
  EXPECT_GT(f->overshoot, 0.0);
  // Then the jerk-limited stop: active, at rest, about 0.2 rad further, no fault.
  EXPECT_TRUE(arm.run_until(
      [&] {
        return arm.controller.state() == ControllerState::kActive &&
               arm.controller.status().motion == MotionState::kIdle;
      },
      3000));
  EXPECT_FALSE(arm.saw(EventKind::kFault));
  EXPECT_NEAR(arm.setpoint()[0] - from, 0.3, 0.03);  // 3 s at 0.1 rad/s and the stop
}

TEST(ControllerStep, StopDuringAStepHoldsWhereTheStepHasTheJoint) {
  Arm arm(dc_axis_file());
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 300; ++k) arm.cycle();
  // A position step: the stop holds its setpoint (no jump back to before the step).
  const double from = arm.setpoint()[0];
  ASSERT_TRUE(arm.send(step(arm, 0, 0.01, 2.0)).accepted());
  for (int k = 0; k < 100; ++k) arm.cycle();
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kStop)).accepted());
  EXPECT_TRUE(arm.run_until(
      [&] { return arm.controller.status().motion == MotionState::kIdle; }, 100));
  EXPECT_EQ(arm.controller.state(), ControllerState::kActive);
  EXPECT_NEAR(arm.setpoint()[0], from + 0.01, 1e-9);
  // A velocity step: braked to rest with the jerk limits, the setpoint continuous.
  for (int k = 0; k < 2000; ++k) arm.cycle();
  ASSERT_TRUE(arm.send(step(arm, 0, 0.3, 2.0, StepMode::kVelocity)).accepted());
  for (int k = 0; k < 300; ++k) arm.cycle();
  double before = arm.setpoint()[0], worst_jump = 0;
  ASSERT_TRUE(arm.send(arm.kind(CommandKind::kDisable)).accepted());
  const bool off = arm.run_until(
      [&] {
        worst_jump = std::max(worst_jump, std::abs(arm.setpoint()[0] - before));
        before = arm.setpoint()[0];
        return arm.controller.state() == ControllerState::kInactive;
      },
      3000);
  EXPECT_TRUE(off);
  EXPECT_LT(worst_jump, 0.3 * 0.001 * 1.5);  // never more than a cycle at the step's speed
  EXPECT_FALSE(arm.saw(EventKind::kFault));
}

TEST(ControllerStep, RefusedWithTheReasonAndNothingChanged) {
  Arm arm(dc_axis_file());
  ASSERT_TRUE(arm.boot());
  const ControllerInfo& info = arm.controller.info();
  // Not enabled.
  CommandAck a = arm.send(step(arm, 0, 0.01, 1.0));
  EXPECT_EQ(a.code, AckCode::kWrongState);
  EXPECT_EQ(describe(a, info),
            "step is not possible in state inactive (enable it first: jointctl enable)");
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 300; ++k) arm.cycle();
  const VectorJ sp = arm.setpoint();
  // Too large: above half the following-error limit at rest (0.1 rad: the default).
  a = arm.send(step(arm, 1, 0.06, 1.0));
  EXPECT_EQ(a.code, AckCode::kStepTooLarge);
  EXPECT_EQ(describe(a, info),
            "joint 2 (j2): step 0.06 above 0.05, half the following-error limit at rest 0.1 "
            "(safety: min_following_error)");
  a = arm.send(step(arm, 0, 1.5, 1.0, StepMode::kVelocity));
  EXPECT_EQ(a.code, AckCode::kStepTooLarge);
  EXPECT_EQ(describe(a, info),
            "joint 1 (j1): velocity step 1.5 above 1.25, half the joint's velocity limit 2.5");
  // Where it would end: outside the joint's range (j1: ±160°).
  a = arm.send(step(arm, 0, 1.0, 3.0, StepMode::kVelocity));
  EXPECT_EQ(a.code, AckCode::kStepOutsideLimits);
  EXPECT_NE(describe(a, info).find("joint 1 (j1): the step would end at 3.2"), std::string::npos)
      << describe(a, info);
  // Bad shape: no joint 7, zero, a duration out of range.
  a = arm.send(step(arm, 6, 0.01, 1.0));
  EXPECT_EQ(a.code, AckCode::kBadShape);
  EXPECT_EQ(describe(a, info), "step: joint 7 outside 1..6");
  a = arm.send(step(arm, 0, 0.0, 1.0));
  EXPECT_EQ(describe(a, info), "joint 1 (j1): step amplitude 0: expected a finite number, not 0");
  a = arm.send(step(arm, 0, 0.01, 11.0));
  EXPECT_EQ(describe(a, info), "step duration 11 s outside (0, 10]");
  // While moving.
  VectorJ target = sp;
  target[2] += 0.3;
  ASSERT_TRUE(arm.send(arm.move_to(target, 0.5)).accepted());
  for (int k = 0; k < 50; ++k) arm.cycle();
  a = arm.send(step(arm, 0, 0.01, 1.0));
  EXPECT_EQ(a.code, AckCode::kNotAtRest);
  EXPECT_EQ(describe(a, info), "the arm is moving: a step starts from rest (wait, or stop first)");
  ASSERT_TRUE(arm.run_until([&] { return arm.saw(EventKind::kMotionFinished); }, 5000));
  // Right after the move the arm still swings: not at rest.
  a = arm.send(step(arm, 0, 0.01, 1.0), 1);
  if (a.code != AckCode::kAccepted) {
    EXPECT_EQ(a.code, AckCode::kNotAtRest);
    EXPECT_NE(describe(a, info).find("still moves"), std::string::npos) << describe(a, info);
  }
  EXPECT_FALSE(arm.saw(EventKind::kFault));
}

TEST(ControllerStep, TheCspPumaTakesAStepWithEverySupervisionOn) {
  // The shipped PUMA (csp at 250 Hz): the drive's own loop answers; nothing faults.
  Arm arm("puma560");
  ASSERT_TRUE(arm.boot());
  ASSERT_TRUE(arm.enable());
  for (int k = 0; k < 100; ++k) arm.cycle();
  const double from = arm.setpoint()[1], at = arm.measured()[1];
  const CommandAck a = arm.send(step(arm, 1, 0.01, 1.0));
  ASSERT_TRUE(a.accepted()) << describe(a, arm.controller.info());
  const auto f = tuning::analyse_step(run_step(arm, 1), at, from + 0.01);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->final, from + 0.01, 1e-3);
  EXPECT_FALSE(arm.saw(EventKind::kFault));
  EXPECT_EQ(arm.controller.state(), ControllerState::kActive);
}

}  // namespace
}  // namespace jointd::daemon
