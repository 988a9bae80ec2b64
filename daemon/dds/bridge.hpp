// The DDS edge of a running controller: one non-real-time thread that turns ControllerPort's
// snapshots, events and acks into DDS samples and DDS commands into ControllerPort::submit calls.
//   rt/joint_states     sensor_msgs JointState (best effort), names from info()
//   jointd/status       full snapshot (best effort), at most max_status_rate_hz
//   jointd/events       reliable, transient local, keep last 100 (late joiners get them)
//   jointd/info         ControllerInfo, reliable, transient local, written once at start()
//   jointd/params       the live parameters (ControllerPort::parameters): reliable, transient
//                       local, keep last 1; at start and after each change the loop took
//   jointd/command      in: reliable, keep last 10; decoded, checked, submitted (set_param:
//                       handed to ControllerPort::set_parameter)
//   jointd/command_ack  out: reliable, transient local (last 32); refusals at once, the loop's
//                       acks as pop_ack yields them
//   jointd/record       out: reliable, keep all: the recorder's per-cycle samples in batches
//                       (when BridgeOptions::recorder is set and a client listens)
// ControllerPort calls are made one thread at a time (the port's contract), by one of two
// non-real-time threads under one mutex (the turn mutex, nothing else takes it): the bridge
// thread, and Fast DDS's receive thread when a command arrives — that one takes and submits the
// command itself (and publishes the acks already there) rather than waking the bridge thread, so
// a command's ack costs one thread wake-up less; if the bridge thread is in its turn, the
// listener rings it instead and it takes the command. The bridge thread sleeps on a Doorbell:
// the loop rings it after every cycle (BridgeOptions::wake); without a loop doorbell it looks
// every poll_period. When the loop says when its next cycle is due (BridgeOptions::
// watch_loop) it watches for that ring without sleeping in a short window (Doorbell::watch).
// Every command the bridge takes gets exactly one ack, and an AckObserver (jointd's journal) is
// told each one.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "daemon/recorder.hpp"
#include "drivers/util/doorbell.hpp"
#include "protocol/controller_port.hpp"
#include "protocol/dds/participant.hpp"

namespace jointd::dds {

// Told every command's outcome as its ack is published — refusals by the bridge's own checks,
// by submit(), and the loop's acks alike — in a bridge turn (the bridge thread's or the command
// listener's: one at a time, never concurrently). on_turn() once per turn and after the last
// one, so an observer that holds lines back can write them when due.
class AckObserver {
 public:
  virtual ~AckObserver() = default;
  virtual void on_ack(const protocol::CommandAck& ack, const std::string& reason) = 0;
  virtual void on_turn() {}
};

struct BridgeOptions {
  ParticipantOptions participant;
  // Every new snapshot is published, but not more often than this (0: no cap). A snapshot that
  // comes too early is held and published when due, so the newest state always goes out.
  double max_status_rate_hz = 250;
  bool publish_joint_states = true;  // rt/joint_states
  // Rung by the loop after each cycle's snapshot, events and acks are in the port: the bridge
  // then sleeps until news (no timer). Must outlive the bridge. Null: it polls (poll_period).
  util::Doorbell* wake = nullptr;
  // Longest sleep between two looks at the port when there is no `wake` (commands are taken at
  // once either way).
  std::chrono::microseconds poll_period{1000};
  // The loop rings `wake` once per cycle with its next deadline (Doorbell::ring(next_due_ns);
  // jointd does). The bridge then sleeps until the loop's next deadline — the same timer expiry
  // as the loop's — and watches for its ring without sleeping (Doorbell::watch) for at most
  // watch_window, only when that snapshot is due for publication: the snapshot goes out without
  // the kernel waking a sleeping thread (≈ 30-50 µs on this VM). The cost: the loop's wake-up to
  // ring time (≤ watch_window) of one CPU per published snapshot, counted in
  // BridgeCounters::watch_ns (docs/dds.md, "The bridge"). false: the thread sleeps until rung.
  bool watch_loop = false;
  std::chrono::nanoseconds watch_window{std::chrono::microseconds(200)};
  // The loop's per-cycle samples, drained onto jointd/record (null: no recorder topic data).
  // Must outlive the bridge.
  daemon::Recorder* recorder = nullptr;
  // A batch goes out when full (32 samples) or when its first sample has waited this long.
  std::chrono::milliseconds record_flush{20};
  // Commands submitted to the port whose ack the loop has not given yet, at most; more are
  // refused by the bridge as busy. Keep it within the loop's ack ring (Controller: 64) so the
  // loop never has to drop an ack, and within its command ring (32).
  int max_commands_in_flight = 32;
  AckObserver* ack_observer = nullptr;  // must outlive the bridge
  // CLOCK_MONOTONIC minus the clock the snapshots are stamped with: 0 on a real bus; on the
  // in-process rig the loop's clock is the rig's time. rt/joint_states' stamps and jointd/record's
  // batches get wall-clock time from it and CLOCK_REALTIME as of each publication.
  std::int64_t monotonic_minus_loop_clock_ns = 0;
};

struct BridgeCounters {
  std::uint64_t status_published = 0;  // jointd/status samples (and as many rt/joint_states)
  std::uint64_t events_published = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_refused = 0;  // refused by the bridge or at once by submit()
  std::uint64_t acks_published = 0;    // all acks (refusals included)
  std::uint64_t in_flight = 0;         // submitted, the loop's ack not yet published
  std::uint64_t record_samples = 0;    // recorder samples published on jointd/record
  std::uint64_t record_batches_failed = 0;  // batches the writer refused (samples lost)
  std::uint64_t commands_in_listener = 0;   // commands taken by the listener's own turn
  std::uint64_t watch_ns = 0;               // time spent watching for the loop's ring
  std::uint64_t rings_watched = 0;          // the loop's rings seen while watching
  std::uint64_t watches_missed = 0;         // windows that ended without the ring
};

class DdsBridge {
 public:
  // Creates the participant and every topic, reader and writer; throws std::runtime_error when
  // Fast DDS refuses (see create_participant). The port must outlive the bridge.
  DdsBridge(protocol::ControllerPort& port, BridgeOptions options);
  ~DdsBridge();  // stop()
  DdsBridge(const DdsBridge&) = delete;
  DdsBridge& operator=(const DdsBridge&) = delete;

  void start();  // publishes jointd/info, starts the thread
  void stop();   // joins the thread; idempotent

  BridgeCounters counters() const;
  // Readers of jointd/status the bridge's writer has matched (a sample written now reaches them).
  int status_readers() const;
  eprosima::fastdds::dds::DomainParticipant& participant();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jointd::dds
