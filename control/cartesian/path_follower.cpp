#include "control/cartesian/path_follower.hpp"

#include <algorithm>

#include "control/planner/stop_distance.hpp"

namespace jointd::control::cartesian {

void start_follow(const PlannedPath& path, FollowState& state) {
  state.time = 0.0;
  state.q = path.q_start;
  state.stopping = false;
  state.stop = {};
  state.stop_limits = {};
}

planner::PathStopLimits stop_limits(const PlannedPath& path, double time) {
  double s = 0, v = 0, a = 0, j = 0;
  path.timing.state_at(time, s, v, a, j);
  // The zones the stop can reach: their lowest limits, until the distance they give is covered.
  planner::ZoneLimits l = planner::limits_between(path.zones, s, s);
  for (int k = 0; k < planner::kMaxSpeedZones; ++k) {
    const double reach = s + planner::stop_distance(v, a, l.acceleration, l.jerk);
    const planner::ZoneLimits wider = planner::limits_between(path.zones, s, reach);
    if (wider.acceleration >= l.acceleration && wider.jerk >= l.jerk) break;
    l = wider;
  }
  planner::PathStopLimits out;
  out.dofs = 1;
  out.max_acceleration[0] = l.acceleration;
  out.max_jerk[0] = l.jerk;
  return out;
}

FollowResult advance_path(const PlannedPath& path, double dt, FollowState& state,
                          FollowOutput& out) {
  FollowResult result = FollowResult::kMoving;
  planner::JointArray p{}, v{}, a{}, j{};
  double sdot = 1.0, sddot = 0.0;
  if (state.stopping && !state.stop.done) {
    if (state.stop_limits.dofs == 0) state.stop_limits = stop_limits(path, state.time);
    planner::PathAhead<planner::ZonedProfile> ahead{&path.timing, state.time,
                                                    std::max(0.0, path.duration - state.time)};
    const planner::PathStopStep step =
        planner::path_stop_step(state.stop_limits, ahead, dt, state.stop);
    state.time = std::min(path.duration, state.time + step.time_step);
    sdot = state.stop.sdot;
    sddot = state.stop.sddot;
    if (state.stop.done) result = FollowResult::kStopped;
  } else {
    state.time = std::min(path.duration, state.time + dt);
  }
  path.timing.at_time(state.time, p, v, a, j);
  if (state.time >= path.duration) {
    result = state.stopping ? FollowResult::kStopped : FollowResult::kFinished;
    v[0] = a[0] = 0.0;
  }
  out.s = p[0];
  out.sd = v[0] * sdot;
  out.sdd = a[0] * sdot * sdot + v[0] * sddot;
  if (result != FollowResult::kMoving) out.sd = out.sdd = 0.0;
  return result;
}

FollowResult follow_step(const kin::Model& model, const ArmIk& ik, const PlannedPath& path,
                         double dt, FollowState& state, FollowScratch& scratch, FollowOutput& out) {
  const FollowResult result = advance_path(path, dt, state, out);
  evaluate(path.segment, out.s, scratch.point);
  out.pose = scratch.point.pose;
  out.q = state.q;
  out.ik = solve_near(model, scratch.data, ik, path.branch, scratch.point.pose, out.q, scratch.ik);
  if (out.ik.result != Result::kOk) return FollowResult::kFailed;
  joint_rates(model, scratch.data, out.q, scratch.point.d1, scratch.point.d2, ik.rows,
              scratch.rates);
  out.qd = scratch.rates.d1 * out.sd;
  out.qdd = scratch.rates.d2 * (out.sd * out.sd) + scratch.rates.d1 * out.sdd;
  state.q = out.q;
  return result;
}

}  // namespace jointd::control::cartesian
