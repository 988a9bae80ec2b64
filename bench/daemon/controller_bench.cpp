// The controller's cycle (CAN rx → joints → supervisor → planner → motors → CAN tx → status),
// timed alone — the in-process rig that answers on the bus is stepped outside the timing. Per
// robot and situation: holding still, following a long move, a new target every 100 cycles
// (re-planning, including the probe that checks a request), and a quick stop + reset + enable
// sequence. Reports mean (the benchmark's time), p50, p99 and max per cycle as counters.
// The *_recorder_on / *_recorder_off pairs time what jointd's loop does per cycle with and
// without the per-cycle recorder: cycle() alone, or cycle() + Recorder::push + the bridge's
// doorbell, with a consumer thread draining the ring and sleeping on the doorbell as the DDS
// bridge does (so the doorbell's wake-up system call is paid as in jointd).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <string>
#include <vector>

#include "daemon/controller.hpp"
#include "daemon/in_process_rig.hpp"
#include "daemon/recorder.hpp"
#include "kinematics/forward_kinematics.hpp"
#include "drivers/util/doorbell.hpp"

namespace {

using namespace jointd;
using namespace jointd::daemon;
using namespace jointd::protocol;

enum class Situation { kHold, kMoving, kNewTargetEvery100, kQuickStopCycle, kCartesianLines };

std::string robot_file(const std::string& name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

struct Arm {
  explicit Arm(const std::string& name)
      : rig(robot_file(name)),
        controller(load_controller_config(robot_file(name)), rig.controller_buses()) {
    controller.start_boot(rig.now_ns());
    while (!controller.boot_step(rig.now_ns())) rig.step(0.001);
  }
  void cycle() {
    controller.cycle(rig.now_ns());
    rig.step(controller.period());
    Event e;
    while (controller.pop_event(e)) {
    }
    CommandAck a;
    while (controller.pop_ack(a)) {
    }
  }
  void send(CommandKind k, double offset = 0.0) {
    Command c;
    c.id = ++id;
    c.kind = k;
    c.dofs = controller.config().robot.nq;
    c.speed_scale = speed_scale;
    for (int j = 0; j < c.dofs; ++j) {
      const auto& l = controller.config().robot.joints[static_cast<std::size_t>(j)].limits;
      // Alternating signs keep YG-1's parallelogram angle θ2 + θ3 near zero (coupled limit).
      const double q = j % 2 == 0 ? offset : -offset;
      c.positions[static_cast<std::size_t>(j)] =
          std::clamp(q, l.position_min + 0.01, l.position_max - 0.01);
    }
    (void)controller.submit(c);  // refusals are counted by the loop's acks (see moves_accepted)
  }
  // A straight line of the tool (docs/cartesian.md) to p, orientation kept.
  void send_line(const Eigen::Vector3d& p) {
    Command c;
    c.id = ++id;
    c.kind = CommandKind::kMoveLinear;
    c.cartesian.xyz = {p.x(), p.y(), p.z()};
    (void)controller.submit(c);
  }
  InProcessRig rig;
  Controller controller;
  std::uint64_t id = 0;
  // The valves' flow at full spool is below hydraulic2's velocity limits: their moves run at 0.6.
  double speed_scale = 1.0;
};

// The bridge's side of the recorder: drain, sleep on the doorbell.
struct Consumer {
  Recorder recorder;
  util::Doorbell bell;
  std::atomic<bool> stop{false};
  std::uint64_t taken = 0;
  std::thread thread{[this] {
    RecordSample r;
    while (!stop.load()) {
      const std::uint32_t t = bell.ticket();
      while (recorder.pop(r)) ++taken;
      bell.wait(t, std::chrono::milliseconds(100));
    }
  }};
  ~Consumer() {
    stop = true;
    bell.ring();
    thread.join();
  }
};

void BM_ControllerCycle(benchmark::State& state, const std::string& robot, Situation s,
                        bool record = false) {
  auto consumer = record ? std::make_unique<Consumer>() : nullptr;
  Arm arm(robot);
  if (robot == "hydraulic2" || robot == "mixed3") arm.speed_scale = 0.6;
  arm.send(CommandKind::kEnable);
  for (int k = 0; k < 100; ++k) arm.cycle();
  // Cartesian lines: from a pose away from the wrist singularity of q = 0, 0.27 m back and forth.
  Eigen::Vector3d line_a = Eigen::Vector3d::Zero(), line_b = Eigen::Vector3d::Zero();
  if (s == Situation::kCartesianLines) {
    Command c;
    c.id = ++arm.id;
    c.kind = CommandKind::kMoveJoints;
    c.dofs = 6;
    c.positions = {0.2, -0.5, 0.6, 0.1, 0.7, 0.2};
    (void)arm.controller.submit(c);
    for (int k = 0; k < 3000; ++k) arm.cycle();
    kin::Data d(arm.controller.config().robot);
    VectorJ q(6);
    q << 0.2, -0.5, 0.6, 0.1, 0.7, 0.2;
    line_a = kin::tool_pose(arm.controller.config().robot, d, q).p;
    line_b = line_a + Eigen::Vector3d(0.15, 0.2, -0.1);
  }
  bool to_b = true;
  std::vector<double> samples;
  samples.reserve(1 << 20);
  std::uint64_t k = 0, accepted = 0, next_move = 0;
  double target = 0.4;
  for (auto _ : state) {
    // What this cycle will see (commands are queued before it; the rig answered the last one).
    switch (s) {
      case Situation::kHold: break;
      case Situation::kMoving:
        // Back and forth: a new far target whenever the last one was reached.
        if (arm.controller.status().motion == MotionState::kIdle && k >= next_move) {
          arm.send(CommandKind::kMoveJoints, target);
          target = -target;
          next_move = k + 2;  // the status shows the move from the next cycle on
        }
        break;
      case Situation::kNewTargetEvery100:
        if (k % 100 == 0) arm.send(CommandKind::kMoveJoints, (k / 100) % 2 == 0 ? 0.3 : -0.3);
        break;
      case Situation::kCartesianLines:
        if (arm.controller.status().motion == MotionState::kIdle && k >= next_move) {
          arm.send_line(to_b ? line_b : line_a);
          to_b = !to_b;
          next_move = k + 2;
        }
        break;
      case Situation::kQuickStopCycle: {
        const std::uint64_t phase = k % 200;
        if (phase == 0) arm.send(CommandKind::kQuickStop);
        if (phase == 50) arm.send(CommandKind::kResetFault);
        if (phase == 150) arm.send(CommandKind::kEnable);
        break;
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    arm.controller.cycle(arm.rig.now_ns());
    if (consumer) {
      consumer->recorder.push(arm.controller.status());
      consumer->bell.ring();
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(t1 - t0).count();
    state.SetIterationTime(dt);
    samples.push_back(dt);
    arm.rig.step(arm.controller.period());
    Event e;
    while (arm.controller.pop_event(e)) {
    }
    CommandAck a;
    while (arm.controller.pop_ack(a)) accepted += a.accepted() ? 1 : 0;
    ++k;
  }
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double p) {
    return samples[std::min(samples.size() - 1, static_cast<std::size_t>(p * samples.size()))];
  };
  state.counters["p50_us"] = at(0.5) * 1e6;
  state.counters["p99_us"] = at(0.99) * 1e6;
  state.counters["max_us"] = samples.back() * 1e6;
  state.counters["period_us"] = arm.controller.period() * 1e6;
  state.counters["commands_accepted"] = static_cast<double>(accepted);
  if (consumer) state.counters["recorder_dropped"] = static_cast<double>(consumer->recorder.dropped());
}

BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_hold, std::string("puma560"), Situation::kHold)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_moving, std::string("puma560"), Situation::kMoving)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
// Beside puma560_moving: the same cycle following straight lines of the tool (path point, IK,
// Jacobian and its bias per cycle; each line planned by the command port in submit(), the cycle
// that takes it copying the plan), at 250 Hz and on the 1 kHz arm.
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_cartesian_lines, std::string("puma560"),
                  Situation::kCartesianLines)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_1khz_cartesian_lines, std::string("puma560_1khz"),
                  Situation::kCartesianLines)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_new_target_every_100, std::string("puma560"),
                  Situation::kNewTargetEvery100)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_quick_stop_reset_enable, std::string("puma560"),
                  Situation::kQuickStopCycle)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_moving_recorder_off, std::string("puma560"),
                  Situation::kMoving, false)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_moving_recorder_on, std::string("puma560"),
                  Situation::kMoving, true)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_1khz_moving_recorder_off,
                  std::string("puma560_1khz"), Situation::kMoving, false)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, puma560_1khz_moving_recorder_on,
                  std::string("puma560_1khz"), Situation::kMoving, true)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, yg1_moving, std::string("yg1"), Situation::kMoving)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
// Hydraulic axes (CiA 408 valves, jointd's PID to the spool) beside the electric ones.
BENCHMARK_CAPTURE(BM_ControllerCycle, hydraulic2_moving, std::string("hydraulic2"),
                  Situation::kMoving)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, mixed3_moving, std::string("mixed3"), Situation::kMoving)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ControllerCycle, yg1_new_target_every_100, std::string("yg1"),
                  Situation::kNewTargetEvery100)
    ->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
