#include "control/tuning/hydraulic_position_loop.hpp"

#include <cmath>

namespace jointd::control::tuning {

HydraulicLinear hydraulic_linear(const HydraulicCylinder& c) {
  HydraulicLinear l;
  const double ct = 2.0 * c.L_m;
  const double stiff = 2.0 * c.A * c.A + c.b * ct;
  l.omega_h = std::sqrt(2.0 * c.B * stiff / (c.V * c.M));
  l.zeta_h = (c.b / c.M + 2.0 * c.B * ct / c.V) / (2.0 * l.omega_h);
  l.tau1 = c.c1 > 0.0 ? stiff / (2.0 * c.A * c.c1) : 0.0;
  return l;
}

HydraulicLoop hydraulic_position_loop(const HydraulicCylinder& c, double K_1) {
  HydraulicLoop l;
  l.plant = hydraulic_linear(c);
  l.K_1 = K_1;
  l.K_v = l.plant.tau1 > 0.0 ? K_1 * c.x_max / l.plant.tau1 : 0.0;
  l.K_v_limit = 2.0 * l.plant.zeta_h * l.plant.omega_h;
  l.stable = l.K_v < l.K_v_limit;
  return l;
}

double hydraulic_gain_for(const HydraulicCylinder& c, double K_v) {
  return K_v * hydraulic_linear(c).tau1 / c.x_max;
}

}  // namespace jointd::control::tuning
