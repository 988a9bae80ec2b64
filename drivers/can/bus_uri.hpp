// Bus URIs (interfaces.md): socketcan://can0[?fd=1], loopback://NAME[?fd=0],
// udp://REMOTE_HOST:REMOTE_PORT?local=LOCAL_PORT[&fd=0]. Parsed at configuration time; errors say
// which part of the URI was wrong.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/can/bus.hpp"

namespace jointd::can {

struct BusUri {
  enum class Kind { kSocketCan, kUdp, kLoopback };
  Kind kind = Kind::kLoopback;
  std::string name;  // interface (socketcan), hub name (loopback), remote host (udp)
  std::uint16_t remote_port = 0;
  std::uint16_t local_port = 0;
  bool fd = false;
  std::string text;  // the URI as given
};

std::optional<BusUri> parse_bus_uri(std::string_view uri, std::string* error);

// The other end of the same bus: a udp:// URI with its ports swapped (what the controller's file
// names for jointd, jointsim serves as its mirror image); other kinds are shared as they are.
std::string mirrored_uri(const BusUri& uri);

// Opens the back-end; nullptr with *error on failure (e.g. "socketcan://can0: kernel has no CAN
// support (EAFNOSUPPORT)").
std::unique_ptr<Bus> open_bus(const BusUri& uri, std::string* error);
std::unique_ptr<Bus> open_bus(std::string_view uri, std::string* error);

}  // namespace jointd::can
