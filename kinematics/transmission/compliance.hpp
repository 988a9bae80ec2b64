// The drive train's elasticity (harmonic drives' flexsplines, belts, screws): a spring between
// the motor and element j's output. Its stiffness K_j is given where a catalogue gives it: at a
// reducer's output (N·m/rad), along a linkage's actuator (N/m: a screw's or an oil column's axial
// stiffness). Referred to the motor shaft both are constant, k_j = K_j c_j² with c_j the
// element's da/dφ (reducer: the speed ratio 1/i) or ds/dφ (linkage: lead/2π, 1 for a cylinder).
// A motor passing τ_φ through the spring twists it by τ_φ / k_j: to put the joint side where the
// path wants it, the motor must turn that much further.
#pragma once

#include "kinematics/transmission/transmission.hpp"

namespace jointd::transmission {

// k_j, N·m/rad at the motor (N/m for a cylinder's piston); 0 for a rigid element (K_j = 0).
double motor_side_stiffness(const Transmission& t, int j) noexcept;

// True when some element has a stiffness (else the drive train is rigid, deflection zero).
bool has_compliance(const Transmission& t) noexcept;

// Δφ_j = τ_φ,j / k_j (0 where rigid): the wind-up of each spring under its motor's torque.
Result compliance_deflection(const Transmission& t, const VectorJ& tau_phi,
                             VectorJ& delta_phi) noexcept;

}  // namespace jointd::transmission
