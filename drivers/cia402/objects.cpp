#include "drivers/cia402/objects.hpp"

namespace jointd::cia402 {

const ProfileObject* find_object(std::string_view name) {
  return canopen::find_object(kObjects, name);
}

const ProfileObject* find_object(std::uint16_t index, std::uint8_t sub) {
  return canopen::find_object(kObjects, index, sub);
}

}  // namespace jointd::cia402
