// The daemon's side and the rig's side in two processes over the cannelloni UDP transport, in
// real time: boot by SDO, then 300 cycles at 1 kHz with PDOs both ways.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "drivers/can/udp_bus.hpp"
#include "drivers/canopen/boot_sequence.hpp"
#include "drivers/canopen/master.hpp"
#include "tests/drivers/support/fixtures.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/drivers/support/ready_pipe.hpp"
#include "tests/drivers/support/udp_slave_server.hpp"
#include "tests/support/cycle_clock.hpp"

namespace jointd::canopen {
namespace {

using test::mono_ns;

TEST(MasterOverUdp, BootsAndCyclesAgainstSlavesInAnotherProcess) {
  const std::uint16_t master_port = test::free_udp_port(), slave_port = test::free_udp_port();
  ASSERT_TRUE(master_port && slave_port && master_port != slave_port);
  test::ReadyPipe ready;
  ASSERT_TRUE(ready.ok());
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    test::UdpSlaveServerOptions o;
    o.ready_fd = ready.write_end();
    o.local_port = slave_port;
    o.remote_port = master_port;
    o.duration_s = 10;
    for (std::uint8_t n = 1; n <= 3; ++n) {
      test::TestSlaveOptions s;
      s.node = n;
      o.slaves.push_back(s);
    }
    _exit(test::run_udp_slave_server(o));
  }
  ASSERT_TRUE(ready.wait(std::chrono::seconds(10))) << "the slave server did not bind";
  std::string e;
  can::UdpBusOptions uo;
  uo.local_port = master_port;
  uo.remote_port = slave_port;
  auto bus = can::UdpBus::open(uo, &e);
  ASSERT_TRUE(bus) << e;
  BusConfig cfg = test::cia402_bus("can0", 3);
  for (NodeConfig& n : cfg.nodes) {
    n.timeouts.sdo_s = 0.1;  // real time, a loaded machine
    n.heartbeat_timeout_s = 0.2;
    n.master_timeout_s = 0.3;
  }
  BootSequence seq(cfg);
  const std::int64_t boot_end = mono_ns() + 5'000'000'000;
  while (!seq.finished() && mono_ns() < boot_end) {
    const std::int64_t now = mono_ns();
    can::CanFrame f;
    while (bus->receive(f, now) == can::BusResult::kOk) seq.on_frame(f, now);
    seq.step(now, *bus);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ASSERT_TRUE(seq.all_ok()) << seq.report_text();
  Master master(cfg, *bus, 0.001);
  std::vector<cia402::Drive> drives(3);
  test::CycleClock clock(1'000'000);
  for (int k = 0; k < 300; ++k) {
    const std::int64_t now = clock.wait();
    master.process_rx(now);
    for (std::size_t i = 0; i < 3; ++i) {
      cia402::DriveCommand c;
      c.request = cia402::DriveRequest::kOperationEnabled;
      c.position = 0.001 * k;
      drives[i].write(c, master.feedback(i), master.command(i));
    }
    master.send_cycle(now);
  }
  // The last SYNC's answers: in once every drive reports the last target (1 s at most).
  const auto all_in = [&] {
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs(drives[i].read(master.feedback(i)).position - 0.299) > 0.02) return false;
    return true;
  };
  for (const std::int64_t end = mono_ns() + 1'000'000'000; mono_ns() < end;) {
    master.process_rx(mono_ns());
    if (all_in()) break;
    pollfd p{bus->wait_fd(), POLLIN, 0};
    poll(&p, 1, 1);
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(drives[i].read(master.feedback(i)).state, cia402::PowerState::kOperationEnabled) << i;
    EXPECT_GE(master.status(i).tpdos_received, 2u * 250) << "2 TPDOs per SYNC, most cycles";
    EXPECT_EQ(master.status(i).tpdo_errors, 0u);
    EXPECT_FALSE(master.status(i).heartbeat_lost);
    EXPECT_NEAR(drives[i].read(master.feedback(i)).position, 0.299, 0.02);
  }
  EXPECT_EQ(bus->counters().rx_malformed, 0u);
  EXPECT_GE(bus->datagrams_sent(), 300u);
}

}  // namespace
}  // namespace jointd::canopen
