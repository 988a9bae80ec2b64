// Blending two Cartesian segments through a zone without stopping (the time-overlap blend):
// the next segment B's profile starts while the running one A still has `radius` of its path
// left, and the tool follows their superposition
//   p = p_A(s_A) + (p_B(s_B) − p_B(0)),   R = ΔR_B · R_A(s_A),   ΔR_B = R_B(s_B) R_B(0)ᵀ,
// so that ω = ω_B + ΔR_B ω_A and α = α_B + ΔR_B α_A + ω_B × (ΔR_B ω_A). Both profiles are
// jerk-limited from rest to rest, so their sum is smooth; B starts where A ends, so once A is at
// its end the sum is B alone. The corner is cut by about the radius. Allocation-free.
#pragma once

#include "control/cartesian/path_follower.hpp"

namespace jointd::control::cartesian {

// A path's pose at its parameter state (s, ṡ, s̈), with the tool's twist and its derivative
// (base frame, [point; rotation]).
struct PathMotion {
  Pose pose;
  Vector6 xd = Vector6::Zero(), xdd = Vector6::Zero();
};

void path_motion(const Segment& segment, double s, double sd, double sdd, PathPoint& scratch,
                 PathMotion& out);

// The superposition of A's motion and B's (B relative to its start pose b0).
void compose(const PathMotion& a, const PathMotion& b, const Pose& b0, PathMotion& out);

// The time on A's profile when only `radius` of its length is left (0 if it is all left).
double time_to_go(const PlannedPath& a, double radius);

}  // namespace jointd::control::cartesian
