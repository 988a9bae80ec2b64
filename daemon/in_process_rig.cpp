#include "daemon/in_process_rig.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

namespace jointd::daemon {

namespace {
std::atomic<int> g_instances{0};  // hubs are process-wide names: one set per instance
}

InProcessRig::InProcessRig(const std::string& file, const std::vector<rig::FaultSpec>& faults) {
  rig::RigConfig config = rig::load_rig(file);  // read once: its buses, then its rig
  const std::size_t buses = config.canopen.buses.size();
  const int id = g_instances.fetch_add(1);
  std::vector<can::Bus*> rig_buses;
  for (std::size_t b = 0; b < buses; ++b) {
    const std::string hub = "jointd-" + std::to_string(b) + "-" + std::to_string(id);
    controller_side_.push_back(std::make_unique<can::LoopbackBus>(hub));
    rig_side_.push_back(std::make_unique<can::LoopbackBus>(hub));
    rig_buses.push_back(rig_side_.back().get());
  }
  rig_ = std::make_unique<rig::ConfiguredRig>(std::move(config), rig_buses, faults);
}

std::vector<can::Bus*> InProcessRig::controller_buses() {
  std::vector<can::Bus*> out;
  for (auto& b : controller_side_) out.push_back(b.get());
  return out;
}

void InProcessRig::step(double dt) { rig_->step(dt); }

}  // namespace jointd::daemon
