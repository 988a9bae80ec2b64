#include "daemon/node_recovery.hpp"

namespace jointd::daemon {

void NodeRecovery::attach(std::size_t buses) {
  nodes_.assign(buses, {});
  begin();
}

void NodeRecovery::begin() {
  for (auto& bus : nodes_) bus.fill(Node::kUntouched);
  failure_[0] = '\0';
  finished_one_ = false;
}

NodeRecovery::Progress NodeRecovery::step(
    const std::vector<std::unique_ptr<canopen::Master>>& masters, std::int64_t now_ns) {
  finished_one_ = false;
  bool running = false, failed = false;
  for (std::size_t b = 0; b < masters.size() && b < nodes_.size(); ++b) {
    canopen::Master& m = *masters[b];
    // Frames cannot leave a bus-off controller: its nodes wait until it is back.
    const bool bus_off = m.bus().state() == can::BusState::kBusOff;
    for (std::size_t i = 0; i < m.node_count() && i < nodes_[b].size(); ++i) {
      Node& n = nodes_[b][i];
      if (n == Node::kUntouched && !bus_off && m.needs_reboot(i)) {
        m.start_reboot(i, now_ns);
        n = Node::kRunning;
      }
      if (n != Node::kRunning) continue;
      switch (m.reboot_result(i)) {
        case canopen::RebootResult::kRunning:
          running = true;
          break;
        case canopen::RebootResult::kOk:
          n = Node::kOk;
          finished_one_ = true;
          break;
        case canopen::RebootResult::kFailed:
          n = Node::kFailed;
          if (!failed && failure_[0] == '\0')
            m.format_reboot_report(i, failure_.data(), failure_.size());
          failed = true;
          break;
        case canopen::RebootResult::kNone:
          n = Node::kUntouched;
          break;
      }
    }
  }
  if (failed) return Progress::kFailed;
  return running ? Progress::kWorking : Progress::kIdle;
}

}  // namespace jointd::daemon
