#include "drivers/canopen/boot_sequence.hpp"

#include <gtest/gtest.h>

#include "drivers/canopen/sdo_abort.hpp"
#include "tests/drivers/support/fixtures.hpp"
#include "tests/support/alloc_counter.hpp"

namespace jointd::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

std::int64_t boot(test::VirtualRig& rig, BootSequence& seq) {
  return rig.run(
      kMs, 2'000 * kMs,
      [&](std::int64_t t) {
        can::CanFrame f;
        while (rig.master_bus.receive(f, t) == can::BusResult::kOk) seq.on_frame(f, t);
        seq.step(t, rig.master_bus);
      },
      [&] { return seq.finished(); });
}

TEST(BootSequence, SixDrivesConfiguredBySdoAndOperational) {
  test::VirtualRig rig("boot-six");
  rig.add_slaves(6);
  const BusConfig cfg = test::cia402_bus("can0", 6);
  BootSequence seq(cfg);
  const std::int64_t t = boot(rig, seq);
  ASSERT_TRUE(seq.all_ok()) << seq.report_text();
  EXPECT_LT(t, 500 * kMs);
  for (std::size_t i = 0; i < 6; ++i) {
    const test::TestSlave& s = rig.slaves.at(i);
    EXPECT_EQ(s.nmt(), NmtState::kOperational);
    const std::uint32_t n = s.node();
    EXPECT_EQ(s.get_u32(0x1400, 1), 0x200 + n) << "RPDO1 enabled with its COB-ID";
    EXPECT_EQ(s.get_u32(0x1400, 2), 1u);
    EXPECT_EQ(s.get_u32(0x1600, 0), 2u);
    EXPECT_EQ(s.get_u32(0x1600, 1), 0x60400010u);
    EXPECT_EQ(s.get_u32(0x1600, 2), 0x607A0020u);
    EXPECT_EQ(s.get_u32(0x1A00, 0), 3u);
    EXPECT_EQ(s.get_u32(0x1A00, 3), 0x60770010u);
    EXPECT_EQ(s.get_u32(0x1017, 0), 10u);
    EXPECT_EQ(s.get_u32(0x1016, 1), (127u << 16) | 50u);
    EXPECT_EQ(s.get_u32(0x6060, 0), 8u) << "CSP";
    EXPECT_EQ(s.get_u32(0x605A, 0), 2u);
    EXPECT_EQ(s.get_u32(0x605E, 0), 2u);
  }
  const auto r = seq.reports();
  EXPECT_EQ(r[2].device_type, 0x00020192u);
  EXPECT_NE(seq.report_text().find("node 3 (joint3): operational after"), std::string::npos);
}

TEST(BootSequence, MissingNodeFailsAtBootUpWithItsTimeout) {
  test::VirtualRig rig("boot-missing");
  rig.add_slaves(2);
  BusConfig cfg = test::cia402_bus("can0", 3);
  cfg.nodes[2].timeouts.boot_up_s = 0.25;
  BootSequence seq(cfg);
  const std::int64_t t = boot(rig, seq);
  ASSERT_TRUE(seq.finished());
  EXPECT_FALSE(seq.all_ok());
  const auto r = seq.reports();
  EXPECT_TRUE(r[0].ok && r[1].ok);
  EXPECT_FALSE(r[2].ok);
  EXPECT_EQ(r[2].failed_step, BootStep::kWaitBootUp);
  EXPECT_NEAR(static_cast<double>(t) * 1e-9, 0.25, 0.01) << "fails at its configured timeout";
  EXPECT_NE(
      seq.report_text().find(
          "node 3 (joint3): failed at wait for boot-up: no boot-up message (0x703) within 0.25 s"),
      std::string::npos)
      << seq.report_text();
}

TEST(BootSequence, WrongDeviceTypeIsReported) {
  test::VirtualRig rig("boot-devtype");
  test::TestSlaveOptions o;
  o.node = 1;
  o.device_type = 0x00000191;  // CiA 401 I/O module, not a drive
  rig.slaves.add(o);
  BootSequence seq(test::cia402_bus("can0", 1));
  boot(rig, seq);
  const auto r = seq.reports();
  ASSERT_FALSE(r[0].ok);
  EXPECT_EQ(r[0].failed_step, BootStep::kReadDeviceType);
  EXPECT_NE(r[0].detail.find("device type 0x00000191 does not match the configured 0x00000192"),
            std::string::npos)
      << r[0].detail;
}

TEST(BootSequence, SdoAbortDuringConfigurationNamesObjectAndCode) {
  test::VirtualRig rig("boot-abort");
  rig.add_slaves(1);
  BusConfig cfg = test::cia402_bus("can0", 1);
  cfg.nodes[0].tpdos[0].entries[2] = {0x1008, 0, 16, false};  // device name: not mappable
  BootSequence seq(cfg);
  boot(rig, seq);
  const auto r = seq.reports();
  ASSERT_FALSE(r[0].ok);
  EXPECT_EQ(r[0].failed_step, BootStep::kConfigure);
  EXPECT_NE(r[0].detail.find("writing TPDO1 mapping entry 3 (0x1A00:3): SDO abort 0x06040041 "
                             "object cannot be mapped to the PDO"),
            std::string::npos)
      << r[0].detail;
}

TEST(BootSequence, NodeThatStopsAnsweringTimesOutOnSdo) {
  test::VirtualRig rig("boot-sdo-timeout");
  rig.add_slaves(1);
  BusConfig cfg = test::cia402_bus("can0", 1);
  BootSequence seq(cfg);
  bool silenced = false;
  rig.run(
      kMs, 2'000 * kMs,
      [&](std::int64_t t) {
        can::CanFrame f;
        while (rig.master_bus.receive(f, t) == can::BusResult::kOk) seq.on_frame(f, t);
        seq.step(t, rig.master_bus);
        if (!silenced && seq.reports()[0].failed_step == BootStep::kConfigure) {
          rig.slaves.at(0).set_silent(true);
          silenced = true;
        }
      },
      [&] { return seq.finished(); });
  const auto r = seq.reports();
  ASSERT_FALSE(r[0].ok);
  EXPECT_EQ(r[0].failed_step, BootStep::kConfigure);
  EXPECT_NE(r[0].detail.find("no SDO response within 0.02 s (2 attempts)"), std::string::npos)
      << r[0].detail;
}

// One node again (a re-boot on reset_fault): only that node is reset and configured, the others
// keep running; nothing allocates, and the report line is in the start-up's words.
TEST(BootSequence, RestartsOneNodeAloneWithoutAllocating) {
  test::VirtualRig rig("boot-one-again");
  rig.add_slaves(3);
  const BusConfig cfg = test::cia402_bus("can0", 3);
  BootSequence first(cfg);
  boot(rig, first);
  ASSERT_TRUE(first.all_ok()) << first.report_text();
  BootSequence again(cfg);  // built at start-up; never start()ed
  std::size_t allocations = 0;
  again.restart_node(1, rig.now);
  const std::int64_t t0 = rig.now;
  rig.run(
      kMs, 2'000 * kMs,
      [&](std::int64_t t) {
        can::CanFrame f;
        while (rig.master_bus.receive(f, t) == can::BusResult::kOk) {
          test::AllocationCounter c;
          again.on_frame(f, t);
          allocations += c.count();
        }
        test::AllocationCounter c;
        again.send_due(t, rig.master_bus);
        allocations += c.count();
        rig.master_bus.flush();
      },
      [&] {
        return again.node_step(1) == BootStep::kDone || again.node_step(1) == BootStep::kFailed;
      });
  ASSERT_EQ(again.node_step(1), BootStep::kDone);
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u);
  }
  EXPECT_EQ(rig.slaves.at(1).nmt(), NmtState::kOperational);
  EXPECT_EQ(rig.slaves.at(0).nmt(), NmtState::kOperational);
  EXPECT_EQ(rig.slaves.at(2).nmt(), NmtState::kOperational);
  EXPECT_EQ(again.node_step(0), BootStep::kResetCommunication) << "never run";
  char line[256];
  again.format_node_report(1, line, sizeof line);
  EXPECT_EQ(std::string(line).rfind("bus can0 node 2 (joint2): operational after", 0), 0u) << line;
  EXPECT_LT(rig.now - t0, 200 * kMs);
  // A truncated report still ends in a NUL within the buffer.
  char small[12];
  EXPECT_EQ(again.format_node_report(1, small, sizeof small), sizeof small - 1);
  EXPECT_STREQ(small, "bus can0 no");
}

}  // namespace
}  // namespace jointd::canopen
