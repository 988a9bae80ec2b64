#include "drivers/canopen/profile_object.hpp"

namespace jointd::canopen {

const ProfileObject* find_object(std::span<const ProfileObject> table, std::string_view name) {
  for (const ProfileObject& o : table)
    if (o.name == name) return &o;
  return nullptr;
}

const ProfileObject* find_object(std::span<const ProfileObject> table, std::uint16_t index,
                                 std::uint8_t sub) {
  for (const ProfileObject& o : table)
    if (o.index == index && o.sub == sub) return &o;
  return nullptr;
}

}  // namespace jointd::canopen
