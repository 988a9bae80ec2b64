#include "kinematics/transmission/compliance.hpp"

namespace jointd::transmission {

double motor_side_stiffness(const Transmission& t, int j) noexcept {
  const auto k = static_cast<std::size_t>(j);
  const ActuatorElement& e = t.elements[k];
  const double c =
      e.kind == ElementKind::kLinkage ? e.linkage.length_per_unit : e.linear.speed_ratio;
  return t.stiffness[k] * c * c;
}

bool has_compliance(const Transmission& t) noexcept {
  for (int j = 0; j < t.n; ++j)
    if (t.stiffness[static_cast<std::size_t>(j)] > 0.0) return true;
  return false;
}

Result compliance_deflection(const Transmission& t, const VectorJ& tau_phi,
                             VectorJ& delta_phi) noexcept {
  const int n = t.n;
  if (tau_phi.size() != n) return Result::kSizeMismatch;
  if (!tau_phi.allFinite()) return Result::kNotFinite;
  delta_phi.resize(n);
  for (int j = 0; j < n; ++j) {
    const double k = motor_side_stiffness(t, j);
    delta_phi[j] = k > 0.0 ? tau_phi[j] / k : 0.0;
  }
  return Result::kOk;
}

}  // namespace jointd::transmission
