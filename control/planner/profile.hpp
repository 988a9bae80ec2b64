// One joint's trajectory: up to two brake phases followed by the seven constant-jerk phases of
// a third-order profile (jerk +,0,-,0,-,0,+ for "UDDU"; holds at phases 1, 5; cruise at 3).
// Boundary states are integrated once (finalize), so evaluation is a phase search and a cubic.
#pragma once

#include <array>

#include "control/planner/joint_limits.hpp"

namespace jointd::control::planner {

// Which limits the main (7-phase) part holds for a non-zero time; names follow the paper.
enum class ReachedLimits {
  kAcc0Acc1Vel,
  kAcc1Vel,
  kAcc0Vel,
  kVel,
  kAcc0Acc1,
  kAcc1,
  kAcc0,
  kNone,
  kFixedDuration,  // step 2 / velocity interface: peaks below the limits
};

const char* to_string(ReachedLimits limits);

enum class Direction { kUp, kDown };

struct Profile {
  static constexpr int kBrakePhases = 2;
  static constexpr int kMainPhases = 7;
  static constexpr int kPhases = kBrakePhases + kMainPhases;

  // Phase k lasts t[k] with jerk j[k]; phases 0-1 are the brake, 2-8 the main profile.
  std::array<double, kPhases> t{};
  std::array<double, kPhases> j{};
  // State at the start of phase k (index kPhases = end of the profile).
  std::array<double, kPhases + 1> p{};
  std::array<double, kPhases + 1> v{};
  std::array<double, kPhases + 1> a{};
  double duration = 0.0;
  ReachedLimits limits = ReachedLimits::kNone;
  Direction direction = Direction::kUp;

  // Integrates the boundary states from the start state and sums the duration.
  void finalize(double p0, double v0, double a0);
  // State at time t in [0, duration]; outside, the end state held (t > duration) or the start.
  void state_at(double time, double& pos, double& vel, double& acc, double& jerk) const;
  double main_duration() const;
  double brake_duration() const { return t[0] + t[1]; }
};

// True if every phase is non-negative and the velocity and acceleration stay within the limits
// (including the velocity extrema inside phases). Expects finalize() to have run.
bool profile_within_limits(const Profile& profile, const JointLimits& limits);
// True if the end state is the target within tolerance (growing with the magnitudes integrated
// along the way). Expects finalize() to have run and non-negative phase times (asked first by
// profile_within_limits).
bool profile_reaches(const Profile& profile, double pf, double vf, double af);
// profile_reaches' end-position tolerance for a path scale sp (|pf| + |p0| + the sum of |v| t).
inline double reach_position_tolerance(double sp) { return 1e-9 + 1e-12 * sp; }

// Integrate one constant-jerk phase.
inline void integrate_phase(double t, double j, double& p, double& v, double& a) {
  p += t * (v + t * (0.5 * a + t * j * (1.0 / 6.0)));
  v += t * (a + 0.5 * j * t);
  a += j * t;
}

}  // namespace jointd::control::planner
