// The hydraulic two-axis arm (config/robots/hydraulic2.yaml): cylinders driving the chain's
// forward dynamics under gravity.
#include "rig/plants/hydraulic_arm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rig/plants/plant_loader.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::rig {
namespace {

struct Hydraulic2 {
  kin::Model model;
  rig::PlantConfig cfg;
  Hydraulic2() {
    cfg = rig::load_plant_config(
        std::string(JOINTD_SOURCE_DIR) + "/config/robots/hydraulic2.yaml", &model);
  }
};

TEST(HydraulicArm, PressuresHoldTheLiftAgainstGravity) {
  Hydraulic2 h;
  HydraulicArmPlant plant(h.model);
  rig::apply_plant_config(h.cfg, plant);
  const VectorJ q0 = VectorJ::Zero(2);
  HydraulicArmState s = make_hydraulic_arm_state(plant, q0);
  // The lift carries both links (450 kg): P1 − P2 = m g / A; the horizontal reach is unloaded.
  EXPECT_NEAR((s.p1[0] - s.p2[0]) * plant.axes[0].piston_area, 450 * 9.81, 1e-6);
  EXPECT_NEAR(s.p1[1] - s.p2[1], 0.0, 1e-6);
  for (int k = 0; k < 200; ++k)
    ASSERT_EQ(hydraulic_arm_advance(plant, s, {}, 1e-3), PlantResult::kOk);
  // Valve closed: only the cross-piston leakage lets the lift creep down (≈ 0.5 mm/s here).
  EXPECT_LT(s.q[0], 0.0);
  EXPECT_GT(s.q[0], -5e-4);
  EXPECT_LT(std::abs(s.q[1]), 1e-6);
}

TEST(HydraulicArm, OpenValveLiftsAtTheLoadedOrificeVelocity) {
  Hydraulic2 h;
  HydraulicArmPlant plant(h.model);
  rig::apply_plant_config(h.cfg, plant);
  HydraulicArmState s = make_hydraulic_arm_state(plant, VectorJ::Zero(2));
  HydraulicArmCommand cmd;
  cmd.valve[0] = 0.3;
  for (int k = 0; k < 300; ++k)
    ASSERT_EQ(hydraulic_arm_advance(plant, s, cmd, 1e-3), PlantResult::kOk);
  // Steady: both edges pass the same flow, P1 + P2 = P_s, A(P1 − P2) = m g + b v + F_c, and
  // v = K x √(P_s − P1) / A (leakage neglected) — solved by fixed-point iteration.
  const HydraulicServoParams& p = plant.axes[0];
  double v = 0.0;
  for (int it = 0; it < 50; ++it) {
    const double dp = (450 * 9.81 + p.viscous_friction * v + p.coulomb_friction) / p.piston_area;
    v = p.valve_coefficient * 0.3 * p.spool_max * std::sqrt(0.5 * (p.supply_pressure - dp)) /
        p.piston_area;
  }
  EXPECT_NEAR(s.qd[0], v, 0.03 * v);
  EXPECT_GT(s.q[0], 0.5 * v * 0.3);
  // Reach stays (decoupled from the vertical lift).
  EXPECT_LT(std::abs(s.q[1]), 1e-6);
}

TEST(HydraulicArm, EndStopAndNoAllocation) {
  Hydraulic2 h;
  HydraulicArmPlant plant(h.model);
  rig::apply_plant_config(h.cfg, plant);
  HydraulicArmState s = make_hydraulic_arm_state(plant, VectorJ::Zero(2));
  HydraulicArmCommand cmd;
  cmd.valve[1] = 1.0;
  for (int k = 0; k < 3000; ++k)
    ASSERT_EQ(hydraulic_arm_advance(plant, s, cmd, 1e-3), PlantResult::kOk);
  EXPECT_DOUBLE_EQ(s.q[1], 0.5 * plant.axes[1].stroke);
  EXPECT_EQ(s.qd[1], 0.0);
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  test::AllocationCounter c;
  for (int k = 0; k < 5; ++k) hydraulic_arm_advance(plant, s, cmd, 1e-3);
  EXPECT_EQ(c.count(), 0u);
}

}  // namespace
}  // namespace jointd::rig
