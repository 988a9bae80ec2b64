// Step 1 for one joint: every extremal (limit-reaching) profile from the current state to the
// target, the time-optimal one among them, and the durations that are infeasible in between
// ("blocked intervals", e.g. a moving start that must either stop short or overshoot).
#pragma once

#include <array>

#include "control/planner/joint_limits.hpp"
#include "control/planner/profile.hpp"

namespace jointd::control::planner {

// Durations in the open interval (lower, upper) cannot be reached by this joint.
struct BlockedInterval {
  double lower = 0.0;
  double upper = 0.0;
};

struct ExtremalProfiles {
  Profile optimal;
  // The brake alone (phases 0-1, finalized from the start): the template of every profile of
  // this joint, step 2's included.
  Profile brake;
  int blocked_count = 0;
  std::array<BlockedInterval, 2> blocked{};
  // The extremal profile whose duration is blocked[i].upper (usable as is at that duration).
  std::array<Profile, 2> upper_profiles{};
  // Every valid extremal profile, sorted by duration (for position-limited planning).
  static constexpr int kMaxCandidates = 12;
  int candidate_count = 0;
  std::array<Profile, kMaxCandidates> candidates{};

  double min_duration() const { return optimal.duration; }
  bool blocks(double T) const {
    for (int i = 0; i < blocked_count; ++i)
      if (T > blocked[i].lower && T < blocked[i].upper) return true;
    return false;
  }
};

// How many extremal profiles to look for. A target at rest has exactly one valid extremal
// profile (no blocked intervals: every longer duration can be reached by arriving more
// slowly), so kAuto stops at the first one found for it, trying first the direction the
// target lies in beyond the stopping point; moving targets get every profile. kAll always
// enumerates everything (the tests compare the two).
enum class Enumeration { kAuto, kAll };

// Position interface, full state target. Includes the brake when the start is outside the
// limits. Returns false only if no valid profile was found (a bug or invalid input).
bool extremal_profiles(const JointState& start, const JointState& target, const JointLimits& limits,
                       ExtremalProfiles& out, Enumeration enumeration = Enumeration::kAuto);

// The profile of the start's brake alone (finalized from start; its main phases empty), written
// into out (every field set: no zeroed temporary and copy per call).
void brake_only_profile(const JointState& start, const JointLimits& limits, Profile& out);

// Sets brake phases (0-1) and main phases (2-8) from times with the UDDU jerk pattern scaled
// by sign (+1 up, -1 down), then finalizes from start.
void set_main_phases(Profile& profile, const double* main_t, double jerk_sign, double max_jerk);

}  // namespace jointd::control::planner
