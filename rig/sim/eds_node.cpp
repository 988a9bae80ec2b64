#include "rig/sim/eds_node.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config/eds_drive_entry.hpp"

namespace jointd::rig {

namespace {

bool rig_type(std::uint16_t t, DataType* out) {
  namespace et = config::eds_type;
  switch (t) {
    case et::kBoolean:
    case et::kUnsigned8:
      *out = DataType::kU8;
      return true;
    case et::kInteger8:
      *out = DataType::kI8;
      return true;
    case et::kUnsigned16:
      *out = DataType::kU16;
      return true;
    case et::kInteger16:
      *out = DataType::kI16;
      return true;
    case et::kUnsigned32:
      *out = DataType::kU32;
      return true;
    case et::kInteger32:
      *out = DataType::kI32;
      return true;
    case et::kVisibleString:
      *out = DataType::kString;
      return true;
    default:
      return false;
  }
}

Access rig_access(config::EdsAccess a) {
  switch (a) {
    case config::EdsAccess::kConst:
      return Access::kConst;
    case config::EdsAccess::kRo:
      return Access::kRo;
    default:
      return Access::kRw;  // rw, rwr, rww, wo: the bus may write it
  }
}

}  // namespace

void apply_eds(const config::Eds& eds, DriveNodeOptions* o) {
  const std::uint8_t id = o->node;
  o->dictionary.clear();
  for (const config::EdsObject& x : eds.objects) {
    ObjectEntry e;
    if (!rig_type(x.data_type, &e.type)) continue;
    e.index = x.index;
    e.sub = x.sub;
    e.access = rig_access(x.access);
    e.mappable = x.pdo_mapping;
    if (e.type == DataType::kString) {
      e.text_len = static_cast<std::uint8_t>(std::min(x.default_text.size(), e.text.size()));
      std::copy_n(x.default_text.begin(), e.text_len, e.text.begin());
    } else {
      // The type's range, narrowed by the EDS's limits.
      ObjectDictionary probe;
      const ObjectEntry& full = probe.add(0, 0, e.type, e.access, 0);
      e.min = x.low_limit.value_or(full.min);
      e.max = x.high_limit.value_or(full.max);
      e.value = e.default_value = x.default_value ? x.default_value->at(id) : 0;
    }
    o->dictionary.push_back(e);
  }
  if (o->dictionary.size() > ObjectDictionary::kCapacity)
    throw std::invalid_argument(eds.file + ": " + std::to_string(o->dictionary.size()) +
                                " objects; a rig node holds " +
                                std::to_string(ObjectDictionary::kCapacity));
  const config::EdsObject* dt = eds.find(0x1000);
  if (dt && dt->default_value)
    o->device_type = static_cast<std::uint32_t>(dt->default_value->at(id));
  o->cia402 = (o->device_type & 0xFFFF) == 402;
  if (!eds.product_name.empty()) o->device_name = eds.product_name;
  if (eds.vendor_number) o->vendor = eds.vendor_number;
  if (eds.product_number) o->product = eds.product_number;
  if (eds.revision_number) o->revision = eds.revision_number;
  if (!o->cia402) return;
  // The drive's own scaling, where its objects say it (as jointctl canopen eds reads them).
  const config::DriveFactors f = config::eds_drive_factors(eds, id);
  if (const auto cpr = config::counts_per_rev(f)) {
    o->counts_per_rev = static_cast<std::int64_t>(std::llround(*cpr));
    o->velocity_units_per_rad_s = *cpr / 6.283185307179586;
  }
  if (const auto r = config::rated_torque_nm(f)) o->rated_torque_nm = *r;
}

}  // namespace jointd::rig
