#include "control/servo/servo_cycle.hpp"

#include "kinematics/balancer.hpp"
#include "kinematics/rnea.hpp"
#include "kinematics/transmission/compliance.hpp"

namespace jointd::control::servo {

ServoData::ServoData(const ServoModel& model) : kin(*model.robot) {
  const int n = model.n;
  for (VectorJ* v : {&motor.position, &motor.velocity, &motor.acceleration, &motor.effort,
                     &joint.position, &joint.velocity, &joint.acceleration, &joint.effort,
                     &previous_motor_position, &motor_velocity_estimate, &balancer_torque, &q, &qd,
                     &tau, &tau_ff_joint, &tau_ff_motor, &deflection, &deflection_rate})
    v->setZero(n);
}

namespace {

// The feed-forward's joint torque with the fraction applied: RNEA − balancer.
void joint_feedforward(const ServoModel& model, ServoData& data, const VectorJ& q,
                       const VectorJ& qd, const VectorJ& qdd) {
  if (!(model.dynamics_feedforward > 0.0)) {
    data.tau_ff_joint.setZero(model.n);
    return;
  }
  data.tau_ff_joint = kin::rnea(*model.robot, data.kin, q, qd, qdd);
  if (model.robot->balancer) {
    kin::balancer_torque(*model.robot, q, data.balancer_torque);
    data.tau_ff_joint -= data.balancer_torque;
  }
  data.tau_ff_joint *= model.dynamics_feedforward;
}

// At rest with the motors held (brakes, or a drive holding position) the springs still carry
// gravity: the joint side is the motor angle less that wind-up. Two fixed-point steps of
// q = g(φ − Δφ(τ_g(q))) (the twist is a few mrad, so the torque barely changes between them).
void settle_on_gravity(const ServoModel& model, ServoData& data) {
  const int n = model.n;
  for (int i = 0; i < n; ++i)
    if (!data.primed[static_cast<std::size_t>(i)]) return;  // no sample yet: nothing to read
  const VectorJ& phi = data.previous_motor_position;
  VectorJ wind = VectorJ::Zero(n), q(n);
  if (transmission::joint_position(*model.drive_train, phi, q) != Result::kOk) return;
  const VectorJ zero = VectorJ::Zero(n);
  const int steps = transmission::has_compliance(*model.drive_train) ? 2 : 0;  // rigid: q = g(φ)
  for (int step = 0; step < steps; ++step) {
    joint_feedforward(model, data, q, zero, zero);
    transmission::JointState js;
    js.position = q;
    js.effort = data.tau_ff_joint;
    transmission::MotorState ms;
    if (transmission::to_motor(*model.drive_train, js, ms) != Result::kOk ||
        transmission::compliance_deflection(*model.drive_train, ms.effort, wind) != Result::kOk ||
        transmission::joint_position(*model.drive_train, phi - wind, q) != Result::kOk)
      return;
  }
  data.deflection = wind;
  data.q = q;
  data.joint.position = q;
}

}  // namespace

void reset(const ServoModel& model, ServoData& data) {
  for (int i = 0; i < model.n; ++i) pid_reset(data.pid[static_cast<std::size_t>(i)]);
  // A hold follows: q is read with the wind-up gravity gives the springs at this pose, which
  // is the one the first command will send (the motor stays where it stands, the joint too).
  settle_on_gravity(model, data);
  data.deflection_rate.setZero(model.n);
  data.primed.fill(false);
  data.motor_velocity_estimate.setZero(model.n);
}

Result measure(const ServoModel& model, ServoData& data, const MotorFeedback& fb) {
  const int n = model.n;
  if (fb.position.size() != n || fb.torque.size() != n ||
      (fb.has_velocity && fb.velocity.size() != n))
    return Result::kSizeMismatch;
  if (!fb.position.allFinite() || !fb.torque.allFinite()) return Result::kNotFinite;
  if (fb.has_velocity) {
    if (!fb.velocity.allFinite()) return Result::kNotFinite;
    data.motor.velocity = fb.velocity - data.deflection_rate;
    data.previous_motor_position = fb.position;
    data.primed.fill(true);
  } else {
    // Differences between samples over the time between them: a cycle without a new sample
    // (a late or lost TPDO) keeps the estimate, and the next sample is not taken as one
    // period's motion.
    const bool timed = fb.sample_interval.size() == n;
    for (int i = 0; i < n; ++i) {
      const double dt = timed ? fb.sample_interval[i] : model.period;
      if (!(dt > 0)) continue;  // no new sample for this motor
      if (data.primed[static_cast<std::size_t>(i)]) {
        const double tau = model.velocity_filter;
        const double alpha = tau > 0 ? dt / (tau + dt) : 1.0;
        const double raw = (fb.position[i] - data.previous_motor_position[i]) / dt;
        data.motor_velocity_estimate[i] += alpha * (raw - data.motor_velocity_estimate[i]);
      }
      data.previous_motor_position[i] = fb.position[i];
      data.primed[static_cast<std::size_t>(i)] = true;
    }
    data.motor.velocity = data.motor_velocity_estimate - data.deflection_rate;
  }
  // The joint side is where the motor is less the springs' wind-up the last command added (and
  // moves as fast less its rate).
  data.motor.position = fb.position - data.deflection;
  data.deflection_rate.setZero(n);  // a rate is the last command's: none if none follows
  data.motor.effort = fb.torque;
  data.motor.acceleration.resize(0);
  const Result r = transmission::to_joint(*model.drive_train, data.motor, data.joint);
  if (r != Result::kOk) return r;
  data.q = data.joint.position;
  data.qd = data.joint.velocity;
  data.tau = data.joint.effort;
  return Result::kOk;
}

Result command(const ServoModel& model, ServoData& data, const JointSetpoint& sp,
               const MotorFeedback& fb, MotorCommand& out) {
  const int n = model.n;
  if (sp.position.size() != n || sp.velocity.size() != n || sp.acceleration.size() != n ||
      fb.position.size() != n)
    return Result::kSizeMismatch;
  if (!sp.position.allFinite() || !sp.velocity.allFinite() || !sp.acceleration.allFinite())
    return Result::kNotFinite;

  joint_feedforward(model, data, sp.position, sp.velocity, sp.acceleration);
  data.joint.position = sp.position;
  data.joint.velocity = sp.velocity;
  data.joint.acceleration = sp.acceleration;
  data.joint.effort = data.tau_ff_joint;
  const Result r = transmission::to_motor(*model.drive_train, data.joint, data.motor);
  if (r != Result::kOk) return r;
  data.tau_ff_motor = data.motor.effort;
  if (transmission::has_compliance(*model.drive_train)) {
    VectorJ wind(n);
    const Result c =
        transmission::compliance_deflection(*model.drive_train, data.tau_ff_motor, wind);
    if (c != Result::kOk) return c;
    // The spring winds up along the path: its rate belongs to the velocity feed-forward.
    data.deflection_rate = (wind - data.deflection) / model.period;
    data.motor.velocity += data.deflection_rate;
    data.motor.position += wind;
    data.deflection = wind;
  }

  out.position = data.motor.position;
  out.velocity = data.motor.velocity;
  out.torque = data.tau_ff_motor;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (model.mode[k] == AxisMode::kPosition) continue;
    PidInput in;
    in.command = data.motor.position[i];
    in.feedback = fb.position[i];
    in.has_velocities = true;
    in.command_velocity = data.motor.velocity[i];
    in.feedback_velocity = fb.has_velocity ? fb.velocity[i] : data.motor_velocity_estimate[i];
    in.command_acceleration = data.motor.acceleration[i];
    in.feedforward = model.mode[k] == AxisMode::kTorque ? data.tau_ff_motor[i] : 0.0;
    const PidOutput o = pid_step(model.pid[k], data.pid[k], in, model.period);
    // kTorque and kSpool both go out as the axis' effort (torque, or spool per unit).
    if (model.mode[k] == AxisMode::kVelocity)
      out.velocity[i] = o.output;
    else
      out.torque[i] = o.output;
  }
  return Result::kOk;
}

}  // namespace jointd::control::servo
