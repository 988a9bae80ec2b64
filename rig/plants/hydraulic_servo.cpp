#include "rig/plants/hydraulic_servo.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "rig/plants/rk4.hpp"

namespace jointd::rig {
namespace {

// √ of a pressure drop with its sign, linear below the laminar drop (continuous at it).
double orifice_root(double drop, double laminar) {
  const double a = std::abs(drop);
  if (a < laminar) return drop / std::sqrt(laminar);
  return std::copysign(std::sqrt(a), drop);
}

using State5 = Eigen::Matrix<double, 5, 1>;

}  // namespace

double valve_command_under(const ValveFaults& f, const HydraulicServoParams& p, double command,
                           double spool) {
  if (f.saturated) return 1.0;
  if (f.stuck) return p.spool_max > 0 ? spool / p.spool_max : 0.0;
  return std::clamp(command, -1.0, 1.0);
}

double supply_pressure_under(const ValveFaults& f, const HydraulicServoParams& p) {
  return f.supply_lost ? p.tank_pressure : p.supply_pressure;
}

HydraulicServoState hydraulic_centred_state(const HydraulicServoParams& p) {
  HydraulicServoState s;
  s.p1 = s.p2 = 0.5 * (p.supply_pressure + p.tank_pressure);
  return s;
}

void hydraulic_servo_derivative(const HydraulicServoParams& p, const double x[5],
                                const HydraulicServoInput& in, double dx[5]) {
  const double p1 = x[0], p2 = x[1], y = x[2], v = x[3], spool = x[4];
  const double ps = p.supply_pressure, pt = p.tank_pressure;
  const double k = p.valve_coefficient;
  double q1, q2;
  if (spool >= 0.0) {
    q1 = k * spool * orifice_root(ps - p1, p.laminar_pressure);
    q2 = -k * spool * orifice_root(p2 - pt, p.laminar_pressure);
  } else {
    q1 = k * spool * orifice_root(p1 - pt, p.laminar_pressure);
    q2 = -k * spool * orifice_root(ps - p2, p.laminar_pressure);
  }
  const double half = 0.5 * p.stroke;
  const double yc = std::clamp(y, -half, half);
  const double v1 = p.dead_volume + p.piston_area * (yc + half);
  const double v2 = p.dead_volume + p.piston_area * (half - yc);
  const double ql = p.leakage * (p1 - p2);
  dx[0] = p.bulk_modulus / v1 * (q1 - ql - p.piston_area * v);
  dx[1] = p.bulk_modulus / v2 * (q2 + ql + p.piston_area * v);
  dx[2] = v;
  const double friction =
      p.viscous_friction * v + p.coulomb_friction * std::tanh(v / p.friction_velocity);
  dx[3] = ((p1 - p2) * p.piston_area - friction - in.external_force) / p.mass;
  const double target = std::clamp(in.valve_command, -1.0, 1.0) * p.spool_max;
  dx[4] = p.spool_time_constant > 0.0 ? (target - spool) / p.spool_time_constant : 0.0;
}

void hydraulic_servo_step(const HydraulicServoParams& p, HydraulicServoState& s,
                          const HydraulicServoInput& in, double h) {
  if (p.spool_time_constant <= 0.0) {
    s.spool = std::clamp(in.valve_command, -1.0, 1.0) * p.spool_max;
  }
  State5 x;
  x << s.p1, s.p2, s.position, s.velocity, s.spool;
  rk4_step(x, h, [&](const State5& y, State5& dy) {
    hydraulic_servo_derivative(p, y.data(), in, dy.data());
  });
  s.p1 = std::max(x[0], 0.0);
  s.p2 = std::max(x[1], 0.0);
  s.position = x[2];
  s.velocity = x[3];
  s.spool = x[4];
  // Inelastic end stops.
  const double half = 0.5 * p.stroke;
  if (s.position > half) {
    s.position = half;
    s.velocity = std::min(s.velocity, 0.0);
  } else if (s.position < -half) {
    s.position = -half;
    s.velocity = std::max(s.velocity, 0.0);
  }
}

control::tuning::HydraulicCylinder hydraulic_cylinder(const HydraulicServoParams& p) {
  control::tuning::HydraulicCylinder c;
  c.B = p.bulk_modulus;
  c.A = p.piston_area;
  c.V = 2.0 * p.dead_volume + p.piston_area * p.stroke;
  c.M = p.mass;
  c.b = p.viscous_friction;
  c.L_m = p.leakage;
  c.c1 = p.valve_coefficient * std::sqrt(0.5 * (p.supply_pressure - p.tank_pressure));
  c.x_max = p.spool_max;
  return c;
}

HydraulicLinearModel hydraulic_linear_model(const HydraulicServoParams& p) {
  const control::tuning::HydraulicCylinder c = hydraulic_cylinder(p);
  const control::tuning::HydraulicLinear l = control::tuning::hydraulic_linear(c);
  return {.omega_n = l.omega_h, .zeta = l.zeta_h, .tau1 = l.tau1, .c1 = c.c1, .total_volume = c.V};
}

}  // namespace jointd::rig
