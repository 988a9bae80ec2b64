// The integration step against the plants' eigenvalues: for every shipped configuration the
// linearised mechanical state matrix (numerical Jacobian of the rig's own derivative, at the
// zero pose and at random poses) has every eigenvalue λ inside RK4's stability region at the
// configured substep h, |R(λh)| ≤ 1; the amplifiers' discrete current loops settle at h; the
// hydraulic axes' oil columns are inside the region with the piston centred and at its stops.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "rig/plants/plant_loader.hpp"
#include "rig/plants/rk4.hpp"
#include "tests/support/robots.hpp"

namespace jointd::rig {
namespace {

std::string robot_file(const std::string& name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

// How much more one RK4 step amplifies the mode than the true solution e^{λh} does (1: no more).
// Unstable physical modes (Re λ > 0: a free arm falling over its holding springs, the rotors
// free) may grow, but not faster than they really do.
double excess_amplification(std::complex<double> z) {
  return rk4_amplification(z) / std::max(1.0, std::exp(z.real()));
}

struct Worst {
  double amplification = 0.0;
  double lambda_h = 0.0;
};

Worst check_pose(ArmPlant& plant, const VectorJ& q0) {
  ArmPlantState s = make_arm_state(plant, q0);
  const int n = plant.model->nq;
  StateVector x(4 * n), f0(4 * n), f1(4 * n);
  x << s.q, s.qd, s.motor_angle, s.motor_velocity;
  VectorJ cur(n);
  for (int j = 0; j < n; ++j) cur[j] = s.electrical[static_cast<std::size_t>(j)].current;
  Eigen::MatrixXd A(4 * n, 4 * n);
  EXPECT_EQ(arm_mechanical_derivative(plant, x, cur, f0), PlantResult::kOk);
  for (int c = 0; c < 4 * n; ++c) {
    StateVector xp = x;
    const double d = 1e-7 * std::max(1.0, std::abs(x[c]));
    xp[c] += d;
    arm_mechanical_derivative(plant, xp, cur, f1);
    A.col(c) = (f1 - f0) / d;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  Worst w;
  for (int k = 0; k < A.rows(); ++k) {
    const std::complex<double> z = es.eigenvalues()[k] * plant.substep;
    w.amplification = std::max(w.amplification, excess_amplification(z));
    w.lambda_h = std::max(w.lambda_h, std::abs(z));
  }
  return w;
}

class ElectricConfigs : public ::testing::TestWithParam<const char*> {};

TEST_P(ElectricConfigs, EveryModeIsInsideTheRk4RegionAtTheSubstep) {
  kin::Model model;
  const rig::PlantConfig c = rig::load_plant_config(robot_file(GetParam()), &model);
  ArmPlant plant(model);
  rig::apply_plant_config(c, plant);
  std::mt19937_64 rng(5);
  Worst worst;
  for (int k = 0; k < 6; ++k) {
    const VectorJ q = k == 0 ? VectorJ::Zero(model.nq) : test::random_q(model, rng, 0.05);
    const Worst w = check_pose(plant, q);
    worst.amplification = std::max(worst.amplification, w.amplification);
    worst.lambda_h = std::max(worst.lambda_h, w.lambda_h);
  }
  // |R| ≤ max(1, e^{Re λh}) (plus finite-difference noise on the marginal rigid-body modes).
  EXPECT_LE(worst.amplification, 1.0 + 1e-6) << "max |λ|h = " << worst.lambda_h;
  EXPECT_LT(worst.lambda_h, 2.6);  // a margin to the region's edge (2.79 real, 2.83 imaginary)
  RecordProperty("max_lambda_h", std::to_string(worst.lambda_h));
}

TEST_P(ElectricConfigs, CurrentLoopsSettleAtTheSubstep) {
  const rig::PlantConfig c = rig::load_plant_config(robot_file(GetParam()));
  for (const rig::AxisPlantConfig& a : c.axes) {
    const DcMotorParams& m = a.electric.motor;
    DcMotorElectricalState e;
    const double target = 0.5 * m.current_limit;
    double peak = 0.0;
    for (int k = 0; k < static_cast<int>(0.05 / c.substep); ++k) {  // locked rotor, 50 ms
      const double u = amplifier_voltage(m, a.electric.current_loop, e,
                                         {AmplifierMode::kCurrent, target}, 0.0, c.substep);
      advance_armature(m, e, u, 0.0, c.substep);
      peak = std::max(peak, e.current);
    }
    EXPECT_NEAR(e.current, target, 0.02 * target) << a.joint;
    EXPECT_LT(peak, 1.3 * target) << a.joint;
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ElectricConfigs,
                         ::testing::Values("puma560", "yg1", "arcwelder5"));

TEST(HydraulicConfig, OilColumnsAreInsideTheRk4RegionAtTheSubstep) {
  const rig::PlantConfig c = rig::load_plant_config(robot_file("hydraulic2"));
  for (const rig::AxisPlantConfig& a : c.axes) {
    const HydraulicServoParams& p = a.hydraulic;
    for (double y : {0.0, 0.49 * p.stroke, -0.49 * p.stroke}) {
      for (double cmd : {0.0, 0.5, -1.0}) {
        HydraulicServoState s = hydraulic_centred_state(p);
        s.position = y;
        s.spool = cmd * p.spool_max;
        double x[5] = {s.p1, s.p2, s.position, s.velocity, s.spool};
        double f0[5], f1[5];
        const HydraulicServoInput in{cmd, 0.0};
        hydraulic_servo_derivative(p, x, in, f0);
        Eigen::Matrix<double, 5, 5> A;
        for (int col = 0; col < 5; ++col) {
          double xp[5] = {x[0], x[1], x[2], x[3], x[4]};
          const double d = 1e-7 * std::max(1.0, std::abs(x[col]));
          xp[col] += d;
          hydraulic_servo_derivative(p, xp, in, f1);
          for (int r = 0; r < 5; ++r) A(r, col) = (f1[r] - f0[r]) / d;
        }
        Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> es(A);
        for (int k = 0; k < 5; ++k) {
          const std::complex<double> z = es.eigenvalues()[k] * c.substep;
          EXPECT_LE(excess_amplification(z), 1.0 + 1e-6) << a.joint << " y " << y << " λh " << z;
        }
      }
    }
  }
}

}  // namespace
}  // namespace jointd::rig
