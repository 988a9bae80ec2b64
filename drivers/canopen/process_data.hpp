// The process image of one node: a fixed array of integer values, one slot per mapped object.
// Well-known CiA 402 objects have fixed slots so drive code addresses them without lookups (the
// rows of cia402::kObjects, drivers/cia402/objects.hpp, in order); other mapped objects get
// slots at configuration time.
#pragma once

#include <array>
#include <cstdint>

namespace jointd::canopen {

inline constexpr std::size_t kMaxSlots = 32;

namespace slot {
inline constexpr std::uint8_t kControlword = 0;      // 0x6040
inline constexpr std::uint8_t kStatusword = 1;       // 0x6041
inline constexpr std::uint8_t kModeOfOperation = 2;  // 0x6060
inline constexpr std::uint8_t kModeDisplay = 3;      // 0x6061
inline constexpr std::uint8_t kPositionActual = 4;   // 0x6064
inline constexpr std::uint8_t kVelocityActual = 5;   // 0x606C
inline constexpr std::uint8_t kTorqueActual = 6;     // 0x6077
inline constexpr std::uint8_t kTargetPosition = 7;   // 0x607A
inline constexpr std::uint8_t kTargetVelocity = 8;   // 0x60FF
inline constexpr std::uint8_t kTargetTorque = 9;     // 0x6071
inline constexpr std::uint8_t kVelocityOffset = 10;  // 0x60B1
inline constexpr std::uint8_t kTorqueOffset = 11;    // 0x60B2
inline constexpr std::uint8_t kErrorCode = 12;       // 0x603F
inline constexpr std::uint8_t kCurrentActual = 13;   // 0x6078
inline constexpr std::uint8_t kFollowingError = 14;  // 0x60F4
inline constexpr std::uint8_t kDigitalInputs = 15;   // 0x60FD
inline constexpr std::uint8_t kDigitalOutputs = 16;  // 0x60FE:1 (bit 0: set brake)
inline constexpr std::uint8_t kFirstFree = 17;
}  // namespace slot

struct ProcessData {
  std::array<std::int64_t, kMaxSlots> values{};
  std::int64_t& operator[](std::size_t i) { return values[i]; }
  std::int64_t operator[](std::size_t i) const { return values[i]; }
};

// Which slot holds which object, per node.
class ObjectSlots {
 public:
  ObjectSlots();
  // The slot for index:sub, assigning a free one if needed; -1 when all are taken.
  int slot(std::uint16_t index, std::uint8_t sub);
  // -1 if not assigned.
  int find(std::uint16_t index, std::uint8_t sub) const;

 private:
  std::array<std::uint32_t, kMaxSlots> keys_{};  // index << 8 | sub, 0 = free
};

}  // namespace jointd::canopen
