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

#include "drivers/canopen/master.hpp"

namespace jointd::daemon {

class NodeRecovery {
 public:
  enum class Progress : std::uint8_t {
    kIdle,     // no re-boot running (none needed, or all done)
    kWorking,  // a re-boot is running: the reset waits for it
    kFailed,   // a re-boot failed: failure() names the node, the step and why
  };

  // Start-up: one entry per bus (Controller::boot_step, once the masters exist).
  void attach(std::size_t buses);
  // A new reset_fault: every node may be re-booted once more.
  void begin();
  // One cycle of the reset window: starts the re-boots that are due, follows those running.
  Progress step(const std::vector<std::unique_ptr<canopen::Master>>& masters, std::int64_t now_ns);
  // A re-boot ended well in the last step(): its drive may need its fault reset again.
  bool finished_one() const { return finished_one_; }
  // After kFailed, the failed re-boot's report line (BootSequence's words); "" otherwise.
  const char* failure() const { return failure_.data(); }

 private:
  enum class Node : std::uint8_t { kUntouched, kRunning, kOk, kFailed };
  std::vector<std::array<Node, 128>> nodes_;  // per bus, per node index
  std::array<char, 224> failure_{};
  bool finished_one_ = false;
};

}  // namespace jointd::daemon
