// Motor angles ↔ joint angles (spec §3): per motor a scalar map a_j = g_j(φ_j) (reducer train or
// linear-actuator linkage), then a constant invertible coupling q = C·a + q0 (parallelograms,
// chains, differential wrists). The model is built once from config; every function below runs
// on the real-time cycle: fixed-capacity storage, no allocation, no exceptions, a Result code.
// On any Result other than kOk the outputs are left untouched.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kinematics/transmission/actuator_element.hpp"
#include "kinematics/transmission/encoder.hpp"
#include "kinematics/transmission/result.hpp"
#include "kinematics/types.hpp"

namespace jointd::transmission {

// What a motor (with its amplifier) can do; 0 = not given.
struct MotorLimits {
  double velocity = 0.0;      // rad/s (m/s for a cylinder)
  double acceleration = 0.0;  // rad/s²
  double torque = 0.0;        // N·m (N for a cylinder)
};

struct MotorInfo {
  std::string name;
  std::string element;  // what drives the joint side, for messages and reports
  Encoder encoder;
  MotorLimits limits;
};

struct Transmission {
  int n = 0;  // motors = joints
  std::array<ActuatorElement, kMaxJoints> elements{};
  MatrixJ coupling;          // C: joints × drive angles
  MatrixJ coupling_inverse;  // C⁻¹, computed once at load time
  VectorJ q0;
  // K_j: torsional stiffness at element j's output, N·m/rad (0 = rigid); compliance.hpp.
  std::array<double, kMaxJoints> stiffness{};
  std::vector<MotorInfo> motors;  // n entries; not used by the maps
};

// Builds an n-motor transmission with linear 1:1 elements, C = I, q0 = 0.
Transmission identity_transmission(int n);
// Sets C and its inverse; false (nothing changed) if C is not n×n or is singular.
bool set_coupling(Transmission& t, const MatrixJ& coupling);

// Encoder counts → motor angles for all motors (the CAN-rx edge); refs[j] and counts[j] belong
// to motor j. kNotReferenced while an incremental encoder is not homed.
Result motor_angles_from_counts(const Transmission& t,
                                const std::array<EncoderReference, kMaxJoints>& refs,
                                const std::array<std::int64_t, kMaxJoints>& counts,
                                VectorJ& phi) noexcept;

// φ → q = C·g(φ) + q0.
Result joint_position(const Transmission& t, const VectorJ& phi, VectorJ& q) noexcept;
// q → φ = g⁻¹(C⁻¹(q − q0)).
Result motor_position(const Transmission& t, const VectorJ& q, VectorJ& phi) noexcept;
// ∂q/∂φ = C·diag(g'(φ)).
Result jacobian(const Transmission& t, const VectorJ& phi, MatrixJ& dq_dphi) noexcept;
// ∂φ/∂q at joint position q = diag(1/g'(φ))·C⁻¹: column j is how each motor turns per unit of
// +q_j (its signs: which way the motors turn). Load time (not for the cycle).
Result motor_per_joint(const Transmission& t, const VectorJ& q, MatrixJ& dphi_dq);

// Both sides of a drive train. velocity, acceleration and effort may be empty (size 0): then
// they are skipped and the corresponding outputs are emptied; otherwise they must have n entries.
// An acceleration given without a velocity is mapped at zero velocity (no g''·φ̇² term).
struct MotorState {
  VectorJ position;      // φ
  VectorJ velocity;      // φ̇
  VectorJ acceleration;  // φ̈
  VectorJ effort;        // τ_φ (motor torque, or cylinder force)
};
struct JointState {
  VectorJ position;      // q
  VectorJ velocity;      // q̇
  VectorJ acceleration;  // q̈
  VectorJ effort;        // τ_q
};

// Motor → joint: q = C g + q0, q̇ = C g' φ̇, q̈ = C (g' φ̈ + g'' φ̇²), τ_q = C⁻ᵀ (τ_φ / g')
// (power conservation τ_qᵀ q̇ = τ_φᵀ φ̇).
Result to_joint(const Transmission& t, const MotorState& motor, JointState& joint) noexcept;
// Joint → motor: φ = g⁻¹(C⁻¹(q − q0)), φ̇ = C⁻¹q̇ / g', φ̈ = (C⁻¹q̈ − g'' φ̇²) / g',
// τ_φ = g' · Cᵀ τ_q.
Result to_motor(const Transmission& t, const JointState& joint, MotorState& motor) noexcept;

}  // namespace jointd::transmission
