// Plans a whole trajectory for one request: validation, per-joint step 1 (with brake), position
// limits, synchronization (time with blocked intervals, phase, none), per-joint step 2. Holds
// its workspace so that calculate() never allocates.
#pragma once

#include <array>

#include "control/planner/extremal_profiles.hpp"
#include "control/planner/input_parameter.hpp"
#include "control/planner/result.hpp"
#include "control/planner/trajectory.hpp"

namespace jointd::control::planner {

class TrajectoryCalculator {
 public:
  // Plans from in.current_* to in.target_* (waypoints are the Planner's business). Returns
  // kWorking on success, an error otherwise (out untouched on error).
  Result calculate(const InputParameter& in, Trajectory& out);
  // Joint whose validation or calculation failed last (-1 if none).
  int failed_joint() const { return failed_joint_; }

 private:
  Result calculate_position(const InputParameter& in, Trajectory& out);
  Result calculate_velocity(const InputParameter& in, Trajectory& out);
  bool phase_synchronize(const InputParameter& in, Trajectory& out);
  Result time_synchronize(const InputParameter& in, const std::array<double, kMaxDofs>& t_min,
                          Trajectory& out);

  std::array<ExtremalProfiles, kMaxDofs> step1_{};
  Trajectory work_{};
  int failed_joint_ = -1;
};

}  // namespace jointd::control::planner
