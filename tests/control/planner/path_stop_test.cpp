#include "control/planner/path_stop.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/planner/planner.hpp"
#include "planner_checks.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::control::planner {
namespace {

using test::Rng;
using test::six_axis;

constexpr double kDt = 0.004;

PathStopLimits limits_of(const InputParameter& in) {
  PathStopLimits l;
  l.dofs = in.dofs;
  l.max_acceleration = in.max_acceleration;
  l.max_jerk = in.max_jerk;
  return l;
}

// Time-optimal jerk-limited stop of one joint from speed v at zero acceleration.
double single_joint_stop_time(double v, double a, double j) {
  v = std::abs(v);
  return v * j >= a * a ? v / a + a / j : 2.0 * std::sqrt(v / j);
}

struct StopRun {
  int cycles = 0;
  double worst_acc = 0, worst_jerk = 0;  // as fractions of the limits
  double worst_path = 0;                 // |setpoint − p(τ)| (must be exactly on the path)
  bool rest = false;
  int over_limits = 0;  // cycles where no s̈ kept every limit
  int held_back = 0;    // cycles that braked less than the greedy most (policy λ < 1)
};

// Runs the planner `before` cycles, then stops on the path, checking every cycle's setpoint.
StopRun run_stop(Planner& planner, InputParameter in, int before) {
  OutputParameter out;
  for (int k = 0; k < before; ++k) {
    planner.update(in, out);
    out.pass_to_input(in);
  }
  const PathStopLimits lim = limits_of(in);
  PathStopState s;
  JointArray v{}, a{}, a_prev = out.new_acceleration;
  StopRun run;
  for (; run.cycles < 20000 && !s.done; ++run.cycles) {
    const PathStopStep st = path_stop_step(
        lim, PathAhead<Trajectory>{&planner.trajectory(), out.time, out.duration - out.time}, kDt,
        s);
    if (!st.within_limits) ++run.over_limits;
    if (st.policy < 1.0) ++run.held_back;
    planner.update(in, out, st.time_step);
    scaled_motion(s, in.dofs, out.new_velocity, out.new_acceleration, v, a);
    JointArray p{}, pv{}, pa{}, pj{};
    planner.trajectory().at_time(out.time, p, pv, pa, pj);
    for (int i = 0; i < in.dofs; ++i) {
      run.worst_path = std::max(run.worst_path, std::abs(p[i] - out.new_position[i]));
      run.worst_acc = std::max(run.worst_acc, std::abs(a[i]) / in.max_acceleration[i]);
      run.worst_jerk = std::max(run.worst_jerk, std::abs(a[i] - a_prev[i]) / kDt / in.max_jerk[i]);
    }
    a_prev = a;
  }
  run.rest = s.done;
  return run;
}

// A straight line at cruise speed: the stop is that of the slowest joint to brake (the
// bottleneck), close to its own time-optimal stop, and the others come along on the line.
TEST(PathStop, CruisingLineStopsInAboutTheBottleneckJointsOptimalTime) {
  InputParameter in = six_axis();
  in.synchronization = Synchronization::kPhase;
  for (int i = 0; i < 6; ++i) in.target_position[i] = 8.0 * (i % 2 ? -1 : 1);
  Planner planner(kDt);
  OutputParameter out;
  constexpr int kCruise = 400;  // 1.6 s: every joint at its synchronized cruise speed
  InputParameter ahead = in;
  for (int k = 0; k < kCruise; ++k) {
    planner.update(ahead, out);
    out.pass_to_input(ahead);
  }
  double t_opt = 0;
  for (int i = 0; i < 6; ++i) {
    ASSERT_NEAR(out.new_acceleration[i], 0.0, 1e-9) << "not cruising yet";
    t_opt = std::max(
        t_opt, single_joint_stop_time(out.new_velocity[i], in.max_acceleration[i], in.max_jerk[i]));
  }
  Planner fresh(kDt);
  const StopRun run = run_stop(fresh, in, kCruise);
  ASSERT_TRUE(run.rest);
  EXPECT_EQ(run.worst_path, 0.0);
  EXPECT_LE(run.worst_acc, 1.0 + 1e-9);
  EXPECT_GE(run.cycles * kDt, t_opt - kDt);
  EXPECT_LE(run.cycles * kDt, 1.15 * t_opt + 2 * kDt) << "optimal " << t_opt;
}

// Random time-synchronized moves stopped at random moments (accelerating, cruising,
// braking): always on the path, to rest, and on the cycle grid every joint's acceleration and
// jerk (the cycle's change of acceleration) within its limits, to rounding. Before the
// look-ahead (each cycle's braking kept only if it stays feasible over the path ahead) the
// jerk reached 2.77× and the acceleration 1.047×: a joint's acceleration bound on s̈ moving
// faster than another's jerk let s̈ follow, and a phase of the path turning mid-stop.
TEST(PathStop, RandomMovesStopOnThePathWithinTheLimits) {
  Rng rng(7);
  double worst_acc = 0, worst_jerk = 0;
  int cycles = 0, held_back = 0;
  for (int trial = 0; trial < 300; ++trial) {
    InputParameter in = six_axis();
    for (int i = 0; i < 6; ++i) {
      in.current_position[i] = rng.uniform(-1, 1);
      in.target_position[i] = rng.uniform(-3, 3);
    }
    Planner planner(kDt);
    Trajectory t;
    ASSERT_FALSE(is_error(planner.calculate(in, t)));
    const int before = static_cast<int>(rng.uniform(0.0, 1.0) * t.duration / kDt);
    const StopRun run = run_stop(planner, in, before);
    ASSERT_TRUE(run.rest) << trial;
    EXPECT_EQ(run.worst_path, 0.0) << trial;
    worst_acc = std::max(worst_acc, run.worst_acc);
    worst_jerk = std::max(worst_jerk, run.worst_jerk);
    EXPECT_EQ(run.over_limits, 0) << trial;
    cycles += run.cycles;
    held_back += run.held_back;
  }
  EXPECT_LE(worst_acc, 1.0 + 1e-6);
  EXPECT_LE(worst_jerk, 1.0 + 1e-6);
  RecordProperty("worst_acceleration_fraction", std::to_string(worst_acc));
  RecordProperty("worst_jerk_fraction", std::to_string(worst_jerk));
  std::printf("worst |q''|/A %.9f, worst |dq''/dt|/J %.9f; %d stop cycles, %d held back\n",
              worst_acc, worst_jerk, cycles, held_back);
}

// A target already reached: nothing to stop.
TEST(PathStop, AtRestIsDoneAtOnce) {
  InputParameter in = six_axis();
  in.target_position = in.current_position;
  Planner planner(kDt);
  Trajectory t;
  ASSERT_FALSE(is_error(planner.calculate(in, t)));
  PathStopState s;
  const PathStopStep st = path_stop_step(limits_of(in), PathAhead<Trajectory>{&t, 0.0}, kDt, s);
  EXPECT_TRUE(s.done);
  EXPECT_EQ(st.time_step, 0.0);
}

TEST(PathStop, StepAllocatesNothing) {
  InputParameter in = six_axis();
  for (int i = 0; i < 6; ++i) in.target_position[i] = 2.0;
  Planner planner(kDt);
  OutputParameter out;
  for (int k = 0; k < 100; ++k) {
    planner.update(in, out);
    out.pass_to_input(in);
  }
  const PathStopLimits lim = limits_of(in);
  PathStopState s;
  jointd::test::AllocationCounter counter;
  while (!s.done) {
    const PathStopStep st =
        path_stop_step(lim, PathAhead<Trajectory>{&planner.trajectory(), out.time}, kDt, s);
    planner.update(in, out, st.time_step);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace jointd::control::planner

namespace jointd::control::planner {
namespace {

// A stop asked for as the trajectory itself is about to rest: the trajectory's own end comes
// sooner than any scaled stop could (2/√k), so its clock runs on unscaled to that end.
TEST(PathStop, ATrajectoryAboutToRestRunsToItsEndUnscaled) {
  InputParameter in;
  in.dofs = 1;
  in.max_velocity[0] = 2;
  in.max_acceleration[0] = 5;
  in.max_jerk[0] = 50;
  in.target_position[0] = 1;
  Planner planner(0.004);
  Trajectory t;
  ASSERT_FALSE(is_error(planner.calculate(in, t)));
  const PathStopLimits l = limits_of(in);
  // 20 ms before its end the joint creeps at J·t²/2 = 0.01 rad/s: k = J/(2|p'|) = 2500, and the
  // shortest scaled stop, √(2/k) = 28 ms, is longer than the trajectory's own.
  PathStopState s;
  EXPECT_DOUBLE_EQ(
      path_stop_step(l, PathAhead<Trajectory>{&t, t.duration - 0.02, 0.02}, 0.004, s).time_step,
      0.004);
  EXPECT_TRUE(s.to_the_end);
  EXPECT_EQ(s.sdot, 1.0);
  PathStopState far;  // far from its end, accelerating (not at its jerk limit): scaled at once
  EXPECT_LT(
      path_stop_step(l, PathAhead<Trajectory>{&t, 0.12, t.duration - 0.12}, 0.004, far).time_step,
      0.004);
  EXPECT_FALSE(far.to_the_end);
}

}  // namespace
}  // namespace jointd::control::planner
