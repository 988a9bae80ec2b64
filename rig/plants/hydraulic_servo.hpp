// Electro-hydraulic servo axis (fig. 4-20): a four-way spool valve feeding a double-acting
// cylinder that moves the load directly (θ_m = y).
//   valve (4-26), x ≥ 0:  Q1 = K x √(P_s − P1)   (supply → chamber 1)
//                         Q2 = −K x √(P2 − P_t)  (chamber 2 → tank); x < 0 mirrored
//   chambers (4-31, 4-32): Q1 = Q_L + (V1/B) Ṗ1 + A ẏ,  Q2 = −Q_L + (V2/B) Ṗ2 − A ẏ,
//                         Q_L = L_m (P1 − P2),  V1 = V_0 + A(y + s/2),  V2 = V_0 + A(s/2 − y)
//   piston (4-35):        (P1 − P2) A = (m + m_p) ÿ + b ẏ + F_c·tanh(ẏ/v_s) + F_ext
// End stops at y = ±s/2 are inelastic (the piston stops there, the oil keeps its pressure);
// pressures are clamped at 0 (cavitation). The orifice root is replaced by a linear law below a
// small pressure drop (laminar region) so that the flow has a finite slope at zero drop.
// Integrated by RK4; the step limit comes from the oil column's frequency, highest with the
// piston at a stop (smallest chamber), checked in the stability test.
#pragma once

#include "control/tuning/hydraulic_position_loop.hpp"

namespace jointd::rig {

struct HydraulicServoParams {
  double supply_pressure = 14e6;     // P_s, Pa
  double tank_pressure = 0.0;        // P_t, Pa
  double valve_coefficient = 0.0;    // K of (4-26), m³/s per (m·√Pa)
  double spool_max = 1e-3;           // x at a full valve command, m
  double spool_time_constant = 0.0;  // first-order valve lag, s (0: ideal valve)
  double bulk_modulus = 1.4e9;       // B, Pa
  double piston_area = 2e-3;         // A, m² (both sides: symmetric cylinder)
  double stroke = 0.5;               // s, m; the piston runs over y ∈ [−s/2, s/2]
  double dead_volume = 1e-4;         // V_0 per chamber (pipes, end cap), m³
  double leakage = 0.0;              // L_m, m³/(s·Pa)
  double mass = 100.0;               // m + m_p, kg
  double viscous_friction = 0.0;     // b, N·s/m
  double coulomb_friction = 0.0;     // F_c, N
  double friction_velocity = 1e-3;   // v_s of the tanh regularisation, m/s
  double laminar_pressure = 1e5;     // Pa: below this drop the orifice flow is linear
};

struct HydraulicServoState {
  double p1 = 0.0;        // Pa
  double p2 = 0.0;        // Pa
  double position = 0.0;  // y, m (0: centred)
  double velocity = 0.0;  // m/s
  double spool = 0.0;     // x, m
};

struct HydraulicServoInput {
  double valve_command = 0.0;   // −1..1 of full spool travel (clamped: valve saturation)
  double external_force = 0.0;  // N, opposing +y
};

// The rig's valve faults (rig/sim/fault.hpp): saturated (the spool sticks fully open), stuck (it
// stays where it is), supply lost (the pump or its line fails: P_s falls to tank pressure).
struct ValveFaults {
  bool saturated = false, stuck = false, supply_lost = false;
};
// The command the spool follows under the faults (spool: its position now, m).
double valve_command_under(const ValveFaults& f, const HydraulicServoParams& p, double command,
                           double spool);
// The supply pressure the valve sees under the faults.
double supply_pressure_under(const ValveFaults& f, const HydraulicServoParams& p);

// The centred, balanced state (x = 0, P1 = P2 = (P_s + P_t)/2).
HydraulicServoState hydraulic_centred_state(const HydraulicServoParams& p);

void hydraulic_servo_step(const HydraulicServoParams& p, HydraulicServoState& s,
                          const HydraulicServoInput& in, double h);

// State derivative [Ṗ1, Ṗ2, ẏ, ÿ, ẋ] (for the stability analysis and tests).
void hydraulic_servo_derivative(const HydraulicServoParams& p, const double x[5],
                                const HydraulicServoInput& in, double dx[5]);

// The cylinder as the linearised model (4-36) sees it (control/tuning/hydraulic_position_loop.hpp):
// V = V1 + V2 with the piston centred, M = m + m_p, c1 = K√((P_s − P_t)/2).
control::tuning::HydraulicCylinder hydraulic_cylinder(const HydraulicServoParams& p);

// The linearised valve-to-position model (4-36) about the centred piston, x = 0:
//   Y/X = ω_n² / (τ1 s (s² + 2ξ ω_n s + ω_n²)), from control::tuning::hydraulic_linear.
struct HydraulicLinearModel {
  double omega_n = 0.0;  // rad/s
  double zeta = 0.0;
  double tau1 = 0.0;  // s/… : Y/X's integrator gain is 1/τ1 (m/s per m of spool)
  double c1 = 0.0;    // flow gain, m²/s
  double total_volume = 0.0;
};

HydraulicLinearModel hydraulic_linear_model(const HydraulicServoParams& p);

}  // namespace jointd::rig
