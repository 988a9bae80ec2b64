// A stop on the path: brings a planned trajectory to rest without leaving it, by slowing the
// trajectory's own clock τ instead of braking each joint on its own. Joint positions stay
// p(τ) exactly — coupled joints (a parallelogram, a differential wrist) stop together, and a
// path that respected the joint and coupled limits still does — while the time scaling s = τ(t)
// goes from ṡ = 1 to 0 as fast as every joint's acceleration and jerk limits allow.
//
// With p', p'', p''' the trajectory's derivatives in its own time, the joints move with
//   q̇ = p'·ṡ,   q̈ = p''·ṡ² + p'·s̈,   q⃛ = p'''·ṡ³ + 3·p''·ṡ·s̈ + p'·s⃛.
// Each cycle picks the end-of-cycle s̈ (s⃛ constant over the cycle). The joints' q̈ at the
// cycle's end (the path evaluated where the cycle ends, not extrapolated) must stay inside
// ±A, its change over the cycle inside ±J·dt — both linear in s̈ — and s̈ must be able to
// return to 0 as ṡ reaches 0 (s̈ ≥ −√(2·k·ṡ), k the time-scaling jerk the joints allow at
// rest, k = min J/|p'|); ṡ never exceeds 1 (|q̇| ≤ |p'| ≤ the planned speed).
//
// Greedy (the strongest braking those allow) is not enough: one joint's acceleration bound on
// s̈ can move faster than another joint's jerk lets s̈ follow, and a phase of the path turning
// its jerk mid-stop can leave no s̈ at all. So a cycle takes a braking only if the same policy,
// rolled out over a horizon on the path ahead, keeps every cycle inside the limits; it tries
// the greedy policy first, then ones that brake to a fraction λ of it (λ = 0: hold ṡ), and the
// first that stays feasible is taken. A joint already braking at its limit leaves no room at
// first: the scaling then waits for the room, never beyond the limit. Past the trajectory's
// end (target at rest) there is nothing to stop. A trajectory that comes to rest by itself no
// later than any scaled stop could (its time to rest within 2/√k, the shortest a jerk-limited
// ṡ: 1 → 0 takes) runs to its end unscaled: it is planned within every limit.
// No allocation; O(joints × horizon × policies) per cycle, horizon kHorizon seconds.
#pragma once

#include <limits>

#include "control/planner/input_parameter.hpp"
#include "control/planner/trajectory.hpp"
#include "control/planner/zoned_profile.hpp"

namespace jointd::control::planner {

struct PathStopLimits {
  int dofs = 0;
  JointArray max_acceleration{}, max_jerk{};  // the joints' own limits (> 0)
};

// The time scaling's state: rate of the trajectory's clock and its derivative.
struct PathStopState {
  double sdot = 1.0;        // dτ/dt
  double sddot = 0.0;       // d²τ/dt²
  bool done = false;        // ṡ reached 0: the arm is at rest on the path
  bool to_the_end = false;  // the trajectory stops by itself sooner: ṡ stays 1
};

// The path being stopped: the trajectory in its own time and where on it the arm is. Path is a
// joint trajectory (Trajectory) or a Cartesian path's arc length (ZonedProfile): anything with
// at_time(tau, p, p', p'', p''').
template <class Path>
struct PathAhead {
  const Path* trajectory = nullptr;
  double time = 0.0;  // τ now
  // The trajectory's own time to rest from here (its end, when it ends at rest); ∞ unknown.
  double time_to_rest = std::numeric_limits<double>::infinity();
};

struct PathStopStep {
  double time_step = 0.0;     // Δτ to advance the trajectory's clock over this cycle
  double policy = 1.0;        // λ the cycle braked with (1: greedy; < 1: held back for the limits)
  bool within_limits = true;  // false: no s̈ kept the joints' limits (acceleration kept first)
};

// The look-ahead of each cycle's decision, in seconds of the stop.
inline constexpr double kPathStopHorizon = 0.12;

// One cycle of length dt: updates the state to the end of the cycle and returns Δτ.
template <class Path>
PathStopStep path_stop_step(const PathStopLimits& limits, const PathAhead<Path>& path, double dt,
                            PathStopState& state) noexcept;
extern template PathStopStep path_stop_step(const PathStopLimits&, const PathAhead<Trajectory>&,
                                            double, PathStopState&) noexcept;
extern template PathStopStep path_stop_step(const PathStopLimits&, const PathAhead<ZonedProfile>&,
                                            double, PathStopState&) noexcept;

// Joint velocity and acceleration on the scaled path: q̇ = p'·ṡ, q̈ = p''·ṡ² + p'·s̈.
void scaled_motion(const PathStopState& state, int dofs, const JointArray& d1, const JointArray& d2,
                   JointArray& velocity, JointArray& acceleration) noexcept;

}  // namespace jointd::control::planner
