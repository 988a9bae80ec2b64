#include "control/planner/trajectory_calculator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "control/planner/fixed_duration_profile.hpp"
#include "control/planner/velocity_change.hpp"
#include "planner_checks.hpp"
#include "tests/support/sweep_size.hpp"

namespace jointd::control::planner {
namespace {

using test::Rng;

int sweep_cases() {  // 4 families: 100 000 requests of 1-7 joints
  return jointd::test::sweep_size("JOINTD_PLANNER_SWEEP", 25000);
}

void sweep(std::uint64_t seed, bool moving, Synchronization sync) {
  Rng rng(seed);
  TrajectoryCalculator calc;
  const int n = sweep_cases();
  for (int k = 0; k < n; ++k) {
    const int dofs = 1 + k % 7;
    InputParameter in = test::random_request(rng, dofs, moving);
    in.synchronization = sync;
    Trajectory traj;
    ASSERT_EQ(calc.calculate(in, traj), Result::kWorking) << k << " " << test::describe(in);
    const bool sample = traj.duration < 5.0 && k % 20 == 0;
    ASSERT_EQ(test::check_trajectory(in, traj, sample ? 1e-3 : 0.0), "")
        << k << " " << test::describe(in);
  }
}

TEST(TrajectoryCalculator, RandomTimeSyncAtRest) {
  sweep(11, false, Synchronization::kTime);
}
TEST(TrajectoryCalculator, RandomTimeSyncMoving) {
  sweep(12, true, Synchronization::kTime);
}
TEST(TrajectoryCalculator, RandomNoSync) {
  sweep(13, true, Synchronization::kNone);
}
TEST(TrajectoryCalculator, RandomPhaseSyncFallsBackWhenNotCollinear) {
  sweep(14, true, Synchronization::kPhase);
}

// The synchronized duration is the smallest common feasible one: every joint reaches its
// target in exactly that time, and at sampled shorter durations (>= the largest minimum) some
// joint cannot (checked with each joint's own fixed-duration solver).
TEST(TrajectoryCalculator, SynchronizedDurationIsSmallestFeasible) {
  Rng rng(21);
  TrajectoryCalculator calc;
  int with_gap = 0, suboptimal = 0;
  for (int k = 0; k < 3000; ++k) {
    InputParameter in = test::random_request(rng, 2 + k % 5, true);
    Trajectory traj, single;
    ASSERT_EQ(calc.calculate(in, traj), Result::kWorking);
    double t_lower = 0.0;
    for (int i = 0; i < in.dofs; ++i) {
      InputParameter one = in;
      one.synchronization = Synchronization::kNone;
      ASSERT_EQ(calc.calculate(one, single), Result::kWorking);
      t_lower = std::max(t_lower, single.profiles[i].duration);
    }
    ASSERT_GE(traj.duration, t_lower * (1 - 1e-12));
    if (traj.duration > t_lower * (1 + 1e-9)) {
      ++with_gap;
      for (double f : {0.25, 0.5, 0.75, 0.999}) {
        const double T = t_lower + f * (traj.duration - t_lower);
        bool all = true;
        for (int i = 0; i < in.dofs && all; ++i) {
          Profile p;
          all =
              fixed_duration_profile(start_of(in, i), target_of(in, i), joint_limits(in, i), T, p);
        }
        // Was 1 of 3 000 before the four-ramp family (a joint after a 109 s brake whose
        // cruise family has no root for 231.7-249.9 s; four_ramp_family_test.cpp keeps it).
        if (all) {
          ++suboptimal;
          break;
        }
      }
    }
  }
  RecordProperty("cases_with_blocked_gap", with_gap);
  RecordProperty("suboptimal_sync", suboptimal);
  EXPECT_EQ(suboptimal, 0) << "of 3000";
}

// The calculator keeps workspaces (step 1's profiles, the trajectory being built, step 2 builds
// in place): a result must not depend on what was calculated before, bit for bit.
TEST(TrajectoryCalculator, ResultIndependentOfEarlierRequests) {
  Rng rng(71);
  std::vector<InputParameter> requests;
  for (int k = 0; k < 300; ++k) {
    InputParameter in = test::random_request(rng, 1 + k % 7, k % 3 != 0);
    if (k % 5 == 0) {  // some with position limits (often unreachable: errors in between)
      in.has_position_limits = true;
      for (int i = 0; i < in.dofs; ++i) {
        in.position_min[i] = std::min(in.current_position[i], in.target_position[i]);
        in.position_max[i] = std::max(in.current_position[i], in.target_position[i]);
      }
    }
    requests.push_back(in);
  }
  TrajectoryCalculator used;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    Trajectory after_others, fresh_result;
    const Result r1 = used.calculate(requests[k], after_others);
    TrajectoryCalculator fresh;
    const Result r2 = fresh.calculate(requests[k], fresh_result);
    ASSERT_EQ(r1, r2) << k;
    if (r1 != Result::kWorking) continue;
    ASSERT_EQ(std::memcmp(&after_others.duration, &fresh_result.duration, sizeof(double)), 0) << k;
    for (int i = 0; i < requests[k].dofs; ++i)
      ASSERT_EQ(std::memcmp(&after_others.profiles[i], &fresh_result.profiles[i], sizeof(Profile)),
                0)
          << k << " joint " << i;
  }
}

TEST(TrajectoryCalculator, PhaseSyncGivesStraightLine) {
  Rng rng(31);
  TrajectoryCalculator calc;
  for (int k = 0; k < 500; ++k) {
    InputParameter in = test::random_request(rng, 4, false);
    in.synchronization = Synchronization::kPhase;
    const double dir[4] = {1.0, -0.5, 0.25, 2.0};
    for (int i = 0; i < 4; ++i) {
      in.current_position[i] = 0.1 * i;
      in.target_position[i] =
          in.current_position[i] + dir[i] * rng.uniform(0.5, 2.0) * 0 + dir[i] * 1.3;
      in.current_velocity[i] = dir[i] * 0.05 *
                               std::min({in.max_velocity[0], in.max_velocity[1], in.max_velocity[2],
                                         in.max_velocity[3]});
      in.current_acceleration[i] = 0.0;
    }
    in.has_min_velocity = in.has_min_acceleration = false;
    Trajectory traj;
    ASSERT_EQ(calc.calculate(in, traj), Result::kWorking);
    ASSERT_EQ(test::check_trajectory(in, traj, 0.0), "");
    JointArray p{}, v{}, a{}, j{};
    for (int s = 0; s <= 50; ++s) {
      traj.at_time(traj.duration * s / 50.0, p, v, a, j);
      const double ref = (p[0] - in.current_position[0]) / dir[0];
      for (int i = 1; i < 4; ++i)
        ASSERT_NEAR((p[i] - in.current_position[i]) / dir[i], ref, 1e-9 * (1 + std::fabs(ref)));
    }
  }
}

TEST(TrajectoryCalculator, VelocityInterfaceReachesTargetVelocityTogether) {
  Rng rng(41);
  TrajectoryCalculator calc;
  int early = 0;
  for (int k = 0; k < 5000; ++k) {
    InputParameter in = test::random_request(rng, 1 + k % 7, true);
    in.control_interface = ControlInterface::kVelocity;
    Trajectory traj;
    ASSERT_EQ(calc.calculate(in, traj), Result::kWorking) << test::describe(in);
    InputParameter unsynced = in;
    unsynced.synchronization = Synchronization::kNone;
    ASSERT_EQ(test::check_trajectory(unsynced, traj, 0.0), "") << test::describe(in);
    for (int i = 0; i < in.dofs; ++i)
      early += std::fabs(traj.profiles[i].duration - traj.duration) > 1e-9 * (1 + traj.duration);
  }
  // Durations a joint cannot realize are skipped as blocked intervals, and the ramp-hold-ramp
  // family covers every other duration: nobody arrives early.
  RecordProperty("velocity_joints_unsynchronized", early);
  EXPECT_EQ(early, 0) << "of ~20000 joints";
}

// From (0, 0.2) to (0.04, 0.21) with a small jerk: ending at that acceleration after a long
// time means dipping below zero acceleration first, which loses more velocity than allowed
// until the dip can be held long enough. The synchronizer must skip that interval.
TEST(TrajectoryCalculator, VelocityInterfaceSkipsBlockedDurations) {
  const JointLimits l{0.525, -0.695, 1.56, -0.743, 0.0726};
  double lower = 0.0, upper = 0.0;
  ASSERT_TRUE(velocity_change_blocked_interval(0.0, 0.2, 0.04, 0.21, l, lower, upper));
  VelocityChange c;
  // Feasible at both ends, infeasible inside.
  EXPECT_TRUE(velocity_change_in_duration(0.0, 0.2, 0.04, 0.21, upper, l, c));
  EXPECT_NEAR(c.t[0] + c.t[1] + c.t[2], upper, 1e-9 * upper);
  EXPECT_FALSE(velocity_change_in_duration(0.0, 0.2, 0.04, 0.21, 0.5 * (lower + upper), l, c));
  EXPECT_TRUE(velocity_change_in_duration(0.0, 0.2, 0.04, 0.21, upper * 1.5, l, c));
  // A second joint that needs 7 s, inside the blocked interval: the common duration moves to
  // its upper end and both joints arrive together.
  InputParameter in;
  in.dofs = 2;
  in.control_interface = ControlInterface::kVelocity;
  in.has_min_velocity = in.has_min_acceleration = true;
  in.current_acceleration = {0.2, 0.0};
  in.target_velocity = {0.04, 0.5};
  in.target_acceleration = {0.21, 0.0};
  in.max_velocity = {0.525, 1.0};
  in.min_velocity = {-0.695, -1.0};
  in.max_acceleration = {1.56, 1.0};
  in.min_acceleration = {-0.743, -1.0};
  in.max_jerk = {0.0726, 1.0};
  in.target_velocity[1] = 6.0;  // time-optimal 7 s at a = 1, J = 1 (1 s ramps, 5 s hold)
  in.max_velocity[1] = 7.0;
  in.min_velocity[1] = -7.0;
  ASSERT_GT(7.0, lower);
  ASSERT_LT(7.0, upper);
  TrajectoryCalculator calc;
  Trajectory traj;
  ASSERT_EQ(calc.calculate(in, traj), Result::kWorking);
  EXPECT_NEAR(traj.duration, upper, 1e-9 * upper);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(traj.profiles[i].duration, traj.duration, 1e-9);
  InputParameter unsynced = in;
  unsynced.synchronization = Synchronization::kNone;
  EXPECT_EQ(test::check_trajectory(unsynced, traj, 1e-2), "");
}

InputParameter simple(int dofs = 2) {
  InputParameter in;
  in.dofs = dofs;
  for (int i = 0; i < dofs; ++i) {
    in.max_velocity[i] = 1;
    in.max_acceleration[i] = 2;
    in.max_jerk[i] = 10;
    in.target_position[i] = 1.0 + i;
  }
  return in;
}

TEST(TrajectoryCalculator, ValidationReasons) {
  TrajectoryCalculator calc;
  Trajectory t;
  InputParameter in = simple();
  in.target_position[1] = NAN;
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorNaN);
  EXPECT_EQ(calc.failed_joint(), 1);
  in = simple();
  in.max_jerk[0] = 0;
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorNonPositiveLimit);
  in = simple();
  in.has_min_velocity = true;
  in.min_velocity = {0.5, -1};
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorNonPositiveLimit);
  in = simple();
  in.target_velocity[0] = 1.5;
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorTargetVelocity);
  in = simple();
  in.target_acceleration[0] = 3;
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorTargetAcceleration);
  in = simple();
  in.target_velocity[0] = 0.9;
  in.target_acceleration[0] = -1.9;  // would have come from above v_max
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorTargetAcceleration);
  in = simple();
  in.dofs = 0;
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorInvalidInput);
  in = simple();
  in.has_position_limits = true;
  in.position_min = {-1, -1};
  in.position_max = {1.5, 1.5};  // joint 1 target 2.0 outside
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorPositionLimits);
  in = simple();
  in.max_velocity[0] = 1e-9;
  in.target_position[0] = 1e3;
  EXPECT_EQ(calc.calculate(in, t), Result::kErrorDurationOverflow);
}

TEST(TrajectoryCalculator, PositionLimitsAvoidOvershoot) {
  TrajectoryCalculator calc;
  InputParameter in = simple(1);
  in.current_velocity[0] = 0.9;  // moving fast towards the target next to the upper limit
  in.target_position[0] = 0.05;
  Trajectory free_traj, limited;
  ASSERT_EQ(calc.calculate(in, free_traj), Result::kWorking);
  const PositionExtrema e = free_traj.position_extrema(0);
  ASSERT_GT(e.max, 0.1);  // unconstrained it overshoots past 0.1
  in.has_position_limits = true;
  in.position_min[0] = -1;
  in.position_max[0] = e.max - 1e-3;
  const Result r = calc.calculate(in, limited);
  if (r == Result::kWorking) {
    EXPECT_LE(limited.position_extrema(0).max, in.position_max[0] + 1e-12);
    EXPECT_EQ(test::check_trajectory(in, limited, 1e-3), "");
  } else {
    EXPECT_EQ(r, Result::kErrorPositionLimits);
  }
  // A limit below the unavoidable stopping distance: unreachable, said so.
  in.position_max[0] = 0.06;
  EXPECT_EQ(calc.calculate(in, limited), Result::kErrorPositionLimits);
}

// Synchronized joints with position limits just around their start and target: either every
// joint's whole profile (step 2 included) stays inside, or the result says the target is
// unreachable within them.
TEST(TrajectoryCalculator, SynchronizedProfilesRespectPositionLimits) {
  Rng rng(61);
  TrajectoryCalculator calc;
  int working = 0, unreachable = 0, lengthened = 0;
  for (int k = 0; k < 3000; ++k) {
    InputParameter in = test::random_request(rng, 2 + k % 4, k % 2 == 0);
    Trajectory free_traj;
    ASSERT_EQ(calc.calculate(in, free_traj), Result::kWorking);
    in.has_position_limits = true;
    for (int i = 0; i < in.dofs; ++i) {
      const double lo = std::min(in.current_position[i], in.target_position[i]);
      const double hi = std::max(in.current_position[i], in.target_position[i]);
      const double margin = rng.coin() ? 0.0 : rng.uniform(0.0, 0.2) * (hi - lo + 1e-3);
      in.position_min[i] = lo - margin;
      in.position_max[i] = hi + margin;
    }
    Trajectory traj;
    const Result r = calc.calculate(in, traj);
    if (r != Result::kWorking) {
      ASSERT_EQ(r, Result::kErrorPositionLimits) << k << " " << test::describe(in);
      ++unreachable;
      continue;
    }
    ++working;
    lengthened += traj.duration > free_traj.duration * (1 + 1e-9);
    ASSERT_EQ(test::check_trajectory(in, traj, 0.0), "") << k << " " << test::describe(in);
    for (int i = 0; i < in.dofs; ++i) {
      const PositionExtrema e = traj.position_extrema(i);
      const double tol = 1e-9 * (1.0 + in.position_max[i] - in.position_min[i]);
      ASSERT_GE(e.min, in.position_min[i] - tol) << k << " joint " << i;
      ASSERT_LE(e.max, in.position_max[i] + tol) << k << " joint " << i;
    }
  }
  RecordProperty("working", working);
  RecordProperty("unreachable", unreachable);
  RecordProperty("lengthened_by_limits", lengthened);
  // Both outcomes occur on this seed, so the test exercises each.
  EXPECT_GT(working, 300);
  EXPECT_GT(unreachable, 30);
}

TEST(TrajectoryCalculator, PositionExtremaMatchDenseSampling) {
  Rng rng(51);
  TrajectoryCalculator calc;
  for (int k = 0; k < 300; ++k) {
    InputParameter in = test::random_request(rng, 3, true, 0.5);
    Trajectory traj;
    ASSERT_EQ(calc.calculate(in, traj), Result::kWorking);
    for (int i = 0; i < 3; ++i) {
      const PositionExtrema e = traj.position_extrema(i);
      double lo = INFINITY, hi = -INFINITY;
      JointArray p{}, v{}, a{}, j{};
      for (int s = 0; s <= 4000; ++s) {
        traj.at_time(traj.duration * s / 4000.0, p, v, a, j);
        lo = std::min(lo, p[i]);
        hi = std::max(hi, p[i]);
      }
      EXPECT_LE(e.min, lo + 1e-12);
      EXPECT_GE(e.max, hi - 1e-12);
      traj.at_time(e.time_of_max, p, v, a, j);
      EXPECT_NEAR(p[i], e.max, 1e-9 * (1 + std::fabs(e.max)));
      traj.at_time(e.time_of_min, p, v, a, j);
      EXPECT_NEAR(p[i], e.min, 1e-9 * (1 + std::fabs(e.min)));
      // Sampling cannot beat the exact extrema by more than the step's worth.
      EXPECT_NEAR(e.max, hi, 1e-3 * (1 + std::fabs(hi)));
    }
  }
}

}  // namespace
}  // namespace jointd::control::planner
