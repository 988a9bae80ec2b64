// Drive nodes on one coupled arm plant (rig/plants' ArmPlant, the arc welder of config/robots):
// the drivers' master boots them, holds the arm against gravity in CSP, and moves the waist.
#include "rig/node/arm_axes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rig/plants/plant_loader.hpp"
#include "tests/rig/support/rig_harness.hpp"

namespace jointd::rig {
namespace {

using cia402::DriveCommand;
using cia402::DriveRequest;
using cia402::Mode;
using cia402::PowerState;

TEST(ArmAxes, MasterHoldsAndMovesTheArcWelderThroughTheRig) {
  kin::Model model;
  const auto pc = rig::load_plant_config(
      std::string(JOINTD_SOURCE_DIR) + "/config/robots/arcwelder5.yaml", &model);
  ArmPlant plant(model);
  rig::apply_plant_config(pc, plant);
  plant.substep = pc.substep;
  VectorJ q0 = VectorJ::Zero(model.nq);
  if (model.nq > 1) q0[1] = 0.2;  // lower arm out of the vertical: gravity loads it
  ArmAxes axes(plant, make_arm_state(plant, q0));
  test::RigHarness h(test::unique_hub("arm"));
  h.rig.add_shared_plant(axes);
  const int n = model.nq;
  for (int i = 0; i < n; ++i) {
    const auto& m = plant.axes[static_cast<std::size_t>(i)].motor;
    DriveNodeOptions o;
    o.node = static_cast<std::uint8_t>(i + 1);
    o.max_torque_nm = m.torque_constant * m.current_limit;
    o.rated_torque_nm = 1.0;
    // Velocity loop sized on the rotor (the arm behind the flexspline is seen through i²).
    o.velocity_loop.pgain = 200.0 * m.rotor_inertia;
    o.velocity_loop.igain = 20.0 * o.velocity_loop.pgain;
    o.position_loop.pgain = 30.0;
    h.rig.add_node(o, axes.axis(i));
  }
  cia402::DriveConfig dc;
  dc.mode = Mode::kCyclicPosition;
  std::string report;
  ASSERT_TRUE(h.boot(test::rig_bus_config(n, Mode::kCyclicPosition, dc), &report)) << report;
  h.drives.assign(static_cast<std::size_t>(n), cia402::Drive(dc));
  std::vector<double> hold(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) hold[static_cast<std::size_t>(i)] = axes.state().motor_angle[i];
  double waist_offset = 0;
  auto command = [&](std::size_t i) {
    DriveCommand c;
    c.request = DriveRequest::kOperationEnabled;
    c.position = hold[i] + (i == 0 ? waist_offset : 0.0);
    return c;
  };
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 40, command));
  for (int k = 0; k < 500; ++k) h.cycle(command);  // 1 s hold
  ASSERT_EQ(axes.last_result(), PlantResult::kOk);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(axes.state().q[i], q0[i], 0.01) << "joint " << i;
  // Waist: 10 rad at the motor in 1 s (smooth), = 0.1 rad at the joint through i = 100.
  for (int k = 1; k <= 500; ++k) {
    const double s = k / 500.0;
    waist_offset = 10.0 * (s - std::sin(2 * M_PI * s) / (2 * M_PI));
    h.cycle(command);
  }
  for (int k = 0; k < 250; ++k) h.cycle(command);
  ASSERT_EQ(axes.last_result(), PlantResult::kOk);
  EXPECT_NEAR(axes.state().motor_angle[0], hold[0] + 10.0, 0.02);
  EXPECT_NEAR(axes.state().q[0], q0[0] + 10.0 / plant.axes[0].flexspline.ratio, 0.002);
}

}  // namespace
}  // namespace jointd::rig

namespace jointd::rig {
namespace {

// With every amplifier off the holding brakes keep the PUMA up; the rotor of an axis whose
// amplifier is on but gives no torque turns, and that joint falls.
TEST(ArmAxes, HoldingBrakesKeepTheArmUpWhileTheAmplifiersAreOff) {
  kin::Model model;
  const auto pc = rig::load_plant_config(
      std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml", &model);
  ArmPlant plant(model);
  rig::apply_plant_config(pc, plant);
  plant.substep = pc.substep;
  VectorJ q0 = VectorJ::Zero(model.nq);
  q0[1] = -0.5;  // shoulder out of balance: gravity loads joints 2 and 3
  ArmAxes axes(plant, make_arm_state(plant, q0));
  const auto run = [&](bool shoulder_enabled) {
    for (int k = 0; k < 4000; ++k) {  // 1 s
      for (int i = 0; i < model.nq; ++i) {
        AxisCommand c;
        c.enabled = shoulder_enabled && i == 1;
        c.brake = !c.enabled;  // as the drive node sets it when it manages the brake
        c.torque = 0.0;
        axes.axis(i).step(c, 2.5e-4);
      }
      axes.advance(2.5e-4);
    }
  };
  run(false);
  EXPECT_EQ(axes.last_result(), PlantResult::kOk);
  EXPECT_LT((axes.state().q - q0).cwiseAbs().maxCoeff(), 2e-3) << axes.state().q.transpose();
  run(true);
  EXPECT_GT(std::abs(axes.state().q[1] - q0[1]), 0.05) << "the unbraked shoulder must fall";
}

}  // namespace
}  // namespace jointd::rig
