// The rig a robot file describes as rig/sim/rig_loader.cpp reads it: the single-axis drives when
// the file's drives: plants: says nothing about them: the amplifier must follow a torque command
// (the old default current loop rang between the voltage limits and the motor went either way —
// issue 11's wrong-way first move).
#include "rig/sim/rig_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "config/diagnostics.hpp"

namespace jointd::rig {
namespace {

constexpr const char* kOneDrive =
    "canopen:\n"
    "  cycle_rate: 250\n"
    "  buses:\n"
    "    - name: can0\n"
    "      uri: loopback://one\n"
    "      drives:\n"
    "        - name: waist\n"
    "          node: 1\n"
    "          scaling: {counts_per_rev: 131072, rated_torque: 20}\n";

// Largest current swing over the last half of 200 steps of 0.5 ms under a constant command.
double ringing(const DcMotorParams& m, const CurrentLoopParams& loop, double torque) {
  DcMotorAxisState s;
  const AmplifierCommand cmd{AmplifierMode::kCurrent, torque_to_current(m, torque)};
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < 200; ++k) {
    s.velocity = 0.0;  // the shaft held: only the electrical loop
    dc_motor_axis_step(m, loop, s, cmd, 0.0, 5e-4);
    if (k >= 100) {
      lo = std::min(lo, s.electrical.current);
      hi = std::max(hi, s.electrical.current);
    }
  }
  return hi - lo;
}

TEST(RigLoader, DefaultDriveAmplifierFollowsTheTorqueCommand) {
  const RigConfig c = load_rig_string(kOneDrive);
  ASSERT_EQ(c.drives.size(), 1u);
  const RigDrive& d = c.drives[0];
  EXPECT_DOUBLE_EQ(d.default_max_torque, 60.0) << "3 × the rated torque";
  EXPECT_FALSE(d.max_torque) << "the file gives none";
  DcMotorAxisState s;
  const AmplifierCommand cmd{AmplifierMode::kCurrent, torque_to_current(d.motor, 0.5)};
  dc_motor_axis_step(d.motor, d.current_loop, s, cmd, 0.0, 5e-4);
  EXPECT_NEAR(d.motor.torque_constant * s.electrical.current, 0.5, 1e-9);
  EXPECT_LT(ringing(d.motor, d.current_loop, 0.5), 1e-9);
  // The old default (kp 1 V/A, ki 1000 V/(A·s) on 1 Ω with no inductance: a pole at −1.28 per
  // step) rings from rail to rail: kept here as the reason for the default.
  EXPECT_GT(ringing(d.motor, {1.0, 1000.0}, 0.5), 40.0);
}

std::string robot_file(const std::string& name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

std::string error_of(const std::string& text) {
  try {
    load_rig_string(text, "t.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

// mixed3 (issue 15: its rig: drives: moved into drives: plants: drives:, the axes' motor keys):
// each drive's plant as the file says, no coupled arm, the rig's step.
TEST(RigLoader, MixedArmDrivesTakeTheirOwnPlants) {
  const RigConfig c = load_rig(robot_file("mixed3"));
  ASSERT_TRUE(c.model);
  ASSERT_TRUE(c.plants);
  EXPECT_TRUE(c.plants->axes.empty());
  EXPECT_DOUBLE_EQ(c.step_s, 1.0e-4);
  ASSERT_EQ(c.drives.size(), 4u);  // lift, reach, wrist, reach_scale
  const RigDrive& lift = c.drives[0];
  EXPECT_EQ(lift.plant, RigDrive::Plant::kHydraulic);
  EXPECT_DOUBLE_EQ(lift.hydraulic.piston_area, 3.1e-3);
  EXPECT_DOUBLE_EQ(lift.hydraulic.mass, 480.0);
  EXPECT_DOUBLE_EQ(c.drives[1].hydraulic.stroke, 0.6);
  const RigDrive& wrist = c.drives[2];
  EXPECT_EQ(wrist.plant, RigDrive::Plant::kDcMotor);
  EXPECT_DOUBLE_EQ(wrist.motor.resistance, 1.3);
  EXPECT_DOUBLE_EQ(wrist.motor.inductance, 0.0);
  EXPECT_DOUBLE_EQ(wrist.motor.rotor_inertia, 0.05);
  EXPECT_DOUBLE_EQ(wrist.motor.viscous_friction, 1.0e-3);
  EXPECT_DOUBLE_EQ(wrist.motor.current_limit, 17.0);
  EXPECT_EQ(wrist.max_torque, 1.8);
  EXPECT_EQ(wrist.position_p, 30.0);
  EXPECT_EQ(wrist.velocity_p, 5.0);
  EXPECT_EQ(wrist.velocity_i, 50.0);
  EXPECT_EQ(c.drives[3].plant, RigDrive::Plant::kDcMotor) << "the encoder node: no entry";
}

// The old top-level rig: is refused where it stands, naming the new place; so is a drive entry
// that names no canopen drive, and the axes' motor keys are the only ones.
TEST(RigLoader, OldRigSectionAndUnknownNamesAreRefusedWithTheirPlace) {
  const std::string text = std::string(kOneDrive) + "rig:\n  step: 0.001\n";
  EXPECT_NE(error_of(text).find("t.yaml:11:3: rig: expected the rig's settings under drives: "
                                "plants: (step, incremental_encoders, drives:"),
            std::string::npos)
      << error_of(text);
  const std::string unknown =
      std::string(kOneDrive) + "drives:\n  plants:\n    drives:\n      - {name: wrist}\n";
  EXPECT_NE(error_of(unknown).find("t.yaml:13:16: drives.plants.drives[0].name: expected the "
                                   "name of a drive in canopen: (waist), found wrist"),
            std::string::npos)
      << error_of(unknown);
  const std::string old_key =
      std::string(kOneDrive) +
      "drives:\n  plants:\n    drives:\n      - name: waist\n"
      "        motor: {resistance: 1, inductance: 0, torque_constant: 0.1, back_emf_constant: "
      "0.1,\n"
      "                inertia: 1e-4, current_limit: 5, voltage_limit: 48}\n";
  EXPECT_NE(error_of(old_key).find("t.yaml:15:17: drives.plants.drives[0].motor.inertia: "
                                   "expected a known key, found unknown key 'inertia'"),
            std::string::npos)
      << error_of(old_key);
  EXPECT_NE(error_of(old_key).find("drives.plants.drives[0].motor: expected a key "
                                   "'rotor_inertia', found none"),
            std::string::npos)
      << error_of(old_key);
}

}  // namespace
}  // namespace jointd::rig
