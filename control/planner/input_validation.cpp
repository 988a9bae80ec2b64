#include "control/planner/input_validation.hpp"

#include <algorithm>
#include <cmath>

namespace jointd::control::planner {

JointState start_of(const InputParameter& in, int i) {
  return JointState{in.current_position[i], in.current_velocity[i], in.current_acceleration[i]};
}
JointState target_of(const InputParameter& in, int i) {
  return JointState{in.target_position[i], in.target_velocity[i], in.target_acceleration[i]};
}

JointLimits joint_limits(const InputParameter& in, int i) {
  JointLimits l;
  l.max_velocity = in.max_velocity[i];
  l.min_velocity = in.has_min_velocity ? in.min_velocity[i] : -in.max_velocity[i];
  l.max_acceleration = in.max_acceleration[i];
  l.min_acceleration = in.has_min_acceleration ? in.min_acceleration[i] : -in.max_acceleration[i];
  l.max_jerk = in.max_jerk[i];
  return l;
}

ValidationError validate_input(const InputParameter& in) {
  if (in.dofs < 1 || in.dofs > kMaxDofs) return {Result::kErrorInvalidInput, -1};
  if (in.waypoint_count < 0 || in.waypoint_count > kMaxWaypoints)
    return {Result::kErrorInvalidInput, -1};
  const bool position = in.control_interface == ControlInterface::kPosition;
  for (int i = 0; i < in.dofs; ++i) {
    const double values[] = {in.current_position[i],
                             in.current_velocity[i],
                             in.current_acceleration[i],
                             in.target_position[i],
                             in.target_velocity[i],
                             in.target_acceleration[i],
                             in.max_velocity[i],
                             in.max_acceleration[i],
                             in.max_jerk[i],
                             in.has_min_velocity ? in.min_velocity[i] : -1.0,
                             in.has_min_acceleration ? in.min_acceleration[i] : -1.0,
                             in.has_position_limits ? in.position_min[i] : 0.0,
                             in.has_position_limits ? in.position_max[i] : 0.0};
    for (double v : values)
      if (!std::isfinite(v)) return {Result::kErrorNaN, i};
    for (int w = 0; w < in.waypoint_count; ++w)
      if (!std::isfinite(in.waypoints[w][i])) return {Result::kErrorNaN, i};
    const JointLimits l = joint_limits(in, i);
    if (!(l.max_velocity > 0.0) || !(l.max_acceleration > 0.0) || !(l.max_jerk > 0.0) ||
        !(l.min_velocity < 0.0) || !(l.min_acceleration < 0.0))
      return {Result::kErrorNonPositiveLimit, i};
    const double vf = in.target_velocity[i], af = in.target_acceleration[i];
    if (vf > l.max_velocity || vf < l.min_velocity) return {Result::kErrorTargetVelocity, i};
    if (af > l.max_acceleration || af < l.min_acceleration)
      return {Result::kErrorTargetAcceleration, i};
    // Arriving with af > 0 means coming from below vf - af^2/2J at least (and mirrored).
    if (position) {
      const double J = l.max_jerk;
      if (af > 0.0 && vf - af * af / (2.0 * J) < l.min_velocity)
        return {Result::kErrorTargetAcceleration, i};
      if (af < 0.0 && vf + af * af / (2.0 * J) > l.max_velocity)
        return {Result::kErrorTargetAcceleration, i};
    }
    if (in.has_position_limits) {
      if (!(in.position_min[i] < in.position_max[i])) return {Result::kErrorNonPositiveLimit, i};
      const auto outside = [&](double q) {
        return q < in.position_min[i] || q > in.position_max[i];
      };
      if (outside(in.current_position[i])) return {Result::kErrorPositionLimits, i};
      if (position && outside(in.target_position[i])) return {Result::kErrorPositionLimits, i};
      for (int w = 0; w < in.waypoint_count; ++w)
        if (outside(in.waypoints[w][i])) return {Result::kErrorPositionLimits, i};
    }
  }
  return {Result::kWorking, -1};
}

bool same_request(const InputParameter& a, const InputParameter& b) {
  // Called every cycle: compare in place (no copy of the request), and only what the plan
  // reads (the first dofs joints, the waypoints in use).
  if (a.dofs != b.dofs || a.control_interface != b.control_interface ||
      a.synchronization != b.synchronization || a.has_min_velocity != b.has_min_velocity ||
      a.has_min_acceleration != b.has_min_acceleration ||
      a.has_position_limits != b.has_position_limits || a.waypoint_count != b.waypoint_count)
    return false;
  const int n = std::clamp(a.dofs, 0, kMaxDofs);
  auto same = [n](const JointArray& x, const JointArray& y) {
    for (int i = 0; i < n; ++i)
      if (!(x[i] == y[i])) return false;
    return true;
  };
  if (!same(a.target_position, b.target_position) || !same(a.target_velocity, b.target_velocity) ||
      !same(a.target_acceleration, b.target_acceleration) ||
      !same(a.max_velocity, b.max_velocity) || !same(a.max_acceleration, b.max_acceleration) ||
      !same(a.max_jerk, b.max_jerk))
    return false;
  if (a.has_min_velocity && !same(a.min_velocity, b.min_velocity)) return false;
  if (a.has_min_acceleration && !same(a.min_acceleration, b.min_acceleration)) return false;
  if (a.has_position_limits &&
      (!same(a.position_min, b.position_min) || !same(a.position_max, b.position_max)))
    return false;
  const int w = std::clamp(a.waypoint_count, 0, kMaxWaypoints);
  for (int k = 0; k < w; ++k)
    if (!same(a.waypoints[k], b.waypoints[k])) return false;
  return true;
}

}  // namespace jointd::control::planner
