// The arm on the rig: the chain's rigid-body forward dynamics (kin::forward_dynamics) under
// gravity, optional spring balancer, each joint driven through a flexspline (two-mass joint) by a
// DC motor with its amplifier. A drive node owns one axis' command and reads its measurement;
// the arm steps all axes together because the links couple them.
//
// State per axis: motor angle/velocity (motor side), armature current; the chain: q, q̇.
// Per substep h: each amplifier computes U (ZOH), the armature current advances exactly
// (rig/plants/dc_motor.hpp), then RK4 integrates [q, q̇, θ_m, ω_m] with the mean motor torques.
// The default substep 0.25 ms (four per 1 ms rig cycle) keeps |R(λh)| ≤ 1 for every mode of the
// shipped configurations (tests/rig/plants/stability_test.cpp computes the eigenvalues).
#pragma once

#include <array>

#include "kinematics/data.hpp"
#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "rig/plants/dc_motor.hpp"
#include "rig/plants/encoder.hpp"
#include "rig/plants/flexible_joint.hpp"

namespace jointd::rig {

inline constexpr int kMaxStates = 4 * kMaxJoints;
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStates, 1>;

struct AxisDriveParams {
  DcMotorParams motor;
  CurrentLoopParams current_loop;
  FlexsplineParams flexspline;  // ratio = motor angle / joint angle (sign included)
  EncoderParams encoder;        // on the motor shaft
};

// kTransmission: the drive train's map failed (a linkage outside its stroke or at a dead centre).
enum class PlantResult { kOk, kSingularMassMatrix, kNotFinite, kTransmission };

// Constant plant description + preallocated workspace (one per thread that steps it).
struct ArmPlant {
  explicit ArmPlant(const kin::Model& m);
  const kin::Model* model;
  kin::Data data;
  std::array<AxisDriveParams, kMaxJoints> axes{};
  bool balancer = false;  // apply model.balancer's spring torque (if the model has one)
  // Optional drive train (config `transmission:`): the motors then drive the joints through its
  // maps φ(q) (so a ball-screw arm sees its configuration-dependent ratio, a differential wrist its
  // coupling) and the elastic element sits on the motor side: τ_φ = k(θ_m − φ(q)) + c(θ̇_m − φ̇),
  // k = K_H / i², c = C_H / i² with i = flexspline.ratio (the nominal ratio), joint torques
  // τ_q = C⁻ᵀ(τ_φ / g') (power-consistent, transmission::to_joint). Null: τ_R of the flexspline
  // through the constant ratio. Not owned; must outlive the plant.
  const transmission::Transmission* transmission = nullptr;
  double substep = 2.5e-4;  // s
};

struct ArmPlantState {
  VectorJ q, qd;  // joint side
  VectorJ motor_angle, motor_velocity;
  std::array<DcMotorElectricalState, kMaxJoints> electrical{};
  std::array<EncoderState, kMaxJoints> encoder{};
  double time = 0.0;
};

struct ArmCommand {
  std::array<AmplifierCommand, kMaxJoints> amplifier{};
  // Holding brake on the motor shaft engaged (a real arm's drives close it whenever the power
  // stage is off, so the arm does not fall): the rotor is held still, the elastic element and
  // the links still move.
  std::array<bool, kMaxJoints> brake{};
};

// What a drive reads back for its axis.
struct ArmAxisMeasurement {
  std::int64_t encoder_counts = 0;
  double motor_angle = 0.0;     // rad (true)
  double motor_velocity = 0.0;  // rad/s
  double current = 0.0;         // A
  double joint_angle = 0.0;     // rad (true, arm side)
};

// At rest at q0, each flexspline already wound up to hold the arm against gravity
// (θ_m = i (q0 + G(q0)/K_H)), so the plant starts in equilibrium under the holding torques.
ArmPlantState make_arm_state(ArmPlant& plant, const VectorJ& q0);

// The motor currents that hold the arm still at the state's pose (for tests and start-up).
void holding_currents(ArmPlant& plant, const VectorJ& q, ArmCommand& cmd);

// One substep of h. Allocation-free.
PlantResult arm_plant_substep(ArmPlant& plant, ArmPlantState& s, const ArmCommand& cmd, double h);

// Advances by dt with the configured substep (dt/substep rounded up to whole substeps).
PlantResult arm_plant_advance(ArmPlant& plant, ArmPlantState& s, const ArmCommand& cmd, double dt);

ArmAxisMeasurement measure_axis(const ArmPlant& plant, ArmPlantState& s, int axis);

// ẋ of the mechanical state [q, q̇, θ_m, ω_m] for given mean currents (for the eigenvalue check).
PlantResult arm_mechanical_derivative(ArmPlant& plant, const StateVector& x,
                                      const VectorJ& motor_current, StateVector& dx,
                                      const std::array<bool, kMaxJoints>* brake = nullptr);

// Total mechanical energy: links (½q̇ᵀHq̇ + potential), rotors, flexsplines, balancer spring.
double arm_plant_energy(ArmPlant& plant, const ArmPlantState& s);

// The rigid arm alone (no drives): RK4 of q̈ = FD(q, q̇, τ) with τ held.
PlantResult rigid_arm_step(const kin::Model& model, kin::Data& data, VectorJ& q, VectorJ& qd,
                           const VectorJ& tau, double h);
// ½ q̇ᵀ H q̇ − Σ m_i gᵀ c_i (world frame).
double rigid_arm_energy(const kin::Model& model, kin::Data& data, const VectorJ& q,
                        const VectorJ& qd);

}  // namespace jointd::rig
