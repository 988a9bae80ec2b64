// The loopback-only rule checked on the wire: a packet capture on every interface (tshark -i any)
// while the bridge (in dds_bridge_helper) and a client exchange status, info, a command and its
// ack. Every UDP packet of the domain's port range must have loopback at both ends, and the
// capture must have seen that traffic at all. SKIPPED where tshark is missing or cannot capture
// (needs root or CAP_NET_RAW).
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>

#include <sstream>
#include <string>
#include <vector>

#include "protocol/dds/convert.hpp"
#include "tests/daemon/dds/fake_port.hpp"
#include "tests/support/subprocess.hpp"
#include "tools/dds_client.hpp"

namespace jointd::dds {
namespace {

constexpr const char* kTshark = "/usr/bin/tshark";

TEST(DdsLoopbackCapture, NoPacketLeavesLoopback) {
  if (access(kTshark, X_OK) != 0) GTEST_SKIP() << "no " << kTshark;
  const int domain = test::unique_domain();
  const int first_port = 7400 + 250 * domain;  // RTPS: every port of the domain is in here
  test::Subprocess capture(
      kTshark,
      {"-i", "any", "-n", "-f",
       "udp portrange " + std::to_string(first_port) + "-" + std::to_string(first_port + 249), "-T",
       "fields", "-e", "ip.src", "-e", "ip.dst", "-l"});
  // tshark says so once its capture runs (or why it cannot: then it exits and the test skips).
  if (!capture.wait_for_stderr("Capturing on", std::chrono::seconds(30))) {
    const auto r = capture.finish("", std::chrono::seconds(5));
    GTEST_SKIP() << "tshark cannot capture here: " << r.err;
  }
  std::vector<std::string> seen;  // capture lines read while the traffic runs
  {
    test::Subprocess helper(DDS_BRIDGE_HELPER_PATH, {std::to_string(domain)});
    ASSERT_EQ(helper.read_line(std::chrono::seconds(10)), std::optional<std::string>("ready"));
    ParticipantOptions o;
    o.domain_id = domain;
    tools::DdsClient client(o);
    const auto deadline = tools::Clock::now() + std::chrono::seconds(3);
    ASSERT_TRUE(client.wait_ready_for_commands(deadline));
    jointd_msgs::Status s;
    ASSERT_TRUE(client.next_status(s, deadline));
    protocol::Command c;
    c.id = tools::fresh_command_id();
    c.kind = protocol::CommandKind::kEnable;
    client.send(to_msg(c));
    ASSERT_TRUE(client.wait_ack(c.id, deadline));
    // The capture may start seeing packets a little after it says it runs: the helper goes on
    // publishing (status, discovery) until the capture has shown traffic, or 20 s.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (seen.size() <= 10 && std::chrono::steady_clock::now() < until)
      if (auto line = capture.read_line(std::chrono::seconds(1))) seen.push_back(*line);
    helper.finish("", std::chrono::seconds(5));
  }
  capture.send_signal(SIGINT);  // tshark writes what it captured and exits 0
  const auto r = capture.finish("", std::chrono::seconds(10));
  if (r.exit_code != 0) GTEST_SKIP() << "tshark cannot capture here: " << r.err;
  int loopback = 0;
  std::vector<std::string> other;
  std::string all;
  for (const std::string& line : seen) all += line + "\n";
  std::istringstream lines(all + r.out);
  for (std::string line; std::getline(lines, line);) {
    const auto tab = line.find('\t');
    const std::string src = line.substr(0, tab);
    const std::string dst = tab == std::string::npos ? "" : line.substr(tab + 1);
    if (src.starts_with("127.") && dst.starts_with("127."))
      ++loopback;
    else
      other.push_back(line);
  }
  EXPECT_GT(loopback, 10) << "the capture did not see the DDS traffic:\n" << r.err;
  EXPECT_TRUE(other.empty()) << other.size()
                             << " packets with a non-loopback end, first: " << other.front();
}

}  // namespace
}  // namespace jointd::dds
