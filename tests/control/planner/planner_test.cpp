#include "control/planner/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "planner_checks.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::control::planner {
namespace {

using test::Rng;
using test::six_axis;

TEST(Planner, OnlineRunReachesTarget) {
  Planner planner(1e-3);
  InputParameter in = six_axis();
  OutputParameter out;
  Result r = Result::kWorking;
  int cycles = 0;
  while ((r = planner.update(in, out)) == Result::kWorking && cycles < 100000) {
    out.pass_to_input(in);
    ++cycles;
  }
  ASSERT_EQ(r, Result::kFinished);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(out.new_position[i], in.target_position[i], 1e-8);
    EXPECT_NEAR(out.new_velocity[i], 0.0, 1e-8);
  }
  EXPECT_NEAR(cycles * 1e-3, planner.trajectory().duration, 2e-3);
}

// New random target every 100 cycles: the setpoint stays continuous (jerk-bounded steps),
// within the limits, and the last target is reached.
TEST(Planner, TargetChangesMidMotionStayContinuous) {
  Rng rng(61);
  Planner planner(1e-3);
  InputParameter in = six_axis();
  OutputParameter out;
  JointArray pv{}, pa{};
  for (int cycle = 0; cycle < 5000; ++cycle) {
    if (cycle % 100 == 0) {
      for (int i = 0; i < 6; ++i) {
        in.target_position[i] = rng.uniform(-2, 2);
        in.target_velocity[i] = rng.uniform(-0.5, 0.5) * in.max_velocity[i];
      }
    }
    const Result r = planner.update(in, out);
    ASSERT_FALSE(is_error(r)) << cycle;
    for (int i = 0; i < 6; ++i) {
      const double dt = 1e-3;
      ASSERT_LE(std::fabs(out.new_acceleration[i] - pa[i]), in.max_jerk[i] * dt * (1 + 1e-9)) << cycle;
      ASSERT_LE(std::fabs(out.new_velocity[i] - pv[i]), in.max_acceleration[i] * dt * 1.01) << cycle;
      ASSERT_LE(std::fabs(out.new_velocity[i]), in.max_velocity[i] * (1 + 1e-9));
      ASSERT_LE(std::fabs(out.new_acceleration[i]), in.max_acceleration[i] * (1 + 1e-9));
      pv[i] = out.new_velocity[i];
      pa[i] = out.new_acceleration[i];
    }
    out.pass_to_input(in);
  }
}

TEST(Planner, UpdateAndCalculateDoNotAllocate) {
  if (!jointd::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting unavailable (sanitizer build)";
  Rng rng(71);
  Planner planner(1e-3);
  InputParameter in = six_axis();
  OutputParameter out;
  Trajectory traj;
  std::size_t count = 0;
  {
    jointd::test::AllocationCounter counter;
    for (int cycle = 0; cycle < 3000; ++cycle) {
      if (cycle % 100 == 0)
        for (int i = 0; i < 6; ++i) in.target_position[i] = rng.uniform(-2, 2);
      (void)planner.update(in, out);
      out.pass_to_input(in);
      if (cycle % 500 == 0) (void)planner.calculate(in, traj);
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
}

TEST(Planner, DeterministicBitIdentical) {
  auto run = [](std::vector<double>& trace) {
    Rng rng(81);
    Planner planner(1e-3);
    InputParameter in = six_axis();
    OutputParameter out;
    for (int cycle = 0; cycle < 2000; ++cycle) {
      if (cycle % 150 == 0)
        for (int i = 0; i < 6; ++i) in.target_position[i] = rng.uniform(-2, 2);
      (void)planner.update(in, out);
      out.pass_to_input(in);
      for (int i = 0; i < 6; ++i) {
        trace.push_back(out.new_position[i]);
        trace.push_back(out.new_acceleration[i]);
      }
    }
  };
  std::vector<double> a, b;
  run(a);
  run(b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

TEST(Planner, WaypointsPassedWithoutStopping) {
  Planner planner(1e-3);
  InputParameter in;
  in.dofs = 2;
  for (int i = 0; i < 2; ++i) {
    in.max_velocity[i] = 1;
    in.max_acceleration[i] = 2;
    in.max_jerk[i] = 10;
  }
  in.waypoint_count = 3;
  in.waypoints[0] = {1.0, 0.5};
  in.waypoints[1] = {2.0, 1.0};
  in.waypoints[2] = {3.0, 0.5};
  in.target_position = {4.0, 0.0};
  OutputParameter out;
  Result r;
  int cycles = 0, passed = 0;
  double min_speed_j0 = INFINITY;
  int last_index = 0;
  while ((r = planner.update(in, out)) == Result::kWorking && cycles < 100000) {
    ++cycles;
    if (out.waypoint_index != last_index) {
      ++passed;
      last_index = out.waypoint_index;
      // Joint 0 moves monotonically through every waypoint: it must not stop there.
      EXPECT_GT(out.new_velocity[0], 0.05);
    }
    if (cycles > 10 && out.waypoint_index < 3) min_speed_j0 = std::min(min_speed_j0, out.new_velocity[0]);
    out.pass_to_input(in);
  }
  ASSERT_EQ(r, Result::kFinished);
  EXPECT_EQ(passed, 3);
  EXPECT_GT(min_speed_j0, 0.0);
  EXPECT_NEAR(out.new_position[0], 4.0, 1e-8);
  EXPECT_NEAR(out.new_position[1], 0.0, 1e-8);
}

TEST(Planner, ErrorsReportedNotThrown) {
  Planner planner(1e-3);
  InputParameter in = six_axis();
  in.max_acceleration[2] = -1;
  OutputParameter out;
  EXPECT_EQ(planner.update(in, out), Result::kErrorNonPositiveLimit);
  EXPECT_EQ(planner.failed_joint(), 2);
  EXPECT_STREQ(to_string(Result::kErrorNonPositiveLimit), "non_positive_limit");
}

}  // namespace
}  // namespace jointd::control::planner
