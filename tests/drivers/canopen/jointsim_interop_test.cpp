// The master against the rig's simulated drives (jointsim, written independently in rig/) in
// another process over UDP: boot by SDO from the same YAML, then cycles with PDOs both ways, and
// jointctl's scanner finds every node. Runs only where the jointsim target is built.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "config/canopen_loader.hpp"
#include "drivers/can/udp_bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "drivers/canopen/scanner.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/cycle_clock.hpp"

namespace jointd::canopen {
namespace {

using test::mono_ns;

class Jointsim : public ::testing::Test {
 protected:
  void SetUp() override {
    master_port_ = test::free_udp_port();
    sim_port_ = test::free_udp_port();
    uri_sim_ =
        "udp://127.0.0.1:" + std::to_string(master_port_) + "?local=" + std::to_string(sim_port_);
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    config_path_ = std::string(JOINTD_BINARY_DIR) + "/jointsim_interop_" + name + ".yaml";
    std::ofstream y(config_path_);
    // tpdo_timeout_syncs 25 (50 ms): on a loaded 2-core CI machine the other process can be
    // descheduled for tens of ms; this test is about the protocol (the count is master_test's).
    y << "canopen:\n  cycle_rate: 500\n  buses:\n    - name: can0\n      uri: " << uri_sim_
      << "\n      master_heartbeat: 0.05\n      tpdo_timeout_syncs: 25\n      drives:\n";
    for (int n = 1; n <= 3; ++n)
      y << "        - name: joint" << n << "\n          node: " << n
        << "\n          mode: csp\n          quick_stop_option: 2\n"
           "          heartbeat: {producer: 0.05, timeout: 0.3, master_timeout: 0.5}\n"
           "          boot: {sdo_timeout: 0.2, sdo_retries: 2}\n"
           "          scaling: {counts_per_rev: 4096, rated_torque: 1.0}\n"
           "          rpdo: [{number: 1, map: [controlword, target_position]}]\n"
           "          tpdo: [{number: 1, map: [statusword, position_actual, torque_actual]}]\n";
    y.close();
    const std::string exe = std::string(JOINTD_BINARY_DIR) + "/bin/jointsim";
    ASSERT_TRUE(sim_.start({exe, "--config", config_path_, "--bus", uri_sim_, "--quiet"}, jointd::test::Stdout::kInherit));
    // Its bus is bound and its nodes boot once it says so.
    ASSERT_TRUE(sim_.wait_for_stderr("jointsim: ready", 20)) << sim_.err();
    std::string e;
    can::UdpBusOptions o;
    o.local_port = master_port_;
    o.remote_port = sim_port_;
    bus_ = can::UdpBus::open(o, &e);
    ASSERT_TRUE(bus_) << e;
  }
  void TearDown() override {
    kill(sim_.pid(), SIGKILL);
    (void)sim_.wait_exit(5);
  }
  template <typename Step, typename Done>
  void run_until(Step step, Done done, double seconds) {
    const std::int64_t end = mono_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (!done() && mono_ns() < end) {
      step(mono_ns());
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  std::uint16_t master_port_ = 0, sim_port_ = 0;
  std::string uri_sim_, config_path_;
  test::Subprocess sim_;
  std::unique_ptr<can::UdpBus> bus_;
};

TEST_F(Jointsim, ScannerFindsEveryDrive) {
  ScanOptions o;
  o.nodes = {1, 2, 3, 4, 5};
  o.timing.timeout_ns = 200'000'000;
  Scanner scan(o);
  run_until(
      [&](std::int64_t now) {
        can::CanFrame f;
        while (bus_->receive(f, now) == can::BusResult::kOk) scan.on_frame(f, now);
        scan.step(now, *bus_);
      },
      [&] { return scan.finished(); }, 5);
  ASSERT_TRUE(scan.finished());
  const auto r = scan.results();
  ASSERT_EQ(r.size(), 3u);
  for (const ScanEntry& e : r) EXPECT_EQ(e.device_type & 0xFFFF, 0x0192u) << int(e.node);
}

TEST_F(Jointsim, BootsByItsConfigAndTakesCspSetpoints) {
  const config::CanopenConfig cfg = config::load_canopen(config_path_);
  BootSequence seq(cfg.buses[0]);
  run_until(
      [&](std::int64_t now) {
        can::CanFrame f;
        while (bus_->receive(f, now) == can::BusResult::kOk) seq.on_frame(f, now);
        seq.step(now, *bus_);
      },
      [&] { return seq.finished(); }, 10);
  ASSERT_TRUE(seq.all_ok()) << seq.report_text();
  Master master(cfg.buses[0], *bus_, 0.002);
  std::vector<cia402::Drive> drives;
  for (const auto& d : cfg.drives[0]) drives.emplace_back(d);
  test::CycleClock clock(2'000'000);
  for (int k = 0; k < 600; ++k) {
    const std::int64_t now = clock.wait();
    master.process_rx(now);
    for (std::size_t i = 0; i < drives.size(); ++i) {
      cia402::DriveCommand c;
      c.request = cia402::DriveRequest::kOperationEnabled;
      c.position = k < 100 ? 0.0 : 0.2 * std::min(1.0, (k - 100) / 300.0);
      drives[i].write(c, master.feedback(i), master.command(i));
    }
    master.send_cycle(now);
  }
  for (std::size_t i = 0; i < drives.size(); ++i) {
    const cia402::DriveFeedback fb = drives[i].read(master.feedback(i));
    EXPECT_EQ(fb.state, cia402::PowerState::kOperationEnabled) << i;
    // Protocol level: the drive takes our CSP targets (statusword bit 12) and its axis moves.
    // How well the simulated axis tracks is the rig's plant and loop tuning, not checked here.
    EXPECT_TRUE(fb.statusword & cia402::sw::kOpMode12) << std::hex << fb.statusword;
    EXPECT_GT(std::abs(fb.position), 0.01) << "axis " << i << " moved";
    EXPECT_GT(master.status(i).tpdos_received, 500u);
    EXPECT_FALSE(master.status(i).comm_fault());
  }
}

}  // namespace
}  // namespace jointd::canopen
