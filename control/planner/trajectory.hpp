// A planned multi-joint trajectory: one profile per joint and the common duration. Offline
// queries (state at t, duration, position extrema with their times) work on it directly.
#pragma once

#include <array>

#include "control/planner/input_parameter.hpp"
#include "control/planner/profile.hpp"

namespace jointd::control::planner {

struct PositionExtrema {
  double min = 0.0, time_of_min = 0.0;
  double max = 0.0, time_of_max = 0.0;
};

struct Trajectory {
  int dofs = 0;
  double duration = 0.0;
  std::array<Profile, kMaxDofs> profiles{};

  // State at time t. Before 0 the start state; past a joint's profile end the motion continues
  // with zero jerk from the end state (a target at rest stays put).
  void at_time(double t, JointArray& pos, JointArray& vel, JointArray& acc, JointArray& jerk) const;
  // Extrema over [0, duration].
  PositionExtrema position_extrema(int joint) const;
};

// One profile's position extrema over [0, duration] (continuing at zero jerk past its end).
PositionExtrema profile_position_extrema(const Profile& profile, double duration);

}  // namespace jointd::control::planner
