// jointctl canopen scan / sdo / monitor end to end: a forked process serves a test slave set on
// the cannelloni UDP transport (127.0.0.1), the command runs in this process against it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "drivers/can/udp_bus.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/drivers/support/ready_pipe.hpp"
#include "tests/drivers/support/udp_slave_server.hpp"
#include "cli/args.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"
#include "tests/support/cycle_clock.hpp"

namespace jointd {
namespace {

using test::mono_ns;

[[noreturn]] void serve_slaves(std::uint16_t local, std::uint16_t remote, int ready_fd) {
  test::UdpSlaveServerOptions o;
  o.ready_fd = ready_fd;
  o.local_port = local;
  o.remote_port = remote;
  for (std::uint8_t n : {2, 5, 9}) {
    test::TestSlaveOptions so;
    so.node = n;
    so.device_name = "udp servo " + std::to_string(n);
    so.serial = 7000u + n;
    so.heartbeat_ms = 20;
    o.slaves.push_back(so);
  }
  _exit(test::run_udp_slave_server(o));
}

class JointctlCanopen : public ::testing::Test {
 protected:
  void SetUp() override {
    // Kernel-chosen ports: parallel ctest runs (also from other build dirs) never collide.
    master_port_ = test::free_udp_port();
    slave_port_ = test::free_udp_port();
    ASSERT_TRUE(master_port_ && slave_port_ && master_port_ != slave_port_);
    test::ReadyPipe ready;
    ASSERT_TRUE(ready.ok());
    child_ = fork();
    ASSERT_GE(child_, 0);
    if (child_ == 0) serve_slaves(slave_port_, master_port_, ready.write_end());
    ASSERT_TRUE(ready.wait(std::chrono::seconds(10))) << "the slave server did not bind";
  }
  void TearDown() override {
    kill(child_, SIGKILL);
    waitpid(child_, nullptr, 0);
  }
  int run(std::vector<std::string> words) {
    words.insert(words.begin() + 1, {"--bus", "udp://127.0.0.1:" + std::to_string(slave_port_) +
                                                  "?local=" + std::to_string(master_port_)});
    cli::Args args(words);
    std::istringstream in;
    out_.str("");
    err_.str("");
    try {
      return tools::run_canopen(args, in, out_, err_);
    } catch (const cli::UsageError& e) {
      err_ << e.what();
      return 2;
    }
  }
  pid_t child_ = -1;
  std::uint16_t master_port_ = 0, slave_port_ = 0;
  std::ostringstream out_, err_;
};

TEST_F(JointctlCanopen, ScanFindsEveryNodeWithDeviceTypes) {
  const auto t0 = mono_ns();
  ASSERT_EQ(run({"scan", "--json"}), 0) << err_.str();
  const double took = static_cast<double>(mono_ns() - t0) * 1e-9;
  EXPECT_LT(took, 2.0) << "125 absent nodes time out in parallel";
  const auto v = json::parse(out_.str());
  ASSERT_TRUE(v) << out_.str();
  const auto& nodes = v->at("nodes");
  ASSERT_EQ(nodes.size(), 3u) << out_.str();
  const std::uint8_t ids[] = {2, 5, 9};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(nodes[i].at("node").get<double>(), ids[i]);
    EXPECT_EQ(nodes[i].at("device_type").get<std::string>(), "0x00020192");
    EXPECT_EQ(nodes[i].at("profile").get<double>(), 402);
    EXPECT_EQ(nodes[i].at("device_name").get<std::string>(), "udp servo " + std::to_string(ids[i]));
    EXPECT_EQ(nodes[i].at("identity").at("serial").get<std::string>(),
              "0x00001B" + std::string(ids[i] == 9   ? "61"
                                       : ids[i] == 5 ? "5D"
                                                     : "5A"));
    EXPECT_EQ(nodes[i].at("nmt").get<std::string>(), "pre-operational");
  }
  EXPECT_EQ(v->at("asked").get<double>(), 127);
}

TEST_F(JointctlCanopen, ScanOfAbsentNodesTimesOutCleanly) {
  const auto t0 = mono_ns();
  EXPECT_EQ(run({"scan", "--nodes", "20-22,100", "--timeout", "0.1", "--listen", "0"}), 1);
  const double took = static_cast<double>(mono_ns() - t0) * 1e-9;
  EXPECT_GE(took, 0.1);
  EXPECT_LT(took, 0.6);
  EXPECT_NE(out_.str().find("0 of 4 nodes answered"), std::string::npos) << out_.str();
  EXPECT_NE(err_.str().find("no node answered"), std::string::npos);
}

TEST_F(JointctlCanopen, SdoReadWriteAndAbort) {
  ASSERT_EQ(run({"sdo", "read", "5", "0x1008"}), 0) << err_.str();
  EXPECT_NE(out_.str().find("node 5 0x1008:0 = \"udp servo 5\""), std::string::npos) << out_.str();
  ASSERT_EQ(run({"sdo", "write", "5", "0x1017", "250", "--type", "u16"}), 0)
      << err_.str() << out_.str();
  ASSERT_EQ(run({"sdo", "read", "5", "0x1017:0", "--json"}), 0) << err_.str();
  const auto v = json::parse(out_.str());
  ASSERT_TRUE(v) << out_.str();
  EXPECT_EQ(v->at("value").get<double>(), 250);
  EXPECT_EQ(v->at("bytes").get<std::string>(), "FA 00");
  EXPECT_EQ(run({"sdo", "read", "5", "0x1234"}), 1);
  EXPECT_NE(err_.str().find("SDO abort 0x06020000 object does not exist"), std::string::npos)
      << err_.str();
  EXPECT_EQ(run({"sdo", "read", "44", "0x1000", "--timeout", "0.05", "--retries", "0"}), 1);
  EXPECT_NE(err_.str().find("no SDO response"), std::string::npos) << err_.str();
  EXPECT_EQ(run({"sdo", "write", "5", "0x6060", "300", "--type", "i8"}), 2);
  EXPECT_NE(err_.str().find("value '300' is not an integer in -128..127"), std::string::npos)
      << err_.str();
}

// Indices are hex with or without 0x, sub-indices decimal or 0x (candump / cansend habits): all
// of these read the identity's serial number, 0x1018:4 (7000 + node). Before, "1018:4" read
// object 1018 decimal = 0x03FA.
TEST_F(JointctlCanopen, ObjectIndicesAreHexSubIndicesDecimalOrHex) {
  for (const char* object : {"1018:4", "0x1018:4", "1018:0x04", "0x1018:0x4"}) {
    ASSERT_EQ(run({"sdo", "read", "5", object, "--json"}), 0) << object << ": " << err_.str();
    const auto v = json::parse(out_.str());
    ASSERT_TRUE(v) << out_.str();
    EXPECT_EQ(v->at("index").get<std::string>(), "0x1018") << object;
    EXPECT_EQ(v->at("sub").get<double>(), 4) << object;
    EXPECT_EQ(v->at("value").get<double>(), 7005) << object;
  }
  // 0x6041 written in decimal: refused with both readings, nothing sent (usage error, exit 2).
  EXPECT_EQ(run({"sdo", "write", "5", "4119", "100", "--type", "u16"}), 1)
      << "4 digits are hex: 0x4119 exists on no slave, so this one is an SDO abort";
  EXPECT_NE(err_.str().find("node 5 0x4119:0: SDO abort 0x06020000"), std::string::npos)
      << err_.str();
  EXPECT_EQ(run({"sdo", "write", "5", "24641:0", "100", "--type", "u16"}), 2);
  EXPECT_NE(err_.str().find("indices are always hex"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("that is 0x6041"), std::string::npos) << err_.str();
}

// jointd holds the master's port (here a bus in this process, run by a thread as jointd's loop
// would): monitor and scan listen as a read-only tap; sdo, which must send, is refused with why.
TEST_F(JointctlCanopen, ABusAnotherProcessHoldsIsTappedReadOnly) {
  std::string e;
  auto holder = can::UdpBus::open({"127.0.0.1", slave_port_, master_port_}, &e);
  ASSERT_TRUE(holder) << e;
  std::atomic<bool> done{false};
  std::thread cycle([&] {
    can::CanFrame f;
    while (!done) {
      while (holder->receive(f, mono_ns()) == can::BusResult::kOk) {
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  });
  EXPECT_EQ(run({"monitor", "--duration", "0.3", "--json"}), 0) << err_.str();
  EXPECT_NE(err_.str().find("listening as a read-only tap"), std::string::npos) << err_.str();
  int heartbeats = 0;
  std::istringstream lines(out_.str());
  std::string line;
  while (std::getline(lines, line))
    if (json::parse(line)->at("kind").get<std::string>() == "heartbeat") ++heartbeats;
  EXPECT_GE(heartbeats, 3 * 10) << "3 nodes at 20 ms for 0.3 s, forwarded by the holder";

  ASSERT_EQ(run({"scan", "--json", "--listen", "0.3"}), 0) << err_.str();
  const auto v = json::parse(out_.str());
  ASSERT_TRUE(v) << out_.str();
  EXPECT_NE(v->at("passive").get<std::string>().find("read-only tap"), std::string::npos);
  const auto& nodes = v->at("nodes");
  ASSERT_EQ(nodes.size(), 3u) << out_.str();
  EXPECT_EQ(nodes[1].at("node").get<double>(), 5);
  EXPECT_EQ(nodes[1].at("nmt").get<std::string>(), "pre-operational");

  EXPECT_EQ(run({"sdo", "read", "5", "1018:4"}), 1) << "bus unavailable is not a usage error";
  EXPECT_NE(err_.str().find("has to send, which a read-only tap never does"), std::string::npos)
      << err_.str();
  done = true;
  cycle.join();
  EXPECT_EQ(holder->counters().rx_malformed, 0u) << "tap requests are not bad input";
}

TEST_F(JointctlCanopen, ALoopbackBusCannotBeTappedAndSaysWhy) {
  cli::Args args({"monitor", "--bus", "loopback://rig?tap=1", "--duration", "0.1"});
  std::istringstream in;
  EXPECT_EQ(tools::run_canopen(args, in, out_, err_), 1);
  EXPECT_NE(err_.str().find("lives inside one process"), std::string::npos) << err_.str();
}

TEST_F(JointctlCanopen, MonitorDecodesLiveFramesAndTraces) {
  const std::string pcap = std::string(JOINTD_BINARY_DIR) + "/jointctl_monitor_test_" +
                           std::to_string(getpid()) + ".pcap";  // one per process
  ASSERT_EQ(run({"monitor", "--duration", "0.3", "--json", "--trace", pcap}), 0) << err_.str();
  int heartbeats = 0, lines = 0;
  std::istringstream s(out_.str());
  std::string line;
  while (std::getline(s, line)) {
    ++lines;
    const auto v = json::parse(line);
    ASSERT_TRUE(v) << line;
    if (v->at("kind").get<std::string>() == "heartbeat") {
      ++heartbeats;
      // The slaves start with their boot-up message (the monitor may start before it goes out),
      // then report pre-operational.
      const std::string text = v->at("text").get<std::string>();
      EXPECT_TRUE(text.find("pre-operational") != std::string::npos ||
                  text.find("boot-up") != std::string::npos)
          << text;
    }
  }
  EXPECT_GE(heartbeats, 3 * 10) << "3 nodes at 20 ms for 0.3 s";
  std::ifstream f(pcap, std::ios::binary | std::ios::ate);
  EXPECT_EQ(static_cast<long>(f.tellg()), 24 + 32L * lines);
  std::remove(pcap.c_str());
}

}  // namespace
}  // namespace jointd
