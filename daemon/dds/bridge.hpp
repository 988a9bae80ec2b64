// The DDS edge of a running controller: one non-real-time thread that turns ControllerPort's
// snapshots, events and acks into DDS samples and DDS commands into ControllerPort::submit calls.
//   rt/joint_states     sensor_msgs JointState (best effort), names from info()
//   jointd/status       full snapshot (best effort), at most max_status_rate_hz
//   jointd/events       reliable, transient local, keep last 100 (late joiners get them)
//   jointd/info         ControllerInfo, reliable, transient local, written once at start()
//   jointd/command      in: reliable, keep last 10; decoded, checked, submitted
//   jointd/command_ack  out: reliable, transient local (last 32); refusals at once, the loop's
//                       acks as pop_ack yields them
// All ControllerPort calls happen on the bridge thread (the port's contract). Fast DDS's own
// threads only wake it when a command arrives.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

#include "daemon/api/controller_port.hpp"
#include "daemon/dds/participant.hpp"

namespace jointd::dds {

struct BridgeOptions {
  ParticipantOptions participant;
  // Every new snapshot is published, but not more often than this (0: no cap). A snapshot that
  // comes too early is held and published when due, so the newest state always goes out.
  double max_status_rate_hz = 250;
  bool publish_joint_states = true;  // rt/joint_states
  // Longest sleep between two looks at the port (commands wake the thread at once).
  std::chrono::microseconds poll_period{1000};
};

struct BridgeCounters {
  std::uint64_t status_published = 0;  // jointd/status samples (and as many rt/joint_states)
  std::uint64_t events_published = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_refused = 0;  // refused by the bridge or at once by submit()
  std::uint64_t acks_published = 0;    // all acks (refusals included)
};

class DdsBridge {
 public:
  // Creates the participant and every topic, reader and writer; throws std::runtime_error when
  // Fast DDS refuses (see create_participant). The port must outlive the bridge.
  DdsBridge(daemon::ControllerPort& port, BridgeOptions options);
  ~DdsBridge();  // stop()
  DdsBridge(const DdsBridge&) = delete;
  DdsBridge& operator=(const DdsBridge&) = delete;

  void start();  // publishes jointd/info, starts the thread
  void stop();   // joins the thread; idempotent

  BridgeCounters counters() const;
  eprosima::fastdds::dds::DomainParticipant& participant();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jointd::dds
