#include "rig/plants/arm_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

#include "rig/plants/plant_loader.hpp"
#include "config/transmission_loader.hpp"
#include "kinematics/mass_matrix.hpp"

#include "tests/support/alloc_counter.hpp"
#include "tests/support/robots.hpp"

namespace jointd::rig {
namespace {

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

// Generic drives for the PUMA's six joints (sizes of the order of the real arm's).
void puma_like_drives(ArmPlant& plant) {
  const double ratio[6] = {-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686};
  const double rotor[6] = {2e-4, 2e-4, 2e-4, 3.3e-5, 3.3e-5, 3.3e-5};
  const double stiff[6] = {3e4, 3e4, 2e4, 3e3, 3e3, 2e3};
  for (int j = 0; j < 6; ++j) {
    AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
    a.motor.resistance = 1.6;
    a.motor.inductance = 4.5e-3;
    a.motor.torque_constant = j < 3 ? 0.26 : 0.09;
    a.motor.back_emf_constant = a.motor.torque_constant;
    a.motor.rotor_inertia = rotor[j];
    a.motor.viscous_friction = 0.0;
    a.motor.current_limit = 10.0;
    a.motor.voltage_limit = 60.0;
    a.current_loop = {4.5e-3 * 3000.0, 1.6 * 3000.0};
    a.flexspline = {stiff[j], 0.0, ratio[j]};
    a.encoder = {4000, 0.0, 1};
  }
}

TEST(RigidArm, EnergyIsConservedWithoutDamping) {
  const kin::Model m = test::shipped_robot("puma560");
  kin::Data d(m);
  std::mt19937_64 rng(7);
  VectorJ q = test::random_q(m, rng, 0.3);
  VectorJ qd = test::random_vector(m.nq, rng, 1.0);
  const VectorJ tau = VectorJ::Zero(m.nq);
  const double e0 = rigid_arm_energy(m, d, q, qd);
  const double ke0 = 0.5 * qd.dot(kin::mass_matrix(m, d, q) * qd);
  double drift = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 10 s at 1 ms
    ASSERT_EQ(rigid_arm_step(m, d, q, qd, tau, 1e-3), PlantResult::kOk);
    if (k % 100 == 99) drift = std::max(drift, std::abs(rigid_arm_energy(m, d, q, qd) - e0));
  }
  // Relative to the initial kinetic energy (stricter than to |E|, whose zero is arbitrary).
  EXPECT_LT(drift / ke0, 1e-5) << "drift " << drift << " J of " << ke0 << " J";
  RecordProperty("energy_drift_relative", sci(drift / ke0));
}

TEST(FlexibleArm, EnergyIsConservedWithoutDampingOrDrive) {
  const kin::Model m = test::shipped_robot("puma560");
  ArmPlant plant(m);
  puma_like_drives(plant);
  for (int j = 0; j < m.nq; ++j)
    plant.axes[static_cast<std::size_t>(j)].motor.torque_constant = 0.0;
  std::mt19937_64 rng(11);
  ArmPlantState s = make_arm_state(plant, test::random_q(m, rng, 0.3));
  s.qd = test::random_vector(m.nq, rng, 0.5);
  const ArmCommand cmd{};
  const double e0 = arm_plant_energy(plant, s);
  const double ke0 = 0.5 * s.qd.dot(kin::mass_matrix(m, plant.data, s.q) * s.qd);
  double drift = 0.0, gain = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 2 s of 1 ms cycles, 4 substeps each
    ASSERT_EQ(arm_plant_advance(plant, s, cmd, 1e-3), PlantResult::kOk);
    const double e = arm_plant_energy(plant, s);
    drift = std::max(drift, std::abs(e - e0));
    gain = std::max(gain, e - e0);
  }
  // RK4 damps the wrist's flexspline modes (≈ 1.1 kHz, ωh ≈ 1.8 at the 0.25 ms substep) a little,
  // so energy may only leave, never enter: no numerical growth, and the loss stays small.
  EXPECT_LT(gain / ke0, 1e-7) << gain;
  EXPECT_LT(drift / ke0, 1e-3) << drift;
  RecordProperty("flexible_energy_drift_relative", sci(drift / ke0));
}

TEST(FlexibleArm, HoldingCurrentsKeepTheArmStill) {
  const kin::Model m = test::shipped_robot("puma560");
  ArmPlant plant(m);
  puma_like_drives(plant);
  // Flexspline damping ≈ 5 % of critical on each link (larger would be stiff for the wrist's tiny
  // link inertias: C_H / I_link is an eigenvalue of the step).
  const double damping[6] = {20.0, 20.0, 5.0, 0.1, 0.05, 0.01};
  for (int j = 0; j < m.nq; ++j)
    plant.axes[static_cast<std::size_t>(j)].flexspline.damping = damping[j];
  std::mt19937_64 rng(3);
  const VectorJ q0 = test::random_q(m, rng, 0.3);
  ArmPlantState s = make_arm_state(plant, q0);
  ArmCommand cmd;
  holding_currents(plant, q0, cmd);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(arm_plant_advance(plant, s, cmd, 1e-3), PlantResult::kOk);
  EXPECT_LT((s.q - q0).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT(s.qd.cwiseAbs().maxCoeff(), 1e-5);
  // Without the holding currents the arm sags under gravity.
  ArmPlantState t = make_arm_state(plant, q0);
  const ArmCommand zero{};
  for (int k = 0; k < 100; ++k)
    ASSERT_EQ(arm_plant_advance(plant, t, zero, 1e-3), PlantResult::kOk);
  EXPECT_GT((t.q - q0).cwiseAbs().maxCoeff(), 1e-3);
  // The measurement reads the motor shaft through the encoder.
  const ArmAxisMeasurement meas = measure_axis(plant, s, 1);
  EXPECT_NEAR(encoder_angle(plant.axes[1].encoder, meas.encoder_counts), meas.motor_angle,
              2 * std::numbers::pi / 4000);
  EXPECT_DOUBLE_EQ(meas.joint_angle, s.q[1]);
}

TEST(FlexibleArm, DeterministicAndAllocationFree) {
  const kin::Model m = test::shipped_robot("puma560");
  ArmPlant a(m), b(m);
  puma_like_drives(a);
  puma_like_drives(b);
  VectorJ q0 = VectorJ::Zero(m.nq);
  ArmPlantState sa = make_arm_state(a, q0), sb = make_arm_state(b, q0);
  ArmCommand cmd;
  for (int j = 0; j < m.nq; ++j)
    cmd.amplifier[static_cast<std::size_t>(j)] = {AmplifierMode::kCurrent, 0.5};
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(arm_plant_advance(a, sa, cmd, 1e-3), PlantResult::kOk);
    ASSERT_EQ(arm_plant_advance(b, sb, cmd, 1e-3), PlantResult::kOk);
  }
  EXPECT_EQ(sa.q, sb.q);
  EXPECT_EQ(sa.motor_velocity, sb.motor_velocity);
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  test::AllocationCounter c;
  for (int k = 0; k < 20; ++k) {
    arm_plant_advance(a, sa, cmd, 1e-3);
    measure_axis(a, sa, k % 6);
  }
  EXPECT_EQ(c.count(), 0u);
}

std::string robot_file(const std::string& name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

TEST(FlexibleArm, ConstantRatioTransmissionEqualsTheFlexsplineRatio) {
  // PUMA's transmission section is six plain reducers with the same ratios as its plants: the
  // motor-side spring through transmission::to_motor/to_joint must give the same motion.
  kin::Model m;
  const rig::PlantConfig cfg = rig::load_plant_config(robot_file("puma560"), &m);
  const auto tr = config::load_transmission(robot_file("puma560"), m);
  ASSERT_TRUE(tr.has_value());
  ArmPlant a(m), b(m);
  rig::apply_plant_config(cfg, a);
  rig::apply_plant_config(cfg, b);
  b.transmission = &*tr;
  VectorJ q0(6);
  q0 << 0.1, -0.8, 1.2, 0.2, 0.5, -0.3;
  ArmPlantState sa = make_arm_state(a, q0), sb = make_arm_state(b, q0);
  EXPECT_LT((sa.motor_angle - sb.motor_angle).cwiseAbs().maxCoeff(), 1e-9);
  ArmCommand cmd;
  holding_currents(a, q0, cmd);
  for (int j = 0; j < 6; ++j) cmd.amplifier[static_cast<std::size_t>(j)].value += 0.3;
  for (int k = 0; k < 300; ++k) {
    ASSERT_EQ(arm_plant_advance(a, sa, cmd, 1e-3), PlantResult::kOk);
    ASSERT_EQ(arm_plant_advance(b, sb, cmd, 1e-3), PlantResult::kOk);
  }
  EXPECT_GT((sa.q - q0).cwiseAbs().maxCoeff(), 1e-2);  // it moved
  EXPECT_LT((sa.q - sb.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((sa.motor_velocity - sb.motor_velocity).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(FlexibleArm, BallScrewArmThroughItsTransmission) {
  // YG-1: the lower and upper arm are driven by ball screws (configuration-dependent ratio) and
  // the wrist through a differential coupling.
  kin::Model m;
  const rig::PlantConfig cfg = rig::load_plant_config(robot_file("yg1"), &m);
  const auto tr = config::load_transmission(robot_file("yg1"), m);
  ASSERT_TRUE(tr.has_value());
  ArmPlant plant(m);
  rig::apply_plant_config(cfg, plant);
  plant.transmission = &*tr;
  VectorJ q0 = VectorJ::Zero(m.nq);
  q0[1] = 0.1;
  q0[2] = -0.1;
  ArmPlantState s = make_arm_state(plant, q0);
  ArmCommand hold;
  holding_currents(plant, q0, hold);
  for (int k = 0; k < 300; ++k)
    ASSERT_EQ(arm_plant_advance(plant, s, hold, 1e-3), PlantResult::kOk);
  EXPECT_LT((s.q - q0).cwiseAbs().maxCoeff(), 1e-6);
  // The ratio is not constant: the motor angle per joint angle differs between two poses.
  VectorJ phi_a(m.nq), phi_b(m.nq), q1 = q0;
  q1[1] += 0.01;
  ASSERT_EQ(transmission::motor_position(*tr, q0, phi_a), transmission::Result::kOk);
  ASSERT_EQ(transmission::motor_position(*tr, q1, phi_b), transmission::Result::kOk);
  const double ratio_here = (phi_b[1] - phi_a[1]) / 0.01;
  VectorJ q2 = q0, q3 = q0;
  q2[1] = -0.3;
  q3[1] = -0.29;
  ASSERT_EQ(transmission::motor_position(*tr, q2, phi_a), transmission::Result::kOk);
  ASSERT_EQ(transmission::motor_position(*tr, q3, phi_b), transmission::Result::kOk);
  EXPECT_GT(std::abs(ratio_here - (phi_b[1] - phi_a[1]) / 0.01), 0.01 * std::abs(ratio_here));
  // Energy through the nonlinear drive train: never gained without drive or damping (gravity off:
  // with the rotors free the arm would otherwise fall out of the screws' strokes).
  m.gravity.setZero();
  for (int j = 0; j < m.nq; ++j) {
    plant.axes[static_cast<std::size_t>(j)].motor.torque_constant = 0.0;
    plant.axes[static_cast<std::size_t>(j)].motor.viscous_friction = 0.0;
    plant.axes[static_cast<std::size_t>(j)].flexspline.damping = 0.0;
  }
  ArmPlantState e = make_arm_state(plant, q0);
  e.qd[0] = 0.3;
  e.qd[1] = 0.05;
  const double e0 = arm_plant_energy(plant, e);
  const double ke0 = 0.5 * e.qd.dot(kin::mass_matrix(m, plant.data, e.q) * e.qd);
  double gain = 0.0, drift = 0.0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(arm_plant_advance(plant, e, ArmCommand{}, 1e-3), PlantResult::kOk);
    const double now = arm_plant_energy(plant, e);
    gain = std::max(gain, now - e0);
    drift = std::max(drift, std::abs(now - e0));
  }
  EXPECT_LT(gain / ke0, 1e-6);
  EXPECT_LT(drift / ke0, 1e-2);
}

}  // namespace
}  // namespace jointd::rig
