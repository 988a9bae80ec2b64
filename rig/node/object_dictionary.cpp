#include "rig/node/object_dictionary.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "drivers/canopen/sdo_abort.hpp"

namespace jointd::rig {

namespace abort = canopen::sdo_abort;

DataType integer_type(std::uint8_t bits, bool is_signed) {
  if (bits == 8) return is_signed ? DataType::kI8 : DataType::kU8;
  if (bits == 16) return is_signed ? DataType::kI16 : DataType::kU16;
  return is_signed ? DataType::kI32 : DataType::kU32;
}

std::size_t type_size(DataType t) {
  switch (t) {
    case DataType::kU8:
    case DataType::kI8:
      return 1;
    case DataType::kU16:
    case DataType::kI16:
      return 2;
    case DataType::kU32:
    case DataType::kI32:
      return 4;
    case DataType::kString:
      return 0;
  }
  return 0;
}

namespace {
void type_range(DataType t, std::int64_t* lo, std::int64_t* hi) {
  switch (t) {
    case DataType::kU8:
      *lo = 0;
      *hi = 0xFF;
      return;
    case DataType::kI8:
      *lo = -128;
      *hi = 127;
      return;
    case DataType::kU16:
      *lo = 0;
      *hi = 0xFFFF;
      return;
    case DataType::kI16:
      *lo = -32768;
      *hi = 32767;
      return;
    case DataType::kU32:
      *lo = 0;
      *hi = 0xFFFFFFFFll;
      return;
    case DataType::kI32:
      *lo = std::numeric_limits<std::int32_t>::min();
      *hi = std::numeric_limits<std::int32_t>::max();
      return;
    case DataType::kString:
      *lo = 0;
      *hi = 0;
      return;
  }
}
bool is_signed(DataType t) {
  return t == DataType::kI8 || t == DataType::kI16 || t == DataType::kI32;
}
}  // namespace

ObjectEntry& ObjectDictionary::add(std::uint16_t index, std::uint8_t sub, DataType type,
                                   Access access, std::int64_t value, bool mappable) {
  std::int64_t lo = 0, hi = 0;
  type_range(type, &lo, &hi);
  return add_ranged(index, sub, type, access, value, lo, hi, mappable);
}

ObjectEntry& ObjectDictionary::add_ranged(std::uint16_t index, std::uint8_t sub, DataType type,
                                          Access access, std::int64_t value, std::int64_t min,
                                          std::int64_t max, bool mappable) {
  if (count_ == kCapacity) throw std::length_error("object dictionary full");
  if (find(index, sub)) throw std::invalid_argument("object added twice");
  ObjectEntry e;
  e.index = index;
  e.sub = sub;
  e.type = type;
  e.access = access;
  e.mappable = mappable;
  e.min = min;
  e.max = max;
  e.value = e.default_value = value;
  // Keep the table sorted by (index, sub) so lookups are a binary search.
  auto key = [](const ObjectEntry& x) { return (std::uint32_t{x.index} << 8) | x.sub; };
  auto* end = entries_.begin() + static_cast<std::ptrdiff_t>(count_);
  auto* pos =
      std::lower_bound(entries_.begin(), end, e,
                       [&](const ObjectEntry& a, const ObjectEntry& b) { return key(a) < key(b); });
  std::move_backward(pos, end, end + 1);
  *pos = e;
  ++count_;
  return *pos;
}

ObjectEntry& ObjectDictionary::set_entry(const ObjectEntry& entry) {
  ObjectEntry* e = find(entry.index, entry.sub);
  if (!e)
    e = &add_ranged(entry.index, entry.sub, entry.type, entry.access, entry.value, entry.min,
                    entry.max, entry.mappable);
  *e = entry;
  return *e;
}

ObjectEntry& ObjectDictionary::add_string(std::uint16_t index, std::uint8_t sub,
                                          std::string_view text, Access access) {
  ObjectEntry& e = add_ranged(index, sub, DataType::kString, access, 0, 0, 0);
  e.text_len = static_cast<std::uint8_t>(std::min(text.size(), e.text.size()));
  std::copy_n(text.begin(), e.text_len, e.text.begin());
  return e;
}

const ObjectEntry* ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) const {
  const std::uint32_t k = (std::uint32_t{index} << 8) | sub;
  const auto* end = entries_.begin() + static_cast<std::ptrdiff_t>(count_);
  const auto* pos =
      std::lower_bound(entries_.begin(), end, k, [](const ObjectEntry& a, std::uint32_t key) {
        return ((std::uint32_t{a.index} << 8) | a.sub) < key;
      });
  if (pos != end && pos->index == index && pos->sub == sub) return pos;
  return nullptr;
}

ObjectEntry* ObjectDictionary::find(std::uint16_t index, std::uint8_t sub) {
  return const_cast<ObjectEntry*>(static_cast<const ObjectDictionary*>(this)->find(index, sub));
}

bool ObjectDictionary::has_index(std::uint16_t index) const {
  for (std::size_t i = 0; i < count_; ++i)
    if (entries_[i].index == index) return true;
  return false;
}

std::int64_t ObjectDictionary::get(std::uint16_t index, std::uint8_t sub) const {
  const ObjectEntry* e = find(index, sub);
  return e ? e->value : 0;
}

void ObjectDictionary::put(std::uint16_t index, std::uint8_t sub, std::int64_t value) {
  if (ObjectEntry* e = find(index, sub)) e->value = value;
}

std::uint32_t ObjectDictionary::check_read(std::uint16_t index, std::uint8_t sub) const {
  if (find(index, sub)) return 0;
  return has_index(index) ? abort::kNoSubIndex : abort::kNoObject;
}

std::size_t ObjectDictionary::read_bytes(const ObjectEntry& e, std::span<std::uint8_t> out) const {
  if (e.type == DataType::kString) {
    const std::size_t n = std::min<std::size_t>(e.text_len, out.size());
    std::copy_n(e.text.begin(), n, out.begin());
    return n;
  }
  const std::size_t n = std::min(type_size(e.type), out.size());
  const auto v = static_cast<std::uint64_t>(e.value);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
  return n;
}

std::uint32_t ObjectDictionary::write_bytes(std::uint16_t index, std::uint8_t sub,
                                            std::span<const std::uint8_t> data) {
  ObjectEntry* e = find(index, sub);
  if (!e) return has_index(index) ? abort::kNoSubIndex : abort::kNoObject;
  if (e->access != Access::kRw) return abort::kReadOnly;
  if (e->type == DataType::kString) {
    if (data.size() > e->text.size()) return abort::kLengthTooHigh;
    std::copy(data.begin(), data.end(), e->text.begin());
    e->text_len = static_cast<std::uint8_t>(data.size());
    return 0;
  }
  const std::size_t n = type_size(e->type);
  if (data.size() != n) return data.size() > n ? abort::kLengthTooHigh : abort::kLengthTooLow;
  std::uint64_t raw = 0;
  for (std::size_t i = 0; i < n; ++i) raw |= std::uint64_t{data[i]} << (8 * i);
  std::int64_t v = static_cast<std::int64_t>(raw);
  if (is_signed(e->type) && n < 8 && (raw >> (8 * n - 1)) & 1u)
    v = static_cast<std::int64_t>(raw | (~std::uint64_t{0} << (8 * n)));
  if (v < e->min || v > e->max) return abort::kValueRange;
  if (validator_)
    if (const std::uint32_t code = validator_(context_, *e, v)) return code;
  e->value = v;
  return 0;
}

void ObjectDictionary::restore_defaults(std::uint16_t first_index, std::uint16_t last_index) {
  for (std::size_t i = 0; i < count_; ++i) {
    ObjectEntry& e = entries_[i];
    if (e.index >= first_index && e.index <= last_index && e.access == Access::kRw)
      e.value = e.default_value;
  }
}

}  // namespace jointd::rig
