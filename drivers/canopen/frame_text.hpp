// One line of text for any frame as CANopen sees it (jointctl canopen monitor), e.g.
//   "NMT start node 3", "SYNC counter 5", "heartbeat node 3 operational",
//   "EMCY node 3 0x2310 continuous over-current; register 0x03 (generic, current); ...",
//   "TPDO1 node 3 27 06 00 10 00 00", "SDO request node 3 upload 0x1000:0".
#pragma once

#include <string>
#include <string_view>

#include "drivers/can/can_frame.hpp"

namespace jointd::canopen {

std::string describe_frame(const can::CanFrame& f);
// "181#2706001000000000" style raw text (candump short form).
std::string raw_frame_text(const can::CanFrame& f);

// "0x0000ABCD": a CANopen word (index, COB-ID, device type) as people write them.
std::string hex_text(std::uint32_t v, int digits);
// What a device profile (0x1000 low word) is: "drive" (CiA 402), "valve" (408), "encoder" (406),
// "I/O module" (401), else "device".
std::string_view device_kind(std::uint32_t device_type);

}  // namespace jointd::canopen
