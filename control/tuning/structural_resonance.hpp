// The structural-resonance rule for flexible joints (ch. 4 §5.3–§5.7, the transmission chain and
// the waist example): the position loop's ω0 stays below about half the lowest mechanical mode,
// else the servo drives the load into its spring's resonance. The lowest mode of the two-mass
// model (motor held by its loop, the load on the transmission's spring) is √(k/J) with k the
// spring and J the load, both referred to the same shaft (here: the motor).
#pragma once

namespace jointd::control::tuning {

inline constexpr double kResonanceFraction = 0.5;  // ω0 ≤ this × the lowest mechanical mode

struct ResonanceMargin {
  double omega_mech = 0.0;  // rad/s
  double ratio = 0.0;       // ω_mech / ω0 (≥ 1/kResonanceFraction keeps the rule)
  bool ok = true;
};

// k: spring at the motor, N·m/rad; J_load: load inertia at the motor, kg·m² (J_L/i²).
double lowest_mechanical_mode(double k, double J_load);
ResonanceMargin resonance_margin(double omega_mech, double omega0);

}  // namespace jointd::control::tuning
