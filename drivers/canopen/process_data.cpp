#include "drivers/canopen/process_data.hpp"

#include <iterator>

#include "drivers/cia402/objects.hpp"

namespace jointd::canopen {

namespace {
constexpr std::uint32_t key(std::uint16_t index, std::uint8_t sub) {
  return (std::uint32_t{index} << 8) | sub;
}
// The fixed slots are the rows of the CiA 402 object table, in its order.
static_assert(std::size(cia402::kObjects) == slot::kFirstFree);
static_assert(cia402::kObjects[slot::kControlword].index == 0x6040);
static_assert(cia402::kObjects[slot::kTargetTorque].index == 0x6071);
static_assert(cia402::kObjects[slot::kDigitalOutputs].index == 0x60FE);
}  // namespace

ObjectSlots::ObjectSlots() {
  for (std::size_t i = 0; i < std::size(cia402::kObjects); ++i)
    keys_[i] = key(cia402::kObjects[i].index, cia402::kObjects[i].sub);
}

int ObjectSlots::find(std::uint16_t index, std::uint8_t sub) const {
  const std::uint32_t k = key(index, sub);
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] == k) return static_cast<int>(i);
  return -1;
}

int ObjectSlots::slot(std::uint16_t index, std::uint8_t sub) {
  if (const int s = find(index, sub); s >= 0) return s;
  for (std::size_t i = slot::kFirstFree; i < keys_.size(); ++i) {
    if (keys_[i] == 0) {
      keys_[i] = key(index, sub);
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace jointd::canopen
