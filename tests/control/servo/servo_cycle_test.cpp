#include "control/servo/servo_cycle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "config/robot_loader.hpp"
#include "config/transmission_loader.hpp"
#include "kinematics/balancer.hpp"
#include "kinematics/rnea.hpp"
#include "kinematics/transmission/compliance.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/robots.hpp"

namespace jointd::control::servo {
namespace {

struct Arm {
  explicit Arm(const std::string& name)
      : robot(test::shipped_robot(name)),
        train(*config::load_transmission(
            std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml", robot)) {
    model.robot = &robot;
    model.drive_train = &train;
    model.n = robot.nq;
    model.period = 0.004;
  }
  kin::Model robot;
  transmission::Transmission train;
  ServoModel model;
};

MotorFeedback feedback_at(const VectorJ& phi, const VectorJ& phid) {
  MotorFeedback fb;
  fb.position = phi;
  fb.velocity = phid;
  fb.torque = VectorJ::Zero(phi.size());
  fb.has_velocity = true;
  return fb;
}

class ShippedArm : public ::testing::TestWithParam<std::string> {};

// command() maps a joint setpoint to the motors and measure() brings the motors back to the
// same joint state: the two halves use one transmission, in opposite directions.
TEST_P(ShippedArm, CommandThenMeasureRoundTrips) {
  Arm arm(GetParam());
  ServoData data(arm.model);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 200; ++k) {
    JointSetpoint sp{test::random_feasible_q(arm.robot, rng, 0.05),
                     test::random_vector(arm.model.n, rng, 0.5),
                     test::random_vector(arm.model.n, rng, 2.0)};
    MotorCommand out;
    const MotorFeedback none = feedback_at(VectorJ::Zero(arm.model.n), VectorJ::Zero(arm.model.n));
    ASSERT_EQ(command(arm.model, data, sp, none, out), Result::kOk);
    ASSERT_EQ(measure(arm.model, data, feedback_at(out.position, out.velocity)), Result::kOk);
    EXPECT_LT((data.q - sp.position).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((data.qd - sp.velocity).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// The feed-forward is the inverse dynamics, carried to the motors power-consistently:
// τ_φᵀ φ̇ = τ_qᵀ q̇ (φ̇ through the drive train: the motor's speed less its springs' wind-up
// rate), and on the joint side it equals RNEA − balancer.
TEST_P(ShippedArm, FeedForwardIsInverseDynamicsOnTheMotors) {
  Arm arm(GetParam());
  ServoData data(arm.model);
  kin::Data ref(arm.robot);
  std::mt19937_64 rng(6);
  for (int k = 0; k < 100; ++k) {
    JointSetpoint sp{test::random_feasible_q(arm.robot, rng, 0.05),
                     test::random_vector(arm.model.n, rng, 0.5),
                     test::random_vector(arm.model.n, rng, 2.0)};
    MotorCommand out;
    const MotorFeedback none = feedback_at(VectorJ::Zero(arm.model.n), VectorJ::Zero(arm.model.n));
    ASSERT_EQ(command(arm.model, data, sp, none, out), Result::kOk);
    VectorJ tau = kin::rnea(arm.robot, ref, sp.position, sp.velocity, sp.acceleration);
    if (arm.robot.balancer) {
      VectorJ tb(arm.model.n);
      kin::balancer_torque(arm.robot, sp.position, tb);
      tau -= tb;
    }
    EXPECT_LT((data.tau_ff_joint - tau).cwiseAbs().maxCoeff(),
              1e-9 * (1 + tau.cwiseAbs().maxCoeff()));
    const double p_joint = tau.dot(sp.velocity),
                 p_motor = out.torque.dot(out.velocity - data.deflection_rate);
    EXPECT_NEAR(p_motor, p_joint, 1e-9 * (1 + std::abs(p_joint)));
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedArm, ::testing::Values("puma560", "yg1", "arcwelder5"));

TEST(ServoCycle, FeedForwardFractionScalesAndZeroTurnsItOff) {
  Arm arm("puma560");
  ServoData data(arm.model);
  const int n = arm.model.n;
  JointSetpoint sp{VectorJ::Constant(n, 0.2), VectorJ::Zero(n), VectorJ::Zero(n)};
  const MotorFeedback none = feedback_at(VectorJ::Zero(n), VectorJ::Zero(n));
  MotorCommand full, half, off;
  ASSERT_EQ(command(arm.model, data, sp, none, full), Result::kOk);
  ASSERT_GT(full.torque.cwiseAbs().maxCoeff(), 1e-3);  // gravity on the PUMA's shoulder
  arm.model.dynamics_feedforward = 0.5;
  ASSERT_EQ(command(arm.model, data, sp, none, half), Result::kOk);
  EXPECT_LT((half.torque - 0.5 * full.torque).cwiseAbs().maxCoeff(), 1e-12);
  arm.model.dynamics_feedforward = 0.0;
  ASSERT_EQ(command(arm.model, data, sp, none, off), Result::kOk);
  EXPECT_EQ(off.torque.cwiseAbs().maxCoeff(), 0.0);
}

// Without drive velocities, q̇ comes from differencing φ: exact on a ramp once primed.
TEST(ServoCycle, EstimatesVelocityFromPositionsWhenTheDriveSendsNone) {
  Arm arm("puma560");
  ServoData data(arm.model);
  const int n = arm.model.n;
  const VectorJ rate = VectorJ::LinSpaced(n, -3.0, 4.0);  // motor rad/s
  for (int k = 0; k < 5; ++k) {
    MotorFeedback fb;
    fb.position = rate * (k * arm.model.period);
    fb.torque = VectorJ::Zero(n);
    ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);
    if (k == 0) {
      EXPECT_EQ(data.qd.cwiseAbs().maxCoeff(), 0.0);
    }
  }
  for (int i = 0; i < n; ++i) {
    const double k = arm.train.elements[static_cast<std::size_t>(i)].linear.speed_ratio;
    EXPECT_NEAR(data.qd[i], k * rate[i], 1e-9) << "joint " << i;
  }
}

// CST: the PID's torque pushes toward the setpoint, and the dynamics feed-forward rides on it.
TEST(ServoCycle, TorqueModePidPushesTowardTheSetpoint) {
  Arm arm("puma560");
  const int n = arm.model.n;
  for (int i = 0; i < n; ++i) {
    arm.model.mode[static_cast<std::size_t>(i)] = AxisMode::kTorque;
    arm.model.pid[static_cast<std::size_t>(i)].pgain = 2.0;
  }
  arm.model.dynamics_feedforward = 0.0;
  ServoData data(arm.model);
  JointSetpoint sp{VectorJ::Constant(n, 0.1), VectorJ::Zero(n), VectorJ::Zero(n)};
  MotorCommand out;
  const MotorFeedback at_zero = feedback_at(VectorJ::Zero(n), VectorJ::Zero(n));
  ASSERT_EQ(command(arm.model, data, sp, at_zero, out), Result::kOk);
  for (int i = 0; i < n; ++i) {
    // φ_d − φ has the sign of the reducer ratio (q_d > 0); the torque follows it.
    EXPECT_NEAR(out.torque[i], 2.0 * out.position[i], 1e-12) << i;
    EXPECT_NE(out.torque[i], 0.0);
  }
}

TEST(ServoCycle, RejectsWrongSizesAndNonFiniteInputsWithoutTouchingOutputs) {
  Arm arm("puma560");
  ServoData data(arm.model);
  const int n = arm.model.n;
  MotorFeedback fb = feedback_at(VectorJ::Zero(n), VectorJ::Zero(n));
  ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);
  const VectorJ q_before = data.q;
  fb.position[2] = std::nan("");
  EXPECT_EQ(measure(arm.model, data, fb), Result::kNotFinite);
  EXPECT_EQ(data.q, q_before);
  fb.position = VectorJ::Zero(n - 1);
  EXPECT_EQ(measure(arm.model, data, fb), Result::kSizeMismatch);
  JointSetpoint sp{VectorJ::Zero(n), VectorJ::Zero(n), VectorJ::Zero(n)};
  sp.velocity[0] = INFINITY;
  MotorCommand out;
  out.position = VectorJ::Constant(n, 7.0);
  EXPECT_EQ(command(arm.model, data, sp, feedback_at(VectorJ::Zero(n), VectorJ::Zero(n)), out),
            Result::kNotFinite);
  EXPECT_EQ(out.position, VectorJ::Constant(n, 7.0));
}

TEST(ServoCycle, AllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  Arm arm("yg1");
  ServoData data(arm.model);
  const int n = arm.model.n;
  JointSetpoint sp{VectorJ::Constant(n, 0.05), VectorJ::Constant(n, 0.1), VectorJ::Zero(n)};
  MotorFeedback fb = feedback_at(VectorJ::Zero(n), VectorJ::Zero(n));
  MotorCommand out;
  ASSERT_EQ(command(arm.model, data, sp, fb, out), Result::kOk);  // sizes the outputs once
  test::AllocationCounter c;
  for (int k = 0; k < 100; ++k) {
    fb.position = out.position;
    (void)measure(arm.model, data, fb);
    (void)command(arm.model, data, sp, fb, out);
  }
  EXPECT_EQ(c.count(), 0u);
}

}  // namespace
}  // namespace jointd::control::servo

namespace jointd::control::servo {
namespace {

// A TPDO that comes late (no sample one cycle, two periods' motion the next) must not look
// like a doubling of speed: the interval between samples is what divides.
TEST(ServoCycle, LateSamplesDoNotLookLikeSpeed) {
  Arm arm("puma560");
  ServoData data(arm.model);
  const int n = arm.model.n;
  const double T = arm.model.period, rate = 10.0;  // motor rad/s
  MotorFeedback fb;
  fb.torque = VectorJ::Zero(n);
  fb.sample_interval = VectorJ::Constant(n, T);
  double t = 0;
  for (int k = 0; k < 3; ++k, t += T) {
    fb.position = VectorJ::Constant(n, rate * t);
    ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);
  }
  const VectorJ before = data.motor.velocity;
  fb.sample_interval.setZero(n);  // this cycle: no new sample (position is the old one)
  ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);
  EXPECT_EQ(data.motor.velocity, before);
  t += T;
  fb.position = VectorJ::Constant(n, rate * t);  // the late sample: two periods of motion
  fb.sample_interval = VectorJ::Constant(n, 2 * T);
  ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(data.motor.velocity[i], rate, 1e-9) << i;
}

}  // namespace
}  // namespace jointd::control::servo

namespace jointd::control::servo {
namespace {

// Standing still at q.
JointSetpoint standing_at(const VectorJ& q) {
  return {q, VectorJ::Zero(q.size()), VectorJ::Zero(q.size())};
}

// The motor angles the drive train's map gives for q (no spring).
VectorJ rigid_motor_angles(const Arm& arm, const VectorJ& q) {
  VectorJ phi(q.size());
  EXPECT_EQ(transmission::motor_position(arm.train, q, phi), Result::kOk);
  return phi;
}

// The PUMA holding a pose against gravity: the feed-forward torque twists each reducer's spring
// (transmission stiffness) and the motor is sent that much further; measure() takes the wind-up
// off again, so the joint side reads where the path wants it.
TEST(ServoCycle, WindsTheSpringsUpByTheFeedForwardTorque) {
  Arm arm("puma560");
  ASSERT_TRUE(transmission::has_compliance(arm.train));
  ServoData data(arm.model);
  const int n = arm.model.n;
  const JointSetpoint sp = standing_at(VectorJ::Constant(n, 0.3));
  const VectorJ rigid = rigid_motor_angles(arm, sp.position);
  MotorCommand out;
  ASSERT_EQ(command(arm.model, data, sp, feedback_at(rigid, VectorJ::Zero(n)), out), Result::kOk);
  for (int i = 0; i < n; ++i) {
    const double full = data.tau_ff_motor[i] / transmission::motor_side_stiffness(arm.train, i);
    EXPECT_NEAR(out.position[i] - rigid[i], full, 1e-12) << "motor " << i;
  }
  // Gravity on the shoulder winds j2's spring by a visible amount (motor rad).
  EXPECT_GT(std::abs(out.position[1] - rigid[1]), 1e-2);
  ASSERT_EQ(measure(arm.model, data, feedback_at(out.position, out.velocity)), Result::kOk);
  EXPECT_LT((data.q - sp.position).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(data.qd.cwiseAbs().maxCoeff(), 1e-9);  // the wind-up's rate is not joint motion
}

// An arm standing with its motors held (brakes) at power-on: the springs carry gravity. A reset
// (on enable) reads the joint that much below the motor angle, so the hold that follows sends
// the motor where it stands: nothing moves at enable, the first time or after a fault.
TEST(ServoCycle, AResetReadsTheJointWithTheWindUpGravityGivesIt) {
  Arm arm("puma560");
  ServoData data(arm.model);
  const int n = arm.model.n;
  const VectorJ phi = rigid_motor_angles(arm, VectorJ::Constant(n, 0.3));
  const MotorFeedback fb = feedback_at(phi, VectorJ::Zero(n));
  ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);  // no command yet: q = g(φ)
  VectorJ raw(n);
  ASSERT_EQ(transmission::joint_position(arm.train, phi, raw), Result::kOk);
  EXPECT_LT((data.q - raw).cwiseAbs().maxCoeff(), 1e-12);
  reset(arm.model, data);
  EXPECT_GT((raw - data.q).cwiseAbs().maxCoeff(), 1e-4);  // the shoulder's sag
  MotorCommand out;
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(command(arm.model, data, standing_at(data.q), fb, out), Result::kOk);
    EXPECT_LT((out.position - phi).cwiseAbs().maxCoeff(), 1e-6) << "cycle " << k;
    ASSERT_EQ(measure(arm.model, data, fb), Result::kOk);
  }
}

// Without a stiffness the drive train is rigid: the motor goes exactly where the map says.
TEST(ServoCycle, ARigidDriveTrainSendsTheMapsMotorAngle) {
  Arm arm("puma560");
  arm.train.stiffness.fill(0.0);
  ServoData data(arm.model);
  const int n = arm.model.n;
  const JointSetpoint sp = standing_at(VectorJ::Constant(n, 0.3));
  const VectorJ rigid = rigid_motor_angles(arm, sp.position);
  MotorCommand out;
  for (int k = 0; k < 100; ++k)
    ASSERT_EQ(command(arm.model, data, sp, feedback_at(rigid, VectorJ::Zero(n)), out), Result::kOk);
  EXPECT_LT((out.position - rigid).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace jointd::control::servo
