// Bus URIs (interfaces.md): socketcan://can0[?fd=1], loopback://NAME[?fd=0],
// udp://REMOTE_HOST:REMOTE_PORT?local=LOCAL_PORT[&fd=0]. Parsed at configuration time; errors say
// which part of the URI was wrong. `tap=1` (udp, socketcan) asks for a read-only listener of a bus
// another process holds (jointctl canopen monitor / scan): on udp the holder of LOCAL_PORT
// forwards a copy of its traffic (udp_bus.hpp); on socketcan every raw socket hears the bus
// anyway, tap=1 only promises never to send. A loopback bus lives inside one process: no other
// process can tap it.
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
  bool tap = false;  // read-only listener (tap=1)
  std::string text;  // the URI as given
};

std::optional<BusUri> parse_bus_uri(std::string_view uri, std::string* error);

// The other end of the same bus: a udp:// URI with its ports swapped (what the controller's file
// names for jointd, jointsim serves as its mirror image); other kinds are shared as they are.
std::string mirrored_uri(const BusUri& uri);

// Opens the back-end; nullptr with *error on failure (e.g. "socketcan://can0: kernel has no CAN
// support (EAFNOSUPPORT)").
// *in_use (if given) tells a udp local port another process holds (EADDRINUSE) from other errors.
std::unique_ptr<Bus> open_bus(const BusUri& uri, std::string* error, bool* in_use = nullptr);
std::unique_ptr<Bus> open_bus(std::string_view uri, std::string* error);

}  // namespace jointd::can
