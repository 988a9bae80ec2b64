#include "drivers/canopen/master.hpp"

#include <gtest/gtest.h>

#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/emcy.hpp"
#include "tests/drivers/support/fixtures.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

class MasterRig : public ::testing::Test {
 protected:
  void boot(const std::string& hub, int nodes, cia402::Mode mode = cia402::Mode::kCyclicPosition) {
    rig_ = std::make_unique<test::VirtualRig>(hub);
    rig_->add_slaves(nodes);
    cfg_ = test::cia402_bus("can0", nodes, mode);
    BootSequence seq(cfg_);
    rig_->run(
        kMs, 2'000 * kMs,
        [&](std::int64_t t) {
          can::CanFrame f;
          while (rig_->master_bus.receive(f, t) == can::BusResult::kOk) seq.on_frame(f, t);
          seq.step(t, rig_->master_bus);
        },
        [&] { return seq.finished(); });
    ASSERT_TRUE(seq.all_ok()) << seq.report_text();
    master_ = std::make_unique<Master>(cfg_, rig_->master_bus, 0.001);
  }
  // One 1 kHz cycle: master rx, control callback, master tx, slaves react.
  void cycle(const std::function<void()>& control = [] {}) {
    master_->process_rx(rig_->now);
    control();
    master_->send_cycle(rig_->now);
    rig_->slaves.pump(rig_->now);
    rig_->now += kMs;
  }
  BusConfig cfg_;
  std::unique_ptr<test::VirtualRig> rig_;
  std::unique_ptr<Master> master_;
};

TEST_F(MasterRig, PdoExchangeEveryCycle) {
  boot("master-pdo", 6);
  // Enable every drive through the power state machine, then command positions.
  std::vector<cia402::Drive> drives(6, cia402::Drive(cia402::DriveConfig{}));
  for (int k = 0; k < 300; ++k) {
    cycle([&] {
      for (std::size_t i = 0; i < 6; ++i) {
        cia402::DriveCommand c;
        c.request = cia402::DriveRequest::kOperationEnabled;
        c.position = 0.001 * k * static_cast<double>(i + 1);
        drives[i].write(c, master_->feedback(i), master_->command(i));
      }
    });
  }
  for (std::size_t i = 0; i < 6; ++i) {
    const auto fb = drives[i].read(master_->feedback(i));
    EXPECT_EQ(fb.state, cia402::PowerState::kOperationEnabled) << i;
    EXPECT_GE(master_->status(i).tpdos_received, 2u * 295) << "2 TPDOs per SYNC";
    EXPECT_EQ(master_->status(i).tpdo_errors, 0u);
    EXPECT_FALSE(master_->status(i).heartbeat_lost);
    // The slave's position follows the command; feedback arrives one cycle later.
    const double expect = 0.001 * 298 * static_cast<double>(i + 1);
    EXPECT_NEAR(fb.position, expect, 0.0011 * static_cast<double>(i + 1) + 1e-3) << i;
    EXPECT_EQ(rig_->slaves.at(i).syncs(), 300u);
  }
  EXPECT_EQ(master_->sync().sent(), 300u);
  EXPECT_EQ(master_->sync().late(), 0u);
  EXPECT_EQ(master_->stats().tx_failures, 0u);
}

TEST_F(MasterRig, HeartbeatLossDetectedWithinTimeout) {
  boot("master-hb", 3);
  for (int k = 0; k < 50; ++k) cycle();
  ASSERT_FALSE(master_->status(1).heartbeat_lost);
  rig_->slaves.at(1).set_silent(true);
  const std::int64_t silent_at = rig_->now;
  // Last heartbeat was at most 10 ms before; timeout 30 ms → detected within 30 ms + 1 cycle.
  std::int64_t detected = -1;
  for (int k = 0; k < 100 && detected < 0; ++k) {
    cycle();
    if (master_->status(1).heartbeat_lost) detected = rig_->now;
  }
  ASSERT_GE(detected, 0);
  EXPECT_LE(detected - silent_at, 31 * kMs + kMs);
  EXPECT_GE(detected - silent_at, 20 * kMs) << "not before the timeout";
  EXPECT_FALSE(master_->status(0).heartbeat_lost);
  EXPECT_FALSE(master_->status(2).heartbeat_lost);
  EXPECT_EQ(master_->status(1).heartbeat_losses, 1u);
}

TEST_F(MasterRig, DrivesStopWhenTheMasterDies) {
  boot("master-dies", 2);
  std::vector<cia402::Drive> drives(2, cia402::Drive(cia402::DriveConfig{}));
  for (int k = 0; k < 20; ++k)
    cycle([&] {
      for (std::size_t i = 0; i < 2; ++i) {
        cia402::DriveCommand c;
        c.request = cia402::DriveRequest::kOperationEnabled;
        drives[i].write(c, master_->feedback(i), master_->command(i));
      }
    });
  ASSERT_EQ(rig_->slaves.at(0).power(), cia402::PowerState::kOperationEnabled);
  // The host goes away: no more frames at all. The drives' consumers (50 ms) trip.
  for (int k = 0; k < 80; ++k) {
    rig_->slaves.pump(rig_->now);
    rig_->now += kMs;
  }
  EXPECT_TRUE(rig_->slaves.at(0).master_lost());
  EXPECT_EQ(rig_->slaves.at(0).power(), cia402::PowerState::kFault);
  EXPECT_EQ(rig_->slaves.at(1).power(), cia402::PowerState::kFault);
}

TEST_F(MasterRig, EmcyIsLoggedAndDecoded) {
  boot("master-emcy", 2);
  for (int k = 0; k < 5; ++k) cycle();
  rig_->slaves.at(1).inject_fault(0x2310, rig_->now, rig_->slave_bus);
  for (int k = 0; k < 5; ++k) cycle();
  ASSERT_EQ(master_->emcy_log_size(), 1u);
  const EmcyMessage& m = master_->emcy_log(0);
  EXPECT_EQ(m.node, 2);
  EXPECT_EQ(m.error_code, 0x2310);
  EXPECT_TRUE(master_->status(1).emcy_active);
  EXPECT_EQ(describe(m),
            "node 2 EMCY 0x2310 continuous over-current; register 0x03 (generic, current); "
            "manufacturer 00 00 00 00 00");
  const auto fb = cia402::Drive().read(master_->feedback(1));
  EXPECT_EQ(fb.state, cia402::PowerState::kFault);
}

// CiA 301: 0x8140 "recovered from bus off" says the node is back, 0x0000 or an error register of
// 0 that nothing is wrong any more; neither is an active emergency. last_emcy still reports it.
TEST_F(MasterRig, EmcyActiveIgnoresRecoveredFromBusOffAndClearsOnRegisterZero) {
  boot("master-emcy-active", 1);
  for (int k = 0; k < 5; ++k) cycle();
  auto emcy_in = [&](std::uint16_t code, std::uint8_t reg) {
    rig_->slave_bus.send(make_emcy(1, code, reg, {}, rig_->now));
    rig_->slave_bus.flush();
    cycle();
    EXPECT_EQ(master_->status(0).last_emcy.error_code, code);
    return master_->status(0).emcy_active;
  };
  EXPECT_FALSE(emcy_in(0x8140, 0x11)) << "recovered from bus off, nothing active before";
  EXPECT_TRUE(emcy_in(0x2310, 0x03));
  EXPECT_TRUE(emcy_in(0x8140, 0x03)) << "the over-current is still there";
  EXPECT_FALSE(emcy_in(0x8140, 0x00)) << "register 0: nothing active any more";
  EXPECT_TRUE(emcy_in(0x4310, 0x09));
  EXPECT_FALSE(emcy_in(0x0000, 0x00)) << "error reset";
  EXPECT_TRUE(emcy_in(0x3210, 0x05));
  EXPECT_FALSE(emcy_in(0x3210, 0x00)) << "same code, register 0: the error has gone";
  EXPECT_EQ(master_->status(0).emcy_count, 8u);
}

TEST_F(MasterRig, BusOffStopsSendingAndRecoveryResumesTraffic) {
  boot("master-busoff", 2);
  for (int k = 0; k < 10; ++k) cycle();
  const std::uint64_t before = master_->status(0).tpdos_received;
  can::CanFrame e;
  e.id = can::err::kBusOff;
  e.len = 8;
  rig_->master_bus.inject_error_frame(e);
  for (int k = 0; k < 10; ++k) cycle();
  EXPECT_EQ(rig_->master_bus.state(), can::BusState::kBusOff);
  EXPECT_GE(master_->stats().tx_failures, 10u) << "sends refused at once, nothing queued";
  EXPECT_TRUE(master_->status(0).tpdo_stale) << "no SYNC → no TPDOs → the axis faults";
  EXPECT_TRUE(master_->status(0).comm_fault());
  e.id = can::err::kRestarted;
  rig_->master_bus.inject_error_frame(e);
  for (int k = 0; k < 10; ++k) cycle();
  EXPECT_EQ(rig_->master_bus.state(), can::BusState::kErrorActive);
  EXPECT_GT(master_->status(0).tpdos_received, before + 10) << "traffic resumed";
  master_->clear_comm_fault(0);
  cycle();
  EXPECT_FALSE(master_->status(0).comm_fault());
  EXPECT_EQ(rig_->master_bus.counters().restarts, 1u);
}

// TPDOs that stop while the node stays alive: a fault after exactly tpdo_timeout_syncs
// unanswered SYNCs, not one earlier; the bus's setting, not a constant.
TEST_F(MasterRig, TpdoTimeoutCountsUnansweredSyncs) {
  for (const std::uint32_t limit : {3u, 7u}) {
    boot("master-tpdo-timeout-" + std::to_string(limit), 1);
    cfg_.tpdo_timeout_syncs = limit;
    master_ = std::make_unique<Master>(cfg_, rig_->master_bus, 0.001);
    for (int k = 0; k < 10; ++k) cycle();
    ASSERT_FALSE(master_->status(0).comm_fault());
    // The slave hears nothing for a while (no pump): SYNCs go out, no TPDO comes back.
    const auto mute_cycle = [&] {
      master_->process_rx(rig_->now);
      master_->send_cycle(rig_->now);
      rig_->now += kMs;
    };
    mute_cycle();  // the SYNC of the last pumped cycle is still owed one answer
    for (std::uint32_t k = 0; k < limit; ++k) mute_cycle();
    EXPECT_FALSE(master_->status(0).tpdo_stale) << limit << " SYNCs unanswered is allowed";
    mute_cycle();
    master_->process_rx(rig_->now);
    EXPECT_TRUE(master_->status(0).tpdo_stale) << limit + 1 << " unanswered is a fault";
    EXPECT_FALSE(master_->status(0).heartbeat_lost) << "the node itself is still alive";
    EXPECT_EQ(master_->status(0).tpdo_stalls, 1u);
    // Forgiven only once TPDOs answer again, and then the node is without fault.
    EXPECT_FALSE(master_->clear_tpdo_stale(0)) << "still stalled";
    EXPECT_TRUE(master_->status(0).tpdo_stale);
    for (int k = 0; k < 3; ++k) cycle();
    EXPECT_TRUE(master_->clear_tpdo_stale(0));
    EXPECT_FALSE(master_->status(0).comm_fault());
  }
}

TEST_F(MasterRig, LateSyncIsCounted) {
  boot("master-latesync", 1);
  for (int k = 0; k < 5; ++k) cycle();
  rig_->now += 2 * kMs;  // the loop overran by two periods
  for (int k = 0; k < 5; ++k) cycle();
  EXPECT_EQ(master_->sync().late(), 1u);
  EXPECT_EQ(master_->sync().max_interval_ns(), 3 * kMs);
}

TEST_F(MasterRig, CycleAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  boot("master-alloc", 6);
  for (int k = 0; k < 10; ++k) cycle();
  test::AllocationCounter c;
  for (int k = 0; k < 100; ++k) {
    master_->process_rx(rig_->now);
    master_->send_cycle(rig_->now);
    rig_->now += kMs;
  }
  EXPECT_EQ(c.count(), 0u);
}

// Recovery: one node rebooted (its configuration gone) is booted again by the master — the
// start-up's steps and SDO writes for it alone — while the other nodes keep their RPDOs, SYNC and
// TPDOs every cycle; then its monitoring starts afresh. Nothing of it allocates.
TEST_F(MasterRig, RebootsOneNodeWhileTheOthersCycleOn) {
  boot("master-reboot", 3);
  for (int k = 0; k < 20; ++k) cycle();
  // Node 2 resets its communication (its PDO mapping, heartbeat times gone): a boot-up arrives.
  rig_->master_bus.send(make_nmt_command(NmtCommand::kResetCommunication, 2, rig_->now));
  rig_->master_bus.flush();
  for (int k = 0; k < 5; ++k) cycle();
  ASSERT_TRUE(master_->status(1).rebooted);
  EXPECT_TRUE(master_->status(1).comm_fault());
  EXPECT_TRUE(master_->needs_reboot(1));
  EXPECT_FALSE(master_->needs_reboot(0));
  EXPECT_FALSE(master_->needs_reboot(2));
  EXPECT_NE(rig_->slaves.at(1).get_u32(0x1017, 0), 10u) << "the heartbeat time is gone";
  EXPECT_FALSE(master_->clear_tpdo_stale(1)) << "a reset alone cannot forgive a reboot";

  const std::uint64_t syncs0 = rig_->slaves.at(0).syncs(), syncs2 = rig_->slaves.at(2).syncs();
  const std::uint64_t tpdos0 = master_->status(0).tpdos_received;
  const std::uint64_t tpdos2 = master_->status(2).tpdos_received;
  master_->start_reboot(1, rig_->now);
  EXPECT_TRUE(master_->status(1).rebooting);
  std::size_t allocations = 0;
  int cycles = 0;
  for (; cycles < 1000 && master_->reboot_result(1) == RebootResult::kRunning; ++cycles) {
    {
      test::AllocationCounter c;
      master_->process_rx(rig_->now);
      master_->send_cycle(rig_->now);
      allocations += c.count();
    }
    rig_->slaves.pump(rig_->now);
    rig_->now += kMs;
    EXPECT_FALSE(master_->status(0).comm_fault()) << "cycle " << cycles;
    EXPECT_FALSE(master_->status(2).comm_fault()) << "cycle " << cycles;
  }
  ASSERT_EQ(master_->reboot_result(1), RebootResult::kOk) << cycles << " cycles";
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u);
  }
  // The others heard every SYNC and answered each (two TPDOs per SYNC).
  EXPECT_EQ(rig_->slaves.at(0).syncs() - syncs0, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(rig_->slaves.at(2).syncs() - syncs2, static_cast<std::uint64_t>(cycles));
  const auto answered = 2u * static_cast<std::uint64_t>(cycles - 1);
  EXPECT_GE(master_->status(0).tpdos_received - tpdos0, answered);
  EXPECT_GE(master_->status(2).tpdos_received - tpdos2, answered);
  // Node 2 configured again, operational, trusted, counted.
  const test::TestSlave& s = rig_->slaves.at(1);
  EXPECT_EQ(s.nmt(), NmtState::kOperational);
  EXPECT_EQ(s.get_u32(0x1017, 0), 10u);
  EXPECT_EQ(s.get_u32(0x1A00, 0), 3u);
  EXPECT_EQ(s.get_u32(0x1016, 1), (127u << 16) | 50u);
  const NodeStatus& st = master_->status(1);
  EXPECT_FALSE(st.comm_fault());
  EXPECT_FALSE(st.rebooting);
  EXPECT_EQ(st.reboots, 1u);
  EXPECT_FALSE(master_->needs_reboot(1));
  EXPECT_GE(st.last_tpdo_ns, 0) << "done once a fresh TPDO came in";
  char line[256];
  master_->format_reboot_report(1, line, sizeof line);
  EXPECT_EQ(std::string(line).rfind("bus can0 node 2 (joint2): operational after", 0), 0u) << line;
  std::printf("re-boot of one node: %d cycles of 1 ms\n", cycles);
  // Fresh monitoring: it stays quiet while the node answers, and sees a new loss in time.
  for (int k = 0; k < 100; ++k) cycle();
  EXPECT_FALSE(master_->status(1).comm_fault());
  rig_->slaves.at(1).set_silent(true);
  int detected = -1;
  for (int k = 0; k < 60 && detected < 0; ++k) {
    cycle();
    if (master_->status(1).heartbeat_lost) detected = k;
  }
  EXPECT_GE(detected, 20) << "heartbeat watched again, with its 30 ms timeout";
  EXPECT_TRUE(master_->needs_reboot(1));
}

TEST_F(MasterRig, RebootOfANodeThatDoesNotAnswerNamesTheFailingStep) {
  boot("master-reboot-fails", 2);
  for (int k = 0; k < 20; ++k) cycle();
  rig_->slaves.at(1).set_silent(true);
  for (int k = 0; k < 50; ++k) cycle();
  ASSERT_TRUE(master_->status(1).heartbeat_lost);
  ASSERT_TRUE(master_->needs_reboot(1));
  const std::int64_t started = rig_->now;
  master_->start_reboot(1, rig_->now);
  for (int k = 0; k < 1000 && master_->reboot_result(1) == RebootResult::kRunning; ++k) cycle();
  ASSERT_EQ(master_->reboot_result(1), RebootResult::kFailed);
  EXPECT_NEAR(static_cast<double>(rig_->now - started) * 1e-9, 0.2, 0.005) << "its boot_up_s";
  char line[256];
  master_->format_reboot_report(1, line, sizeof line);
  EXPECT_STREQ(line,
               "bus can0 node 2 (joint2): failed at wait for boot-up: no boot-up message (0x702) "
               "within 0.2 s after NMT reset communication");
  EXPECT_TRUE(master_->status(1).comm_fault());
  EXPECT_FALSE(master_->status(1).rebooting);
  EXPECT_FALSE(master_->status(0).comm_fault()) << "the other node was never disturbed";
}

// Back from bus-off the nodes' state is unknown: each is a fault until its heartbeat is heard
// again; a bus-off longer than the heartbeat timeout leaves every node to be re-booted.
TEST_F(MasterRig, BackFromBusOffEveryNodeMustBeHeardAgain) {
  boot("master-busoff-recheck", 2);
  for (int k = 0; k < 20; ++k) cycle();
  can::CanFrame e;
  e.len = 8;
  const auto bus_off_for = [&](int cycles) {
    e.id = can::err::kBusOff;
    rig_->master_bus.inject_error_frame(e);
    for (int k = 0; k < cycles; ++k) cycle();
    e.id = can::err::kRestarted;
    rig_->master_bus.inject_error_frame(e);
    master_->process_rx(rig_->now);
  };
  bus_off_for(10);  // shorter than the 30 ms heartbeat timeout
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(master_->status(i).unheard_since_bus_off) << i;
    EXPECT_TRUE(master_->status(i).comm_fault()) << i;
    EXPECT_FALSE(master_->needs_reboot(i)) << i;
  }
  master_->send_cycle(rig_->now);
  rig_->slaves.pump(rig_->now);
  rig_->now += kMs;
  for (int k = 0; k < 15; ++k) cycle();  // heartbeats every 10 ms
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_FALSE(master_->status(i).unheard_since_bus_off) << i;
    EXPECT_TRUE(master_->clear_tpdo_stale(i)) << i;
  }
  bus_off_for(50);  // longer: every heartbeat was lost meanwhile
  for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(master_->needs_reboot(i)) << i;
}

TEST(Master, BadConfigurationListsEveryProblem) {
  can::LoopbackBus bus("master-badcfg");
  BusConfig cfg = test::cia402_bus("can0", 2);
  cfg.nodes[1].id = 1;
  cfg.nodes[0].tpdos[0].entries.push_back({0x606C, 0, 32, true});
  try {
    Master m(cfg, bus, 0.001);
    FAIL() << "accepted a bad configuration";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("node 1 listed twice"), std::string::npos) << what;
    EXPECT_NE(what.find("TPDO1 of node 1: 12 bytes mapped"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jointd::canopen
