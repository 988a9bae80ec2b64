#include "drivers/cia408/objects.hpp"

namespace jointd::cia408 {

const ProfileObject* find_object(std::string_view name) {
  return canopen::find_object(kObjects, name);
}

const ProfileObject* find_object(std::uint16_t index, std::uint8_t sub) {
  return canopen::find_object(kObjects, index, sub);
}

std::string_view emcy_text(std::uint16_t code) {
  switch (code) {
    case emcy_code::kTransducer:
      return "position transducer failure";
    case emcy_code::kHeartbeat:
      return "master heartbeat lost";
    case emcy_code::kSupplyPressure:
      return "supply pressure low";
    case emcy_code::kSpoolDeviation:
      return "spool control deviation (spool stuck)";
    default:
      return {};
  }
}

}  // namespace jointd::cia408
