// jointd's default arm: the rig the robot file describes, inside the daemon's process, on
// in-process loopback buses (loopback://jointd-<bus>-<id>). It meets the controller only on the
// CAN wire, exactly as jointsim would over UDP. step() runs it in virtual time; the daemon's
// loop steps it once per control cycle after the controller has sent (lock-step).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "drivers/can/loopback_bus.hpp"
#include "rig/sim/configured_rig.hpp"

namespace jointd::daemon {

class InProcessRig {
 public:
  // Throws config::ConfigError / std::invalid_argument like ConfiguredRig.
  InProcessRig(const std::string& config_file, const std::vector<rig::FaultSpec>& faults = {});
  // The controller's ends of the buses, in canopen: order.
  std::vector<can::Bus*> controller_buses();
  void step(double dt);
  std::int64_t now_ns() { return rig_->rig(0).now_ns(); }
  rig::ConfiguredRig& rig() { return *rig_; }

 private:
  std::vector<std::unique_ptr<can::LoopbackBus>> controller_side_, rig_side_;
  std::unique_ptr<rig::ConfiguredRig> rig_;
};

}  // namespace jointd::daemon
