// Following a planned Cartesian segment in the control cycle: the path parameter's profile at
// the cycle's time → the pose on the path → IK near the previous cycle's joints (the move's
// branch) → joint velocity and acceleration through the Jacobian (q̇ = q'ṡ, q̈ = q''ṡ² + q's̈).
// A stop brakes the path parameter on its own profile (path_stop.hpp, within the acceleration
// and jerk of the speed zones it reaches — which keep every joint inside its limits): the tool
// stops on the path.
// Allocation-free, bounded time (one IK, one Jacobian, one outward recursion per cycle).
#pragma once

#include "control/cartesian/path_timing.hpp"
#include "control/planner/path_stop.hpp"

namespace jointd::control::cartesian {

struct FollowState {
  double time = 0.0;  // on the path parameter's profile
  VectorJ q;          // the last cycle's joints: the IK's seed
  bool stopping = false;
  planner::PathStopState stop;
  planner::PathStopLimits stop_limits;  // set as the stop begins (dofs 0 before)
};

enum class FollowResult : std::uint8_t {
  kMoving,
  kFinished,     // the end of the segment reached, at rest
  kStopped,      // a stop brought it to rest on the path
  kFailed,       // the IK lost the path (ik says why): nothing to follow any more
  kBrakeJoints,  // (a Cartesian jog) brake the joints where they are: a joint's range (or a
                 // coupled limit) ahead, or the IK lost the reference pose (ik says which)
};

struct FollowOutput {
  VectorJ q, qd, qdd;
  double s = 0.0, sd = 0.0, sdd = 0.0;
  Pose pose;
  IkStep ik;
};

struct FollowScratch {
  explicit FollowScratch(const kin::Model& model) : data(model) {}
  kin::Data data;
  kin::IkSolutions ik;
  JointRates rates;
  PathPoint point;
};

// Starts following `path` from its start joints.
void start_follow(const PlannedPath& path, FollowState& state);

// The limits of s a stop begun at `time` brakes within: the lowest of the zones it can reach
// (each zone's keep its joints inside their limits at any speed up to the zone's).
planner::PathStopLimits stop_limits(const PlannedPath& path, double time);

// One cycle's step of the path parameter alone (out.s, sd, sdd), braking on its profile when
// stopping: kMoving, kFinished (at the end) or kStopped.
FollowResult advance_path(const PlannedPath& path, double dt, FollowState& state,
                          FollowOutput& out);

// One cycle of length dt.
FollowResult follow_step(const kin::Model& model, const ArmIk& ik, const PlannedPath& path,
                         double dt, FollowState& state, FollowScratch& scratch, FollowOutput& out);

}  // namespace jointd::control::cartesian
