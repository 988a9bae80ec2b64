#include "control/planner/planner.hpp"

#include <algorithm>
#include <cmath>

#include "control/planner/input_validation.hpp"

namespace jointd::control::planner {

Result Planner::calculate(const InputParameter& in, Trajectory& trajectory) {
  InputParameter direct = in;
  direct.waypoint_count = 0;
  return calculator_.calculate(direct, trajectory);
}

void waypoint_pass_velocity(const InputParameter& in, int w, JointArray& velocity) {
  for (int i = 0; i < in.dofs; ++i) {
    const double prev = w == 0 ? in.current_position[i] : in.waypoints[w - 1][i];
    const double here = in.waypoints[w][i];
    const double next = w + 1 < in.waypoint_count ? in.waypoints[w + 1][i] : in.target_position[i];
    const double d_in = here - prev, d_out = next - here;
    if (d_in * d_out <= 0.0) {
      velocity[i] = 0.0;
      continue;
    }
    const JointLimits l = joint_limits(in, i);
    const double d = std::min(std::fabs(d_in), std::fabs(d_out));
    // Speed from which half the shorter segment suffices to stop (acceleration and jerk bound).
    const double amax = d_in > 0 ? l.max_acceleration : -l.min_acceleration;
    const double vlim = d_in > 0 ? l.max_velocity : -l.min_velocity;
    const double by_acc = std::sqrt(amax * d);
    const double by_jerk = std::cbrt(l.max_jerk * d * d / 4.0);
    const double speed = 0.5 * std::min({vlim, by_acc, by_jerk});
    velocity[i] = d_in > 0 ? speed : -speed;
  }
}

Result Planner::plan_segment(const InputParameter& in, const JointArray& p, const JointArray& v,
                             const JointArray& a) {
  segment_ = in;
  segment_.waypoint_count = 0;
  segment_.current_position = p;
  segment_.current_velocity = v;
  segment_.current_acceleration = a;
  if (waypoint_ < in.waypoint_count) {
    segment_.target_position = in.waypoints[waypoint_];
    waypoint_pass_velocity(in, waypoint_, segment_.target_velocity);
    segment_.target_acceleration = JointArray{};
  }
  return calculator_.calculate(segment_, trajectory_);
}

Result Planner::update(const InputParameter& in, OutputParameter& out, double time_step) {
  out.dofs = in.dofs;
  out.new_calculation = false;
  if (!have_plan_ || !same_request(in, request_)) {
    waypoint_ = 0;
    const Result r = plan_segment(in, in.current_position, in.current_velocity,
                                  in.current_acceleration);
    if (is_error(r)) {
      have_plan_ = false;
      return r;
    }
    request_ = in;
    have_plan_ = true;
    time_ = 0.0;
    out.new_calculation = true;
  }
  time_ += time_step;
  // Segment done and waypoints left: continue from the segment's end state, carrying the
  // leftover time so the sampling stays uniform.
  while (time_ >= trajectory_.duration && waypoint_ < request_.waypoint_count) {
    JointArray p{}, v{}, a{}, j{};
    trajectory_.at_time(trajectory_.duration, p, v, a, j);
    const double rest = time_ - trajectory_.duration;
    ++waypoint_;
    const Result r = plan_segment(request_, p, v, a);
    if (is_error(r)) {
      have_plan_ = false;
      return r;
    }
    time_ = rest;
    out.new_calculation = true;
  }
  trajectory_.at_time(time_, out.new_position, out.new_velocity, out.new_acceleration,
                      out.new_jerk);
  out.time = time_;
  out.duration = trajectory_.duration;
  out.waypoint_index = waypoint_;
  if (time_ >= trajectory_.duration && waypoint_ >= request_.waypoint_count)
    return Result::kFinished;
  return Result::kWorking;
}

}  // namespace jointd::control::planner
