#include "drivers/canopen/process_data.hpp"

namespace jointd::canopen {

namespace {
constexpr std::uint32_t key(std::uint16_t index, std::uint8_t sub) {
  return (std::uint32_t{index} << 8) | sub;
}
}  // namespace

ObjectSlots::ObjectSlots() {
  keys_[slot::kControlword] = key(0x6040, 0);
  keys_[slot::kStatusword] = key(0x6041, 0);
  keys_[slot::kModeOfOperation] = key(0x6060, 0);
  keys_[slot::kModeDisplay] = key(0x6061, 0);
  keys_[slot::kPositionActual] = key(0x6064, 0);
  keys_[slot::kVelocityActual] = key(0x606C, 0);
  keys_[slot::kTorqueActual] = key(0x6077, 0);
  keys_[slot::kTargetPosition] = key(0x607A, 0);
  keys_[slot::kTargetVelocity] = key(0x60FF, 0);
  keys_[slot::kTargetTorque] = key(0x6071, 0);
  keys_[slot::kVelocityOffset] = key(0x60B1, 0);
  keys_[slot::kTorqueOffset] = key(0x60B2, 0);
  keys_[slot::kErrorCode] = key(0x603F, 0);
  keys_[slot::kCurrentActual] = key(0x6078, 0);
  keys_[slot::kFollowingError] = key(0x60F4, 0);
  keys_[slot::kDigitalInputs] = key(0x60FD, 0);
  keys_[slot::kDigitalOutputs] = key(0x60FE, 1);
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

ObjectType known_object_type(std::uint16_t index, std::uint8_t sub) {
  if (sub != 0) return {};
  switch (index) {
    case 0x6040:
    case 0x6041:
    case 0x603F:
      return {16, false};
    case 0x6060:
    case 0x6061:
      return {8, true};
    case 0x6064:
    case 0x606C:
    case 0x607A:
    case 0x60FF:
    case 0x60B1:
    case 0x60F4:
      return {32, true};
    case 0x6077:
    case 0x6071:
    case 0x6078:
    case 0x60B2:
      return {16, true};
    case 0x60FD:
      return {32, false};
    case 0x60FE:
      return {32, false};
    default:
      return {};
  }
}

}  // namespace jointd::canopen
