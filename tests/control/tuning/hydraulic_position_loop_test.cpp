#include "control/tuning/hydraulic_position_loop.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>

#include "rig/plants/plant_loader.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace jointd::control::tuning {
namespace {

rig::PlantConfig shipped_hydraulic2() {
  return rig::load_plant_config(std::string(JOINTD_SOURCE_DIR) +
                                   "/config/robots/hydraulic2.yaml");
}

// The rig plant's Jacobian ∂ẋ/∂x at x (central differences of hydraulic_servo_derivative).
Eigen::Matrix<double, 5, 5> rig_jacobian(const rig::HydraulicServoParams& p, const double x[5]) {
  const rig::HydraulicServoInput in{};
  const double scale[5] = {p.supply_pressure, p.supply_pressure, p.stroke, 1.0, p.spool_max};
  Eigen::Matrix<double, 5, 5> J;
  for (int c = 0; c < 5; ++c) {
    double xp[5], xm[5], fp[5], fm[5];
    for (int r = 0; r < 5; ++r) xp[r] = xm[r] = x[r];
    const double d = 1e-6 * scale[c];
    xp[c] += d;
    xm[c] -= d;
    rig::hydraulic_servo_derivative(p, xp, in, fp);
    rig::hydraulic_servo_derivative(p, xm, in, fm);
    for (int r = 0; r < 5; ++r) J(r, c) = (fp[r] - fm[r]) / (2.0 * d);
  }
  return J;
}

TEST(HydraulicPositionLoop, FormulaTerms) {
  HydraulicCylinder c;
  c.B = 1e9;
  c.A = 2e-3;
  c.V = 1e-3;
  c.M = 200.0;
  c.b = 2000.0;
  c.c1 = 0.5;
  const HydraulicLinear l = hydraulic_linear(c);
  // L_m = 0: the erratum's √(4 B A² / (V M)) and ζ = b / (2 M ω_h).
  EXPECT_NEAR(l.omega_h, std::sqrt(4.0 * 1e9 * 4e-6 / (1e-3 * 200.0)), 1e-9);
  EXPECT_NEAR(l.zeta_h, 2000.0 / (2.0 * 200.0 * l.omega_h), 1e-12);
  EXPECT_NEAR(l.tau1, 2e-3 / 0.5, 1e-15);  // ẏ = c1 x / A
  const HydraulicLoop below = hydraulic_position_loop(c, 0.99 * hydraulic_gain_for(c, 2.0 * l.zeta_h * l.omega_h));
  EXPECT_TRUE(below.stable);
  EXPECT_NEAR(below.K_v, 0.99 * below.K_v_limit, 1e-9);
  EXPECT_FALSE(hydraulic_position_loop(c, 1.01 * hydraulic_gain_for(c, below.K_v_limit)).stable);
}

// Must-show (issue 12): the predicted ω_h agrees with the rig plant's linearised eigenvalues
// within 2 %, for both shipped axes of hydraulic2.yaml. The rig's Coulomb friction is taken out:
// its tanh regularisation has the slope F_c/v_s (4e5 N·s/m for the lift) at ẏ = 0, a numerical
// stand-in for sticking that (4-36), a model with viscous friction b, does not have.
TEST(HydraulicPositionLoop, OmegaHIsTheRigPlantsEigenvalue) {
  for (const rig::AxisPlantConfig& axis : shipped_hydraulic2().axes) {
    rig::HydraulicServoParams p = axis.hydraulic;
    p.coulomb_friction = 0.0;
    const rig::HydraulicServoState s = rig::hydraulic_centred_state(p);
    const double x[5] = {s.p1, s.p2, s.position, s.velocity, s.spool};
    Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(rig_jacobian(p, x));
    ASSERT_EQ(es.info(), Eigen::Success);
    std::complex<double> pair(0.0, 0.0);
    for (int k = 0; k < 5; ++k)
      if (es.eigenvalues()[k].imag() > pair.imag()) pair = es.eigenvalues()[k];
    ASSERT_GT(pair.imag(), 0.0) << axis.joint << ": no oscillating mode";
    const HydraulicLinear l = hydraulic_linear(rig::hydraulic_cylinder(p));
    const double omega = std::abs(pair), zeta = -pair.real() / omega;
    std::printf("%s: w_h predicted %.4f rad/s, rig eigenvalue |l| %.4f rad/s (%+.3f %%); zeta_h "
                "predicted %.5f, rig %.5f\n",
                axis.joint.c_str(), l.omega_h, omega, 100.0 * (omega / l.omega_h - 1.0),
                l.zeta_h, zeta);
    EXPECT_NEAR(omega, l.omega_h, 0.02 * l.omega_h) << axis.joint;
    EXPECT_NEAR(zeta, l.zeta_h, 0.05 * l.zeta_h) << axis.joint;
  }
}

}  // namespace
}  // namespace jointd::control::tuning
