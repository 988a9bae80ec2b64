#include "drivers/can/bus_uri.hpp"

#include <gtest/gtest.h>

#include "tests/drivers/support/free_port.hpp"

namespace jointd::can {
namespace {

TEST(BusUri, ParsesTheThreeForms) {
  std::string e;
  auto s = parse_bus_uri("socketcan://can0", &e);
  ASSERT_TRUE(s) << e;
  EXPECT_EQ(s->kind, BusUri::Kind::kSocketCan);
  EXPECT_EQ(s->name, "can0");
  EXPECT_FALSE(s->fd);
  s = parse_bus_uri("socketcan://can1?fd=1", &e);
  ASSERT_TRUE(s) << e;
  EXPECT_TRUE(s->fd);
  auto u = parse_bus_uri("udp://127.0.0.1:15001?local=15000", &e);
  ASSERT_TRUE(u) << e;
  EXPECT_EQ(u->kind, BusUri::Kind::kUdp);
  EXPECT_EQ(u->name, "127.0.0.1");
  EXPECT_EQ(u->remote_port, 15001);
  EXPECT_EQ(u->local_port, 15000);
  EXPECT_FALSE(u->tap);
  u = parse_bus_uri("udp://127.0.0.1:15001?local=15000&tap=1", &e);
  ASSERT_TRUE(u) << e;
  EXPECT_TRUE(u->tap);
  auto l = parse_bus_uri("loopback://rig", &e);
  ASSERT_TRUE(l) << e;
  EXPECT_EQ(l->kind, BusUri::Kind::kLoopback);
  EXPECT_EQ(l->name, "rig");
}

TEST(BusUri, ErrorsNameTheProblem) {
  struct Case {
    const char* uri;
    const char* says;
  } cases[] = {
      {"can0", "missing scheme"},
      {"tcp://x", "unknown scheme 'tcp'"},
      {"udp://127.0.0.1:15001", "missing '?local=LOCAL_PORT'"},
      {"udp://127.0.0.1?local=1", "missing ':REMOTE_PORT'"},
      {"udp://127.0.0.1:99999?local=1", "remote port '99999'"},
      {"udp://127.0.0.1:5?local=abc", "local port 'abc'"},
      {"udp://10.0.0.1:5?local=6", "not in 127.0.0.0/8"},
      {"socketcan://", "missing interface"},
      {"socketcan://can0?speed=1", "unknown option 'speed'"},
      {"socketcan://averyveryverylongname", "longer than 15"},
      {"loopback://x?fd=maybe", "fd must be 0 or 1"},
      {"udp://127.0.0.1:5?local=6&tap=yes please", "tap must be 0 or 1"},
  };
  for (const Case& c : cases) {
    std::string e;
    EXPECT_FALSE(parse_bus_uri(c.uri, &e)) << c.uri;
    EXPECT_NE(e.find(c.says), std::string::npos) << c.uri << " → " << e;
    EXPECT_NE(e.find(c.uri), std::string::npos) << "the error quotes the URI";
  }
}

TEST(BusUri, OpensLoopbackAndUdp) {
  std::string e;
  auto a = open_bus("loopback://uri-open", &e);
  auto b = open_bus("loopback://uri-open", &e);
  ASSERT_TRUE(a && b) << e;
  a->send(make_frame(0x80, {}));
  CanFrame f;
  EXPECT_EQ(b->receive(f, 0), BusResult::kOk);
  const std::string uri = "udp://127.0.0.1:" + std::to_string(test::free_udp_port()) +
                          "?local=" + std::to_string(test::free_udp_port());
  auto u = open_bus(uri, &e);
  ASSERT_TRUE(u) << e;
  EXPECT_EQ(u->name(), uri);
}

}  // namespace
}  // namespace jointd::can

namespace jointd::can {
namespace {

// jointsim serves the other end of the bus a controller's file names.
TEST(BusUri, MirrorSwapsUdpPortsAndKeepsOthers) {
  std::string e;
  const auto u = parse_bus_uri("udp://127.0.0.1:15001?local=15000", &e);
  ASSERT_TRUE(u) << e;
  EXPECT_EQ(mirrored_uri(*u), "udp://127.0.0.1:15000?local=15001");
  const auto m = parse_bus_uri(mirrored_uri(*u), &e);
  ASSERT_TRUE(m) << e;
  EXPECT_EQ(m->remote_port, 15000);
  EXPECT_EQ(m->local_port, 15001);
  const auto fd = parse_bus_uri("udp://127.0.0.1:2?local=1&fd=0", &e);
  ASSERT_TRUE(fd) << e;
  EXPECT_EQ(mirrored_uri(*fd), "udp://127.0.0.1:1?local=2&fd=0");
  const auto l = parse_bus_uri("loopback://rig", &e);
  ASSERT_TRUE(l) << e;
  EXPECT_EQ(mirrored_uri(*l), "loopback://rig");
}

}  // namespace
}  // namespace jointd::can
