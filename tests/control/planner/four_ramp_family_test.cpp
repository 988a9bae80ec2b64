#include "control/planner/four_ramp_family.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/planner/brake.hpp"
#include "control/planner/extremal_profiles.hpp"
#include "control/planner/fixed_duration_profile.hpp"
#include "planner_checks.hpp"

namespace jointd::control::planner {
namespace {

using test::Rng;

Profile at_rest_base(const JointState& s) {
  Profile base;
  base.finalize(s.position, s.velocity, s.acceleration);
  return base;
}

// Jerk signs of the main phases alternate +,-,+,- (or the mirror) with holds in between.
bool alternates(const Profile& p) {
  double last = 0.0;
  int ramps = 0;
  for (int k = Profile::kBrakePhases; k < Profile::kPhases; ++k) {
    if (p.j[k] == 0.0) continue;
    if (last != 0.0 && (p.j[k] > 0.0) == (last > 0.0)) return false;
    last = p.j[k];
    ++ramps;
  }
  return ramps == 4;
}

struct GapCase {
  const char* name;
  JointState start, target;
  JointLimits limits;
  double duration;
};

// Durations the cruise family and the lowered-limit profiles could not reach before this
// family existed (found by the tests' sweeps): between t_min 2.410 and a blocked interval from
// 2.438 (the valley held at a_min), and 231.7-249.9 s after a 109 s brake (a valley above zero).
TEST(FourRampFamily, ReachesTheDurationsTheCruiseFamilyMisses) {
  const GapCase cases[] = {
      {"valley held at a_min next to a blocked interval",
       {93.091093975602263, 0, -8.4562429460415274},
       {59.228111790080263, -23.60214188990636, 0},
       {25.65452674187371, -25.65452674187371, 13.823474861710395, -13.823474861710395,
        11.361625634288586},
       2.43},
      {"valley above zero after a brake",
       {-4131.3452482174798, 0, 2.5660226219712325},
       {1340.3278595206482, 4.7246277866297426, -0.98864956235970514},
       {18.264348673161852, -18.682147131746454, 6.6831453683212247, -4.4476066794245908,
        0.044554104205420872},
       245.0},
  };
  for (const GapCase& c : cases) {
    Profile p;
    ASSERT_TRUE(fixed_duration_profile(c.start, c.target, c.limits, c.duration, p)) << c.name;
    EXPECT_NEAR(p.duration, c.duration, 1e-9 * c.duration) << c.name;
    EXPECT_TRUE(alternates(p)) << c.name << ": the profile comes from this family";
    EXPECT_TRUE(profile_within_limits(p, c.limits)) << c.name;
    EXPECT_TRUE(profile_reaches(p, c.target.position, c.target.velocity, c.target.acceleration))
        << c.name;
  }
}

// Mirroring the request (p, v, a, limits -> their negatives) mirrors the solutions.
TEST(FourRampFamily, MirroredRequestHasMirroredSolutions) {
  const JointState s{93.091093975602263, 0, -8.4562429460415274};
  const JointState t{59.228111790080263, -23.60214188990636, 0};
  const JointLimits l{25.65452674187371, -25.65452674187371, 13.823474861710395,
                      -13.823474861710395, 11.361625634288586};
  Profile a[4], b[4];
  const int na = four_ramp_profiles(at_rest_base(s), t, l, 2.43, a, 4);
  const int nb = four_ramp_profiles(at_rest_base({-s.position, -s.velocity, -s.acceleration}),
                                    {-t.position, -t.velocity, -t.acceleration}, l.mirrored(),
                                    2.43, b, 4);
  ASSERT_GE(na, 1);
  ASSERT_EQ(na, nb);
  for (int k = 0; k < Profile::kPhases; ++k) {
    EXPECT_NEAR(a[0].t[k], b[0].t[k], 1e-9) << k;
    EXPECT_EQ(a[0].j[k], -b[0].j[k]) << k;
  }
}

// Durations shorter than the joint's minimum have no profile in this family either.
TEST(FourRampFamily, NothingBelowTheMinimumDuration) {
  Rng rng(8080);
  int checked = 0;
  for (int k = 0; k < 3000; ++k) {
    const InputParameter in = test::random_request(rng, 1, rng.coin());
    const JointLimits l = joint_limits(in, 0);
    const JointState s = start_of(in, 0);
    const JointState t = target_of(in, 0);
    if (!state_inside_limits(s.velocity, s.acceleration, l)) continue;
    ExtremalProfiles ep;
    ASSERT_TRUE(extremal_profiles(s, t, l, ep));
    if (ep.min_duration() <= 1e-6) continue;
    Profile out[4];
    for (double f : {0.5, 0.99, 1 - 1e-6}) {
      EXPECT_EQ(four_ramp_profiles(at_rest_base(s), t, l, ep.min_duration() * f, out, 4), 0)
          << f << " " << test::describe(in);
    }
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// Step 2 as a whole, densely: 40 durations per case from t_min to 2 t_min (outside blocked
// intervals, 1e-7 away from their ends) must each give a profile of exactly that duration.
// Before this family: 230 of 797 951 missed on this seed (46 of 20 000 cases); now none. Larger
// sweeps (200 000 cases, other seeds) still miss about 1 in 200 000 durations, in narrow bands
// where the target velocity is within 0.1 % of a velocity limit.
TEST(FourRampFamily, StepTwoReachesEveryUnblockedDuration) {
  Rng rng(777);
  long tried = 0, missed = 0;
  for (int k = 0; k < 20000; ++k) {
    const InputParameter in = test::random_request(rng, 1, rng.coin());
    const JointLimits l = joint_limits(in, 0);
    const JointState s = start_of(in, 0);
    const JointState t = target_of(in, 0);
    ExtremalProfiles ep;
    ASSERT_TRUE(extremal_profiles(s, t, l, ep, Enumeration::kAll));
    const double t_min = ep.min_duration();
    if (t_min <= 1e-6) continue;
    for (int i = 1; i <= 40; ++i) {
      const double T = t_min * (1 + i * i / 1600.0);
      bool near_blocked = false;
      for (int b = 0; b < ep.blocked_count; ++b)
        near_blocked |= T > ep.blocked[b].lower * (1 - 1e-7) && T < ep.blocked[b].upper * (1 + 1e-7);
      if (near_blocked) continue;
      ++tried;
      Profile p;
      if (!fixed_duration_profile(s, t, l, T, p)) {
        ++missed;
        ADD_FAILURE() << "T = " << T << " (" << T / t_min << " t_min): " << test::describe(in);
      } else {
        ASSERT_NEAR(p.duration, T, 1e-9 * T) << test::describe(in);
      }
    }
  }
  RecordProperty("durations_tried", static_cast<int>(tried));
  EXPECT_GT(tried, 700000);
  EXPECT_EQ(missed, 0);
}

}  // namespace
}  // namespace jointd::control::planner
