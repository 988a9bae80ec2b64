// Test harness for the rig: the drivers' master (boot sequence, Master, cia402::Drive) and the
// rig on two endpoints of one loopback bus, plus a third endpoint that records every frame on
// the wire, all advanced cycle by cycle in virtual time.
#pragma once

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/can/loopback_bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/cia402/drive.hpp"
#include "rig/node/axis_plant.hpp"
#include "rig/sim/rig.hpp"
#include "tests/rig/support/inertia.hpp"

namespace jointd::test {

inline std::string unique_hub(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return prefix + "-" + info->test_suite_name() + "-" + info->name();
}

struct RigHarness {
  explicit RigHarness(const std::string& hub, double step_s = 0.0005)
      : master_bus(hub), rig_bus(hub), sniffer(hub), rig(rig_bus, rig::RigOptions{step_s, 7}) {}

  can::LoopbackBus master_bus, rig_bus, sniffer;
  rig::Rig rig;
  std::vector<can::CanFrame> wire;    // everything seen on the bus
  std::vector<std::int64_t> seen_ns;  // rig time at which each frame of `wire` was recorded
  std::unique_ptr<canopen::Master> master;
  std::vector<cia402::Drive> drives;
  double cycle_s = 0.002;

  std::int64_t now() const { return rig.now_ns(); }
  void record() {
    can::CanFrame f;
    while (sniffer.receive(f, rig.now_ns()) == can::BusResult::kOk) {
      wire.push_back(f);
      seen_ns.push_back(rig.now_ns());
    }
  }
  void advance(double dt) {
    rig.step(dt);
    record();
  }
  // Frames on the wire matching pred since index `from`.
  std::vector<can::CanFrame> frames(const std::function<bool(const can::CanFrame&)>& pred,
                                    std::size_t from = 0) const {
    std::vector<can::CanFrame> out;
    for (std::size_t i = from; i < wire.size(); ++i)
      if (pred(wire[i])) out.push_back(wire[i]);
    return out;
  }
  static std::function<bool(const can::CanFrame&)> id_is(std::uint32_t id) {
    return [id](const can::CanFrame& f) { return f.id == id && !f.error(); };
  }

  // One blocking SDO transfer through the drivers' client, in virtual time.
  struct SdoResult {
    canopen::SdoState state = canopen::SdoState::kIdle;
    std::uint32_t abort = 0;
    std::vector<std::uint8_t> data;
  };
  SdoResult sdo(std::uint8_t node, bool upload, std::uint16_t index, std::uint8_t sub,
                std::vector<std::uint8_t> data = {}) {
    canopen::SdoClient c(node, canopen::SdoTiming{50'000'000, 0});
    if (upload)
      c.upload(index, sub, now());
    else
      c.download(index, sub, data, now());
    for (int k = 0; k < 500 && c.busy(); ++k) {
      can::CanFrame f;
      while (c.poll(now(), &f)) master_bus.send(f);
      master_bus.flush();
      advance(0.001);
      while (master_bus.receive(f, now()) == can::BusResult::kOk) c.on_frame(f, now());
    }
    SdoResult r;
    r.state = c.state();
    r.abort = c.abort_code();
    r.data.assign(c.data().begin(), c.data().end());
    return r;
  }
  static std::vector<std::uint8_t> le(std::uint32_t v, int n) {
    std::vector<std::uint8_t> b;
    for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    return b;
  }

  // Boots the bus with the drivers' boot sequence; returns the report text on failure.
  bool boot(const canopen::BusConfig& bus, std::string* report) {
    canopen::BootSequence seq(bus);
    seq.start(now());
    for (int k = 0; k < 5000 && !seq.finished(); ++k) {
      can::CanFrame f;
      while (master_bus.receive(f, now()) == can::BusResult::kOk) seq.on_frame(f, now());
      seq.step(now(), master_bus);
      master_bus.flush();
      advance(0.001);
    }
    if (report) *report = seq.report_text();
    if (!seq.all_ok()) return false;
    master = std::make_unique<canopen::Master>(bus, master_bus, cycle_s);
    return true;
  }
  // One control cycle: master rx, command per drive, master tx (RPDO, SYNC, heartbeat), rig.
  void cycle(const std::function<cia402::DriveCommand(std::size_t)>& command) {
    master->process_rx(now());
    for (std::size_t i = 0; i < drives.size(); ++i)
      drives[i].write(command(i), master->feedback(i), master->command(i));
    master->send_cycle(now());
    advance(cycle_s);
  }
  // Cycles until every drive reports `state` (or n cycles); true if reached.
  bool cycle_until(cia402::PowerState state, int n,
                   const std::function<cia402::DriveCommand(std::size_t)>& command) {
    for (int k = 0; k < n; ++k) {
      cycle(command);
      bool all = true;
      for (std::size_t i = 0; i < rig.size(); ++i) all &= rig.node(i).power() == state;
      if (all) return true;
    }
    return false;
  }
};

// A CiA 402 bus config for the rig's nodes: RPDO1 controlword + target, RPDO2 mode; TPDO1
// statusword + position + torque, TPDO2 mode display + velocity (as the drivers' fixtures).
inline canopen::BusConfig rig_bus_config(int nodes, cia402::Mode mode,
                                         const cia402::DriveConfig& dc) {
  canopen::BusConfig b;
  b.name = "can0";
  b.master_heartbeat_s = 0.01;
  for (int i = 1; i <= nodes; ++i) {
    using canopen::PdoConfig;
    canopen::NodeConfig n;
    n.id = static_cast<std::uint8_t>(i);
    n.name = "joint" + std::to_string(i);
    n.expected_device_type = 0x00000192;
    PdoConfig r{canopen::PdoDirection::kRx, 1, 0, 1, {{0x6040, 0, 16, false}}};
    if (mode == cia402::Mode::kCyclicTorque)
      r.entries.push_back({0x6071, 0, 16, true});
    else if (mode == cia402::Mode::kCyclicVelocity)
      r.entries.push_back({0x60FF, 0, 32, true});
    else
      r.entries.push_back({0x607A, 0, 32, true});
    PdoConfig r2{canopen::PdoDirection::kRx, 2, 0, 1, {{0x6060, 0, 8, true}}};
    PdoConfig t{canopen::PdoDirection::kTx,
                1,
                0,
                1,
                {{0x6041, 0, 16, false}, {0x6064, 0, 32, true}, {0x6077, 0, 16, true}}};
    PdoConfig t2{
        canopen::PdoDirection::kTx, 2, 0, 1, {{0x6061, 0, 8, true}, {0x606C, 0, 32, true}}};
    n.rpdos = {r, r2};
    n.tpdos = {t, t2};
    cia402::DriveConfig d = dc;
    d.mode = mode;
    n.extra_writes = cia402::drive_boot_writes(d);
    n.heartbeat_producer_s = 0.01;
    n.heartbeat_timeout_s = 0.05;
    n.master_timeout_s = 0.05;
    n.timeouts.boot_up_s = 0.2;
    n.timeouts.sdo_s = 0.02;
    n.timeouts.operational_s = 0.1;
    b.nodes.push_back(n);
  }
  return b;
}

}  // namespace jointd::test
