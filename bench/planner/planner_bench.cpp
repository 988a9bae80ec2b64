// Planner timing: calculation for 1, 3, 6, 7 joints to targets at rest and moving (random
// requests from a fixed seed, cycled), and update() per cycle with and without a new target
// every 100 cycles. Mean, median and p99 come from --benchmark_repetitions aggregates and
// from the per-call distribution reported as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "control/planner/four_ramp_family.hpp"
#include "control/planner/path_stop.hpp"
#include "control/planner/planner.hpp"
#include "control/planner/trajectory_calculator.hpp"

namespace {

using namespace jointd::control::planner;

InputParameter request(std::mt19937_64& rng, int dofs, bool moving) {
  std::uniform_real_distribution<double> u(-1, 1);
  InputParameter in;
  in.dofs = dofs;
  for (int i = 0; i < dofs; ++i) {
    in.max_velocity[i] = 1.0 + 0.5 * u(rng) + 0.5;
    in.max_acceleration[i] = 2.0 + u(rng);
    in.max_jerk[i] = 10.0 + 5 * u(rng);
    in.current_position[i] = u(rng);
    in.current_velocity[i] = 0.5 * u(rng) * in.max_velocity[i];
    in.current_acceleration[i] = 0.5 * u(rng) * in.max_acceleration[i];
    in.target_position[i] = 2 * u(rng);
    if (moving) {
      in.target_velocity[i] = 0.5 * u(rng) * in.max_velocity[i];
      in.target_acceleration[i] = 0.2 * u(rng) * in.max_acceleration[i];
    }
  }
  return in;
}

void BM_Calculate(benchmark::State& state) {
  const int dofs = static_cast<int>(state.range(0));
  const bool moving = state.range(1) != 0;
  std::mt19937_64 rng(1234);
  std::vector<InputParameter> inputs;
  for (int k = 0; k < 1024; ++k) inputs.push_back(request(rng, dofs, moving));
  TrajectoryCalculator calc;
  Trajectory traj;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(calc.calculate(inputs[k++ & 1023], traj));
    const auto t1 = std::chrono::steady_clock::now();
    if (ns.size() < ns.capacity())
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    benchmark::ClobberMemory();
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    double sum = 0;
    for (double x : ns) sum += x;
    state.counters["mean_us"] = sum / ns.size() / 1e3;
    state.counters["p50_us"] = ns[ns.size() / 2] / 1e3;
    state.counters["p99_us"] = ns[ns.size() * 99 / 100] / 1e3;
  }
}
BENCHMARK(BM_Calculate)
    ->ArgsProduct({{1, 3, 6, 7}, {0, 1}})
    ->ArgNames({"dofs", "moving"})
    ->Unit(benchmark::kMicrosecond);

void BM_Update(benchmark::State& state) {
  const bool retarget = state.range(0) != 0;
  std::mt19937_64 rng(99);
  std::vector<InputParameter> targets;
  for (int k = 0; k < 64; ++k) targets.push_back(request(rng, 6, false));
  Planner planner(1e-3);
  InputParameter in = targets[0];
  OutputParameter out;
  std::size_t cycle = 0, t = 0;
  for (auto _ : state) {
    if (retarget && cycle % 100 == 0) {
      const InputParameter& next = targets[++t & 63];
      in.target_position = next.target_position;
    }
    benchmark::DoNotOptimize(planner.update(in, out));
    out.pass_to_input(in);
    ++cycle;
    // Without re-targeting keep the trajectory running (restart when finished).
    if (!retarget && out.time >= out.duration) in.target_position[0] = -in.target_position[0];
  }
}
BENCHMARK(BM_Update)->Arg(0)->Arg(1)->ArgName("new_target_every_100");

// One cycle of a stop on the path (path_stop_step: its look-ahead over kPathStopHorizon, up to
// five policies), 6 joints, stops started at every 7th cycle of random moves, at the cycle
// time given (µs); beside BM_Update, the cycle's planner cost it is added to.
void BM_PathStopStep(benchmark::State& state) {
  const double dt = 1e-6 * static_cast<double>(state.range(0));
  std::mt19937_64 rng(5);
  std::vector<InputParameter> moves;
  for (int k = 0; k < 16; ++k) {
    InputParameter in = request(rng, 6, false);
    in.current_velocity.fill(0.0);
    in.current_acceleration.fill(0.0);
    moves.push_back(in);
  }
  PathStopLimits lim;
  lim.dofs = 6;
  std::size_t m = 0;
  int start = 7;
  Planner planner(dt);
  OutputParameter out;
  InputParameter in = moves[0];
  PathStopState s;
  s.done = true;
  for (auto _ : state) {
    if (s.done) {  // the next stop: a move run for `start` cycles, then stopped
      state.PauseTiming();
      in = moves[++m & 15];
      lim.max_acceleration = in.max_acceleration;
      lim.max_jerk = in.max_jerk;
      planner.reset();
      for (int k = 0; k < start; ++k) {
        planner.update(in, out);
        out.pass_to_input(in);
      }
      start = 7 + (start * 13) % 400;
      s = {};
      state.ResumeTiming();
    }
    const PathStopStep st = path_stop_step(lim, PathAhead<Trajectory>{&planner.trajectory(), out.time}, dt, s);
    benchmark::DoNotOptimize(planner.update(in, out, st.time_step));
  }
}
BENCHMARK(BM_PathStopStep)
    ->Arg(4000)
    ->Arg(1000)
    ->ArgName("cycle_us")
    ->Unit(benchmark::kMicrosecond);

}  // namespace

// Step 2's four-ramp fallback when it finds nothing (a duration below the joint's minimum): its
// bounded worst case, every curve sampled and every valid stretch's ends bisected.
void BM_FourRampWorstCase(benchmark::State& state) {
  using namespace jointd::control::planner;
  const JointLimits lim{1.0, -1.0, 1.0, -1.0, 1.0};
  Profile base;
  base.finalize(0.0, 0.3, 0.2);
  const JointState target{2.0, -0.2, 0.1};
  Profile out[1];
  for (auto _ : state) benchmark::DoNotOptimize(four_ramp_profiles(base, target, lim, 1.0, out, 1));
}
BENCHMARK(BM_FourRampWorstCase);

BENCHMARK_MAIN();
