// A drive's object dictionary: a fixed table of entries (index, sub, data type, access, value
// range), allocated once at construction and never resized, so SDO and PDO access in the cycle
// allocate nothing. Numeric values live in an int64; strings (0x1008) in a small fixed buffer.
// Writes are checked here (existence, access, length, range) and return the CiA 301 abort code
// (0 = accepted); object-specific rules (PDO mapping, device state) are added by the owner
// through a validator callback.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace jointd::rig {

enum class DataType : std::uint8_t { kU8, kI8, kU16, kI16, kU32, kI32, kString };
enum class Access : std::uint8_t { kRo, kRw, kConst };  // kConst: fixed by the device

std::size_t type_size(DataType t);  // bytes; 0 for strings (variable)
// The integer type of a profile table's row (8, 16 or 32 bits).
DataType integer_type(std::uint8_t bits, bool is_signed);

struct ObjectEntry {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  DataType type = DataType::kU8;
  Access access = Access::kRo;
  bool mappable = false;
  std::int64_t min = 0, max = 0;  // accepted range of writes (numeric)
  std::int64_t value = 0;
  std::int64_t default_value = 0;
  std::array<char, 32> text{};  // strings
  std::uint8_t text_len = 0;
};

class ObjectDictionary {
 public:
  static constexpr std::size_t kCapacity = 512;  // an EDS-described node may list many

  // Configuration time: adds an entry with the full range of its type unless given.
  ObjectEntry& add(std::uint16_t index, std::uint8_t sub, DataType type, Access access,
                   std::int64_t value, bool mappable = false);
  ObjectEntry& add_ranged(std::uint16_t index, std::uint8_t sub, DataType type, Access access,
                          std::int64_t value, std::int64_t min, std::int64_t max,
                          bool mappable = false);
  ObjectEntry& add_string(std::uint16_t index, std::uint8_t sub, std::string_view text,
                          Access access);

  // The entry as given, replacing one at the same index:sub (an EDS over the rig's own).
  ObjectEntry& set_entry(const ObjectEntry& entry);

  ObjectEntry* find(std::uint16_t index, std::uint8_t sub);
  const ObjectEntry* find(std::uint16_t index, std::uint8_t sub) const;
  bool has_index(std::uint16_t index) const;

  // Value as stored (0 if missing) and a direct store (the drive's own updates; no checks).
  std::int64_t get(std::uint16_t index, std::uint8_t sub = 0) const;
  void put(std::uint16_t index, std::uint8_t sub, std::int64_t value);

  // Access check for reading: 0 or the abort code (no object / no sub-index).
  std::uint32_t check_read(std::uint16_t index, std::uint8_t sub) const;
  // Little-endian bytes of the entry into out; returns the length (strings: text length).
  std::size_t read_bytes(const ObjectEntry& e, std::span<std::uint8_t> out) const;
  // A checked write from the bus (SDO): existence, access, length, type range, then the
  // validator. Returns 0 and stores the value, or the abort code.
  std::uint32_t write_bytes(std::uint16_t index, std::uint8_t sub,
                            std::span<const std::uint8_t> data);

  // Object-specific checks after the generic ones (value already decoded).
  using Validator = std::uint32_t (*)(void* context, const ObjectEntry& entry, std::int64_t value);
  void set_validator(Validator v, void* context) {
    validator_ = v;
    context_ = context;
  }

  // Every rw entry back to its default (CiA 301 reset, for the given index range).
  void restore_defaults(std::uint16_t first_index, std::uint16_t last_index);
  std::size_t size() const { return count_; }

 private:
  std::array<ObjectEntry, kCapacity> entries_{};
  std::size_t count_ = 0;
  Validator validator_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace jointd::rig
