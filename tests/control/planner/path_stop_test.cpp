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
  PathDerivatives at{out.new_velocity, out.new_acceleration, out.new_jerk,
                     out.duration - out.time};
  JointArray v{}, a{}, a_prev = out.new_acceleration;
  StopRun run;
  for (; run.cycles < 20000 && !s.done; ++run.cycles) {
    const PathStopStep st = path_stop_step(lim, at, kDt, s);
    planner.update(in, out, st.time_step);
    at = {out.new_velocity, out.new_acceleration, out.new_jerk, out.duration - out.time};
    scaled_motion(s, in.dofs, at.d1, at.d2, v, a);
    JointArray p{}, pv{}, pa{}, pj{};
    planner.trajectory().at_time(out.time, p, pv, pa, pj);
    for (int i = 0; i < in.dofs; ++i) {
      run.worst_path = std::max(run.worst_path, std::abs(p[i] - out.new_position[i]));
      run.worst_acc = std::max(run.worst_acc, std::abs(a[i]) / in.max_acceleration[i]);
      run.worst_jerk =
          std::max(run.worst_jerk, std::abs(a[i] - a_prev[i]) / kDt / in.max_jerk[i]);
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
    t_opt = std::max(t_opt, single_joint_stop_time(out.new_velocity[i], in.max_acceleration[i],
                                                   in.max_jerk[i]));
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
// braking): always on the path, to rest. On the cycle grid the acceleration stays within 5 %
// of the limit (a phase of the path switching inside a cycle) and the jerk, as the cycle's
// change of acceleration, within 2.8× — known residual: where the path's own jerk is at a
// joint's limit, braking adds to it (s̈ ≤ 0 at ṡ = 1 cannot cancel it), and a joint braking at
// its acceleration limit makes s̈ chatter as the path's phases change. It was 3.5× before a
// trajectory about to rest by itself ran to its end unscaled (time_to_rest).
TEST(PathStop, RandomMovesStopOnThePathWithinTheLimits) {
  Rng rng(7);
  double worst_acc = 0, worst_jerk = 0;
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
  }
  EXPECT_LE(worst_acc, 1.05);
  EXPECT_LE(worst_jerk, 2.8);
  RecordProperty("worst_acceleration_fraction", std::to_string(worst_acc));
  RecordProperty("worst_jerk_fraction", std::to_string(worst_jerk));
  std::printf("worst |q''|/A %.4f, worst |dq''/dt|/J %.4f\n", worst_acc, worst_jerk);
}

// A target already reached: nothing to stop.
TEST(PathStop, AtRestIsDoneAtOnce) {
  PathStopLimits l = limits_of(six_axis());
  PathStopState s;
  const PathStopStep st = path_stop_step(l, PathDerivatives{}, kDt, s);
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
    const PathDerivatives at{out.new_velocity, out.new_acceleration, out.new_jerk};
    planner.update(in, out, path_stop_step(lim, at, kDt, s).time_step);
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
  PathStopLimits l;
  l.dofs = 1;
  l.max_acceleration[0] = 5;
  l.max_jerk[0] = 50;
  PathDerivatives at;
  at.d1[0] = 0.02;  // k = J/|p'| = 2500: the shortest scaled stop takes 2/√k = 0.04 s
  at.time_to_rest = 0.02;
  PathStopState s;
  EXPECT_DOUBLE_EQ(path_stop_step(l, at, 0.004, s).time_step, 0.004);
  EXPECT_TRUE(s.to_the_end);
  EXPECT_EQ(s.sdot, 1.0);
  at.time_to_rest = 0.5;  // far from its end: scaled as before
  PathStopState t;
  EXPECT_LT(path_stop_step(l, at, 0.004, t).time_step, 0.004);
  EXPECT_FALSE(t.to_the_end);
}

}  // namespace
}  // namespace jointd::control::planner
