// End-to-end between two processes on 127.0.0.1: a forked child opens the mirror-image URI and
// echoes every frame back (id + 1, first byte + 1) in one datagram per batch.
#include "drivers/can/udp_bus.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "drivers/can/bus_uri.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/support/cycle_clock.hpp"

namespace jointd::can {
namespace {

using test::mono_ns;

// Child: echo until a frame with id 0x7FF arrives or 5 s pass.
[[noreturn]] void run_echo(std::uint16_t my_port, std::uint16_t peer_port) {
  std::string e;
  UdpBusOptions o;
  o.remote_port = peer_port;
  o.local_port = my_port;
  auto bus = UdpBus::open(o, &e);
  if (!bus) _exit(3);
  const std::int64_t end = mono_ns() + 5'000'000'000;
  CanFrame f;
  while (mono_ns() < end) {
    bool any = false;
    while (bus->receive(f, mono_ns()) == BusResult::kOk) {
      if (f.id == 0x7FF) _exit(bus->datagrams_received() > 0 ? 0 : 4);
      f.id += 1;
      f.data[0] = static_cast<std::uint8_t>(f.data[0] + 1);
      bus->send(f);
      any = true;
    }
    if (any) bus->flush();
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  _exit(5);
}

class UdpEcho : public ::testing::Test {
 protected:
  void start() {
    const std::uint16_t parent_port = test::free_udp_port();
    const std::uint16_t child_port = test::free_udp_port();
    ASSERT_TRUE(parent_port && child_port && parent_port != child_port);
    parent_port_ = parent_port;
    child_ = fork();
    ASSERT_GE(child_, 0);
    if (child_ == 0) run_echo(child_port, parent_port);
    std::string e;
    bus_ = open_bus(
        "udp://127.0.0.1:" + std::to_string(child_port) + "?local=" + std::to_string(parent_port),
        &e);
    ASSERT_TRUE(bus_) << e;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // child binds
  }
  int finish() {
    bus_->send(make_frame(0x7FF, {}));
    bus_->flush();
    int status = 0;
    waitpid(child_, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Waits up to 2 s for n frames.
  std::vector<CanFrame> collect(std::size_t n) {
    std::vector<CanFrame> out;
    const std::int64_t end = mono_ns() + 2'000'000'000;
    CanFrame f;
    while (out.size() < n && mono_ns() < end) {
      if (bus_->receive(f, mono_ns()) == BusResult::kOk)
        out.push_back(f);
      else
        std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    return out;
  }
  pid_t child_ = -1;
  std::uint16_t parent_port_ = 0;
  std::unique_ptr<Bus> bus_;
};

TEST_F(UdpEcho, CycleOfFramesTravelsInOneDatagramEachWay) {
  start();
  for (std::uint8_t i = 0; i < 13; ++i) {
    CanFrame f = make_frame(0x200u + i, {});
    f.len = 8;
    f.data[0] = i;
    ASSERT_EQ(bus_->send(f), BusResult::kOk);
  }
  ASSERT_EQ(bus_->flush(), BusResult::kOk);
  auto& udp = static_cast<UdpBus&>(*bus_);
  EXPECT_EQ(udp.datagrams_sent(), 1u);
  const auto got = collect(13);
  ASSERT_EQ(got.size(), 13u);
  for (std::uint8_t i = 0; i < 13; ++i) {
    EXPECT_EQ(got[i].id, 0x201u + i);
    EXPECT_EQ(got[i].data[0], i + 1);
  }
  EXPECT_EQ(udp.datagrams_received(), 1u) << "the echo's 13 frames came in one datagram";
  EXPECT_EQ(finish(), 0);
}

TEST_F(UdpEcho, FdFramesAndMalformedDatagramsAreHandled) {
  start();
  // Garbage straight at our port from a plain socket: dropped and counted, never fatal.
  const int raw = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(parent_port_);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::uint8_t garbage[][6] = {{1, 0, 0, 0, 1, 0}, {2, 0, 0, 0, 0, 0}, {2, 0, 0, 0, 5, 0}};
  for (const auto& g : garbage)
    sendto(raw, g, sizeof g, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  close(raw);
  CanFrame fd;
  fd.id = 0x181;
  fd.flags = kFd | kBrs;
  fd.len = 48;
  fd.data[0] = 9;
  fd.data[47] = 0x55;
  ASSERT_EQ(bus_->send(fd), BusResult::kOk);
  bus_->flush();
  const auto got = collect(1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].fd());
  EXPECT_EQ(got[0].len, 48);
  EXPECT_EQ(got[0].data[0], 10);
  EXPECT_EQ(got[0].data[47], 0x55);
  EXPECT_EQ(bus_->counters().rx_malformed, 3u);
  EXPECT_EQ(finish(), 0);
}

TEST(UdpBus, RefusesNonLoopbackAndReportsBindErrors) {
  std::string e;
  UdpBusOptions o;
  o.remote_host = "192.168.1.10";
  o.remote_port = 1;
  EXPECT_EQ(UdpBus::open(o, &e), nullptr);
  EXPECT_NE(e.find("not a 127.0.0.0/8 address"), std::string::npos) << e;
  UdpBusOptions a;
  a.remote_port = test::free_udp_port();
  a.local_port = test::free_udp_port();
  auto first = UdpBus::open(a, &e);
  ASSERT_TRUE(first) << e;
  EXPECT_EQ(UdpBus::open(a, &e), nullptr);
  EXPECT_NE(e.find("bind 127.0.0.1:" + std::to_string(a.local_port)), std::string::npos) << e;
  CanFrame f;
  EXPECT_EQ(first->receive(f, 0), BusResult::kWouldBlock) << "non-blocking when idle";
}

}  // namespace
}  // namespace jointd::can
