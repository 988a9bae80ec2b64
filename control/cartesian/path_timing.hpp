// Timing along a Cartesian segment: the path parameter s planned jerk-limited from rest to rest
// by the joint planner (one degree of freedom: the arc length), its speed, acceleration and
// jerk limits the Cartesian ones *and* those that keep every joint inside its own limits along
// the whole path. The path is sampled (IK with the start's branch, joint rates through the
// Jacobian); with q̇ = q'ṡ and q̈ = q''ṡ² + q's̈, per sample and joint
//   ṡ ≤ V_j / |q'|,   ṡ² ≤ A_j / (2|q''|),   s̈ ≤ (A_j − |q''| ṡ²) / |q'|,
// so near a wrist singularity (|q'| large) the joints bound the speed, not the tool. The
// bounds vary along the path: the samples are grouped into speed zones (at most
// planner::kMaxSpeedZones, neighbours merged where it costs the least time), each with the lowest
// speed of its samples and the acceleration and jerk its joints leave at that speed, and s is
// planned through the zones (zoned_profile.hpp): the tool slows where the joints demand it, not
// along the whole path. Refused before motion, with the point: out of reach, the base axis
// singularity, a wrist singularity the joints cannot follow, a joint or coupled limit, a branch
// change. Allocation-free: runs in the control cycle when a move is accepted.
#pragma once

#include <array>

#include "control/cartesian/arm_ik.hpp"
#include "control/cartesian/joint_rates.hpp"
#include "control/cartesian/segment.hpp"
#include "control/planner/input_parameter.hpp"
#include "control/planner/zoned_profile.hpp"

namespace jointd::control::cartesian {

// The tool's limits for one move (base frame): the point's, and the orientation's for the slerp
// part (the robot file's, or less as the command asks).
struct CartesianLimits : kin::ToolLimits {
  // A trapezoidal speed profile (infinite jerk: the acceleration steps within one cycle), for
  // comparison with the jerk-limited one; the joints' jerk limits do not apply to it.
  bool trapezoid = false;
};

// The joints' limits the path must keep (the robot's, scaled by the move's speed scale).
struct JointRateLimits {
  int dofs = 0;
  planner::JointArray velocity{}, acceleration{}, jerk{};
};

inline constexpr int kMaxPathSamples = 256;
// Samples at most this far apart along the path (m, or rad on the spot); at least 32.
inline constexpr double kPathSampleSpacing = 0.002;
// Share of each joint limit the sampled bounds use: the rest covers between the samples.
inline constexpr double kJointLimitShare = 0.95;
// Closer than this to the base axis singularity (m) is crossing it.
inline constexpr double kBaseAxisClearance = 0.02;
// Below this share of the requested speed the joints cannot follow: a wrist singularity.
inline constexpr double kMinSpeedShare = 0.01;

struct PlannedPath {
  Segment segment;
  kin::IkFlags branch;
  VectorJ q_start, q_end;        // the joints at the start and (as planned) at the end
  planner::SpeedZones zones;     // the limits of s along the path
  double limited_speed = 0.0;    // the lowest zone's speed: the Cartesian limit, or at
  int limiting_joint = -1;       // the joint that bounds it most (−1: the Cartesian limit)
  int limiting_point = -1;       // where
  planner::ZonedProfile timing;  // s(t)
  double duration = 0.0;
};

// Scratch for planning: the samples along the path.
struct PathSamples {
  int count = 0;
  std::array<VectorJ, kMaxPathSamples + 1> q, d1, d2;
  std::array<double, kMaxPathSamples + 1> s{}, speed{};  // where, and the speed the joints allow
  // Grouping the samples into zones: the sample each starts at, and its speed.
  std::array<int, kMaxPathSamples + 1> zone_first{};
  std::array<double, kMaxPathSamples> zone_speed{};
};

struct PlanScratch {
  explicit PlanScratch(const kin::Model& model) : data(model) {}
  kin::Data data;
  kin::IkSolutions ik;
  JointRates rates;
  PathSamples samples;
};

// Plans segment from joints q_start (at rest on the segment's start). On kOk, out is ready to
// follow (path_follower.hpp).
Refusal plan_path(const kin::Model& model, const ArmIk& ik, const Segment& segment,
                  const VectorJ& q_start, const JointRateLimits& joints,
                  const CartesianLimits& limits, PlanScratch& scratch, PlannedPath& out);

}  // namespace jointd::control::cartesian
