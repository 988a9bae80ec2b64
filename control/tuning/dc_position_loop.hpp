// The DC motor's position loop as the book models it (ch. 4 §5.1, fig. 4-19): a P(D) loop around
// a permanent-magnet motor that turns its rotor and, through a reducer of ratio i, the load.
// With L_a neglected the loop is the second-order (4-22)
//   J θ̈_m + C θ̇_m + K θ_m = K θ_d − τ_T,     ω0 = √(K/J) (4-24),  ξ = C / (2√(JK)) (4-25)
// where J = J_m + J_L/i² (rotor plus the load reflected to the motor). The book writes C = K + f;
// its own example's C_m shows what the damping is (spec §7 erratum): for a voltage amplifier
// (U = K_p e + K_D ė, the book's loop) K = K_p K_a/R_a and C = f + K_a K_b/R_a + K_D K_a/R_a — the
// back-EMF damps; for a current (torque) amplifier, as behind a CiA 402 drive in cst, the
// current loop cancels the back-EMF: K = K_p and C = f + K_D (gains in N·m per rad at the motor).
#pragma once

namespace jointd::control::tuning {

struct DcMotor {
  double R_a = 1.0;  // armature resistance, Ω
  double K_a = 0.1;  // torque constant, N·m/A
  double K_b = 0.1;  // back-EMF constant, V·s/rad
  double J_m = 0.0;  // rotor inertia (+ whatever turns at motor speed), kg·m²
  double f = 0.0;    // viscous friction at the motor, N·m·s/rad
};

enum class DcAmplifier { kVoltage, kCurrent };

struct DcAxis {
  DcMotor motor;
  double i = 1.0;    // motor angle per joint angle (sign ignored)
  double J_L = 0.0;  // load inertia at the joint, kg·m² (kg for a prismatic joint, i in rad/m)
  DcAmplifier amplifier = DcAmplifier::kVoltage;
};

// kVoltage: K_p V/rad, K_D V·s/rad. kCurrent: K_p N·m/rad, K_D N·m·s/rad (motor side).
struct DcGains {
  double K_p = 0.0;
  double K_D = 0.0;
};

struct DcLoop {
  double J = 0.0;       // kg·m² at the motor
  double K = 0.0;       // N·m/rad
  double C = 0.0;       // N·m·s/rad
  double omega0 = 0.0;  // rad/s (4-24)
  double xi = 0.0;      // (4-25), with the damping C above
};

// J = J_m + J_L/i².
double motor_side_inertia(const DcAxis& axis);
// The damping the loop has without a D gain: f (+ K_a K_b/R_a for a voltage amplifier).
double inherent_damping(const DcAxis& axis);

// K ≤ 0 gives ω0 = ξ = 0 (no position loop).
DcLoop dc_position_loop(const DcAxis& axis, const DcGains& gains);

// The gains that give ω0 and ξ: K = J ω0², C = 2ξ√(JK). A ξ below the inherent damping's needs a
// negative D gain (xi_reachable false; gains.K_D = 0 and loop the ξ it then has).
struct DcGainProposal {
  DcGains gains;
  DcLoop loop;
  bool xi_reachable = true;
  double xi_min = 0.0;  // the ξ with K_D = 0 at this ω0
};
DcGainProposal dc_gains_for(const DcAxis& axis, double omega0, double xi);

// The step response of the under-damped (4-23) (0 < ξ < 1): overshoot e^{−πξ/√(1−ξ²)} (fraction
// of the step) and the damped period 2π/(ω0√(1−ξ²)); ξ ≥ 1: no overshoot, period 0.
struct SecondOrderStep {
  double overshoot = 0.0;
  double period = 0.0;  // s
};
SecondOrderStep second_order_step(double omega0, double xi);

}  // namespace jointd::control::tuning
