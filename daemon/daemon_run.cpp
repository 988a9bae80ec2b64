#include "daemon/daemon_run.hpp"

#include <poll.h>
#include <systemd/sd-daemon.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "config/diagnostics.hpp"
#include "daemon/controller.hpp"
#include "daemon/dds/bridge.hpp"
#include "daemon/in_process_rig.hpp"
#include "daemon/logging_port.hpp"
#include "daemon/params/parameter_port.hpp"
#include "daemon/recorder.hpp"
#include "daemon/startup.hpp"
#include "drivers/can/bus_uri.hpp"
#include "drivers/trace/trace_recorder.hpp"
#include "drivers/util/doorbell.hpp"
#include "protocol/dds/presence.hpp"
#include "protocol/dds/security.hpp"

namespace jointd::daemon {
namespace {

void say(const std::string& s) {
  std::fprintf(stderr, "jointd: %s\n", s.c_str());
  std::fflush(stderr);
}

// What the real-time thread shares with the rest: plain atomics, written by it only.
struct LoopShared {
  std::atomic<std::uint64_t> cycles{0};
  std::atomic<std::uint8_t> state{0};
  std::atomic<bool> finished{false};
};

}  // namespace

int run_daemon(const DaemonOptions& o, const std::atomic<bool>& stop) {
  const std::string config_name = o.config.value_or("puma560");
  // Everything --check-config checks, by the same function (daemon/startup.hpp).
  Startup startup;
  try {
    StartupOptions so;
    so.config = o.config;
    so.bus_uri = o.bus_uri;
    so.in_process_rig = o.in_process_rig;
    startup = prepare_startup(so);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    say(config_name + ": " + e.what());
    return 2;
  }
  if (!startup.refusals.empty()) {
    for (const std::string& r : startup.refusals) say(r);
    say("configuration refused (jointd --check-config --config " + config_name +
        " prints what follows from the file)");
    return 2;
  }
  const ControllerConfig& config = startup.config;

  // DDS: this controller's name must be nobody else's on the domain, and a secured identity
  // must be accepted, before the drives are touched. The participant that listens for a
  // namesake stays until the bridge's own is up, so the name is never unclaimed.
  const std::string name = o.name.empty() ? config.robot.name : o.name;
  dds::ParticipantOptions participant;
  participant.domain_id = o.dds_domain;
  participant.profile_file = o.dds_profile;
  participant.security_dir = o.security_dir;
  participant.controller = name;
  participant.presence = dds::this_process(name, config.robot.name, !o.security_dir.empty());
  dds::PresenceListener presence;
  dds::ParticipantPtr claim;
  if (o.dds) {
    try {
      claim = dds::create_participant(participant, &presence);
    } catch (const dds::SecurityError& e) {
      say(e.what());
      say("refusing to start without the DDS Security asked for (--security " + o.security_dir +
          ")");
      return 2;
    } catch (const std::exception& e) {
      say("DDS: " + std::string(e.what()));
      return 1;
    }
    dds::ControllerPresence self = *participant.presence;
    self.guid = dds::participant_guid(*claim);
    if (const auto other = dds::namesake(presence, self, dds::kNameClaimWindow)) {
      say("controller name " + name + " is taken on DDS domain " + std::to_string(o.dds_domain) +
          ": jointd " + other->describe() + " has it; start this one with another --name");
      return 2;
    }
  }

  // Buses: the in-process rig's, or the file's (jointsim over UDP, a SocketCAN interface).
  std::unique_ptr<InProcessRig> rig = std::move(startup.rig);
  std::vector<std::unique_ptr<can::Bus>> opened;
  std::vector<can::Bus*> buses;
  if (rig) {
    buses = rig->controller_buses();
    say("in-process rig: " + config.robot.name + " (" + std::to_string(rig->rig().bus_count()) +
        " bus, virtual time locked to the loop)");
    for (const std::string& note : startup.rig_notes) say("in-process rig: " + note);
  } else {
    for (const auto& b : config.canopen.buses) {
      std::string error;
      auto bus = can::open_bus(b.uri, &error);
      if (!bus) {
        say("bus " + b.name + " '" + b.uri + "': " + error);
        return 1;
      }
      buses.push_back(bus.get());
      opened.push_back(std::move(bus));
    }
  }
  // The loop's clock: the rig's time on the in-process rig, else CLOCK_MONOTONIC. Frames, the
  // snapshots and the events are stamped with it.
  const auto clock_now = [&]() { return rig ? rig->now_ns() : monotonic_now_ns(); };
  // What turns its stamps into CLOCK_MONOTONIC (0 on a real bus), now. (The rig's boot runs
  // ahead of real time: the trace takes it at its start, the bridge after the boot.)
  const auto monotonic_minus_loop_clock = [&]() { return monotonic_now_ns() - clock_now(); };
  trace::TraceRecorder recorder;
  std::vector<std::unique_ptr<trace::TracingBus>> traced;
  if (!o.can_trace.empty()) {
    trace::TraceOptions to;
    to.pcap_path = o.can_trace;
    to.time_offset_ns = monotonic_minus_loop_clock();
    to.wall_clock = true;
    std::string error;
    if (!recorder.start(to, &error)) {
      say("--can-trace " + o.can_trace + ": " + error);
      return 2;
    }
    for (can::Bus*& b : buses) {
      traced.push_back(std::make_unique<trace::TracingBus>(*b, recorder));
      b = traced.back().get();
    }
  }

  Controller controller(config, buses);

  // Boot (not real-time): NMT, SDO configuration, operational.
  const std::int64_t origin_ns = clock_now();
  controller.start_boot(origin_ns);
  while (!controller.boot_step(clock_now())) {
    if (stop.load()) return 0;
    if (rig) {
      rig->step(0.001);
    } else {
      pollfd fd{buses[0]->wait_fd(), POLLIN, 0};
      if (fd.fd >= 0) poll(&fd, 1, 1);
    }
  }
  std::fprintf(stderr, "%s", controller.boot_report().c_str());
  if (!controller.boot_ok()) {
    say("boot failed; not starting the loop");
    return 1;
  }
  say("booted " + std::to_string(config.robot.nq) + " drives; " + config.robot.name +
      " inactive, cycle " + std::to_string(config.period * 1e3) + " ms");

  // The per-cycle recorder's ring and the bridge's doorbell: made (and written) before the loop
  // thread's mlockall, rung / pushed by the loop once per cycle (daemon/recorder.hpp).
  auto cycle_recorder = std::make_unique<Recorder>();
  auto bell = std::make_unique<util::Doorbell>();

  // DDS: the bridge is the port's one reader; events also go to the journal.
  ParameterPort params(controller);  // live parameters (jointctl param), checked off the loop
  LoggingPort port(params, stderr, origin_ns);
  CommandJournal journal(stderr);  // every command's outcome, floods folded into counts
  std::unique_ptr<dds::DdsBridge> bridge;
  if (o.dds) {
    try {
      dds::BridgeOptions bo;
      bo.ack_observer = &journal;
      bo.wake = bell.get();
      // The loop rings once per period with its next deadline: the bridge watches for the ring
      // of a snapshot it is to publish instead of sleeping through it (BridgeOptions::watch_loop).
      bo.watch_loop = true;
      bo.recorder = cycle_recorder.get();
      bo.participant = participant;
      bo.monotonic_minus_loop_clock_ns = monotonic_minus_loop_clock();
      bridge = std::make_unique<dds::DdsBridge>(port, bo);
      claim.reset();
      bridge->start();
      say("DDS domain " + std::to_string(o.dds_domain) + ", controller " + name +
          (o.dds_profile.empty() ? " (loopback only" : " (profile " + o.dds_profile) +
          (o.security_dir.empty() ? ", unsecured)"
                                  : ", secured with " + o.security_dir + ")"));
    } catch (const dds::SecurityError& e) {
      say(e.what());
      return 2;
    } catch (const std::exception& e) {
      say("DDS: " + std::string(e.what()));
      return 1;
    }
  }

  // The real-time thread.
  LoopShared shared;
  std::string rt_notes;
  std::atomic<bool> rt_ready{false};
  // Made here (its histogram is 9 kB) and read after the thread has joined.
  auto pacer_owner = std::make_unique<Pacer>(static_cast<std::int64_t>(config.period * 1e9));
  std::thread rt([&] {
    Pacer& pacer = *pacer_owner;
    // mlockall, prefault and the first deadline one period after them (not after the Pacer's
    // construction: the first cycles were 25-37 ms late on every start).
    rt_notes = describe(o.realtime, prepare_loop_thread(o.realtime, pacer));
    rt_ready.store(true);
    const std::int64_t start = monotonic_now_ns();
    int shutdown_cycles = -1;  // counting down once shut down
    std::int64_t leave_by = -1;  // a controlled stop gets this long before the loop ends anyway
    for (;;) {
      const CycleTiming timing = pacer.wait();
      const std::int64_t now = monotonic_now_ns();
      const bool time_up = o.duration >= 0 && now - start >= o.duration * 1e9;
      if (leave_by < 0 && (stop.load(std::memory_order_relaxed) || time_up)) {
        controller.shutdown();  // a motion in progress stops on its path, then disable
        leave_by = now + 10'000'000'000;
      }
      if (leave_by >= 0 && shutdown_cycles < 0 &&
          (controller.state() == protocol::ControllerState::kShutdown || now > leave_by))
        shutdown_cycles = 10;  // let the drives see "disable" before the bus goes quiet
      controller.cycle(clock_now(), timing);
      cycle_recorder->push(controller.status());
      // The bridge publishes while the rig steps; told when the next cycle starts, it wakes with
      // it (BridgeOptions::watch_loop).
      bell->ring(pacer.next_deadline_ns());
      if (rig) rig->step(config.period);
      pacer.done();
      shared.cycles.store(controller.status().loop.cycles, std::memory_order_relaxed);
      shared.state.store(static_cast<std::uint8_t>(controller.state()), std::memory_order_relaxed);
      if (shutdown_cycles >= 0 && --shutdown_cycles < 0) break;
    }
    shared.finished.store(true);
  });
  while (!rt_ready.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  say(rt_notes);

  // systemd: ready now; the watchdog is fed only while the loop makes progress.
  sd_notify(0, "READY=1\nSTATUS=inactive");
  std::uint64_t watchdog_usec = 0;
  const bool watchdog = sd_watchdog_enabled(0, &watchdog_usec) > 0;
  std::uint64_t last_cycles = 0;
  std::uint8_t last_state = 255;
  while (!shared.finished.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(
        watchdog ? std::min<std::uint64_t>(100, watchdog_usec / 4000) : 100));
    const std::uint64_t cycles = shared.cycles.load();
    if (watchdog && cycles != last_cycles) sd_notify(0, "WATCHDOG=1");
    last_cycles = cycles;
    const std::uint8_t state = shared.state.load();
    if (state != last_state) {
      last_state = state;
      const std::string s =
          "STATUS=" + std::string(to_string(static_cast<protocol::ControllerState>(state)));
      sd_notify(0, s.c_str());
    }
  }
  rt.join();
  sd_notify(0, "STOPPING=1");
  if (bridge) {
    bridge->stop();
    journal.flush_all();
    const dds::BridgeCounters c = bridge->counters();
    say("DDS: " + std::to_string(c.commands_received) + " commands received, " +
        std::to_string(c.acks_published) + " answered (" + std::to_string(c.commands_refused) +
        " refused), " + std::to_string(c.in_flight) + " still queued when the loop stopped; " +
        std::to_string(journal.outcomes()) + " outcomes in the journal; recorder: " +
        std::to_string(c.record_samples) + " samples published, " +
        std::to_string(cycle_recorder->dropped()) + " dropped by a full ring, " +
        std::to_string(c.record_batches_failed) + " batches refused by DDS");
  }
  // Events of the last cycles (the bridge has stopped: drain them here).
  protocol::Event e;
  while (port.pop_event(e)) {
  }
  if (!o.can_trace.empty()) {
    recorder.stop();
    say("CAN trace: " + std::to_string(recorder.written()) + " frames written to " + o.can_trace +
        (recorder.dropped() ? " (" + std::to_string(recorder.dropped()) + " dropped)" : ""));
  }
  const protocol::Status& s = controller.status();
  char line[256];
  std::snprintf(
      line, sizeof line,
      "stopped after %llu cycles, %llu overruns; wake-up latency p50 %.0f us, p99 %.0f us, "
      "p99.9 %.0f us, max %lld us; max compute %lld us",
      static_cast<unsigned long long>(s.loop.cycles),
      static_cast<unsigned long long>(s.loop.overruns), pacer_owner->latency_quantile_us(0.5),
      pacer_owner->latency_quantile_us(0.99), pacer_owner->latency_quantile_us(0.999),
      static_cast<long long>(s.loop.max_latency_ns / 1000),
      static_cast<long long>(s.loop.max_exec_ns / 1000));
  say(line);
  return 0;
}

}  // namespace jointd::daemon
