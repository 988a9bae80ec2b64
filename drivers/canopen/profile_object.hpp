// One row of a device profile's object table — the CiA 402 drive's (drivers/cia402/objects.hpp),
// the CiA 408 valve's (drivers/cia408/objects.hpp): the robot file's name for the object in a
// PDO map, where it is, its type, whether the master writes it (read-write on the device),
// whether it is process data (PDO-mappable; the others are parameters written by SDO at boot).
// Every side of the wire reads these tables: the drivers, the robot file's loader and the rig's
// nodes (the drivers' tests' slave is one).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace jointd::canopen {

struct ProfileObject {
  std::string_view name;
  std::uint16_t index;
  std::uint8_t sub;
  std::uint8_t bits;
  bool is_signed;
  bool master_writes;
  bool pdo;
  std::string_view what;
};

// nullptr when the name / address is not in the table.
const ProfileObject* find_object(std::span<const ProfileObject> table, std::string_view name);
const ProfileObject* find_object(std::span<const ProfileObject> table, std::uint16_t index,
                                 std::uint8_t sub);

}  // namespace jointd::canopen
