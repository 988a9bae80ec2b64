#include "rig/plants/arm_plant.hpp"

#include <cmath>

#include "kinematics/balancer.hpp"
#include "kinematics/forward_dynamics.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "kinematics/mass_matrix.hpp"
#include "kinematics/rnea.hpp"
#include "rig/plants/rk4.hpp"

namespace jointd::rig {

ArmPlant::ArmPlant(const kin::Model& m) : model(&m), data(m) {}

namespace {

double motor_side_stiffness(const AxisDriveParams& a) {
  return a.flexspline.stiffness / (a.flexspline.ratio * a.flexspline.ratio);
}
double motor_side_damping(const AxisDriveParams& a) {
  return a.flexspline.damping / (a.flexspline.ratio * a.flexspline.ratio);
}

// The elastic elements' torques: on the joints (tau_q) and back on the rotors (tau_phi).
PlantResult elastic_torques(const ArmPlant& plant, const VectorJ& q, const VectorJ& qd,
                            const VectorJ& theta_m, const VectorJ& omega_m, VectorJ& tau_q,
                            VectorJ& tau_phi) {
  const int n = plant.model->nq;
  if (!plant.transmission) {
    for (int j = 0; j < n; ++j) {
      const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
      tau_q[j] = flexspline_torque(a.flexspline, theta_m[j], omega_m[j], q[j], qd[j]);
      tau_phi[j] = tau_q[j] / a.flexspline.ratio;
    }
    return PlantResult::kOk;
  }
  transmission::JointState js;
  js.position = q;
  js.velocity = qd;
  transmission::MotorState ms;
  if (transmission::to_motor(*plant.transmission, js, ms) != transmission::Result::kOk) {
    return PlantResult::kTransmission;
  }
  for (int j = 0; j < n; ++j) {
    const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
    tau_phi[j] = motor_side_stiffness(a) * (theta_m[j] - ms.position[j]) +
                 motor_side_damping(a) * (omega_m[j] - ms.velocity[j]);
  }
  ms.velocity.resize(0);
  ms.acceleration.resize(0);
  ms.effort = tau_phi;
  transmission::JointState out;
  if (transmission::to_joint(*plant.transmission, ms, out) != transmission::Result::kOk) {
    return PlantResult::kTransmission;
  }
  tau_q = out.effort;
  return PlantResult::kOk;
}

// Motor angles and motor-side torques that hold the joints at q against `hold` (joint torques).
PlantResult holding_motor_side(const ArmPlant& plant, const VectorJ& q, const VectorJ& hold,
                               VectorJ& theta_m, VectorJ& tau_phi) {
  const int n = plant.model->nq;
  if (!plant.transmission) {
    for (int j = 0; j < n; ++j) {
      const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
      const double wind = a.flexspline.stiffness > 0.0 ? hold[j] / a.flexspline.stiffness : 0.0;
      theta_m[j] = a.flexspline.ratio * (q[j] + wind);
      tau_phi[j] = hold[j] / a.flexspline.ratio;
    }
    return PlantResult::kOk;
  }
  transmission::JointState js;
  js.position = q;
  js.effort = hold;
  transmission::MotorState ms;
  if (transmission::to_motor(*plant.transmission, js, ms) != transmission::Result::kOk) {
    return PlantResult::kTransmission;
  }
  for (int j = 0; j < n; ++j) {
    const double k = motor_side_stiffness(plant.axes[static_cast<std::size_t>(j)]);
    tau_phi[j] = ms.effort[j];
    theta_m[j] = ms.position[j] + (k > 0.0 ? ms.effort[j] / k : 0.0);
  }
  return PlantResult::kOk;
}

}  // namespace

ArmPlantState make_arm_state(ArmPlant& plant, const VectorJ& q0) {
  const int n = plant.model->nq;
  ArmPlantState s;
  s.q = q0;
  s.qd = VectorJ::Zero(n);
  s.motor_angle = VectorJ::Zero(n);
  s.motor_velocity = VectorJ::Zero(n);
  VectorJ hold = kin::gravity_torque(*plant.model, plant.data, q0);
  if (plant.balancer && plant.model->balancer) {
    VectorJ tb(n);
    kin::balancer_torque(*plant.model, q0, tb);
    hold -= tb;
  }
  VectorJ tau_phi = VectorJ::Zero(n);
  holding_motor_side(plant, q0, hold, s.motor_angle, tau_phi);
  for (int j = 0; j < n; ++j) {
    const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
    // The current (and the current loop's integrator, which holds the voltage) that balance the
    // wound-up elastic element; a motor without torque constant carries none.
    DcMotorElectricalState& e = s.electrical[static_cast<std::size_t>(j)];
    e.current = a.motor.torque_constant != 0.0 ? tau_phi[j] / a.motor.torque_constant : 0.0;
    e.integrator = a.motor.resistance * e.current;
    e.voltage = e.integrator;
    s.encoder[static_cast<std::size_t>(j)] = make_encoder_state(a.encoder);
  }
  return s;
}

void holding_currents(ArmPlant& plant, const VectorJ& q, ArmCommand& cmd) {
  const int n = plant.model->nq;
  VectorJ hold = kin::gravity_torque(*plant.model, plant.data, q);
  if (plant.balancer && plant.model->balancer) {
    VectorJ tb(n);
    kin::balancer_torque(*plant.model, q, tb);
    hold -= tb;
  }
  VectorJ theta(n), tau_phi = VectorJ::Zero(n);
  holding_motor_side(plant, q, hold, theta, tau_phi);
  for (int j = 0; j < n; ++j) {
    const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
    const double i = a.motor.torque_constant != 0.0 ? tau_phi[j] / a.motor.torque_constant : 0.0;
    cmd.amplifier[static_cast<std::size_t>(j)] = {AmplifierMode::kCurrent, i};
  }
}

PlantResult arm_mechanical_derivative(ArmPlant& plant, const StateVector& x,
                                      const VectorJ& motor_current, StateVector& dx,
                                      const std::array<bool, kMaxJoints>* brake) {
  const kin::Model& m = *plant.model;
  const int n = m.nq;
  const VectorJ q = x.segment(0, n);
  const VectorJ qd = x.segment(n, n);
  VectorJ tau(n), tau_phi(n);
  const PlantResult r =
      elastic_torques(plant, q, qd, x.segment(2 * n, n), x.segment(3 * n, n), tau, tau_phi);
  if (r != PlantResult::kOk) return r;
  for (int j = 0; j < n; ++j) {
    const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
    if (brake != nullptr && (*brake)[static_cast<std::size_t>(j)]) {
      dx[2 * n + j] = 0.0;  // the brake holds the rotor
      dx[3 * n + j] = 0.0;
      continue;
    }
    dx[2 * n + j] = x[3 * n + j];
    dx[3 * n + j] = (a.motor.torque_constant * motor_current[j] -
                     a.motor.viscous_friction * x[3 * n + j] - tau_phi[j]) /
                    a.motor.rotor_inertia;
  }
  if (plant.balancer && m.balancer) {
    VectorJ tb(n);
    kin::balancer_torque(m, q, tb);
    tau += tb;
  }
  VectorJ qdd(n);
  if (kin::forward_dynamics(m, plant.data, q, qd, tau, qdd) != kin::DynamicsResult::kOk) {
    return PlantResult::kSingularMassMatrix;
  }
  dx.segment(0, n) = qd;
  dx.segment(n, n) = qdd;
  return PlantResult::kOk;
}

PlantResult arm_plant_substep(ArmPlant& plant, ArmPlantState& s, const ArmCommand& cmd, double h) {
  const int n = plant.model->nq;
  VectorJ current(n);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const AxisDriveParams& a = plant.axes[k];
    const double u = amplifier_voltage(a.motor, a.current_loop, s.electrical[k], cmd.amplifier[k],
                                       s.motor_velocity[j], h);
    current[j] = advance_armature(a.motor, s.electrical[k], u, s.motor_velocity[j], h);
  }
  StateVector x(4 * n);
  for (int j = 0; j < n; ++j)
    if (cmd.brake[static_cast<std::size_t>(j)]) s.motor_velocity[j] = 0.0;  // brake closes
  x << s.q, s.qd, s.motor_angle, s.motor_velocity;
  PlantResult result = PlantResult::kOk;
  rk4_step(x, h, [&](const StateVector& y, StateVector& dy) {
    const PlantResult r = arm_mechanical_derivative(plant, y, current, dy, &cmd.brake);
    if (r != PlantResult::kOk) {
      result = r;
      dy.setZero();
    }
  });
  if (result != PlantResult::kOk) return result;
  if (!x.allFinite()) return PlantResult::kNotFinite;
  s.q = x.segment(0, n);
  s.qd = x.segment(n, n);
  s.motor_angle = x.segment(2 * n, n);
  s.motor_velocity = x.segment(3 * n, n);
  s.time += h;
  return PlantResult::kOk;
}

PlantResult arm_plant_advance(ArmPlant& plant, ArmPlantState& s, const ArmCommand& cmd, double dt) {
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / plant.substep - 1e-9)));
  const double h = dt / steps;
  for (int k = 0; k < steps; ++k) {
    const PlantResult r = arm_plant_substep(plant, s, cmd, h);
    if (r != PlantResult::kOk) return r;
  }
  return PlantResult::kOk;
}

ArmAxisMeasurement measure_axis(const ArmPlant& plant, ArmPlantState& s, int axis) {
  const auto k = static_cast<std::size_t>(axis);
  ArmAxisMeasurement out;
  out.motor_angle = s.motor_angle[axis];
  out.motor_velocity = s.motor_velocity[axis];
  out.current = s.electrical[k].current;
  out.joint_angle = s.q[axis];
  out.encoder_counts = encoder_counts(plant.axes[k].encoder, s.encoder[k], s.motor_angle[axis]);
  return out;
}

double rigid_arm_energy(const kin::Model& model, kin::Data& data, const VectorJ& q,
                        const VectorJ& qd) {
  const MatrixJ& H = kin::mass_matrix(model, data, q);  // runs forward kinematics too
  double e = 0.5 * qd.dot(H * qd);
  for (int j = 0; j < model.nq; ++j) {
    const kin::Joint& jt = model.joints[static_cast<std::size_t>(j)];
    const Pose& f = data.oMi[static_cast<std::size_t>(j + 1)];
    const Eigen::Vector3d c = f.R * jt.link.com + f.p;
    e -= jt.link.mass * model.gravity.dot(c);
  }
  return e;
}

double arm_plant_energy(ArmPlant& plant, const ArmPlantState& s) {
  const kin::Model& m = *plant.model;
  double e = rigid_arm_energy(m, plant.data, s.q, s.qd);
  VectorJ phi(m.nq);
  if (plant.transmission) transmission::motor_position(*plant.transmission, s.q, phi);
  for (int j = 0; j < m.nq; ++j) {
    const AxisDriveParams& a = plant.axes[static_cast<std::size_t>(j)];
    // Motor-side twist θ_m − φ(q) with k = K_H/i² (for the constant ratio φ = i q).
    const double twist =
        s.motor_angle[j] - (plant.transmission ? phi[j] : a.flexspline.ratio * s.q[j]);
    e += 0.5 * a.motor.rotor_inertia * s.motor_velocity[j] * s.motor_velocity[j] +
         0.5 * motor_side_stiffness(a) * twist * twist;
  }
  if (plant.balancer && m.balancer) {
    // Spring energy ½K(l' − l0)² of (6-16)'s geometry.
    const kin::SpringBalancer& b = *m.balancer;
    const double th = s.q[b.joint] + b.angle_offset;
    const double r = b.l2 - b.h2;
    const double len = std::sqrt(b.h1 * b.h1 + r * r - 2.0 * b.h1 * r * std::cos(th));
    e += 0.5 * b.stiffness * (len - b.free_length) * (len - b.free_length);
  }
  return e;
}

PlantResult rigid_arm_step(const kin::Model& model, kin::Data& data, VectorJ& q, VectorJ& qd,
                           const VectorJ& tau, double h) {
  const int n = model.nq;
  StateVector x(2 * n);
  x << q, qd;
  PlantResult result = PlantResult::kOk;
  rk4_step(x, h, [&](const StateVector& y, StateVector& dy) {
    const VectorJ qq = y.segment(0, n);
    const VectorJ vv = y.segment(n, n);
    VectorJ qdd(n);
    if (kin::forward_dynamics(model, data, qq, vv, tau, qdd) != kin::DynamicsResult::kOk) {
      result = PlantResult::kSingularMassMatrix;
      qdd.setZero();
    }
    dy.segment(0, n) = vv;
    dy.segment(n, n) = qdd;
  });
  if (result != PlantResult::kOk) return result;
  if (!x.allFinite()) return PlantResult::kNotFinite;
  q = x.segment(0, n);
  qd = x.segment(n, n);
  return PlantResult::kOk;
}

}  // namespace jointd::rig
