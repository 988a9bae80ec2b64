#include "kinematics/transmission/compliance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace jointd::transmission {
namespace {

// A harmonic drive 1:100 (K = 4e4 N·m/rad at its output) and a ball screw of 5 mm lead
// (K = 1e6 N/m along the screw), the second motor rigid.
Transmission three_motors() {
  Transmission t = identity_transmission(3);
  t.elements[0].linear.speed_ratio = -1.0 / 100;
  t.stiffness[0] = 4.0e4;
  t.elements[1].kind = ElementKind::kLinkage;
  t.elements[1].linkage.length_per_unit = 0.005 / (2 * std::numbers::pi);
  t.stiffness[1] = 1.0e6;
  return t;
}

// At the motor a reducer's spring is K/i² (the sign of the ratio does not matter), a screw's
// K·(lead/2π)²: the figures the rig's two-mass plant uses (flexible_joint.hpp).
TEST(Compliance, MotorSideStiffnessIsTheOutputStiffnessThroughTheRatioSquared) {
  const Transmission t = three_motors();
  EXPECT_NEAR(motor_side_stiffness(t, 0), 4.0e4 / (100.0 * 100.0), 1e-12);
  const double c = 0.005 / (2 * std::numbers::pi);
  EXPECT_NEAR(motor_side_stiffness(t, 1), 1.0e6 * c * c, 1e-12);
  EXPECT_EQ(motor_side_stiffness(t, 2), 0.0);
  EXPECT_TRUE(has_compliance(t));
  EXPECT_FALSE(has_compliance(identity_transmission(3)));
}

// The wind-up is the motor torque over the motor-side stiffness, in the torque's sense; a rigid
// element winds nothing. A reducer's output then twists by τ_out/K with τ_out = i·τ_φ.
TEST(Compliance, DeflectionIsTheTorqueOverTheMotorSideStiffness) {
  const Transmission t = three_motors();
  VectorJ tau(3), d;
  tau << 0.5, -0.2, 3.0;
  ASSERT_EQ(compliance_deflection(t, tau, d), Result::kOk);
  ASSERT_EQ(d.size(), 3);
  EXPECT_NEAR(d[0], 0.5 / 4.0, 1e-12);
  EXPECT_NEAR(d[1], -0.2 / motor_side_stiffness(t, 1), 1e-12);
  EXPECT_EQ(d[2], 0.0);
  const double output_twist = std::abs(d[0] * t.elements[0].linear.speed_ratio);
  EXPECT_NEAR(output_twist, 100 * 0.5 / 4.0e4, 1e-12);
}

TEST(Compliance, RefusesWrongSizesAndNonFiniteTorquesWithoutTouchingTheOutput) {
  const Transmission t = three_motors();
  VectorJ d = VectorJ::Constant(3, 7.0);
  EXPECT_EQ(compliance_deflection(t, VectorJ::Zero(2), d), Result::kSizeMismatch);
  VectorJ tau = VectorJ::Zero(3);
  tau[1] = std::nan("");
  EXPECT_EQ(compliance_deflection(t, tau, d), Result::kNotFinite);
  EXPECT_EQ(d, VectorJ::Constant(3, 7.0));
}

}  // namespace
}  // namespace jointd::transmission
