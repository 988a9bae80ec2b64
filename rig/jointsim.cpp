// jointsim: the hardware-in-loop rig as a program. Serves the drives of a config's canopen:
// section as simulated CiA 402 servo amplifiers on a bus (interfaces.md: --config, --bus,
// --fault, --realtime).
//
// Time: with --realtime the rig is paced by the wall clock (clock_nanosleep on absolute
// deadlines, 1 ms cycles). Without it the rig runs in virtual time locked to the master: every
// SYNC received advances it by one --cycle; while no SYNC comes (boot, configuration, a dead
// master, silence over 250 ms) it follows the wall clock, so SDO, NMT, heartbeats and the
// heartbeat consumer work in both modes; between SYNCs that come closer than that it waits.
#include <poll.h>
#include <signal.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "config/diagnostics.hpp"
#include "drivers/can/bus_uri.hpp"
#include "drivers/canopen/cob_id.hpp"
#include "drivers/cia402/power_state.hpp"
#include "drivers/util/clock.hpp"
#include "drivers/util/pacer.hpp"
#include "drivers/util/realtime_thread.hpp"
#include "rig/sim/configured_rig.hpp"

namespace {

using namespace jointd;

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}

// Holds the frames read from the real bus so the main loop can see SYNCs before the rig
// consumes them.
class QueueBus final : public can::Bus {
 public:
  explicit QueueBus(can::Bus& bus) : bus_(bus) {}
  // Reads everything waiting; returns the number of SYNCs among the new frames.
  int pull(std::int64_t now_ns) {
    int syncs = 0;
    can::CanFrame f;
    while (queue_.size() < 4096 && bus_.receive(f, now_ns) == can::BusResult::kOk) {
      if (is_sync(f)) ++syncs;
      queue_.push_back(f);
    }
    return syncs;
  }
  can::BusResult send(const can::CanFrame& f) override { return bus_.send(f); }
  can::BusResult flush() override { return bus_.flush(); }
  can::BusResult receive(can::CanFrame& out, std::int64_t) override {
    if (queue_.empty() || syncs_allowed_ == 0) return can::BusResult::kWouldBlock;
    out = queue_.front();
    queue_.pop_front();
    if (syncs_allowed_ > 0 && is_sync(out)) --syncs_allowed_;
    return can::BusResult::kOk;
  }
  // Lock-step: let the rig see frames up to and including the next n SYNCs, then nothing until
  // allowed again, so each rig cycle answers its own SYNC with the state after the previous
  // cycle — also when several SYNCs queued up while jointsim was not scheduled. −1: no gate.
  void allow_syncs(int n) { syncs_allowed_ = n; }
  static bool is_sync(const can::CanFrame& f) {
    return !f.error() && !f.extended() && f.id == canopen::kSyncCobId;
  }
  bool set_filters(std::span<const can::CanFilter> f) override { return bus_.set_filters(f); }
  can::BusState state() const override { return bus_.state(); }
  const can::BusCounters& counters() const override { return bus_.counters(); }
  std::string_view name() const override { return bus_.name(); }
  bool fd_enabled() const override { return bus_.fd_enabled(); }
  int wait_fd() const override { return bus_.wait_fd(); }

 private:
  can::Bus& bus_;
  std::deque<can::CanFrame> queue_;
  int syncs_allowed_ = -1;
};

void usage(std::ostream& out) {
  out << "usage: jointsim --config FILE [--bus URI] [--fault SPEC]... [--realtime]\n"
         "                [--cycle S] [--duration S] [--rt-priority N] [--drive-states] [--quiet]\n"
         "  --config FILE  robot YAML with a canopen: section (and optional drives: plants:)\n"
         "  --bus URI      serve on this bus (single-bus configs); default: the other end of\n"
         "                 the config's (udp ports swapped: the file names jointd's end):\n"
         "                 udp://127.0.0.1:PORT?local=PORT, loopback://NAME, socketcan://can0\n"
         "  --fault SPEC   inject a fault, e.g. drive_fault:node=2:t=1.5:code=0x2310,\n"
         "                 silent:node=3:t=2, frame_loss:p=0.01, frame_delay:ms=3,\n"
         "                 bus_off:t=1:for=0.5, encoder_jump:node=1:t=1:counts=1000,\n"
         "                 locked_rotor:node=2:t=1, valve_saturation:node=4:t=1 (repeatable)\n"
         "                 ranges: t, for [0, 86400] s; p [0, 1]; ms (0, 1000]; node [1, 127];\n"
         "                 code [0x0001, 0xFFFF]; counts ±2147483647, not 0\n"
         "  --realtime     pace by the wall clock (default: virtual time locked to SYNC)\n"
         "  --cycle S      virtual time per SYNC (default: 1/canopen.cycle_rate)\n"
         "  --rt-priority N  run the rig SCHED_FIFO at N with memory locked (like the drives'\n"
         "                 firmware: a descheduled rig looks like drives whose TPDOs stopped)\n"
         "  --duration S   stop after S seconds of rig time\n"
         "  --drive-states journal each drive's CiA 402 state changes, the loss of its master's\n"
         "                 heartbeat (with when it was last heard) and its motor starting to move\n"
         "                 and coming to rest, in rig time\n";
}

struct Args {
  std::string config, bus;
  std::vector<std::string> faults;
  bool realtime = false, quiet = false, drive_states = false;
  int rt_priority = 0;
  double cycle = 0, duration = -1;
};

// A positive number of seconds (--cycle, --duration); `fallback` when absent.
double seconds_option(cli::Args& args, std::string_view flag, double fallback) {
  const std::optional<std::string> text = args.option(flag);
  if (!text) return fallback;
  char* end = nullptr;
  const double v = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !(v > 0) || v > 1e9)
    throw cli::UsageError(std::string(flag) + " wants a positive number of seconds, got '" +
                          *text + "'");
  return v;
}

// The command line (interfaces.md), read with the parser jointd and jointctl use.
Args parse_args(int argc, char** argv) {
  cli::Args args(argc - 1, argv + 1);
  Args a;
  const std::optional<std::string> config = args.option("--config");
  a.bus = args.option("--bus").value_or("");
  a.faults = args.repeated_option("--fault");
  a.realtime = args.flag("--realtime");
  a.quiet = args.flag("--quiet");
  a.drive_states = args.flag("--drive-states");
  if (const std::optional<std::string> p = args.option("--rt-priority")) {
    char* end = nullptr;
    const long v = std::strtol(p->c_str(), &end, 10);
    if (end == p->c_str() || *end != '\0' || v < 0 || v > 99)
      throw cli::UsageError("--rt-priority wants an integer 0..99, got '" + *p + "'");
    a.rt_priority = static_cast<int>(v);
  }
  a.cycle = seconds_option(args, "--cycle", 0);
  a.duration = seconds_option(args, "--duration", -1);
  args.finish();
  if (!config) throw cli::UsageError("--config FILE is required");
  a.config = *config;
  return a;
}

// Runs a configuration step; on an error prints it (config errors carry file:line themselves)
// and returns false.
template <typename F>
bool say_config_errors(const std::string& config, F&& step) {
  try {
    step();
    return true;
  } catch (const config::ConfigError& e) {
    std::cerr << "jointsim: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "jointsim: " << config << ": " << e.what() << "\n";
  }
  return false;
}

// What --drive-states last said about a node.
struct NodeSeen {
  cia402::PowerState power = cia402::PowerState::kNotReadyToSwitchOn;
  bool master_lost = false;
  bool moving = false;
};

struct ServedBus {
  std::unique_ptr<can::Bus> bus;
  std::unique_ptr<QueueBus> queue;
  rig::Rig* rig = nullptr;  // owned by the ConfiguredRig
  std::size_t logged = 0;
  std::vector<NodeSeen> seen;
};

// --drive-states: one line per change, in rig time. Moving / at rest with hysteresis on the
// motor's speed (moving above 2 rad/s, at rest below 0.2 rad/s: a holding loop's jitter is
// neither).
void print_drive_states(ServedBus& s) {
  s.seen.resize(s.rig->size());
  const double t = s.rig->now();
  for (std::size_t i = 0; i < s.rig->size(); ++i) {
    const rig::DriveNode& n = s.rig->node(i);
    NodeSeen& seen = s.seen[i];
    const unsigned id = n.node();
    if (n.power() != seen.power) {
      std::fprintf(stderr, "jointsim: t=%.6f node %u %s -> %s\n", t, id,
                   std::string(cia402::to_string(seen.power)).c_str(),
                   std::string(cia402::to_string(n.power())).c_str());
      seen.power = n.power();
    }
    if (n.master_lost() != seen.master_lost) {
      if (n.master_lost())
        std::fprintf(stderr, "jointsim: t=%.6f node %u master lost, last heard t=%.6f (timeout %.3f s)\n",
                     t, id, static_cast<double>(n.master_last_heard_ns()) * 1e-9,
                     n.master_timeout_s());
      else
        std::fprintf(stderr, "jointsim: t=%.6f node %u master heard again\n", t, id);
      seen.master_lost = n.master_lost();
    }
    const double v = std::abs(n.measured().velocity);
    if (!seen.moving && v > 2.0) {
      seen.moving = true;
      std::fprintf(stderr, "jointsim: t=%.6f node %u moving\n", t, id);
    } else if (seen.moving && v < 0.2) {
      seen.moving = false;
      std::fprintf(stderr, "jointsim: t=%.6f node %u at rest\n", t, id);
    }
  }
}

void print_new_faults(ServedBus& s, bool quiet) {
  const auto& log = s.rig->fault_log();
  for (; s.logged < log.size(); ++s.logged)
    if (!quiet)
      std::fprintf(stderr, "jointsim: fault %s\n", s.rig->describe(log[s.logged]).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (cli::Args(argc - 1, argv + 1).wants_help()) {
    usage(std::cout);
    return 0;
  }
  Args args;
  try {
    args = parse_args(argc, argv);
  } catch (const cli::UsageError& e) {
    std::cerr << "jointsim: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }
  std::string error;
  std::vector<rig::FaultSpec> faults;
  for (const std::string& text : args.faults) {
    auto f = rig::parse_fault(text, &error);
    if (!f) {
      std::cerr << "jointsim: " << error << "\n";
      return 2;
    }
    faults.push_back(*f);
  }
  // Read the file once; open its buses (the rig serves on them), then build the rig it describes.
  std::optional<rig::RigConfig> cfg;
  if (!say_config_errors(args.config, [&] { cfg = rig::load_rig(args.config); })) return 2;
  const std::size_t bus_count = cfg->canopen.buses.size();
  if (bus_count == 0) {
    std::cerr << "jointsim: " << args.config << ": canopen: has no buses\n";
    return 2;
  }
  if (!args.bus.empty() && bus_count != 1) {
    std::cerr << "jointsim: --bus overrides the bus of a single-bus config; " << args.config
              << " has " << bus_count << " buses\n";
    return 2;
  }
  std::vector<ServedBus> served;
  std::vector<can::Bus*> rig_buses;
  for (std::size_t b = 0; b < bus_count; ++b) {
    // The file names the controller's end of each bus; jointsim serves the other end.
    std::string uri = args.bus;
    if (uri.empty()) {
      const auto parsed = can::parse_bus_uri(cfg->canopen.buses[b].uri, &error);
      if (!parsed) {
        std::cerr << "jointsim: " << args.config << ": bus '" << cfg->canopen.buses[b].uri
                  << "': " << error << "\n";
        return 2;
      }
      uri = can::mirrored_uri(*parsed);
    }
    ServedBus s;
    s.bus = can::open_bus(uri, &error);
    if (!s.bus) {
      std::cerr << "jointsim: bus '" << uri << "': " << error << "\n";
      return 2;
    }
    s.queue = std::make_unique<QueueBus>(*s.bus);
    rig_buses.push_back(s.queue.get());
    served.push_back(std::move(s));
  }
  std::unique_ptr<rig::ConfiguredRig> configured;
  if (!say_config_errors(args.config, [&] {
        configured = std::make_unique<rig::ConfiguredRig>(std::move(*cfg), rig_buses, faults);
      }))
    return 2;
  for (std::size_t b = 0; b < served.size(); ++b) served[b].rig = &configured->rig(b);
  const double cycle = args.cycle > 0 ? args.cycle : configured->cycle();

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  for (std::size_t b = 0; b < served.size(); ++b) {
    std::string ids;
    for (std::size_t i = 0; i < served[b].rig->size(); ++i) {
      if (!ids.empty()) ids.append(",");
      ids.append(std::to_string(served[b].rig->node(i).node()));
    }
    std::fprintf(stderr, "jointsim: serving nodes %s on %s (%s)\n", ids.c_str(),
                 std::string(served[b].bus->name()).c_str(),
                 args.realtime ? "realtime" : "virtual time locked to SYNC");
  }
  if (args.rt_priority > 0) {
    const util::RealtimeSetup rt = util::make_thread_realtime({args.rt_priority, -1, true});
    std::fprintf(stderr, "jointsim: %s\n",
                 rt.notes.empty() ? ("SCHED_FIFO " + std::to_string(args.rt_priority)).c_str()
                                  : ("running without: " + rt.notes).c_str());
  }
  std::fprintf(stderr, "jointsim: ready\n");
  std::fflush(stderr);

  const std::int64_t period_ns = 1'000'000;  // realtime cycle; wall-clock fallback granularity
  const std::int64_t start_ns = util::monotonic_now_ns();
  std::int64_t last_step_wall = start_ns, last_sync_wall = start_ns - 1'000'000'000;
  // While SYNCs come (at most this far apart) time is theirs alone: a late master pauses the
  // plant instead of letting the drives hold a stale setpoint. Longer silence (boot, a dead
  // master): the wall clock drives the rig, so heartbeats and timeouts run.
  constexpr std::int64_t kSyncLockNs = 250'000'000;
  std::uint64_t cycles = 0;
  // --realtime: the rig's time keeps to the wall's (a late cycle runs at once).
  util::Pacer pacer(period_ns, util::WhenBehind::kCatchUp);
  auto rig_time = [&] { return served[0].rig->now(); };
  // Virtual time, several buses: a cycle is stepped once every bus has brought its SYNC (the
  // master sends them together), all buses' rigs together, substeps interleaved
  // (ConfiguredRig::step); a bus whose SYNC has not come kBusWaitNs after another's is left
  // behind for that cycle (counted: `late`).
  constexpr std::int64_t kBusWaitNs = 20'000'000;
  std::vector<int> pending(served.size(), 0);
  std::int64_t first_pending_wall = -1;
  std::uint64_t late = 0;
  const auto after_step = [&] {
    for (ServedBus& s : served) {
      print_new_faults(s, args.quiet);
      if (args.drive_states) print_drive_states(s);
    }
  };
  while (!g_stop.load() && (args.duration < 0 || rig_time() < args.duration)) {
    if (args.realtime) {
      for (ServedBus& s : served) s.queue->pull(s.rig->now_ns());
      configured->step(static_cast<double>(period_ns) * 1e-9);
      after_step();
      ++cycles;
      (void)pacer.wait();
      continue;
    }
    // Virtual time: wait for frames (1 ms at most), one cycle per SYNC.
    std::vector<pollfd> fds;
    for (ServedBus& s : served)
      if (s.bus->wait_fd() >= 0) fds.push_back({s.bus->wait_fd(), POLLIN, 0});
    if (!fds.empty())
      poll(fds.data(), fds.size(), 1);
    else {
      timespec d{0, 1'000'000};
      nanosleep(&d, nullptr);
    }
    const std::int64_t wall = util::monotonic_now_ns();
    bool any = false, all = true;
    for (std::size_t b = 0; b < served.size(); ++b) {
      pending[b] += served[b].queue->pull(served[b].rig->now_ns());
      any = any || pending[b] > 0;
      all = all && pending[b] > 0;
    }
    if (any) {
      if (first_pending_wall < 0) first_pending_wall = wall;
      if (!all && wall - first_pending_wall < kBusWaitNs) continue;  // the other bus' SYNC
      if (!all) ++late;
      last_sync_wall = wall;
      int k = 0;  // whole cycles every bus has (at least one: the late case)
      for (int p : pending)
        if (p > 0) k = k == 0 ? p : std::min(k, p);
      if (!all) k = 1;
      for (int c = 0; c < k; ++c) {
        // Each rig cycle answers its own SYNC with the state after the previous cycle.
        for (std::size_t b = 0; b < served.size(); ++b)
          served[b].queue->allow_syncs(pending[b] > 0 ? 1 : -1);
        configured->step(cycle);
        for (int& p : pending) p = std::max(0, p - 1);
        after_step();
        ++cycles;
      }
      // SYNCs still queued wait for their cycle; frames of a bus without one flow.
      for (std::size_t b = 0; b < served.size(); ++b)
        served[b].queue->allow_syncs(pending[b] > 0 ? 0 : -1);
      first_pending_wall = -1;
      for (int p : pending)
        if (p > 0) first_pending_wall = wall;
    } else if (wall - last_sync_wall < kSyncLockNs) {
      continue;  // cyclic operation: the rig waits for the next SYNC, however late it is
    } else if (wall - last_step_wall >= period_ns) {
      configured->step(static_cast<double>(wall - last_step_wall) *
                       1e-9);  // no master cycle: wall clock
      after_step();
    } else {
      configured->step(configured->config().step_s);  // answer SDO/NMT promptly
      continue;
    }
    if (wall - last_step_wall >= period_ns) last_step_wall = wall;
  }
  for (ServedBus& s : served) print_new_faults(s, args.quiet);
  // The arm's true joint angles where it stopped (the plant's, not an encoder's): what a move
  // really reached (the process tests read this line).
  if (const rig::ArmAxes* arm = configured->arm()) {
    std::string q;
    for (Eigen::Index j = 0; j < arm->state().q.size(); ++j) {
      char v[32];
      std::snprintf(v, sizeof v, "%s%.9g", j ? "," : "", arm->state().q[j]);
      q += v;
    }
    std::fprintf(stderr, "jointsim: true joint positions %s\n", q.c_str());
  }
  std::fprintf(stderr,
               "jointsim: stopped at t=%.3f s after %llu cycles (%llu overruns, %llu late: "
               "stepped without every bus' SYNC)\n",
               rig_time(), static_cast<unsigned long long>(cycles),
               static_cast<unsigned long long>(pacer.overruns()), static_cast<unsigned long long>(late));
  return 0;
}
