#include "controller_config/tunables.hpp"

namespace jointd::daemon {

Tunables tunables_of(const ControllerConfig& c) {
  Tunables t;
  t.pid = c.pid;
  t.feedforward = c.feedforward;
  t.speed_override = c.speed_override;
  t.following_error = c.supervisor.following_error;
  t.min_following_error = c.supervisor.min_following_error;
  for (int j = 0; j < c.robot.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::JointLimits& l = c.robot.joints[k].limits;
    t.velocity[k] = l.velocity;
    t.acceleration[k] = l.acceleration;
    t.jerk[k] = l.jerk;
  }
  return t;
}

void apply_tunables(const Tunables& t, ControllerConfig& c) {
  c.pid = t.pid;
  c.feedforward = t.feedforward;
  c.speed_override = t.speed_override;
  auto& s = c.supervisor;
  s.following_error = t.following_error;
  s.min_following_error = t.min_following_error;
  for (int j = 0; j < c.robot.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    kin::JointLimits& l = c.robot.joints[k].limits;
    l.velocity = t.velocity[k];
    l.acceleration = t.acceleration[k];
    l.jerk = t.jerk[k];
    s.max_velocity[k] = l.velocity;
  }
  derive_step_bounds(c);
}

}  // namespace jointd::daemon
