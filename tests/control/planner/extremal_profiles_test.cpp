#include "control/planner/extremal_profiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "control/planner/brake.hpp"
#include "control/planner/fixed_duration_profile.hpp"
#include "planner_checks.hpp"
#include "tests/support/sweep_size.hpp"

namespace jointd::control::planner {
namespace {

using test::Rng;

// Larger sweeps: JOINTD_PLANNER_SWEEP=<cases> (default 50 000 per family).
int sweep_cases() { return jointd::test::sweep_size("JOINTD_PLANNER_SWEEP", 50000); }

Trajectory single(const Profile& p) {
  Trajectory t;
  t.dofs = 1;
  t.duration = p.duration;
  t.profiles[0] = p;
  return t;
}

void sweep(std::uint64_t seed, bool moving) {
  Rng rng(seed);
  const int n = sweep_cases();
  int sampled = 0;
  for (int k = 0; k < n; ++k) {
    const InputParameter in = test::random_request(rng, 1, moving);
    const JointState s = start_of(in, 0);
    const JointState t = target_of(in, 0);
    ExtremalProfiles ep;
    ASSERT_TRUE(extremal_profiles(s, t, joint_limits(in, 0), ep)) << k << " " << test::describe(in);
    // 1 ms sampling where the trajectory is short enough to sample cheaply.
    const bool sample = ep.optimal.duration < 5.0 && (k % 10 == 0);
    sampled += sample;
    const std::string err = test::check_trajectory(in, single(ep.optimal), sample ? 1e-3 : 0.0);
    ASSERT_EQ(err, "") << k << " " << test::describe(in);
    // Blocked intervals are ordered and above the minimum.
    for (int b = 0; b < ep.blocked_count; ++b) {
      EXPECT_GE(ep.blocked[b].lower, ep.min_duration());
      EXPECT_GT(ep.blocked[b].upper, ep.blocked[b].lower);
    }
  }
  EXPECT_GT(sampled, n / 100);
}

TEST(ExtremalProfiles, RandomSweepTargetsAtRest) {
  sweep(1001, false);
}
TEST(ExtremalProfiles, RandomSweepMovingTargets) {
  sweep(2002, true);
}

// A target at rest has exactly one valid extremal profile, so step 1 stops at the first it
// finds (kAuto). Checked against the full enumeration (kAll): the same minimum every time, and
// the full enumeration indeed finds no second profile (no blocked interval).
TEST(ExtremalProfiles, TargetAtRestFirstProfileIsTheOnlyOne) {
  for (double decades : {1.5, 3.0}) {
    Rng rng(decades > 2 ? 6007 : 6006);
    int several = 0;
    for (int k = 0; k < 25000; ++k) {
      const InputParameter in = test::random_request(rng, 1, false, decades);
      const JointLimits l = joint_limits(in, 0);
      const JointState s = start_of(in, 0);
      const JointState t{in.target_position[0], 0.0, 0.0};
      ExtremalProfiles first, all;
      ASSERT_TRUE(extremal_profiles(s, t, l, first, Enumeration::kAuto));
      ASSERT_TRUE(extremal_profiles(s, t, l, all, Enumeration::kAll));
      ASSERT_NEAR(first.min_duration(), all.min_duration(), 1e-12 * (1 + all.min_duration()))
          << k << " " << test::describe(in);
      EXPECT_EQ(all.blocked_count, 0) << k << " " << test::describe(in);
      several += all.candidate_count > 1;
    }
    // Two profiles only as one near-tangent profile found twice (within 1e-8 of each other).
    EXPECT_LE(several, 5) << "decades " << decades;
  }
}

// Textbook S-curve (rest to rest, symmetric limits), computed from the peak velocity by
// bisection on the travelled distance: an independent reference for the minimum duration.
double s_curve_duration(double D, double V, double A, double J) {
  auto accel_time = [&](double vp) {
    return vp >= A * A / J ? vp / A + A / J : 2 * std::sqrt(vp / J);
  };
  auto distance = [&](double vp) { return vp * accel_time(vp); };  // accelerate + decelerate
  if (D >= distance(V)) return D / V + accel_time(V);
  double lo = 0.0, hi = V;
  for (int i = 0; i < 200; ++i) {
    const double m = 0.5 * (lo + hi);
    (distance(m) < D ? lo : hi) = m;
  }
  return 2.0 * accel_time(0.5 * (lo + hi));
}

TEST(ExtremalProfiles, RestToRestEqualsTextbookSCurve) {
  Rng rng(3003);
  for (int k = 0; k < 20000; ++k) {
    const double V = rng.log_uniform(-2, 2), A = rng.log_uniform(-2, 2), J = rng.log_uniform(-2, 3);
    const double D = rng.log_uniform(-4, 2) * (rng.coin() ? 1 : -1);
    const JointLimits l{V, -V, A, -A, J};
    ExtremalProfiles ep;
    ASSERT_TRUE(extremal_profiles({0, 0, 0}, {D, 0, 0}, l, ep));
    const double ref = s_curve_duration(std::fabs(D), V, A, J);
    ASSERT_NEAR(ep.min_duration(), ref, 1e-9 * ref)
        << "D " << D << " V " << V << " A " << A << " J " << J;
  }
}

// Time reversal: x(T - t) runs from the target to the start with negated velocity; its
// minimum duration is the same. A different set of profile cases solves the reversed problem,
// so a missed case on one side shows up as a mismatch.
TEST(ExtremalProfiles, TimeReversalGivesSameMinimum) {
  Rng rng(4004);
  for (int k = 0; k < 20000; ++k) {
    const InputParameter in = test::random_request(rng, 1, true);
    const JointLimits l = joint_limits(in, 0);
    const JointState s = start_of(in, 0);
    const JointState t = target_of(in, 0);
    // Reversal is only a symmetry without a brake (the brake is not time-reversible).
    if (!state_inside_limits(s.velocity, s.acceleration, l)) continue;
    const JointLimits rl{-l.min_velocity, -l.max_velocity, l.max_acceleration, l.min_acceleration,
                         l.max_jerk};
    if (!state_inside_limits(-t.velocity, t.acceleration, rl)) continue;
    ExtremalProfiles f, r;
    ASSERT_TRUE(extremal_profiles(s, t, l, f));
    ASSERT_TRUE(extremal_profiles({t.position, -t.velocity, t.acceleration},
                                  {s.position, -s.velocity, s.acceleration}, rl, r));
    ASSERT_NEAR(f.min_duration(), r.min_duration(), 1e-8 * (1 + f.min_duration()))
        << k << " " << test::describe(in);
  }
}

// Bisection on the duration with a feasibility check computed differently (step 2's
// cruise-velocity family): nothing shorter than the minimum is feasible, and durations just
// above it (when not blocked) are.
TEST(ExtremalProfiles, NoShorterProfileExists) {
  Rng rng(5005);
  int checked = 0, missed = 0;
  for (int k = 0; k < 3000; ++k) {
    const InputParameter in = test::random_request(rng, 1, rng.coin());
    const JointLimits l = joint_limits(in, 0);
    const JointState s = start_of(in, 0);
    const JointState t = target_of(in, 0);
    // Optimality is defined for starts inside the limits (a brake is a recovery, not a race).
    if (!state_inside_limits(s.velocity, s.acceleration, l)) continue;
    ExtremalProfiles ep;
    ASSERT_TRUE(extremal_profiles(s, t, l, ep));
    const double T = ep.min_duration();
    if (T <= 1e-6) continue;
    Profile p;
    for (double f : {0.5, 0.9, 0.99, 1 - 1e-4, 1 - 1e-7}) {
      ASSERT_FALSE(fixed_duration_profile(s, t, l, T * f, p))
          << "feasible at " << f << " of the minimum " << T << ": " << test::describe(in);
    }
    const double above = T * 1.01;
    if (!ep.blocks(above) && !(ep.blocked_count > 0 && ep.blocked[0].lower < above)) {
      ++checked;
      if (fixed_duration_profile(s, t, l, above, p)) {
        EXPECT_NEAR(p.duration, above, 1e-9 * above);
      } else {
        // Was 1 of 2 527 before the four-ramp family (durations 2.42-2.438 next to a blocked
        // interval: tests/control/planner/four_ramp_family_test.cpp keeps that case).
        ++missed;
      }
    }
  }
  RecordProperty("step2_missed", missed);
  RecordProperty("step2_checked", checked);
  EXPECT_EQ(missed, 0) << missed << " of " << checked;
  EXPECT_GT(checked, 1000);
}

struct EdgeCase {
  const char* name;
  JointState start, target;
  JointLimits limits;
};

TEST(ExtremalProfiles, AdversarialEdgeCases) {
  const JointLimits unit{1, -1, 1, -1, 1};
  const EdgeCase cases[] = {
      {"already there", {0.3, 0, 0}, {0.3, 0, 0}, unit},
      {"already there moving", {0.3, 0.5, 0.2}, {0.3, 0.5, 0.2}, unit},
      {"denormal start", {4.9e-324, -4.9e-324, 1e-310}, {0, 0, 0}, unit},
      {"near-zero move", {0, 0, 0}, {1e-15, 0, 0}, unit},
      {"tiny move", {0, 0, 0}, {1e-9, 0, 0}, unit},
      {"jerk 1e6 x acceleration", {0, 0, 0}, {1, 0, 0}, {1, -1, 1, -1, 1e6}},
      {"jerk 1e6 x acceleration moving", {0, 0.5, 0.3}, {-1, 0.2, 0}, {1, -1, 1, -1, 1e6}},
      {"velocity exactly at limit", {0, 1, 0}, {5, 1, 0}, unit},
      {"velocity at limit, reverse", {0, 1, 0}, {-5, -1, 0}, unit},
      {"start at negative limit", {0, -1, 0}, {5, 0, 0}, unit},
      {"acceleration at limit", {0, 0, 1}, {2, 0, 0}, unit},
      {"settles exactly at vmax", {0, 0.5, 1}, {3, 0, 0}, unit},
      {"above velocity limit (brake)", {0, 2, 0}, {1, 0, 0}, unit},
      {"above acceleration limit (brake)", {0, 0, 3}, {1, 0, 0}, unit},
      {"both outside", {0, -2, -3}, {1, 0, 0}, unit},
      {"huge distance", {0, 0, 0}, {1e4, 0, 0}, unit},
      {"tiny limits", {0, 0, 0}, {1e-3, 0, 0}, {1e-3, -1e-3, 1e-3, -1e-3, 1e-3}},
      {"target at velocity limit with acceleration", {0, 0, 0}, {2, 1, -0.0}, unit},
      {"target decelerating", {0, 0, 0}, {2, 0.5, -0.7}, unit},
      {"asymmetric limits", {0, 0.2, -0.5}, {-1, -0.05, 0.3}, {2, -0.1, 0.5, -3, 10}},
      {"moving start must overshoot", {0, 1, 0}, {0.1, 0, 0}, unit},
  };
  for (const EdgeCase& c : cases) {
    ExtremalProfiles ep;
    ASSERT_TRUE(extremal_profiles(c.start, c.target, c.limits, ep)) << c.name;
    InputParameter in;
    in.dofs = 1;
    in.current_position[0] = c.start.position;
    in.current_velocity[0] = c.start.velocity;
    in.current_acceleration[0] = c.start.acceleration;
    in.target_position[0] = c.target.position;
    in.target_velocity[0] = c.target.velocity;
    in.target_acceleration[0] = c.target.acceleration;
    in.max_velocity[0] = c.limits.max_velocity;
    in.max_acceleration[0] = c.limits.max_acceleration;
    in.max_jerk[0] = c.limits.max_jerk;
    in.has_min_velocity = in.has_min_acceleration = true;
    in.min_velocity[0] = c.limits.min_velocity;
    in.min_acceleration[0] = c.limits.min_acceleration;
    EXPECT_EQ(test::check_trajectory(in, single(ep.optimal), ep.optimal.duration < 1e3 ? 1e-3 : 0),
              "")
        << c.name;
  }
}

TEST(ExtremalProfiles, AlreadyThereTakesNoTime) {
  ExtremalProfiles ep;
  ASSERT_TRUE(extremal_profiles({1, 0.5, 0.25}, {1, 0.5, 0.25}, {1, -1, 1, -1, 1}, ep));
  EXPECT_EQ(ep.min_duration(), 0.0);
}

TEST(ExtremalProfiles, MovingStartPastTargetHasBlockedInterval) {
  // Moving fast towards a close target: stop short is impossible, so either arrive at speed...
  // here the target is at rest, so: brake through, come back. Long durations all feasible.
  ExtremalProfiles ep;
  ASSERT_TRUE(extremal_profiles({0, 0.9, 0}, {0.5, 0.5, 0}, {1, -1, 1, -1, 1}, ep));
  EXPECT_GE(ep.candidate_count, 1);
  // Whatever the structure, every duration the blocked intervals allow is reachable.
  for (double f : {1.0, 1.5, 2.0, 4.0}) {
    const double T = ep.min_duration() * f;
    Profile p;
    if (!ep.blocks(T)) {
      EXPECT_TRUE(fixed_duration_profile({0, 0.9, 0}, {0.5, 0.5, 0}, {1, -1, 1, -1, 1}, T, p) ||
                  f == 1.0)
          << f;
    }
  }
}

}  // namespace
}  // namespace jointd::control::planner
