// End-to-end between two processes on 127.0.0.1: a forked child opens the mirror-image URI and
// echoes every frame back (id + 1, first byte + 1) in one datagram per batch.
#include "drivers/can/udp_bus.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "drivers/can/bus_uri.hpp"
#include "tests/drivers/support/free_port.hpp"
#include "tests/drivers/support/ready_pipe.hpp"
#include "tests/support/cycle_clock.hpp"

namespace jointd::can {
namespace {

using test::mono_ns;

// Child: echo until a frame with id 0x7FF arrives or 5 s pass.
[[noreturn]] void run_echo(std::uint16_t my_port, std::uint16_t peer_port, int ready_fd) {
  std::string e;
  UdpBusOptions o;
  o.remote_port = peer_port;
  o.local_port = my_port;
  auto bus = UdpBus::open(o, &e);
  if (!bus) _exit(3);
  test::ReadyPipe::signal(ready_fd);  // bound: the parent may send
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
    test::ReadyPipe ready;
    ASSERT_TRUE(ready.ok());
    child_ = fork();
    ASSERT_GE(child_, 0);
    if (child_ == 0) run_echo(child_port, parent_port, ready.write_end());
    std::string e;
    bus_ = open_bus(
        "udp://127.0.0.1:" + std::to_string(child_port) + "?local=" + std::to_string(parent_port),
        &e);
    ASSERT_TRUE(bus_) << e;
    ASSERT_TRUE(ready.wait(std::chrono::seconds(10))) << "the echo child did not bind";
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

// Read-only taps: jointd (the holder) and jointsim (its peer) exchange datagrams; a third bus
// opened with tap=1 on the holder's port hears both directions and sends nothing.
class UdpTap : public ::testing::Test {
 protected:
  void SetUp() override {
    holder_port_ = test::free_udp_port();
    peer_port_ = test::free_udp_port();
    std::string e;
    holder_ = UdpBus::open({"127.0.0.1", peer_port_, holder_port_}, &e);
    ASSERT_TRUE(holder_) << e;
    peer_ = UdpBus::open({"127.0.0.1", holder_port_, peer_port_}, &e);
    ASSERT_TRUE(peer_) << e;
  }
  // Opens a tap while a thread runs the holder's receive loop (the holder answers there, as
  // jointd's cycle would), then hands the holder back to this thread.
  std::unique_ptr<UdpBus> open_tap(std::string* e, UdpOpenError* code = nullptr) {
    std::atomic<bool> done{false};
    std::thread cycle([&] {
      CanFrame f;
      while (!done) {
        while (holder_->receive(f, mono_ns()) == BusResult::kOk) {
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
    });
    UdpBusOptions o{"127.0.0.1", peer_port_, holder_port_};
    o.tap = true;
    auto tap = UdpBus::open(o, e, code);
    done = true;
    cycle.join();
    return tap;
  }
  // Frames `bus` receives within 1 s, up to n.
  static std::vector<CanFrame> collect(UdpBus& bus, std::size_t n, UdpBus* pump = nullptr) {
    std::vector<CanFrame> out;
    const std::int64_t end = mono_ns() + 1'000'000'000;
    CanFrame f;
    while (out.size() < n && mono_ns() < end) {
      if (pump)
        while (pump->receive(f, mono_ns()) == BusResult::kOk) {
        }
      if (bus.receive(f, mono_ns()) == BusResult::kOk)
        out.push_back(f);
      else
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    return out;
  }
  std::uint16_t holder_port_ = 0, peer_port_ = 0;
  std::unique_ptr<UdpBus> holder_, peer_;
};

// A frame with these data bytes.
CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  const std::vector<std::uint8_t> b(bytes);
  return make_frame(id, b);
}

TEST_F(UdpTap, HearsBothDirectionsAndNeverSends) {
  std::string e;
  // Without tap=1 the holder's port is simply taken, and the error says how to listen.
  UdpOpenError code = UdpOpenError::kOk;
  EXPECT_EQ(UdpBus::open({"127.0.0.1", peer_port_, holder_port_}, &e, &code), nullptr);
  EXPECT_EQ(code, UdpOpenError::kAddressInUse);
  EXPECT_NE(e.find("add &tap=1"), std::string::npos) << e;
  auto tap = open_tap(&e);
  ASSERT_TRUE(tap) << e;
  EXPECT_EQ(holder_->taps(), 1u);
  EXPECT_EQ(tap->name(), "udp://127.0.0.1:" + std::to_string(peer_port_) +
                             "?local=" + std::to_string(holder_port_) + "&tap=1");
  // Holder -> peer: the peer gets it, and so does the tap.
  ASSERT_EQ(holder_->send(frame(0x201, {1, 2})), BusResult::kOk);
  ASSERT_EQ(holder_->flush(), BusResult::kOk);
  ASSERT_EQ(collect(*peer_, 1).size(), 1u);
  auto got = collect(*tap, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x201u);
  // Peer -> holder: copied to the tap as the holder reads it.
  ASSERT_EQ(peer_->send(frame(0x181, {3})), BusResult::kOk);
  ASSERT_EQ(peer_->flush(), BusResult::kOk);
  got = collect(*tap, 1, holder_.get());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 0x181u);
  EXPECT_EQ(holder_->datagrams_received(), 1u) << "the tap's requests are not bus traffic";
  EXPECT_EQ(holder_->counters().rx_malformed, 0u);
  EXPECT_EQ(holder_->datagrams_tapped(), 2u);
  // A tap never sends: nothing reaches either peer.
  EXPECT_EQ(tap->send(frame(0x601, {0x40})), BusResult::kError);
  EXPECT_EQ(tap->flush(), BusResult::kOk);
  EXPECT_TRUE(collect(*peer_, 1, holder_.get()).empty());
  EXPECT_EQ(holder_->datagrams_received(), 1u);
  // Leaving: the holder stops forwarding.
  tap.reset();
  CanFrame f;
  const std::int64_t end = mono_ns() + 1'000'000'000;
  while (holder_->taps() > 0 && mono_ns() < end) {
    holder_->receive(f, mono_ns());
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  EXPECT_EQ(holder_->taps(), 0u);
}

TEST_F(UdpTap, AtMostFourTapsAndAPortNobodyServesIsNamed) {
  std::string e;
  std::vector<std::unique_ptr<UdpBus>> taps;
  for (std::size_t i = 0; i < tap::kMaxTaps; ++i) {
    taps.push_back(open_tap(&e));
    ASSERT_TRUE(taps.back()) << e;
  }
  EXPECT_EQ(open_tap(&e), nullptr);
  EXPECT_NE(e.find("already serves 4 taps"), std::string::npos) << e;
  // A port held by something that does not answer tap requests (a plain socket here).
  const int plain = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const std::uint16_t plain_port = test::free_udp_port();
  a.sin_port = htons(plain_port);
  ASSERT_EQ(bind(plain, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  UdpBusOptions o{"127.0.0.1", peer_port_, plain_port};
  o.tap = true;
  o.tap_answer_ns = 100'000'000;
  UdpOpenError code = UdpOpenError::kOk;
  EXPECT_EQ(UdpBus::open(o, &e, &code), nullptr);
  EXPECT_EQ(code, UdpOpenError::kNoTapServer);
  EXPECT_NE(e.find("does not serve read-only taps"), std::string::npos) << e;
  close(plain);
  // A port nobody holds.
  o.local_port = test::free_udp_port();
  EXPECT_EQ(UdpBus::open(o, &e, &code), nullptr);
  EXPECT_NE(e.find("nothing holds 127.0.0.1:" + std::to_string(o.local_port)), std::string::npos)
      << e;
}

}  // namespace
}  // namespace jointd::can
