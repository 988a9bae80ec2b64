#include "control/tuning/dc_position_loop.hpp"

#include <algorithm>
#include <cmath>

namespace jointd::control::tuning {

double motor_side_inertia(const DcAxis& a) { return a.motor.J_m + a.J_L / (a.i * a.i); }

double inherent_damping(const DcAxis& a) {
  const DcMotor& m = a.motor;
  return a.amplifier == DcAmplifier::kVoltage ? m.f + m.K_a * m.K_b / m.R_a : m.f;
}

namespace {
// Volts → N·m for a voltage amplifier (the quasi-static armature i = U/R_a), 1 for a current one.
double torque_per_unit(const DcAxis& a) {
  return a.amplifier == DcAmplifier::kVoltage ? a.motor.K_a / a.motor.R_a : 1.0;
}
}  // namespace

DcLoop dc_position_loop(const DcAxis& a, const DcGains& g) {
  DcLoop l;
  const double u = torque_per_unit(a);
  l.J = motor_side_inertia(a);
  l.K = g.K_p * u;
  l.C = inherent_damping(a) + g.K_D * u;
  if (l.K > 0.0 && l.J > 0.0) {
    l.omega0 = std::sqrt(l.K / l.J);
    l.xi = l.C / (2.0 * std::sqrt(l.J * l.K));
  }
  return l;
}

DcGainProposal dc_gains_for(const DcAxis& a, double omega0, double xi) {
  DcGainProposal p;
  const double u = torque_per_unit(a);
  const double j = motor_side_inertia(a);
  const double k = j * omega0 * omega0;
  const double c = 2.0 * xi * std::sqrt(j * k);
  const double c0 = inherent_damping(a);
  p.gains.K_p = k / u;
  p.gains.K_D = std::max(0.0, (c - c0) / u);
  p.xi_reachable = c >= c0;
  p.xi_min = k > 0.0 ? c0 / (2.0 * std::sqrt(j * k)) : 0.0;
  p.loop = dc_position_loop(a, p.gains);
  return p;
}

SecondOrderStep second_order_step(double omega0, double xi) {
  SecondOrderStep s;
  if (xi >= 1.0 || omega0 <= 0.0) return s;
  const double root = std::sqrt(1.0 - xi * xi);
  s.overshoot = std::exp(-M_PI * xi / root);
  s.period = 2.0 * M_PI / (omega0 * root);
  return s;
}

}  // namespace jointd::control::tuning
