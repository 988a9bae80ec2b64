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

void InProcessRig::step(double dt) {
  if (rig_->bus_count() == 1) {
    rig_->rig(0).step(dt);
    return;
  }
  // An arm split over buses (puma560_1khz): the buses' rigs take their substeps in turn, so the
  // drives on every bus act on the shared arm plant within one substep of each other.
  const double sub = rig_->config().step_s;
  const auto n = std::max<std::int64_t>(1, std::llround(dt / sub));
  for (std::int64_t i = 0; i < n; ++i)
    for (std::size_t b = 0; b < rig_->bus_count(); ++b) rig_->rig(b).step(sub);
}

}  // namespace jointd::daemon
