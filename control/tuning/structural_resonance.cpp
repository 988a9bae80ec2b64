#include "control/tuning/structural_resonance.hpp"

#include <cmath>
#include <limits>

namespace jointd::control::tuning {

double lowest_mechanical_mode(double k, double J_load) {
  if (k <= 0.0 || J_load <= 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(k / J_load);
}

ResonanceMargin resonance_margin(double omega_mech, double omega0) {
  ResonanceMargin r;
  r.omega_mech = omega_mech;
  r.ratio = omega0 > 0.0 ? omega_mech / omega0 : std::numeric_limits<double>::infinity();
  r.ok = omega0 <= kResonanceFraction * omega_mech;
  return r;
}

}  // namespace jointd::control::tuning
