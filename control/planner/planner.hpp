// The online trajectory generator: call update() once per control cycle. It re-plans (from the
// state given as current, normally the previous output) whenever the request changes, passes
// through waypoints without stopping, and otherwise evaluates the stored trajectory. No
// allocation, no exceptions, deterministic.
#pragma once

#include "control/planner/input_parameter.hpp"
#include "control/planner/output_parameter.hpp"
#include "control/planner/result.hpp"
#include "control/planner/trajectory.hpp"
#include "control/planner/trajectory_calculator.hpp"

namespace jointd::control::planner {

class Planner {
 public:
  explicit Planner(double cycle_time) : cycle_time_(cycle_time) {}

  // Offline: the whole trajectory to the target (waypoints ignored).
  Result calculate(const InputParameter& in, Trajectory& trajectory);
  // Online: the state one cycle later. kWorking while moving, kFinished once at the target.
  Result update(const InputParameter& in, OutputParameter& out) {
    return update(in, out, cycle_time_);
  }
  // The same with the trajectory's clock advanced by time_step instead of one cycle: a
  // time-scaled evaluation (path_stop.hpp slows it to bring the arm to rest on the path). The
  // output's derivatives stay those of the trajectory's own time.
  Result update(const InputParameter& in, OutputParameter& out, double time_step);
  void reset() { have_plan_ = false; }

  const Trajectory& trajectory() const { return trajectory_; }
  double cycle_time() const { return cycle_time_; }
  int failed_joint() const { return calculator_.failed_joint(); }

 private:
  // Plans the current segment (to waypoint_ or the final target) from the given state.
  Result plan_segment(const InputParameter& in, const JointArray& p, const JointArray& v,
                      const JointArray& a);

  double cycle_time_;
  TrajectoryCalculator calculator_;
  Trajectory trajectory_;
  InputParameter request_;
  InputParameter segment_;
  bool have_plan_ = false;
  double time_ = 0.0;
  int waypoint_ = 0;
};

// Velocity at which waypoint w is passed, per joint: zero where the joint reverses there,
// otherwise a speed the neighbouring segments can reach and leave.
void waypoint_pass_velocity(const InputParameter& in, int w, JointArray& velocity);

}  // namespace jointd::control::planner
