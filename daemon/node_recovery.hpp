// What reset_fault does for the nodes' communication before the controller's usual checks
// (Controller::step_lifecycle, kFault): a node that rebooted, lost its heartbeat or reports an NMT
// state other than operational is booted again — canopen::Master::start_reboot, the start-up's
// BootSequence for that node alone, run inside the master's cycle while the other nodes keep their
// RPDOs, SYNC and heartbeats and stay in their safe state. A bus back from bus-off first has to
// answer: its nodes count as faulty until their heartbeats are heard again (and those whose
// heartbeat was lost meanwhile are re-booted). Each node is re-booted at most once per reset.
// Runs in the loop: allocation-free after attach().
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "controller_config/controller_config.hpp"
#include "drivers/canopen/master.hpp"
#include "protocol/event.hpp"

namespace jointd::daemon {

class NodeRecovery {
 public:
  enum class Progress : std::uint8_t {
    kIdle,     // no re-boot running (none needed, or all done)
    kWorking,  // a re-boot is running: the reset waits for it
    kFailed,   // a re-boot failed: failure() names the node, the step and why
  };

  // Start-up (Controller::boot_step, once the masters exist): sizes everything; `drives` names
  // each motor's node, for the events.
  void attach(const std::vector<std::unique_ptr<canopen::Master>>& masters,
              const std::vector<DriveBinding>& drives);
  // A new reset_fault: every node may be re-booted once more.
  void begin();
  // One cycle of the reset window: starts the re-boots that are due, follows those running.
  Progress step(const std::vector<std::unique_ptr<canopen::Master>>& masters, std::int64_t now_ns);
  // Re-boots that ended well in the last step(): their drives may need their fault reset again,
  // and each is an event (kNodeRebooted: the motor's joint, the node id, the seconds it took).
  bool finished_one() const { return finished_count_ > 0; }
  std::size_t finished_count() const { return finished_count_; }
  protocol::Event finished_event(std::size_t k, std::int64_t now_ns) const;
  // After kFailed, the failed re-boot's report line (BootSequence's words); "" otherwise.
  const char* failure() const { return failure_.data(); }

 private:
  enum class Node : std::uint8_t { kUntouched, kRunning, kOk, kFailed };
  struct Finished {
    int joint = -1;
    std::uint8_t node_id = 0;
    double seconds = 0;  // reset communication → first TPDO
  };
  std::vector<std::array<int, 128>> joint_;   // per bus, per node index: its motor (−1: none)
  std::vector<std::array<Node, 128>> nodes_;  // per bus, per node index
  std::vector<std::array<std::int64_t, 128>> started_ns_;
  std::vector<Finished> finished_;  // capacity: every node of every bus
  std::size_t finished_count_ = 0;
  std::array<char, 224> failure_{};
};

}  // namespace jointd::daemon
