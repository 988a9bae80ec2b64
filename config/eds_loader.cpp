#include "config/eds_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "config/ini_reader.hpp"

namespace jointd::config {

namespace {

// A whole string as an integer: decimal, 0x hex or 0-prefixed octal, optionally signed.
bool parse_integer(std::string_view s, std::int64_t* out, bool* was_hex = nullptr) {
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  } else if (s.size() > 1 && s[0] == '0') {
    base = 8;
    s.remove_prefix(1);
  }
  if (was_hex) *was_hex = base == 16;
  std::uint64_t u = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), u, base);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) return false;
  if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return false;
  *out = negative ? -static_cast<std::int64_t>(u) : static_cast<std::int64_t>(u);
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// "0x180", "$NODEID+0x180", "0x180 + $NODEID", "$NODEID".
bool parse_value(std::string_view s, EdsValue* v, bool* was_hex) {
  s = trim(s);
  const std::string lower = ini_lower(s);
  const std::size_t at = lower.find("$nodeid");
  if (at == std::string::npos) return parse_integer(s, &v->number, was_hex);
  v->plus_node_id = true;
  const std::string_view before = trim(s.substr(0, at)), after = trim(s.substr(at + 7));
  if (!before.empty() && !after.empty()) return false;  // "a+$NODEID+b"
  if (before.empty() && after.empty()) {
    v->number = 0;
    return true;
  }
  // The other term with its operator next to $NODEID: "+0x180" after it, "0x180+" before it.
  std::string_view term;
  if (before.empty()) {
    if (after.front() != '+') return false;
    term = after.substr(1);
  } else {
    if (before.back() != '+') return false;
    term = before.substr(0, before.size() - 1);
  }
  return parse_integer(trim(term), &v->number, was_hex);
}

bool type_range(std::uint16_t t, std::int64_t* lo, std::int64_t* hi) {
  const int bits = eds_type_bits(t);
  if (bits == 0 || !eds_type_integer(t)) return false;
  if (bits >= 64) {
    *lo = eds_type_signed(t) ? std::numeric_limits<std::int64_t>::min() : 0;
    *hi = std::numeric_limits<std::int64_t>::max();
  } else if (eds_type_signed(t)) {
    *lo = -(std::int64_t{1} << (bits - 1));
    *hi = (std::int64_t{1} << (bits - 1)) - 1;
  } else {
    *lo = 0;
    *hi = (std::int64_t{1} << bits) - 1;
  }
  return true;
}

std::string hex4(unsigned v) {
  char b[8];
  std::snprintf(b, sizeof b, "%04X", v & 0xFFFF);
  return b;
}

class Reader {
 public:
  Reader(const IniFile& ini, Diagnostics& diag, Eds& eds) : ini_(ini), diag_(diag), eds_(eds) {}

  void read() {
    read_device_info();
    for (const char* list : {"MandatoryObjects", "OptionalObjects", "ManufacturerObjects"})
      read_list(list);
    std::sort(eds_.objects.begin(), eds_.objects.end(), [](const auto& a, const auto& b) {
      return a.index != b.index ? a.index < b.index : a.sub < b.sub;
    });
    if (!eds_.find(0x1000) && diag_.empty())
      diag_.add(1, 1, "[MandatoryObjects]", "object 0x1000 (device type, mandatory)", "none");
  }

 private:
  void problem(const IniEntry& e, const std::string& path, const std::string& expected) {
    diag_.add(e.line, e.value_column, path, expected, e.value.empty() ? "nothing" : e.value);
  }

  std::optional<std::int64_t> number(const IniSection& s, const char* key, std::int64_t lo,
                                     std::int64_t hi) {
    const IniEntry* e = s.find(key);
    if (!e) return std::nullopt;
    std::int64_t v = 0;
    if (!parse_integer(trim(e->value), &v) || v < lo || v > hi) {
      problem(*e, "[" + s.name + "] " + key,
              "an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
      return std::nullopt;
    }
    return v;
  }

  void read_device_info() {
    const IniSection* s = ini_.find("DeviceInfo");
    if (!s) {
      diag_.add(1, 1, "[DeviceInfo]", "a [DeviceInfo] section (CiA 306)", "none");
      return;
    }
    if (const IniEntry* e = s->find("VendorName")) eds_.vendor_name = e->value;
    if (const IniEntry* e = s->find("ProductName")) eds_.product_name = e->value;
    const std::int64_t u32 = 0xFFFFFFFFll;
    eds_.vendor_number = static_cast<std::uint32_t>(number(*s, "VendorNumber", 0, u32).value_or(0));
    eds_.product_number =
        static_cast<std::uint32_t>(number(*s, "ProductNumber", 0, u32).value_or(0));
    eds_.revision_number =
        static_cast<std::uint32_t>(number(*s, "RevisionNumber", 0, u32).value_or(0));
    eds_.rx_pdos = static_cast<int>(number(*s, "NrOfRXPDO", 0, 512).value_or(0));
    eds_.tx_pdos = static_cast<int>(number(*s, "NrOfTXPDO", 0, 512).value_or(0));
  }

  void read_list(const char* name) {
    const IniSection* s = ini_.find(name);
    if (!s) return;
    const auto count = number(*s, "SupportedObjects", 0, 0xFFFF);
    int listed = 0;
    for (const IniEntry& e : s->entries) {
      if (ini_lower(e.key) == "supportedobjects") continue;
      std::int64_t k = 0, index = 0;
      if (!parse_integer(e.key, &k) || k < 1) {
        diag_.add(e.line, 1, "[" + s->name + "] " + e.key, "N=0xINDEX (N = 1, 2, ...)", e.key);
        continue;
      }
      ++listed;
      if (!parse_integer(trim(e.value), &index) || index < 1 || index > 0xFFFF) {
        problem(e, "[" + s->name + "] " + e.key, "an object index 0x0001..0xFFFF");
        continue;
      }
      const std::string section = hex4(static_cast<unsigned>(index));
      const IniSection* obj = ini_.find(section);
      if (!obj) {
        problem(e, "[" + s->name + "] " + e.key, "an object with a [" + section + "] section");
        continue;
      }
      if (eds_.has_index(static_cast<std::uint16_t>(index))) {
        problem(e, "[" + s->name + "] " + e.key, "each object listed once");
        continue;
      }
      read_object(*obj, static_cast<std::uint16_t>(index));
    }
    if (count && *count != listed)
      diag_.add(s->line, 1, "[" + s->name + "] SupportedObjects",
                std::to_string(*count) +
                    " objects listed (SupportedObjects=" + std::to_string(*count) + ")",
                std::to_string(listed));
  }

  // The fields of one variable from its section (for CompactSubObj arrays, the array's own
  // section, whose name is not the entry's: need_name false).
  bool read_variable(const IniSection& s, EdsObject* o, bool need_name = true) {
    const std::string p = "[" + s.name + "] ";
    bool ok = true;
    o->line = s.line;
    if (const IniEntry* e = s.find("ParameterName"))
      o->name = e->value;
    else if (need_name) {
      diag_.add(s.line, 1, p + "ParameterName", "a ParameterName", "none");
      ok = false;
    }
    const auto type = number(s, "DataType", 1, 0xFFFF);
    if (!type) {
      if (!s.find("DataType")) diag_.add(s.line, 1, p + "DataType", "a DataType", "none");
      return false;
    }
    o->data_type = static_cast<std::uint16_t>(*type);
    if (const IniEntry* e = s.find("AccessType")) {
      static const std::pair<const char*, EdsAccess> kAccess[] = {
          {"ro", EdsAccess::kRo},   {"wo", EdsAccess::kWo},   {"rw", EdsAccess::kRw},
          {"rwr", EdsAccess::kRwr}, {"rww", EdsAccess::kRww}, {"const", EdsAccess::kConst}};
      bool found = false;
      for (const auto& [word, a] : kAccess)
        if (ini_lower(e->value) == word) o->access = a, found = true;
      if (!found) {
        problem(*e, p + "AccessType", "ro, wo, rw, rwr, rww or const");
        ok = false;
      }
    } else {
      diag_.add(s.line, 1, p + "AccessType", "an AccessType", "none");
      ok = false;
    }
    if (const IniEntry* e = s.find("PDOMapping")) {
      const std::string v(trim(e->value));
      if (v != "0" && v != "1") {
        problem(*e, p + "PDOMapping", "0 or 1");
        ok = false;
      }
      o->pdo_mapping = v == "1";
    }
    std::int64_t lo = 0, hi = 0;
    const bool integer = type_range(o->data_type, &lo, &hi);
    auto limit = [&](const char* key) -> std::optional<std::int64_t> {
      const IniEntry* e = s.find(key);
      if (!e || trim(e->value).empty() || !integer) return std::nullopt;
      EdsValue v;
      bool was_hex = false;
      if (!parse_value(e->value, &v, &was_hex) || v.plus_node_id) {
        problem(*e, p + key, "an integer (0x.., decimal or 0.. octal)");
        ok = false;
        return std::nullopt;
      }
      return v.number;
    };
    o->low_limit = limit("LowLimit");
    o->high_limit = limit("HighLimit");
    if (o->low_limit && o->high_limit && *o->low_limit > *o->high_limit) {
      diag_.add(s.line, 1, p + "LowLimit", "LowLimit <= HighLimit",
                std::to_string(*o->low_limit) + " > " + std::to_string(*o->high_limit));
      ok = false;
    }
    if (const IniEntry* e = s.find("DefaultValue")) {
      o->default_text = e->value;
      if (integer && !trim(e->value).empty()) {
        EdsValue v;
        bool was_hex = false;
        if (!parse_value(e->value, &v, &was_hex)) {
          problem(*e, p + "DefaultValue",
                  "an integer (0x.., decimal, 0.. octal) or $NODEID+integer");
          ok = false;
        } else {
          // Hex written as the bit pattern of a negative number: 0xFFFF for INTEGER16 -1.
          const int bits = eds_type_bits(o->data_type);
          if (was_hex && eds_type_signed(o->data_type) && bits < 64 && v.number > hi &&
              v.number < (std::int64_t{1} << bits))
            v.number -= std::int64_t{1} << bits;
          const std::int64_t low = o->low_limit.value_or(lo), high = o->high_limit.value_or(hi);
          if (!v.plus_node_id && (v.number < low || v.number > high)) {
            problem(*e, p + "DefaultValue",
                    "a value in " + std::to_string(low) + ".." + std::to_string(high));
            ok = false;
          } else {
            o->default_value = v;
          }
        }
      } else if (o->data_type == eds_type::kBoolean && !trim(e->value).empty()) {
        o->default_value = EdsValue{trim(e->value) == "0" ? 0 : 1, false};
      }
    }
    return ok;
  }

  void read_object(const IniSection& s, std::uint16_t index) {
    const std::string p = "[" + s.name + "] ";
    const std::int64_t type = number(s, "ObjectType", 0, 0xFF).value_or(7);
    if (type == 7 || type == 2) {  // VAR, DOMAIN
      EdsObject o;
      o.index = index;
      if (read_variable(s, &o)) eds_.objects.push_back(std::move(o));
      return;
    }
    if (type != 8 && type != 9) {
      diag_.add(s.line, 1, p + "ObjectType", "0x7 (VAR), 0x8 (ARRAY), 0x9 (RECORD) or 0x2",
                std::to_string(type));
      return;
    }
    if (!s.find("ParameterName"))
      diag_.add(s.line, 1, p + "ParameterName", "a ParameterName", "none");
    const auto compact = number(s, "CompactSubObj", 0, 254);
    if (compact && *compact > 0) {
      // One section for the array: sub 0 the count, subs 1..N alike, names in [XXXXName].
      EdsObject count;
      count.index = index;
      count.name = "Number of entries";
      count.data_type = eds_type::kUnsigned8;
      count.access = EdsAccess::kRo;
      count.default_value = EdsValue{*compact, false};
      count.line = s.line;
      eds_.objects.push_back(count);
      const IniSection* names = ini_.find(hex4(index) + "Name");
      for (std::int64_t k = 1; k <= *compact; ++k) {
        EdsObject o;
        o.index = index;
        o.sub = static_cast<std::uint8_t>(k);
        if (!read_variable(s, &o, false)) return;
        const IniEntry* n = names ? names->find(std::to_string(k)) : nullptr;
        o.name = n ? n->value
                   : (s.find("ParameterName") ? s.find("ParameterName")->value : "") + " " +
                         std::to_string(k);
        eds_.objects.push_back(std::move(o));
      }
      return;
    }
    const auto sub_number = number(s, "SubNumber", 0, 255);
    int found = 0;
    for (unsigned sub = 0; sub <= 255; ++sub) {
      char name[24];
      std::snprintf(name, sizeof name, "%Xsub%X", index, sub);
      const IniSection* ss = ini_.find(name);
      if (!ss) continue;
      ++found;
      EdsObject o;
      o.index = index;
      o.sub = static_cast<std::uint8_t>(sub);
      if (!read_variable(*ss, &o)) continue;
      // "Spool position set point: Value": the entry's name says whose it is.
      if (const IniEntry* parent = s.find("ParameterName"); parent && sub > 0)
        o.name = parent->value + ": " + o.name;
      eds_.objects.push_back(std::move(o));
    }
    if (found == 0)
      diag_.add(s.line, 1, p + "SubNumber", "[" + hex4(index) + "subN] sections for its entries",
                "none");
    else if (sub_number && *sub_number != found)
      diag_.add(s.line, 1, p + "SubNumber", std::to_string(*sub_number) + " sub-index sections",
                std::to_string(found));
  }

  const IniFile& ini_;
  Diagnostics& diag_;
  Eds& eds_;
};

}  // namespace

int eds_type_bits(std::uint16_t t) {
  switch (t) {
    case eds_type::kBoolean:
    case eds_type::kInteger8:
    case eds_type::kUnsigned8:
      return 8;
    case eds_type::kInteger16:
    case eds_type::kUnsigned16:
      return 16;
    case 0x0010:  // INTEGER24
    case 0x0016:  // UNSIGNED24
      return 24;
    case eds_type::kInteger32:
    case eds_type::kUnsigned32:
    case eds_type::kReal32:
      return 32;
    case 0x0012:  // INTEGER40
    case 0x0018:
      return 40;
    case 0x0013:  // INTEGER48
    case 0x0019:
      return 48;
    case 0x0014:  // INTEGER56
    case 0x001A:
      return 56;
    case eds_type::kInteger64:
    case eds_type::kUnsigned64:
    case 0x0011:  // REAL64
      return 64;
    default:
      return 0;
  }
}

bool eds_type_signed(std::uint16_t t) {
  return t == eds_type::kInteger8 || t == eds_type::kInteger16 || t == eds_type::kInteger32 ||
         (t >= 0x0010 && t <= 0x0015 && t != 0x0011);
}

bool eds_type_integer(std::uint16_t t) {
  return eds_type_bits(t) > 0 && t != eds_type::kReal32 && t != 0x0011 && t != eds_type::kBoolean;
}

bool eds_readable(EdsAccess a) {
  return a != EdsAccess::kWo;
}
bool eds_writable(EdsAccess a) {
  return a == EdsAccess::kWo || a == EdsAccess::kRw || a == EdsAccess::kRwr || a == EdsAccess::kRww;
}

const EdsObject* Eds::find(std::uint16_t index, std::uint8_t sub) const {
  const auto it = std::lower_bound(
      objects.begin(), objects.end(), std::pair{index, sub}, [](const EdsObject& o, auto key) {
        return o.index != key.first ? o.index < key.first : o.sub < key.second;
      });
  return it != objects.end() && it->index == index && it->sub == sub ? &*it : nullptr;
}

bool Eds::has_index(std::uint16_t index) const {
  return std::any_of(objects.begin(), objects.end(),
                     [&](const EdsObject& o) { return o.index == index; });
}

std::string Eds::where(const EdsObject& o) const {
  return file + ":" + std::to_string(o.line);
}

Eds load_eds_string(const std::string& text, const std::string& name) {
  Diagnostics diag(name);
  const IniFile ini = parse_ini(text, diag);
  Eds eds;
  eds.file = name;
  Reader(ini, diag, eds).read();
  diag.throw_if_any();
  return eds;
}

Eds load_eds(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    Diagnostics diag(file);
    diag.add(0, 0, "file", "a readable EDS file", "cannot open it");
    diag.throw_if_any();
  }
  std::ostringstream s;
  s << in.rdbuf();
  return load_eds_string(s.str(), file);
}

}  // namespace jointd::config
