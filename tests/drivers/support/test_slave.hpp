// The drivers' protocol tests' CiA 301/402 slave: the rig's drive node (rig/node/drive_node.hpp:
// object dictionary, SDO server, NMT, heartbeats, PDOs, the power state machine, EMCY, its fault
// hooks) on a rigid inertia, under a test identity, so the master is tested against the one
// slave in the tree. Runs in the caller's time: TestSlaveSet::pump(now) feeds it the bus.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/canopen/nmt.hpp"
#include "drivers/cia402/power_state.hpp"
#include "rig/node/drive_node.hpp"
#include "tests/rig/support/inertia.hpp"

namespace jointd::test {

struct TestSlaveOptions {
  std::uint8_t node = 1;
  std::uint32_t device_type = 0x00020192;  // CiA 402, servo drive
  std::string device_name = "jointd test servo";
  std::uint32_t vendor = 0x000004D2, product = 0x00001A02, revision = 0x00010003, serial = 1;
  std::uint16_t heartbeat_ms = 0;  // 0x1017 default (restored on reset communication)
};

class TestSlave {
 public:
  explicit TestSlave(const TestSlaveOptions& options);

  // Fault injection: the rig node's own.
  void inject_fault(std::uint16_t emcy_code, std::int64_t now_ns, can::Bus& out) {
    node_.inject_fault(emcy_code, now_ns, out);
  }
  void clear_fault_cause() { node_.clear_fault_cause(); }
  void set_silent(bool silent) { node_.set_silent(silent); }  // a dead node: sends nothing at all

  // An object as the node holds it: little-endian bytes (a string's text), empty if missing.
  std::vector<std::uint8_t> get(std::uint16_t index, std::uint8_t sub) const;
  std::uint32_t get_u32(std::uint16_t index, std::uint8_t sub) const {
    return static_cast<std::uint32_t>(node_.od().get(index, sub));
  }

  std::uint8_t node() const { return node_.node(); }
  canopen::NmtState nmt() const { return node_.nmt(); }
  cia402::PowerState power() const { return node_.power(); }
  // Actual values in drive units: 0x6064, 0x606C, 0x6077.
  std::int32_t position() const { return static_cast<std::int32_t>(node_.od().get(0x6064)); }
  std::int32_t velocity() const { return static_cast<std::int32_t>(node_.od().get(0x606C)); }
  std::int16_t torque() const { return static_cast<std::int16_t>(node_.od().get(0x6077)); }
  std::uint64_t syncs() const { return node_.stats().syncs; }
  bool master_lost() const { return node_.master_lost(); }
  rig::DriveNode& drive() { return node_; }

 private:
  Inertia plant_;
  rig::DriveNode node_;
};

// Several slaves sharing one bus endpoint: pumps the bus into every slave.
class TestSlaveSet {
 public:
  explicit TestSlaveSet(can::Bus& bus) : bus_(bus) {}
  TestSlave& add(const TestSlaveOptions& options);
  // Advances every slave to now (in the rig's plant steps), then hands them everything pending
  // and runs their timers and drives at now; flushes the bus.
  void pump(std::int64_t now_ns);
  TestSlave& at(std::size_t i) { return *slaves_[i]; }
  std::size_t size() const { return slaves_.size(); }

 private:
  void step_all(std::int64_t now_ns, double h);

  can::Bus& bus_;
  std::vector<std::unique_ptr<TestSlave>> slaves_;
  std::int64_t last_ns_ = -1;  // the last pump (-1: none yet)
};

}  // namespace jointd::test
