#include "control/safety/supervisor.hpp"

#include <algorithm>
#include <cmath>

namespace jointd::control::safety {

std::string_view to_string(FaultKind f) {
  switch (f) {
    case FaultKind::kNone:
      return "none";
    case FaultKind::kFollowingError:
      return "following_error";
    case FaultKind::kPositionLimit:
      return "position_limit";
    case FaultKind::kVelocityLimit:
      return "velocity_limit";
    case FaultKind::kDriveFault:
      return "drive_fault";
    case FaultKind::kCommunication:
      return "communication";
    case FaultKind::kPlanner:
      return "planner";
    case FaultKind::kTransmission:
      return "transmission";
    case FaultKind::kOverrun:
      return "overrun";
    case FaultKind::kEnableTimeout:
      return "enable_timeout";
    case FaultKind::kQuickStop:
      return "quick_stop";
    case FaultKind::kHoming:
      return "homing";
    case FaultKind::kPressureLoss:
      return "pressure_loss";
  }
  return "unknown";
}

bool fault_kind_from_string(std::string_view s, FaultKind& out) {
  for (std::size_t k = 0; k < kFaultKindCount; ++k)
    if (to_string(static_cast<FaultKind>(k)) == s) {
      out = static_cast<FaultKind>(k);
      return true;
    }
  return false;
}

double following_error_limit(const SupervisorModel& m, int j, double qd_setpoint) noexcept {
  const auto k = static_cast<std::size_t>(j);
  const double vmax = m.max_velocity[k];
  const double f = vmax > 0 ? std::min(1.0, std::abs(qd_setpoint) / vmax) : 1.0;
  return m.min_following_error[k] + f * (m.following_error[k] - m.min_following_error[k]);
}

Verdict supervise(const SupervisorModel& m, const SupervisorInput& in) noexcept {
  const auto axis = [&](int j) -> const AxisHealth& {
    return in.axes[static_cast<std::size_t>(j)];
  };
  if (in.bus_off) return {FaultKind::kCommunication, -1, 0};
  for (int j = 0; j < m.n; ++j)
    if (axis(j).comm_fault) return {FaultKind::kCommunication, j, 0};
  // A valve's lost supply before its fault state: the cause, not its consequence.
  for (int j = 0; j < m.n; ++j)
    if (axis(j).pressure_loss)
      return {FaultKind::kPressureLoss, j, static_cast<double>(axis(j).emcy_code)};
  for (int j = 0; j < m.n; ++j)
    if (axis(j).drive_fault || axis(j).emergency)
      return {FaultKind::kDriveFault, j, static_cast<double>(axis(j).emcy_code)};
  if (!in.transmission_ok || in.q == nullptr) return {FaultKind::kTransmission, -1, 0};
  const VectorJ& q = *in.q;
  if (in.q_step != nullptr)
    for (int j = 0; j < m.n; ++j) {
      const double limit = m.max_step[static_cast<std::size_t>(j)];
      if (limit > 0 && !(std::abs((*in.q_step)[j]) <= limit))
        return {FaultKind::kTransmission, j, (*in.q_step)[j]};
    }
  for (int j = 0; j < m.n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    // NaN compares false everywhere: test the allowed range, not its complement.
    if (!(q[j] >= m.position_min[k] - m.position_margin &&
          q[j] <= m.position_max[k] + m.position_margin))
      return {FaultKind::kPositionLimit, j, q[j]};
  }
  for (int k = 0; k < m.coupled_count; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double v = coupled_value(m, k, q);
    if (!(v >= m.coupled_min[kk] - m.position_margin && v <= m.coupled_max[kk] + m.position_margin))
      return {FaultKind::kPositionLimit, -1, v, k};
  }
  if (in.qd != nullptr) {
    const VectorJ& qd = *in.qd;
    for (int j = 0; j < m.n; ++j) {
      const double limit = m.max_velocity[static_cast<std::size_t>(j)] * (1.0 + m.velocity_margin);
      if (!(std::abs(qd[j]) <= limit)) return {FaultKind::kVelocityLimit, j, qd[j]};
    }
  }
  if (in.q_setpoint != nullptr) {
    const VectorJ& qs = *in.q_setpoint;
    for (int j = 0; j < m.n; ++j) {
      const double e = qs[j] - q[j];
      const double speed = in.qd_setpoint != nullptr ? (*in.qd_setpoint)[j] : 0.0;
      if (!(std::abs(e) <= following_error_limit(m, j, speed)))
        return {FaultKind::kFollowingError, j, e};
    }
  }
  if (m.max_cycle_gap > 0 && in.cycle_gap > m.max_cycle_gap)
    return {FaultKind::kOverrun, -1, in.cycle_gap};
  if (m.max_consecutive_overruns > 0 && in.consecutive_overruns >= m.max_consecutive_overruns)
    return {FaultKind::kOverrun, -1, static_cast<double>(in.consecutive_overruns)};
  return {};
}

}  // namespace jointd::control::safety
