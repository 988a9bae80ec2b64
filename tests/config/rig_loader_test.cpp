// The rig's single-axis drives as config/rig_loader.cpp builds them when the file's rig: section
// says nothing: the amplifier must follow a torque command (the old default current loop rang
// between the voltage limits and the motor went either way — issue 11's wrong-way first move).
#include "config/rig_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace jointd::config {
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
double ringing(const rig::DcMotorParams& m, const rig::CurrentLoopParams& loop, double torque) {
  rig::DcMotorAxisState s;
  const rig::AmplifierCommand cmd{rig::AmplifierMode::kCurrent, rig::torque_to_current(m, torque)};
  double lo = INFINITY, hi = -INFINITY;
  for (int k = 0; k < 200; ++k) {
    s.velocity = 0.0;  // the shaft held: only the electrical loop
    rig::dc_motor_axis_step(m, loop, s, cmd, 0.0, 5e-4);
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
  EXPECT_DOUBLE_EQ(d.max_torque, 60.0) << "3 × the rated torque";
  rig::DcMotorAxisState s;
  const rig::AmplifierCommand cmd{rig::AmplifierMode::kCurrent,
                                  rig::torque_to_current(d.motor, 0.5)};
  rig::dc_motor_axis_step(d.motor, d.current_loop, s, cmd, 0.0, 5e-4);
  EXPECT_NEAR(d.motor.torque_constant * s.electrical.current, 0.5, 1e-9);
  EXPECT_LT(ringing(d.motor, d.current_loop, 0.5), 1e-9);
  // The old default (kp 1 V/A, ki 1000 V/(A·s) on 1 Ω with no inductance: a pole at −1.28 per
  // step) rings from rail to rail: kept here as the reason for the default.
  EXPECT_GT(ringing(d.motor, {1.0, 1000.0}, 0.5), 40.0);
}

}  // namespace
}  // namespace jointd::config
