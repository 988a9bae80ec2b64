// The per-cycle servo pipeline's constant model and its preallocated workspace (Pinocchio's
// Model/Data split): the arm, its transmission, and per motor what the drive is given — a
// position (CSP: the drive closes the loops, jointd adds velocity and torque feed-forward), a
// velocity (CSV: jointd's PID closes the position loop) or a torque (CST: jointd's PID closes it
// with the dynamics model's feed-forward), or a valve's spool (CiA 408 spool modes: jointd's PID
// closes the position loop on the piston transducer, the output is the spool, per unit of its
// stroke, ±1; the planner's velocity reaches it through FF1 — the valve's flow gain, spool per
// unit of piston speed — not through a torque model).
#pragma once

#include <array>

#include "control/pid/pid.hpp"
#include "kinematics/data.hpp"
#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"

namespace jointd::control::servo {

enum class AxisMode : std::uint8_t { kPosition, kVelocity, kTorque, kSpool };

struct ServoModel {
  const kin::Model* robot = nullptr;                        // not owned
  const transmission::Transmission* drive_train = nullptr;  // not owned
  int n = 0;                                                // joints = motors
  double period = 0.004;                                    // s
  std::array<AxisMode, kMaxJoints> mode{};
  std::array<PidParameters, kMaxJoints> pid{};  // CSV / CST / spool axes
  // τ_ff = RNEA(q_d, q̇_d, q̈_d) − balancer, mapped to the motors (0 = off). A fraction lets a
  // commissioning engineer bring the model in gradually.
  double dynamics_feedforward = 1.0;
  // Without a velocity from the drive, q̇ is the backward difference of φ through this
  // first-order filter (time constant, s; 0 = raw difference).
  double velocity_filter = 0.0;
};

// What the drives report this cycle (motor side, SI).
struct MotorFeedback {
  VectorJ position, velocity, torque;
  bool has_velocity = false;  // velocity comes from the drives (else estimated)
  // Without drive velocities: per motor the time since its previous sample (s), 0 when no new
  // sample came this cycle. Empty: every cycle brings one sample per motor, one period apart.
  VectorJ sample_interval;
};

// The setpoint of this cycle (joint side, from the planner).
struct JointSetpoint {
  VectorJ position, velocity, acceleration;
};

// What goes to the drives this cycle (motor side, SI): the quantity of each axis' mode plus
// the feed-forwards a CSP drive can take. A spool axis' output is in `torque` (the axis'
// effort: per unit of spool stroke there).
struct MotorCommand {
  VectorJ position, velocity, torque;
};

struct ServoData {
  explicit ServoData(const ServoModel& model);
  kin::Data kin;
  transmission::MotorState motor;
  transmission::JointState joint;
  std::array<PidState, kMaxJoints> pid{};
  VectorJ previous_motor_position, motor_velocity_estimate, balancer_torque;
  std::array<bool, kMaxJoints> primed{};  // previous_motor_position[i] holds a sample
  // Measured joint state of the last measure() (q, q̇, τ).
  VectorJ q, qd, tau;
  // Feed-forward of the last command(): joint and motor side.
  VectorJ tau_ff_joint, tau_ff_motor;
  // Motor angle added to wind the drive train's springs up by the feed-forward torque in the
  // last command() (Δφ, transmission stiffness: compliance.hpp) and its rate. measure() takes
  // both off the motor: q is the joint side's angle, not the motor's.
  VectorJ deflection, deflection_rate;
};

}  // namespace jointd::control::servo
