// Reads a CiA 306 Electronic Data Sheet (the INI file a drive's vendor ships) into the object
// list it describes: [DeviceInfo] identity and PDO counts, and every object named in
// [MandatoryObjects] / [OptionalObjects] / [ManufacturerObjects] with its sub-indices
// ([1018sub4] sections, or CompactSubObj=N for arrays written as one section), each with its
// data type, access, default value (hex 0x.., decimal, octal 0.., or an expression with
// $NODEID), limits and PDO-mappable flag. Every problem is reported as file:line (ConfigError,
// all at once); nothing half-read is returned.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/diagnostics.hpp"

namespace jointd::config {

// CiA 301 data type indices (the DataType= entry).
namespace eds_type {
constexpr std::uint16_t kBoolean = 0x0001, kInteger8 = 0x0002, kInteger16 = 0x0003,
                        kInteger32 = 0x0004, kUnsigned8 = 0x0005, kUnsigned16 = 0x0006,
                        kUnsigned32 = 0x0007, kReal32 = 0x0008, kVisibleString = 0x0009,
                        kOctetString = 0x000A, kDomain = 0x000F, kInteger64 = 0x0015,
                        kUnsigned64 = 0x001B;
}

enum class EdsAccess : std::uint8_t { kRo, kWo, kRw, kRwr, kRww, kConst };

// A value as the EDS writes it: a number, plus the node id if it said $NODEID.
struct EdsValue {
  std::int64_t number = 0;
  bool plus_node_id = false;
  std::int64_t at(std::uint8_t node_id) const { return number + (plus_node_id ? node_id : 0); }
};

struct EdsObject {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::string name;             // ParameterName
  std::uint16_t data_type = 0;  // eds_type
  EdsAccess access = EdsAccess::kRo;
  bool pdo_mapping = false;
  std::optional<EdsValue> default_value;  // numeric types
  std::string default_text;               // as written (strings keep this)
  std::optional<std::int64_t> low_limit, high_limit;
  int line = 0;  // the section's header line
};

struct Eds {
  std::string file;
  std::string vendor_name, product_name;
  std::uint32_t vendor_number = 0, product_number = 0, revision_number = 0;
  int rx_pdos = 0, tx_pdos = 0;    // [DeviceInfo] NrOfRXPDO / NrOfTXPDO
  std::vector<EdsObject> objects;  // every variable (sub-index), by index then sub

  const EdsObject* find(std::uint16_t index, std::uint8_t sub = 0) const;
  bool has_index(std::uint16_t index) const;
  // "FILE:LINE" of the object's section, for messages.
  std::string where(const EdsObject& o) const;
};

// Bits of a data type (0 for strings and domains).
int eds_type_bits(std::uint16_t data_type);
bool eds_type_signed(std::uint16_t data_type);
bool eds_type_integer(std::uint16_t data_type);
// Readable by the master / writable by it (PDO direction checks).
bool eds_readable(EdsAccess a);
bool eds_writable(EdsAccess a);

Eds load_eds(const std::string& file);
Eds load_eds_string(const std::string& text, const std::string& name = "<string>");

}  // namespace jointd::config
