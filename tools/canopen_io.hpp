// What jointctl's bus commands (canopen_command.cpp, commission_command.cpp) share: the steady
// clock, hex words, node lists, waiting for traffic, and one SDO transfer run to its end.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "drivers/can/bus.hpp"
#include "drivers/canopen/frame_text.hpp"
#include "drivers/canopen/sdo_client.hpp"

namespace jointd::tools {

std::int64_t steady_ns();
inline std::string hex(std::uint32_t v, int digits) {  // "0x0000ABCD"
  return canopen::hex_text(v, digits);
}
// "5" or "0x10": a node id 1..127 (cli::UsageError otherwise).
std::uint8_t parse_node(const std::string& s);
// "1-5,9,0x10"
std::vector<std::uint8_t> parse_nodes(const std::string& s);
// Waits up to 1 ms for a frame on the bus.
void wait_for_traffic(can::Bus& bus);
// Drives the client's transfer on `bus` until it finishes (or Ctrl-C), calling wait() between
// polls; sends a final abort if the client has one.
void run_transfer(can::Bus& bus, canopen::SdoClient& c, const std::function<void()>& wait);

}  // namespace jointd::tools
