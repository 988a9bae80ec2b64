// The rig in lock-step with the drivers' master: determinism, and each injected fault's effect
// on the wire, checked on the frames a third bus endpoint records.
#include "rig/sim/rig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "drivers/canopen/cob_id.hpp"
#include "drivers/canopen/nmt.hpp"
#include "tests/rig/support/rig_harness.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::rig {
namespace {

using cia402::DriveCommand;
using cia402::DriveRequest;
using cia402::Mode;
using cia402::PowerState;
using test::RigHarness;

struct RigTest : ::testing::Test {
  RigTest() : h(test::unique_hub("rig")) {}
  void add_inertias(int n) {
    for (int i = 1; i <= n; ++i) {
      DriveNodeOptions o;
      o.node = static_cast<std::uint8_t>(i);
      o.max_torque_nm = 0.5;
      h.rig.add_node(o, std::make_unique<test::Inertia>());
    }
  }
  void boot(int n, Mode mode = Mode::kCyclicVelocity) {
    cia402::DriveConfig dc;
    dc.quick_stop_option = 2;
    dc.fault_reaction_option = 2;
    std::string report;
    ASSERT_TRUE(h.boot(test::rig_bus_config(n, mode, dc), &report)) << report;
    for (int i = 0; i < n; ++i) {
      dc.mode = mode;
      h.drives.emplace_back(dc);
    }
  }
  static std::function<DriveCommand(std::size_t)> run(double target) {
    return [=](std::size_t) {
      DriveCommand c;
      c.request = DriveRequest::kOperationEnabled;
      c.velocity = c.position = c.torque = target;
      return c;
    };
  }
  // Boots n nodes in CSV and runs them at `v` rad/s.
  void running(int n, double v = 10.0) {
    add_inertias(n);
    boot(n);
    ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 40, run(v)));
    for (int k = 0; k < 50; ++k) h.cycle(run(v));
  }
  void cycles_until(double t, double v = 10.0) {
    while (h.rig.now() < t) h.cycle(run(v));
  }
  // Fault times in the tests are relative to the end of the boot: "@" in the text stands for
  // now + 0.1 s (t0).
  std::string at(std::string text) {
    t0 = h.rig.now() + 0.1;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", t0);
    const auto pos = text.find('@');
    if (pos != std::string::npos) text.replace(pos, 1, buf);
    return text;
  }
  double t0 = 0;
  FaultSpec fault(const std::string& text) {
    std::string e;
    auto f = parse_fault(text, &e);
    EXPECT_TRUE(f) << e;
    return *f;
  }
  std::size_t from_time(double t) const {
    std::size_t i = 0;
    while (i < h.seen_ns.size() && static_cast<double>(h.seen_ns[i]) * 1e-9 < t) ++i;
    return i;
  }
  RigHarness h;
};

TEST_F(RigTest, LockStepIsDeterministic) {
  auto run_once = [](const std::string& hub) {
    RigHarness r(hub);
    for (int i = 1; i <= 2; ++i) {
      DriveNodeOptions o;
      o.node = static_cast<std::uint8_t>(i);
      r.rig.add_node(o, std::make_unique<test::Inertia>());
    }
    cia402::DriveConfig dc;
    dc.mode = Mode::kCyclicPosition;
    std::string report;
    EXPECT_TRUE(r.boot(test::rig_bus_config(2, Mode::kCyclicPosition, dc), &report)) << report;
    r.drives = {cia402::Drive(dc), cia402::Drive(dc)};
    std::string e;
    r.rig.add_fault(*parse_fault("frame_loss:p=0.05", &e));
    for (int k = 0; k < 300; ++k)
      r.cycle([&](std::size_t i) {
        DriveCommand c;
        c.request = DriveRequest::kOperationEnabled;
        c.position = std::sin(r.rig.now() * (1.0 + static_cast<double>(i)));
        return c;
      });
    return std::make_pair(r.rig.node(1).measured().position, r.wire.size());
  };
  const auto a = run_once(test::unique_hub("det-a"));
  const auto b = run_once(test::unique_hub("det-b"));
  EXPECT_EQ(a.first, b.first);  // bit for bit
  EXPECT_EQ(a.second, b.second);
  EXPECT_NE(a.first, 0.0);
}

TEST_F(RigTest, DriveFaultSendsEmcyAtItsTime) {
  running(2);
  const std::string spec = at("drive_fault:node=2:t=@:code=0x2310");
  h.rig.add_fault(fault(spec));
  cycles_until(t0 + 0.2);
  auto emcy = h.frames(RigHarness::id_is(0x82));
  ASSERT_EQ(emcy.size(), 1u);
  EXPECT_EQ(emcy[0].data[0] | (emcy[0].data[1] << 8), 0x2310);
  EXPECT_NEAR(static_cast<double>(emcy[0].timestamp_ns) * 1e-9, t0, 0.0005);
  EXPECT_EQ(h.rig.node(1).power(), PowerState::kFault);
  EXPECT_EQ(h.rig.node(0).power(), PowerState::kOperationEnabled);  // the other axis runs on
  ASSERT_EQ(h.rig.fault_log().size(), 1u);
  EXPECT_EQ(h.rig.describe(h.rig.fault_log()[0]).substr(0, 8),
            "t=" + std::to_string(t0).substr(0, 6));
  EXPECT_NE(h.rig.describe(h.rig.fault_log()[0]).find("start " + spec), std::string::npos);
  // The master saw it.
  EXPECT_EQ(h.master->status(1).last_emcy.error_code, 0x2310);
  EXPECT_EQ(h.drives[1].read(h.master->feedback(1)).state, PowerState::kFault);
}

TEST_F(RigTest, SilentNodeSendsNothingAndTheMasterNotices) {
  running(2);
  h.rig.add_fault(fault(at("silent:node=1:t=@")));
  cycles_until(t0 + 0.2);
  const std::size_t after = from_time(t0 + 0.0005);
  for (std::uint32_t id : {0x701u, 0x181u, 0x81u, 0x581u})
    EXPECT_TRUE(h.frames(RigHarness::id_is(id), after).empty()) << std::hex << id;
  EXPECT_FALSE(h.frames(RigHarness::id_is(0x182), after).empty());  // node 2 still talks
  EXPECT_TRUE(h.master->status(0).heartbeat_lost);
  EXPECT_FALSE(h.master->status(1).heartbeat_lost);
  EXPECT_EQ(h.sdo(1, true, 0x1000, 0).state, canopen::SdoState::kFailed);
}

TEST_F(RigTest, FrameLossDropsTheExpectedShare) {
  running(1);
  h.rig.add_fault(fault(at("frame_loss:p=0.1:t=@:for=1")));
  cycles_until(t0);
  const std::size_t mark = h.wire.size();
  for (int k = 0; k < 500; ++k) h.cycle(run(10));
  const double tpdos = static_cast<double>(h.frames(RigHarness::id_is(0x181), mark).size());
  // A TPDO needs its SYNC to arrive and itself to get out: (1 − p)² of 500 (3σ ≈ 0.05).
  EXPECT_NEAR(tpdos / 500.0, 0.81, 0.05);
  EXPECT_GT(h.rig.wire().lost, 50u);
  // Over: every SYNC answered again.
  const std::size_t mark2 = h.wire.size();
  for (int k = 0; k < 100; ++k) h.cycle(run(10));
  EXPECT_EQ(h.frames(RigHarness::id_is(0x181), mark2).size(), 100u);
}

TEST_F(RigTest, FrameDelayDelaysTheAnswers) {
  running(1);
  auto tpdo_latency = [&] {
    // One SYNC by hand; step the rig finely and see when TPDO1 appears.
    h.master_bus.send(can::CanFrame{canopen::kSyncCobId, 0, 0, {}, h.now()});
    const std::int64_t sent = h.now();
    const std::size_t mark = h.wire.size();
    for (int k = 0; k < 40; ++k) {
      h.advance(0.0005);
      auto t = h.frames(RigHarness::id_is(0x181), mark);
      if (!t.empty()) return static_cast<double>(h.now() - sent) * 1e-9;
    }
    return -1.0;
  };
  const double before = tpdo_latency();
  EXPECT_NEAR(before, 0.0005, 1e-9);
  h.rig.add_fault(fault("frame_delay:ms=3"));
  h.advance(0.001);
  const double delayed = tpdo_latency();
  EXPECT_NEAR(delayed - before, 0.003, 0.0005 + 1e-9);
  EXPECT_GT(h.rig.wire().delayed, 0u);
}

TEST_F(RigTest, BusOffSilencesTheRigThenEmcy8140AndHeartbeatLoss) {
  running(2);
  h.rig.add_fault(fault(at("bus_off:t=@:for=0.1")));
  cycles_until(t0 + 0.3);
  const std::size_t during = from_time(t0 + 0.0005), end = from_time(t0 + 0.1);
  for (std::size_t i = during; i < end; ++i) {
    const auto c = canopen::classify(h.wire[i]);
    const bool from_rig = c.kind == canopen::FrameKind::kTpdo ||
                          c.kind == canopen::FrameKind::kEmcy ||
                          c.kind == canopen::FrameKind::kSdoResponse ||
                          (c.kind == canopen::FrameKind::kHeartbeat && c.node != 127);
    EXPECT_FALSE(from_rig) << "rig frame during bus-off: 0x" << std::hex << h.wire[i].id;
  }
  // Back: "recovered from bus off" from both. Meanwhile the drives missed the master's heartbeat
  // for 100 ms (> 50 ms consumer time) and went to fault (their EMCY 0x8130 fell into the
  // bus-off: a controller off the bus sends nothing); the statusword on the wire says fault.
  for (std::uint8_t n : {1, 2}) {
    bool recovered = false;
    for (const auto& f : h.frames(RigHarness::id_is(0x80u + n), end))
      recovered |= (f.data[0] | (f.data[1] << 8)) == 0x8140;
    EXPECT_TRUE(recovered) << int(n);
    auto tpdo = h.frames(RigHarness::id_is(0x180u + n), end);
    ASSERT_FALSE(tpdo.empty());
    EXPECT_EQ(cia402::decode_statusword(
                  static_cast<std::uint16_t>(tpdo.back().data[0] | (tpdo.back().data[1] << 8))),
              PowerState::kFault);
    EXPECT_EQ(h.rig.node(n - 1u).od().get(0x603F), 0x8130);
    // 0x8140 is informational: no active emergency on the master (the fault shows in the
    // statusword and the heartbeat loss), though it is the EMCY the master last saw.
    EXPECT_EQ(h.master->status(n - 1u).last_emcy.error_code, 0x8140);
    EXPECT_FALSE(h.master->status(n - 1u).emcy_active) << int(n);
  }
  EXPECT_EQ(h.rig.fault_log().size(), 2u);
  EXPECT_TRUE(h.master->status(0).heartbeat_losses > 0);
}

// With consumer times longer than the bus-off, the drives ride through it: after 100 ms off the
// bus they report "recovered from bus off" with error register 0, keep running, and the master
// has no active emergency.
TEST_F(RigTest, BusOffOf100msThenRecoveryLeavesNoActiveEmergency) {
  add_inertias(2);
  cia402::DriveConfig dc;
  dc.quick_stop_option = 2;
  dc.fault_reaction_option = 2;
  auto cfg = test::rig_bus_config(2, Mode::kCyclicVelocity, dc);
  for (auto& n : cfg.nodes) n.master_timeout_s = n.heartbeat_timeout_s = 0.5;
  std::string report;
  ASSERT_TRUE(h.boot(cfg, &report)) << report;
  dc.mode = Mode::kCyclicVelocity;
  h.drives = {cia402::Drive(dc), cia402::Drive(dc)};
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 40, run(10.0)));
  h.rig.add_fault(fault(at("bus_off:t=@:for=0.1")));
  cycles_until(t0 + 0.2);
  ASSERT_EQ(h.rig.fault_log().size(), 2u);
  for (std::uint8_t n : {1, 2}) {
    auto emcy = h.frames(RigHarness::id_is(0x80u + n), from_time(t0 + 0.1));
    ASSERT_EQ(emcy.size(), 1u) << int(n);
    EXPECT_EQ(emcy[0].data[0] | (emcy[0].data[1] << 8), 0x8140);
    EXPECT_EQ(emcy[0].data[2], 0x00) << "error register: nothing wrong";
    EXPECT_EQ(h.rig.node(n - 1u).power(), PowerState::kOperationEnabled);
    EXPECT_EQ(h.rig.node(n - 1u).od().get(0x1001), 0);
    EXPECT_EQ(h.master->status(n - 1u).last_emcy.error_code, 0x8140);
    EXPECT_FALSE(h.master->status(n - 1u).emcy_active) << int(n);
    EXPECT_FALSE(h.master->status(n - 1u).heartbeat_lost);
  }
}

// A power cycle: off for 50 ms (nothing on the wire, amplifier off), then a boot-up message and
// every object at its default — the master's mapping, heartbeat time and mode are gone — in
// switch on disabled; the master notices the reboot. The shaft reading carries on.
TEST_F(RigTest, RebootPowerCyclesTheNodeBackToItsDefaults) {
  running(2);
  ASSERT_EQ(h.rig.node(0).od().get(0x1017), 10);
  h.rig.add_fault(fault(at("reboot:node=1:t=@:for=0.05")));
  cycles_until(t0 + 0.02);
  EXPECT_TRUE(h.rig.node(0).powered_off());
  const double position_off = h.rig.node(0).measured().position;
  cycles_until(t0 + 0.2);
  const std::size_t off = from_time(t0 + 0.0005), on = from_time(t0 + 0.05);
  for (std::uint32_t id : {0x701u, 0x181u, 0x81u})
    for (std::size_t i = off; i < on; ++i) EXPECT_NE(h.wire[i].id, id) << "sent while off";
  const auto boot_up = h.frames(RigHarness::id_is(0x701), on);
  ASSERT_FALSE(boot_up.empty());
  EXPECT_EQ(boot_up.front().data[0], 0x00) << "boot-up";
  const DriveNode& n = h.rig.node(0);
  EXPECT_FALSE(n.powered_off());
  EXPECT_EQ(n.nmt(), canopen::NmtState::kPreOperational);
  EXPECT_EQ(n.power(), PowerState::kSwitchOnDisabled);
  EXPECT_EQ(n.od().get(0x1017), 0) << "heartbeat time back to its default";
  EXPECT_EQ(n.od().get(0x6060), 0) << "mode back to its default";
  // The inertia (no brake) coasted on from 10 rad/s; the reading went on with it, not from 0.
  EXPECT_GT(n.measured().position, position_off);
  EXPECT_LT(n.measured().position, position_off + 10.0 * 0.2);
  EXPECT_TRUE(h.master->status(0).rebooted);
  EXPECT_FALSE(h.master->status(1).rebooted);
  EXPECT_EQ(h.rig.node(1).power(), PowerState::kOperationEnabled) << "node 2 untouched";
  EXPECT_EQ(h.rig.fault_log().size(), 2u);
}

TEST_F(RigTest, EncoderJumpShowsInPositionActual) {
  running(1, 0.0);
  h.rig.add_fault(fault(at("encoder_jump:node=1:t=@:counts=1000")));
  cycles_until(t0 - 0.01, 0.0);
  h.master->process_rx(h.now());
  const auto before = h.master->feedback(0)[canopen::slot::kPositionActual];
  cycles_until(t0 + 0.05, 0.0);
  h.master->process_rx(h.now());
  const auto after = h.master->feedback(0)[canopen::slot::kPositionActual];
  EXPECT_NEAR(static_cast<double>(after - before), 1000.0, 3.0);
  EXPECT_NEAR(h.rig.node(0).measured().position, 0.0, 0.01);  // the shaft did not move
}

TEST_F(RigTest, LockedRotorStopsTheShaftAndSaturatesTheTorque) {
  running(1, 10.0);
  h.rig.add_fault(fault(at("locked_rotor:node=1:t=@")));
  cycles_until(t0 + 0.2);
  EXPECT_EQ(h.rig.node(0).measured().velocity, 0.0);
  h.master->process_rx(h.now());
  // Torque actual at the amplifier limit (0.5 N·m of 1 N·m rated = 500 per mille).
  EXPECT_NEAR(static_cast<double>(h.master->feedback(0)[canopen::slot::kTorqueActual]), 500.0, 1.0);
}

TEST_F(RigTest, ValveSaturationDrivesTheCylinderToItsStop) {
  HydraulicServoParams p;
  p.valve_coefficient = 2e-4;
  p.viscous_friction = 2000;
  DriveNodeOptions o;
  o.node = 4;
  o.counts_per_rev = 62832;  // 10 000 counts per metre of stroke (rad ↔ m)
  h.rig.add_node(o, std::make_unique<HydraulicAxis>(p));
  cia402::DriveConfig dc;
  dc.mode = Mode::kCyclicTorque;
  auto cfg = test::rig_bus_config(4, Mode::kCyclicTorque, dc);
  cfg.nodes.erase(cfg.nodes.begin(), cfg.nodes.begin() + 3);
  std::string report;
  ASSERT_TRUE(h.boot(cfg, &report)) << report;
  h.drives.emplace_back(dc);
  ASSERT_TRUE(h.cycle_until(PowerState::kOperationEnabled, 40, run(0.0)));
  h.rig.add_fault(fault(at("valve_saturation:node=4:t=@")));
  cycles_until(t0 - 0.01, 0.0);
  const double y0 = h.rig.node(0).measured().position;
  EXPECT_NEAR(y0, 0.0, 1e-3);  // centred valve: the piston holds
  cycles_until(t0 + 2.0, 0.0);
  EXPECT_NEAR(h.rig.node(0).measured().position, p.stroke / 2, 1e-6);  // at the end stop
  EXPECT_EQ(h.rig.node(0).measured().velocity, 0.0);
  ASSERT_EQ(h.rig.fault_log().size(), 1u);
  EXPECT_NEAR(static_cast<double>(h.rig.fault_log()[0].t_ns) * 1e-9, t0, 0.0005);
}

TEST_F(RigTest, CycleAllocatesNothing) {
  if (!test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting unavailable (sanitizer)";
  running(3, 5.0);
  h.rig.add_fault(fault(at("frame_loss:p=0.05:t=@")));
  h.rig.add_fault(fault(at("frame_delay:ms=1:t=@")));
  h.rig.add_fault(fault(at("drive_fault:node=3:t=@:code=0x2310")));
  DriveCommand c;
  c.request = DriveRequest::kOperationEnabled;
  c.velocity = 5.0;
  std::size_t count = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 200; ++k) {  // across the faults' start
      h.master->process_rx(h.now());
      for (std::size_t i = 0; i < h.drives.size(); ++i)
        h.drives[i].write(c, h.master->feedback(i), h.master->command(i));
      h.master->send_cycle(h.now());
      h.rig.step(h.cycle_s);
    }
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(h.rig.fault_log().size(), 3u);
  EXPECT_EQ(h.rig.node(2).power(), PowerState::kFault);
}

TEST_F(RigTest, FaultsNamingUnknownNodesAreRefused) {
  add_inertias(1);
  EXPECT_THROW(h.rig.add_fault(fault("silent:node=9")), std::invalid_argument);
  EXPECT_THROW(h.rig.add_node(DriveNodeOptions{}, std::make_unique<test::Inertia>()),
               std::invalid_argument);  // node 1 twice
}

TEST_F(RigTest, RealtimeModeKeepsPace) {
  add_inertias(1);
  std::atomic<bool> stop{false};
  timespec a{}, b{};
  clock_gettime(CLOCK_MONOTONIC, &a);
  const RealtimeStats st = h.rig.run_realtime(0.001, stop, 0.2);
  clock_gettime(CLOCK_MONOTONIC, &b);
  const double wall =
      static_cast<double>(b.tv_sec - a.tv_sec) + static_cast<double>(b.tv_nsec - a.tv_nsec) * 1e-9;
  EXPECT_EQ(st.cycles, 200u);
  EXPECT_NEAR(h.rig.now(), 0.2, 1e-9);
  EXPECT_GT(wall, 0.195);  // paced, not free-running
  EXPECT_LT(wall, 0.5);
  h.record();
  EXPECT_FALSE(h.frames(RigHarness::id_is(0x701)).empty());  // boot-up went out
}

}  // namespace
}  // namespace jointd::rig
