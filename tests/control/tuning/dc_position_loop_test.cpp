#include "control/tuning/dc_position_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "rig/plants/plant_loader.hpp"
#include "kinematics/data.hpp"
#include "kinematics/mass_matrix.hpp"
#include "rig/plants/dc_motor.hpp"

namespace jointd::control::tuning {
namespace {

// The waist of the book's arc-welding arm (ch. 4 §5.7) as config/robots/arcwelder5.yaml ships it.
struct Waist {
  kin::Model model;
  rig::AxisPlantConfig plant;
  DcAxis axis;
  double K_p = 0.0;
};

Waist shipped_waist() {
  Waist w;
  const rig::PlantConfig pc = rig::load_plant_config(
      std::string(JOINTD_SOURCE_DIR) + "/config/robots/arcwelder5.yaml", &w.model);
  w.plant = pc.axes.at(0);
  const rig::DcMotorParams& m = w.plant.electric.motor;
  w.axis.motor = {.R_a = m.resistance, .K_a = m.torque_constant, .K_b = m.back_emf_constant,
                  .J_m = m.rotor_inertia, .f = m.viscous_friction};
  w.axis.i = w.plant.electric.flexspline.ratio;
  // The arm's inertia about the waist at a stated pose: every joint at 0.
  kin::Data data(w.model);
  w.axis.J_L = kin::mass_matrix(w.model, data, VectorJ::Zero(w.model.nq))(0, 0);
  w.K_p = *w.plant.position_gain;
  return w;
}

TEST(DcPositionLoop, BookWaistWithBackEmfDamping) {
  Waist w = shipped_waist();
  w.axis.J_L = 0.0;  // the rotor alone: the book's I_m
  const DcLoop l = dc_position_loop(w.axis, {.K_p = w.K_p});
  EXPECT_NEAR(l.K, 50.0, 0.05);   // K_m = K_p K_a / R_a
  EXPECT_NEAR(l.C, 0.142, 5e-4);  // C_m = f + K_a K_b / R_a, not K + f
  EXPECT_NEAR(l.omega0, std::sqrt(50.0 / 5.56e-3), 0.1);
  EXPECT_NEAR(l.xi, 0.142 / (2.0 * std::sqrt(5.56e-3 * 50.0)), 1e-3);
}

TEST(DcPositionLoop, CurrentAmplifierHasNoBackEmfDamping) {
  DcAxis a;
  a.motor = {.R_a = 2.0, .K_a = 0.2, .K_b = 0.2, .J_m = 1e-4, .f = 1e-3};
  a.i = 10.0;
  a.J_L = 0.01;
  a.amplifier = DcAmplifier::kCurrent;
  const DcLoop l = dc_position_loop(a, {.K_p = 0.8, .K_D = 0.005});
  EXPECT_DOUBLE_EQ(l.J, 1e-4 + 0.01 / 100.0);
  EXPECT_DOUBLE_EQ(l.K, 0.8);
  EXPECT_DOUBLE_EQ(l.C, 1e-3 + 0.005);
  a.amplifier = DcAmplifier::kVoltage;
  EXPECT_NEAR(dc_position_loop(a, {.K_p = 0.8}).C, 1e-3 + 0.2 * 0.2 / 2.0, 1e-12);
}

TEST(DcPositionLoop, GainsForAWantedLoopGiveIt) {
  const Waist w = shipped_waist();
  for (DcAmplifier amp : {DcAmplifier::kVoltage, DcAmplifier::kCurrent}) {
    DcAxis a = w.axis;
    a.amplifier = amp;
    const DcGainProposal p = dc_gains_for(a, 40.0, 0.7);
    EXPECT_TRUE(p.xi_reachable);
    EXPECT_NEAR(p.loop.omega0, 40.0, 1e-9);
    EXPECT_NEAR(p.loop.xi, 0.7, 1e-9);
    EXPECT_GT(p.gains.K_D, 0.0);
    // Below the damping the motor has anyway, ξ needs a negative D gain: not proposed.
    const DcGainProposal low = dc_gains_for(a, 40.0, 0.5 * p.xi_min);
    EXPECT_FALSE(low.xi_reachable);
    EXPECT_EQ(low.gains.K_D, 0.0);
    EXPECT_NEAR(low.loop.xi, low.xi_min, 1e-12);
  }
}

TEST(DcPositionLoop, SecondOrderStep) {
  const SecondOrderStep s = second_order_step(10.0, 0.5);
  EXPECT_NEAR(s.overshoot, 0.163, 1e-3);
  EXPECT_NEAR(s.period, 2.0 * M_PI / (10.0 * std::sqrt(0.75)), 1e-12);
  EXPECT_EQ(second_order_step(10.0, 1.2).overshoot, 0.0);
}

// The book's loop U = K_p (θ_d − θ_m) on the rig's DC axis (rig/plants/dc_motor, with the
// amplifier's voltage window) at the plant step, a 0.1 rad step at the motor (38 V, 7 A: inside
// the window); the load is the arm's inertia about the waist at q = 0, reflected through i = 100.
SecondOrderStep rig_step(const Waist& w, double inductance) {
  rig::DcMotorParams m = w.plant.electric.motor;
  m.rotor_inertia = motor_side_inertia(w.axis);
  m.inductance = inductance;
  const rig::CurrentLoopParams no_loop{};  // voltage mode: the current loop is not used
  rig::DcMotorAxisState s;
  const double target = 0.1, h = 1e-5;
  std::vector<double> peak_time;
  double peak = 0.0, prev = 0.0, prev2 = 0.0;
  for (int k = 0; k < static_cast<int>(0.4 / h); ++k) {
    const double u = w.K_p * (target - s.angle);
    rig::dc_motor_axis_step(m, no_loop, s, {rig::AmplifierMode::kVoltage, u}, 0.0, h);
    EXPECT_LT(std::abs(s.electrical.voltage - u), 1e-9) << "the amplifier clamped the step";
    if (k >= 2 && prev > prev2 && prev >= s.angle) {
      peak_time.push_back((k - 1) * h);
      if (peak_time.size() == 1) peak = prev;
    }
    prev2 = prev;
    prev = s.angle;
  }
  EXPECT_GE(peak_time.size(), 2u);
  if (peak_time.size() < 2) return {};
  return {.overshoot = (peak - target) / target, .period = peak_time[1] - peak_time[0]};
}

// Must-show (issue 12): a closed-loop step on the rig's DC axis has the overshoot and period
// that (4-24)/(4-25) predict, within 5 %, for the armature (4-22) assumes: L_a neglected.
TEST(DcPositionLoop, RigStepHasThePredictedOvershootAndPeriod) {
  const Waist w = shipped_waist();
  const DcLoop l = dc_position_loop(w.axis, {.K_p = w.K_p});
  const SecondOrderStep predicted = second_order_step(l.omega0, l.xi);
  ASSERT_GT(predicted.overshoot, 0.1);  // an under-damped loop: something to measure
  const SecondOrderStep measured = rig_step(w, 0.0);
  std::printf("waist: J %.4g kg.m2, w0 %.4g rad/s, xi %.4g; overshoot predicted %.4f measured "
              "%.4f, period predicted %.5f s measured %.5f s\n",
              l.J, l.omega0, l.xi, predicted.overshoot, measured.overshoot, predicted.period,
              measured.period);
  EXPECT_NEAR(measured.overshoot, predicted.overshoot, 0.05 * predicted.overshoot);
  EXPECT_NEAR(measured.period, predicted.period, 0.05 * predicted.period);
}

// With the file's L_a (5 mH: τ_e = 1 ms against 1/ω0 = 12 ms) the armature lags the back-EMF
// damping: the period still agrees, the overshoot is larger than (4-25) says — (4-22) is a
// model for ω0 well below R_a/L_a, and the table is optimistic on damping above that.
TEST(DcPositionLoop, ArmatureInductanceTakesDampingOff) {
  const Waist w = shipped_waist();
  const DcLoop l = dc_position_loop(w.axis, {.K_p = w.K_p});
  const SecondOrderStep predicted = second_order_step(l.omega0, l.xi);
  const SecondOrderStep measured = rig_step(w, w.plant.electric.motor.inductance);
  std::printf("waist with L_a %.3g H: overshoot predicted %.4f measured %.4f, period predicted "
              "%.5f s measured %.5f s\n",
              w.plant.electric.motor.inductance, predicted.overshoot, measured.overshoot,
              predicted.period, measured.period);
  EXPECT_NEAR(measured.period, predicted.period, 0.05 * predicted.period);
  EXPECT_GT(measured.overshoot, predicted.overshoot * 1.05);
}

}  // namespace
}  // namespace jointd::control::tuning
