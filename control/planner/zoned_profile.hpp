// A rest-to-rest motion of one coordinate (the arc length along a Cartesian path) through speed
// zones: zone k runs from the previous zone's end to its own, with its own speed, acceleration
// and jerk limit — near a wrist singularity the joints allow the tool less speed than elsewhere
// on the same path, so the path slows there only.
//
// Each speed change lies inside one zone and keeps that zone's limits: where the limit falls,
// the motion has slowed to it by the slower zone's start; where it rises, it speeds up only once
// inside the faster zone. So the speed at a zone border is at most min(V_k, V_k+1), and zone k
// goes from its start speed u up to a peak P ≤ V_k (a cruise at V_k when there is room) and
// down to its end speed w. Every change is a jerk-limited ramp between two speeds at zero
// acceleration (jerk +J, hold A, −J; only ±J when |Δv| < A²/J), its length
//   D(u, w) = (u + w)/2 · T,   T = |Δv|/A + A/J  (|Δv| ≥ A²/J),   T = 2√(|Δv|/J)  (else),
// as the ramp's speed is point-symmetric about its middle. D grows with the higher of its two
// speeds (not with the lower: slowing from u to u/3 can take longer than to 0), so
//   forward pass:  a zone too short to speed up from u to w lowers w,
//   backward pass: a zone too short to slow down from u to w lowers u,
// each a bisection on the higher speed; after both, every zone holds D(u, w), and its peak is a
// bisection on P between max(u, w) and V_k. One zone is the planner's rest-to-rest profile
// (ramps through zero acceleration at the peak: its 7 phases). Allocation-free, bounded time.
#pragma once

#include <array>

#include "control/planner/input_parameter.hpp"
#include "control/planner/result.hpp"

namespace jointd::control::planner {

inline constexpr int kMaxSpeedZones = 16;

struct SpeedZone {
  double end = 0.0;  // where the zone ends (the first starts at 0)
  double speed = 0.0, acceleration = 0.0, jerk = 0.0;
};

struct SpeedZones {
  int count = 0;
  std::array<SpeedZone, kMaxSpeedZones> zone{};
};

struct ZonedProfile {
  // Per zone: ramp up (3 phases), cruise (1), ramp down (3).
  static constexpr int kMaxPhases = 7 * kMaxSpeedZones;
  int phases = 0;
  // Phase k starts at time t[k] in state (p, v, a)[k] with jerk j[k]; index `phases` is the end.
  std::array<double, kMaxPhases + 1> t{}, p{}, v{}, a{};
  std::array<double, kMaxPhases> j{};
  double duration = 0.0;
  double top_speed = 0.0;  // the highest speed reached

  // State at `time`; before 0 the start, past the end the end (at rest).
  void state_at(double time, double& pos, double& vel, double& acc, double& jerk) const noexcept;
  // The same in coordinate 0 (the interface path_stop.hpp evaluates paths by).
  void at_time(double time, JointArray& pos, JointArray& vel, JointArray& acc,
               JointArray& jerk) const noexcept;
};

// The length of a ramp from speed u to w (both ≥ 0) at zero acceleration at both ends.
double ramp_length(double u, double w, double acceleration, double jerk) noexcept;

// Plans from rest at 0 to rest at the last zone's end. kWorking on success; an error for no
// zones or too many (kErrorInvalidInput), zone ends not increasing from 0 or a limit not
// positive (kErrorNonPositiveLimit), a non-finite number (kErrorNaN).
Result plan_zoned(const SpeedZones& zones, ZonedProfile& out) noexcept;

// The lowest acceleration and jerk limit of the zones that [from, to] touches.
struct ZoneLimits {
  double acceleration = 0.0, jerk = 0.0;
};
ZoneLimits limits_between(const SpeedZones& zones, double from, double to) noexcept;

}  // namespace jointd::control::planner
