#include "config/eds_drive_entry.hpp"

#include <cmath>

#include "config/canopen_loader.hpp"
#include "config/canopen_writer.hpp"
#include "drivers/canopen/frame_text.hpp"
#include "drivers/cia402/objects.hpp"

namespace jointd::config {

namespace {

constexpr double kTwoPi = 6.283185307179586;
using canopen::PdoDirection;

std::optional<std::int64_t> default_of(const Eds& eds, std::uint16_t index, std::uint8_t sub,
                                       std::uint8_t node) {
  const EdsObject* o = eds.find(index, sub);
  if (!o || !o->default_value) return std::nullopt;
  return o->default_value->at(node);
}

// The PDO entry for an EDS variable (its size and sign from the data type).
canopen::PdoEntry entry_of(const EdsObject& o) {
  return {o.index, o.sub, static_cast<std::uint8_t>(eds_type_bits(o.data_type)),
          eds_type_signed(o.data_type)};
}

std::string entry_text(const Eds& eds, const canopen::PdoEntry& e) {
  const EdsObject* o = eds.find(e.index, e.sub);
  const std::string name = pdo_entry_name(e);
  std::string s = name;
  if (name.rfind("0x", 0) != 0)
    s += " " + canopen::hex_text(e.index, 4) + (e.sub ? ":" + std::to_string(e.sub) : "");
  if (o && !o->name.empty() && name.rfind("0x", 0) == 0) s += " (" + o->name + ")";
  return s;
}

bool carries(const canopen::PdoConfig& p, std::uint16_t index) {
  for (const canopen::PdoEntry& e : p.entries)
    if (e.index == index) return true;
  return false;
}

std::size_t bits_of(const std::vector<canopen::PdoEntry>& v) {
  std::size_t b = 0;
  for (const auto& e : v) b += e.bits;
  return b;
}

// An EDS default map as jointd cycles it: on every SYNC (type 1), at its default COB-ID.
canopen::PdoConfig synchronous(const EdsPdo& p) {
  canopen::PdoConfig c = p.pdo;
  c.transmission_type = 1;
  c.cob_id = 0;
  return c;
}

// A default map the entry can take as it is: PDO 1..4 (what the loader configures), 1..8
// objects, one classic frame.
bool usable(const EdsPdo& p) {
  return p.pdo.number >= 1 && p.pdo.number <= 4 && !p.pdo.entries.empty() &&
         p.pdo.entries.size() <= canopen::kMaxPdoEntries && bits_of(p.pdo.entries) <= 64;
}

struct Builder {
  const Eds& eds;
  const EdsEntryOptions& options;
  EdsDriveEntry out;

  void problem(const std::string& s) { out.problems.push_back(s); }
  void note(const std::string& s) { out.comments.push_back(s); }

  // The object, if present and mappable in this direction; otherwise a problem (when needed).
  std::optional<canopen::PdoEntry> mappable(std::uint16_t index, std::uint8_t sub, PdoDirection dir,
                                            const char* what, bool needed) {
    const EdsObject* o = eds.find(index, sub);
    std::string why;
    if (!o)
      why = "is not in the EDS";
    else if (!o->pdo_mapping)
      why = "is not PDO-mappable (" + eds.where(*o) + ": PDOMapping=0)";
    else if (dir == PdoDirection::kRx ? !eds_writable(o->access) : !eds_readable(o->access))
      why = std::string("cannot be mapped in a ") + (dir == PdoDirection::kRx ? "RPDO" : "TPDO") +
            " (" + eds.where(*o) + ": access)";
    else if (eds_type_bits(o->data_type) == 0 || eds_type_bits(o->data_type) > 64)
      why = "has a data type a PDO cannot carry (" + eds.where(*o) + ")";
    if (!why.empty()) {
      if (needed) problem(eds.file + ": " + canopen::hex_text(index, 4) + " " + what + " " + why);
      return std::nullopt;
    }
    return entry_of(*o);
  }

  void identity() {
    canopen::NodeConfig& n = out.node;
    n.name = options.name;
    n.id = options.node;
    const auto device_type = default_of(eds, 0x1000, 0, options.node);
    if (!device_type) {
      const EdsObject* o = eds.find(0x1000);
      problem(eds.file + (o ? ":" + std::to_string(o->line) : "") +
              ": 0x1000 device type has no DefaultValue (the entry's device_type comes from it)");
    }
    n.expected_device_type = static_cast<std::uint32_t>(device_type.value_or(0x00000192));
    const auto from = [&](std::uint32_t info, std::uint8_t sub) -> std::optional<std::uint32_t> {
      if (info) return info;
      if (auto v = default_of(eds, 0x1018, sub, options.node); v && *v)
        return static_cast<std::uint32_t>(*v);
      return std::nullopt;
    };
    n.expected_vendor = from(eds.vendor_number, 1);
    n.expected_product = from(eds.product_number, 2);
    n.expected_revision = from(eds.revision_number, 3);
    const std::uint32_t profile = *n.expected_device_type & 0xFFFF;
    note("from " + eds.file + ": " + (eds.vendor_name.empty() ? "?" : eds.vendor_name) + ", " +
         (eds.product_name.empty() ? "?" : eds.product_name));
    note("device type " + canopen::hex_text(*n.expected_device_type, 8) + ": CiA " +
         std::to_string(profile) +
         (profile == 402   ? " drive"
          : profile == 408 ? " fluid power (valve): booted at the CiA 301 layer only"
                           : " device: booted at the CiA 301 layer only"));
    // Heartbeats: only what the device has.
    if (!eds.find(0x1017)) {
      n.heartbeat_producer_s = 0;
      n.heartbeat_timeout_s = 0;
      note("no 0x1017 heartbeat producer: the master cannot watch this node");
    }
    if (!eds.find(0x1016, 1)) {
      n.master_timeout_s = 0;
      note("no 0x1016 heartbeat consumer: the node does not watch the master");
    }
  }

  // Default maps, as comments.
  void describe_defaults(const std::vector<EdsPdo>& pdos) {
    for (const EdsPdo& p : pdos) {
      std::string s =
          "default " + canopen::pdo_name(p.pdo) + " (" +
          (p.enabled ? "COB-ID " + canopen::hex_text(p.cob_id, 3) : std::string("disabled")) +
          ", type " + std::to_string(p.pdo.transmission_type) + "): ";
      for (std::size_t i = 0; i < p.pdo.entries.size(); ++i)
        s += (i ? ", " : "") + entry_text(eds, p.pdo.entries[i]);
      if (p.pdo.entries.empty()) s += "nothing mapped";
      note(s);
    }
  }

  // The default PDO carrying every one of `indices` (fits a classic frame), if any.
  const EdsPdo* default_with(const std::vector<EdsPdo>& pdos,
                             std::initializer_list<std::uint16_t> indices) {
    for (const EdsPdo& p : pdos) {
      bool all = usable(p);
      for (std::uint16_t i : indices) all = all && carries(p.pdo, i);
      if (all) return &p;
    }
    return nullptr;
  }

  void cia402_part(const std::vector<EdsPdo>& rx, const std::vector<EdsPdo>& tx) {
    cia402::DriveConfig& d = out.drive;
    canopen::NodeConfig& n = out.node;
    // Mode: what 0x6502 supports and jointd runs (bits 7 csp, 8 csv, 9 cst).
    struct ModeRow {
      cia402::Mode mode;
      const char* word;
      int bit;
      std::uint16_t target;
      const char* target_name;
    };
    const ModeRow rows[] = {{cia402::Mode::kCyclicPosition, "csp", 7, 0x607A, "target position"},
                            {cia402::Mode::kCyclicVelocity, "csv", 8, 0x60FF, "target velocity"},
                            {cia402::Mode::kCyclicTorque, "cst", 9, 0x6071, "target torque"}};
    const auto supported = default_of(eds, cia402::obj::kSupportedDriveModes, 0, n.id);
    std::string modes;
    for (const ModeRow& r : rows)
      if (!supported || (*supported >> r.bit) & 1)
        modes += std::string(modes.empty() ? "" : " ") + r.word;
    if (supported && (*supported >> 5) & 1) modes += " homing";
    note(supported ? "0x6502 supported modes " +
                         canopen::hex_text(static_cast<std::uint32_t>(*supported), 8) + ": " +
                         (modes.empty() ? "none jointd runs" : modes)
                   : std::string("no 0x6502 default: modes taken from the mappable targets"));
    const ModeRow* chosen = nullptr;
    for (const ModeRow& r : rows) {
      const bool ok = (!supported || (*supported >> r.bit) & 1) &&
                      mappable(r.target, 0, PdoDirection::kRx, r.target_name, false);
      if (options.mode ? *options.mode == r.mode : (ok && !chosen)) {
        chosen = &r;
        if (!ok) {
          if (supported && !((*supported >> r.bit) & 1))
            problem(eds.file + ": mode " + r.word + " is not in 0x6502 supported modes");
          else
            mappable(r.target, 0, PdoDirection::kRx, r.target_name, true);
        }
      }
    }
    if (!chosen) {
      problem(eds.file + ": no cyclic mode (csp, csv, cst) with a PDO-mappable target");
      chosen = &rows[0];
    }
    d.mode = chosen->mode;
    // PDOs: controlword + target in, statusword + position actual out.
    const auto cw = mappable(0x6040, 0, PdoDirection::kRx, "controlword", true);
    const auto target = mappable(chosen->target, 0, PdoDirection::kRx, chosen->target_name, false);
    const auto sw = mappable(0x6041, 0, PdoDirection::kTx, "statusword", true);
    const auto pos = mappable(0x6064, 0, PdoDirection::kTx, "position actual value", true);
    if (const EdsPdo* p = default_with(rx, {0x6040, chosen->target})) {
      n.rpdos.push_back(synchronous(*p));
      note("rpdo: the default " + canopen::pdo_name(n.rpdos.back()) + " map, synchronous (type 1)");
    } else if (cw && target) {
      canopen::PdoConfig c;
      c.direction = PdoDirection::kRx;
      c.entries = {*cw, *target};
      n.rpdos.push_back(c);
    }
    if (const EdsPdo* p = default_with(tx, {0x6041, 0x6064})) {
      n.tpdos.push_back(synchronous(*p));
      note("tpdo: the default " + canopen::pdo_name(n.tpdos.back()) +
           " map, sent at every SYNC (type 1)");
    } else if (sw && pos) {
      canopen::PdoConfig c;
      c.direction = PdoDirection::kTx;
      c.entries = {*sw, *pos};
      for (std::uint16_t extra : {0x6077, 0x606C})
        if (auto e = mappable(extra, 0, PdoDirection::kTx, "", false);
            e && bits_of(c.entries) + e->bits <= 64)
          c.entries.push_back(*e);
      n.tpdos.push_back(c);
    }
    scaling();
    // Option codes: the EDS's defaults, when the loader takes them.
    const auto option = [&](std::uint16_t index, std::int64_t lo, std::int64_t hi,
                            std::optional<std::int16_t>* to, const char* what) {
      const auto v = default_of(eds, index, 0, n.id);
      if (!v) return;
      if (*v >= lo && *v <= hi)
        *to = static_cast<std::int16_t>(*v);
      else
        note(canopen::hex_text(index, 4) + " " + what + " default " + std::to_string(*v) +
             " is outside what jointd writes (" + std::to_string(lo) + ".." + std::to_string(hi) +
             "): left out");
    };
    option(0x605A, 0, 8, &d.quick_stop_option, "quick stop option code");
    option(0x605E, 0, 4, &d.fault_reaction_option, "fault reaction option code");
    option(0x6007, -32768, 3, &d.abort_connection_option, "abort connection option code");
    if (auto v = default_of(eds, 0x6085, 0, n.id))
      note("0x6085 quick stop deceleration default " + std::to_string(*v) + " (velocity units/s)");
    if (auto lo = default_of(eds, 0x607D, 1, n.id), hi = default_of(eds, 0x607D, 2, n.id); lo && hi)
      note("0x607D software position limits default [" + std::to_string(*lo) + ", " +
           std::to_string(*hi) + "]");
    if (auto v = default_of(eds, 0x6072, 0, n.id))
      note("0x6072 max torque default " + std::to_string(*v) + " per mille of rated torque");
  }

  void scaling() {
    cia402::DriveConfig& d = out.drive;
    const DriveFactors f = eds_drive_factors(eds, out.node.id);
    if (f.encoder_increments && f.encoder_revolutions)
      note("0x608F position encoder resolution " + std::to_string(*f.encoder_increments) +
           " inc / " + std::to_string(*f.encoder_revolutions) + " rev");
    if (f.gear_motor && f.gear_shaft)
      note("0x6091 gear ratio " + std::to_string(*f.gear_motor) +
           " motor rev : " + std::to_string(*f.gear_shaft) + " shaft rev");
    if (f.feed && f.feed_revolutions)
      note("0x6092 feed constant " + std::to_string(*f.feed) + " per " +
           std::to_string(*f.feed_revolutions) + " shaft rev");
    if (const auto cpr = counts_per_rev(f)) {
      d.scaling.counts_per_rad = *cpr / kTwoPi;
      d.scaling.velocity_units_per_rad_s = *cpr / kTwoPi;
      note("counts_per_rev " + yaml_number(*cpr) +
           ": position units per motor revolution from the objects above; velocity in position "
           "units per second");
    } else {
      note(
          "PLACEHOLDER counts_per_rev: the EDS gives no 0x608F / 0x6092 defaults; take it from "
          "the drive's manual");
    }
    if (const auto r = rated_torque_nm(f)) {
      d.scaling.rated_torque_nm = *r;
      note("0x6076 rated torque default " + std::to_string(*f.rated_torque_mnm) + " mN·m");
    } else {
      note(
          "PLACEHOLDER rated_torque: 0x6076 has no default in the EDS; take it from the motor's "
          "data sheet (N·m)");
    }
  }

  void other_profile(const std::vector<EdsPdo>& rx, const std::vector<EdsPdo>& tx) {
    // At the CiA 301 layer jointd maps what the device maps by default (synchronous): the PDOs
    // enabled by default, or every default map when none is.
    for (const auto* list : {&rx, &tx}) {
      bool any_enabled = false;
      for (const EdsPdo& p : *list)
        any_enabled = any_enabled || (p.enabled && !p.pdo.entries.empty());
      for (const EdsPdo& p : *list) {
        if (!usable(p) || (any_enabled && !p.enabled)) continue;
        (p.pdo.direction == PdoDirection::kRx ? out.node.rpdos : out.node.tpdos)
            .push_back(synchronous(p));
      }
    }
    if (out.node.rpdos.empty() && out.node.tpdos.empty())
      note("no default PDO map: the entry maps nothing (add rpdo/tpdo by hand)");
    std::string mappable;
    for (const EdsObject& o : eds.objects)
      if (o.pdo_mapping && o.index >= 0x6000)
        mappable += (mappable.empty() ? "" : ", ") + canopen::hex_text(o.index, 4) + ":" +
                    std::to_string(o.sub) + (o.name.empty() ? "" : " " + o.name);
    if (!mappable.empty()) note("PDO-mappable profile objects: " + mappable);
  }
};

}  // namespace

std::optional<double> counts_per_rev(const DriveFactors& f) {
  if (f.feed && f.feed_revolutions && *f.feed > 0 && *f.feed_revolutions > 0) {
    double units = static_cast<double>(*f.feed) / static_cast<double>(*f.feed_revolutions);
    if (f.gear_motor && f.gear_shaft && *f.gear_motor > 0 && *f.gear_shaft > 0)
      units *= static_cast<double>(*f.gear_shaft) / static_cast<double>(*f.gear_motor);
    return units;
  }
  if (f.encoder_increments && f.encoder_revolutions && *f.encoder_increments > 0 &&
      *f.encoder_revolutions > 0)
    return static_cast<double>(*f.encoder_increments) / static_cast<double>(*f.encoder_revolutions);
  return std::nullopt;
}

std::optional<double> rated_torque_nm(const DriveFactors& f) {
  if (f.rated_torque_mnm && *f.rated_torque_mnm > 0)
    return static_cast<double>(*f.rated_torque_mnm) / 1000.0;
  return std::nullopt;
}

DriveFactors eds_drive_factors(const Eds& eds, std::uint8_t node) {
  const auto v = [&](std::uint16_t i, std::uint8_t s) { return default_of(eds, i, s, node); };
  return {v(0x608F, 1), v(0x608F, 2), v(0x6091, 1), v(0x6091, 2),
          v(0x6092, 1), v(0x6092, 2), v(0x6076, 0)};
}

std::vector<EdsPdo> eds_default_pdos(const Eds& eds, PdoDirection dir, std::uint8_t node,
                                     std::vector<std::string>* problems) {
  std::vector<EdsPdo> out;
  const bool rx = dir == PdoDirection::kRx;
  for (std::uint16_t k = 0; k < 512; ++k) {
    const auto comm = static_cast<std::uint16_t>((rx ? 0x1400 : 0x1800) + k);
    const auto map = static_cast<std::uint16_t>((rx ? 0x1600 : 0x1A00) + k);
    if (!eds.find(comm, 1) || !eds.find(map, 0)) continue;
    EdsPdo p;
    p.pdo.direction = dir;
    p.pdo.number = static_cast<std::uint16_t>(k + 1);
    const auto cob = default_of(eds, comm, 1, node).value_or(0x80000000ll);
    p.enabled = !(cob & 0x80000000ll);
    p.cob_id = static_cast<std::uint32_t>(cob & 0x7FF);
    p.pdo.transmission_type =
        static_cast<std::uint8_t>(default_of(eds, comm, 2, node).value_or(255) & 0xFF);
    const auto count = default_of(eds, map, 0, node).value_or(0);
    for (std::int64_t s = 1; s <= count && s <= 64; ++s) {
      const auto v = default_of(eds, map, static_cast<std::uint8_t>(s), node);
      if (!v || *v == 0) continue;
      canopen::PdoEntry e;
      e.index = static_cast<std::uint16_t>(*v >> 16);
      e.sub = static_cast<std::uint8_t>(*v >> 8);
      e.bits = static_cast<std::uint8_t>(*v & 0xFF);
      const EdsObject* o = eds.find(e.index, e.sub);
      if (!o || e.bits == 0) {
        const EdsObject* m = eds.find(map, static_cast<std::uint8_t>(s));
        if (problems)
          problems->push_back(eds.where(*m) + ": default " + (rx ? "RPDO" : "TPDO") +
                              std::to_string(k + 1) + " maps " + canopen::hex_text(e.index, 4) +
                              ":" + std::to_string(e.sub) + ", which the EDS does not describe");
        continue;
      }
      e.is_signed = eds_type_signed(o->data_type);
      p.pdo.entries.push_back(e);
    }
    out.push_back(std::move(p));
  }
  return out;
}

EdsDriveEntry drive_entry_from_eds(const Eds& eds, const EdsEntryOptions& options) {
  Builder b{eds, options, {}};
  b.identity();
  const auto rx = eds_default_pdos(eds, PdoDirection::kRx, options.node, &b.out.problems);
  const auto tx = eds_default_pdos(eds, PdoDirection::kTx, options.node, &b.out.problems);
  b.describe_defaults(rx);
  b.describe_defaults(tx);
  if (is_cia402(b.out.node))
    b.cia402_part(rx, tx);
  else
    b.other_profile(rx, tx);
  return b.out;
}

}  // namespace jointd::config
