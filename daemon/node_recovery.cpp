#include "daemon/node_recovery.hpp"

namespace jointd::daemon {

void NodeRecovery::attach(const std::vector<std::unique_ptr<canopen::Master>>& masters,
                          const std::vector<DriveBinding>& drives) {
  const std::size_t buses = masters.size();
  nodes_.assign(buses, {});
  started_ns_.assign(buses, {});
  joint_.assign(buses, {});
  for (auto& bus : joint_) bus.fill(-1);
  for (std::size_t m = 0; m < drives.size(); ++m)
    if (drives[m].bus < buses && drives[m].node < 128)
      joint_[drives[m].bus][drives[m].node] = static_cast<int>(m);
  finished_.assign(buses * 128, {});
  begin();
}

protocol::Event NodeRecovery::finished_event(std::size_t k, std::int64_t now_ns) const {
  protocol::Event e;
  e.stamp_ns = now_ns;
  e.kind = protocol::EventKind::kNodeRebooted;
  e.joint = finished_[k].joint;
  e.code = finished_[k].node_id;
  e.value = finished_[k].seconds;
  return e;
}

void NodeRecovery::begin() {
  for (auto& bus : nodes_) bus.fill(Node::kUntouched);
  failure_[0] = '\0';
  finished_count_ = 0;
}

NodeRecovery::Progress NodeRecovery::step(
    const std::vector<std::unique_ptr<canopen::Master>>& masters, std::int64_t now_ns) {
  finished_count_ = 0;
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
        started_ns_[b][i] = now_ns;
      }
      if (n != Node::kRunning) continue;
      switch (m.reboot_result(i)) {
        case canopen::RebootResult::kRunning:
          running = true;
          break;
        case canopen::RebootResult::kOk:
          n = Node::kOk;
          if (finished_count_ < finished_.size())
            finished_[finished_count_++] = {joint_[b][i], m.node_id(i),
                                            static_cast<double>(now_ns - started_ns_[b][i]) * 1e-9};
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
