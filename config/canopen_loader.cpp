#include "config/canopen_loader.hpp"

#include "config/robot_file.hpp"
#include "drivers/canopen/od_address.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include "drivers/can/bus_uri.hpp"
#include "drivers/canopen/frame_text.hpp"
#include "drivers/cia402/objects.hpp"

namespace jointd::config {

namespace {

// A map entry's name: the CiA 402 drive's (cia402::kObjects), the CiA 408 valve's
// (cia408::kObjects), the CiA 406 encoder's position value.
bool named_entry(const std::string& name, canopen::PdoEntry* entry) {
  if (const cia402::ProfileObject* o = cia402::find_object(name))
    return *entry = {o->index, o->sub, o->bits, o->is_signed}, true;
  if (const cia408::ProfileObject* o = cia408::find_object(name))
    return *entry = {o->index, o->sub, o->bits, o->is_signed}, true;
  if (name == "position_value") return *entry = cia408::kEncoderPositionValue, true;
  return false;
}

bool parse_raw_entry(const std::string& s, canopen::PdoEntry* e) {
  // INDEX:SUB/BITS[s], the address as jointctl reads one (index hex always: od_address.hpp)
  const std::size_t slash = s.find('/');
  if (slash == std::string::npos || s.find(':') > slash) return false;
  const auto address = canopen::parse_od_address(std::string_view(s).substr(0, slash), nullptr);
  std::string bits_s = s.substr(slash + 1);
  bool is_signed = false;
  if (!bits_s.empty() && bits_s.back() == 's') {
    is_signed = true;
    bits_s.pop_back();
  }
  unsigned long bits = 0;
  const auto r = std::from_chars(bits_s.data(), bits_s.data() + bits_s.size(), bits);
  if (!address || bits_s.empty() || r.ec != std::errc() || r.ptr != bits_s.data() + bits_s.size() ||
      bits == 0 || bits > 64)
    return false;
  const unsigned long index = address->index, sub = address->sub;
  *e = {static_cast<std::uint16_t>(index), static_cast<std::uint8_t>(sub),
        static_cast<std::uint8_t>(bits), is_signed};
  return true;
}

std::vector<canopen::PdoConfig> read_pdos(const YamlNode& list, canopen::PdoDirection dir,
                                          std::uint8_t node) {
  std::vector<canopen::PdoConfig> out;
  std::set<long> numbers;
  for (const YamlNode& p : list.elements()) {
    MapReader m(p);
    canopen::PdoConfig c;
    c.direction = dir;
    c.number = static_cast<std::uint16_t>(m.required("number").integer(1, 4));
    if (!numbers.insert(c.number).second)
      p.problem("a PDO number used once per direction",
                "number " + std::to_string(c.number) + " again");
    if (auto t = m.optional("transmission_type")) {
      const std::int64_t v = t->integer(0, 255);
      if (v > 240 && v < 252)
        t->problem("0..240 (synchronous) or 252..255 (event)", std::to_string(v));
      c.transmission_type = static_cast<std::uint8_t>(v);
    }
    if (auto id = m.optional("cob_id"))
      c.cob_id = static_cast<std::uint32_t>(id->integer(1, 0x7FF));
    const YamlNode map = m.required("map");
    std::size_t bits = 0;
    for (const YamlNode& e : map.elements()) {
      const std::string name = e.string();
      canopen::PdoEntry entry;
      if (!named_entry(name, &entry) && !parse_raw_entry(name, &entry)) {
        e.problem(
            "an object name (controlword, statusword, target_position, ...) or INDEX:SUB/BITS[s] "
            "(index hex: 2001 or 0x2001)",
            name);
        continue;
      }
      bits += entry.bits;
      c.entries.push_back(entry);
    }
    if (!map.is_missing() && c.entries.empty())
      map.problem("at least one mapped object", "an empty map");
    if (c.entries.size() > canopen::kMaxPdoEntries)
      map.problem("at most 8 mapped objects", std::to_string(c.entries.size()));
    if (bits > 64)
      map.problem("at most 64 bits (8 bytes) on a classic CAN bus", std::to_string(bits) + " bits");
    (void)node;
    out.push_back(std::move(c));
  }
  if (out.size() > 4) list.problem("at most 4 PDOs", std::to_string(out.size()));
  return out;
}

bool same_object(const canopen::PdoEntry& a, const canopen::PdoEntry& b) {
  return a.index == b.index && a.sub == b.sub;
}

bool mapped(const std::vector<canopen::PdoConfig>& pdos, const canopen::PdoEntry& e) {
  for (const canopen::PdoConfig& p : pdos)
    for (const canopen::PdoEntry& m : p.entries)
      if (same_object(m, e)) return true;
  return false;
}

// A valve entry's object: a map name or a raw INDEX:SUB/BITS, as in a map.
canopen::PdoEntry read_entry(const YamlNode& n) {
  canopen::PdoEntry e;
  const std::string s = n.string();
  if (!named_entry(s, &e) && !parse_raw_entry(s, &e))
    n.problem(
        "an object name (spool_set_point, spool_actual, axis_position_actual, "
        "axis_demand, position_value, ...) or INDEX:SUB/BITS[s]",
        s);
  return e;
}

// A transducer on another node, checked once the bus' nodes are all read.
struct TransducerCheck {
  std::size_t valve = 0;  // index in the bus' nodes
  YamlNode at;
};

// The `valve:` key of a CiA 408 node (checks that need the node's maps included).
cia408::ValveConfig read_valve(const YamlNode& v, const canopen::NodeConfig& n,
                               std::vector<TransducerCheck>* checks, std::size_t index) {
  MapReader m(v);
  cia408::ValveConfig c;
  if (auto mode = m.optional("control_mode")) {
    const std::size_t k =
        mode->choice({cia408::kModeNames[0], cia408::kModeNames[1], cia408::kModeNames[2]});
    c.mode = *cia408::mode_from_name(cia408::kModeNames[k]);
  }
  c.scaling.spool_full_scale =
      static_cast<double>(m.required("spool_full_scale").integer(1, 32767));
  if (auto h = m.optional("hold_spool")) c.hold_spool = h->number_in(-1.0, 1.0);
  if (auto o = m.optional("overlap")) c.overlap = o->number_in(0.0, 0.5);
  c.set_point = cia408::default_set_point(c.mode);
  if (auto s = m.optional("set_point")) c.set_point = read_entry(*s);
  if (!mapped(n.rpdos, c.set_point))
    v.problem("the valve's set point " + pdo_entry_name(c.set_point) + " in an rpdo map",
              "not mapped");
  if (auto s = m.optional("spool_actual")) {
    c.spool_actual = read_entry(*s);
    if (!mapped(n.tpdos, c.spool_actual))
      s->problem("the spool actual value " + pdo_entry_name(c.spool_actual) + " in a tpdo map",
                 "not mapped");
  }
  const YamlNode t = m.required("transducer");
  MapReader tm(t);
  const auto per_m = tm.optional("counts_per_metre");
  const auto per_rad = tm.optional("counts_per_rad");
  if (per_m && per_rad) per_rad->problem("counts_per_metre or counts_per_rad, not both", "both");
  if (per_m)
    c.scaling.counts_per_unit = per_m->positive();
  else if (per_rad)
    c.scaling.counts_per_unit = per_rad->positive();
  else if (!t.is_missing())
    t.problem("counts_per_metre (a cylinder) or counts_per_rad (a hydraulic motor)", "neither");
  if (auto z = tm.optional("zero")) c.scaling.zero_counts = z->integer(-2147483648LL, 4294967295LL);
  if (auto node = tm.optional("node")) {
    c.transducer.source = cia408::TransducerSource::kNode;
    c.transducer.node = static_cast<std::uint8_t>(node->integer(1, 127));
    c.transducer.entry = cia408::kEncoderPositionValue;
    if (c.transducer.node == n.id)
      node->problem("another node than the valve's own (" + std::to_string(n.id) + ")",
                    std::to_string(c.transducer.node));
  }
  if (auto p = tm.optional("position")) c.transducer.entry = read_entry(*p);
  if (c.transducer.source == cia408::TransducerSource::kValve) {
    if (!t.is_missing() && !mapped(n.tpdos, c.transducer.entry))
      t.problem("the transducer position " + pdo_entry_name(c.transducer.entry) +
                    " in a tpdo map of the valve",
                "not mapped");
  } else {
    if (c.mode == cia408::ControlMode::kAxisPosition)
      t.problem(
          "the transducer on the valve in axis_position mode (the valve closes the loop "
          "on it)",
          "node " + std::to_string(c.transducer.node));
    checks->push_back({index, t});
  }
  return c;
}

}  // namespace

CanopenConfig read_canopen(const YamlNode& section) {
  CanopenConfig cfg;
  MapReader top(section);
  cfg.cycle_rate_hz = top.required("cycle_rate").positive();
  std::set<std::string> bus_names;
  for (const YamlNode& b : top.required("buses").elements()) {
    MapReader m(b);
    canopen::BusConfig bus;
    bus.name = m.required("name").string();
    if (!bus_names.insert(bus.name).second) b.problem("a unique bus name", bus.name + " again");
    const YamlNode uri = m.required("uri");
    bus.uri = uri.string();
    std::string e;
    if (!uri.is_missing() && !can::parse_bus_uri(bus.uri, &e)) uri.problem("a bus URI", e);
    if (auto v = m.optional("bitrate"))
      bus.bitrate = static_cast<std::uint32_t>(v->integer(10'000, 1'000'000));
    if (auto v = m.optional("data_bitrate"))
      bus.data_bitrate = static_cast<std::uint32_t>(v->integer(0, 12'000'000));
    if (auto v = m.optional("master_node_id"))
      bus.master_node_id = static_cast<std::uint8_t>(v->integer(1, 127));
    if (auto v = m.optional("sync_counter")) {
      const std::int64_t c = v->integer(0, 240);
      if (c == 1) v->problem("0 (no counter) or 2..240", "1");
      bus.sync_counter_overflow = static_cast<std::uint8_t>(c);
    }
    if (auto v = m.optional("master_heartbeat")) bus.master_heartbeat_s = v->number_in(0, 65.535);
    if (auto v = m.optional("load_ceiling")) bus.load_ceiling = v->number_in(0.01, 1.0);
    if (auto v = m.optional("tpdo_timeout_syncs"))
      bus.tpdo_timeout_syncs = static_cast<std::uint32_t>(v->integer(1, 1000));
    std::vector<cia402::DriveConfig> drives;
    std::vector<std::optional<cia408::ValveConfig>> valves;
    std::vector<TransducerCheck> transducer_checks;
    std::set<long> ids;
    for (const YamlNode& d : m.required("drives").elements()) {
      MapReader dm(d);
      canopen::NodeConfig n;
      cia402::DriveConfig dc;
      n.name = dm.required("name").string();
      n.id = static_cast<std::uint8_t>(dm.required("node").integer(1, 127));
      if (n.id == bus.master_node_id)
        d.problem("a node id other than the master's (" + std::to_string(bus.master_node_id) + ")",
                  std::to_string(n.id));
      if (!ids.insert(n.id).second)
        d.problem("a node id used once per bus", std::to_string(n.id) + " again");
      if (auto v = dm.optional("device_type"))
        n.expected_device_type = static_cast<std::uint32_t>(v->integer(0, 0xFFFFFFFFLL));
      else
        n.expected_device_type = 0x00000192;
      if (auto id = dm.optional("identity")) {
        MapReader im(*id);
        const auto word = [&](const char* key, std::optional<std::uint32_t>* out) {
          if (auto v = im.optional(key))
            *out = static_cast<std::uint32_t>(v->integer(0, 0xFFFFFFFFLL));
        };
        word("vendor", &n.expected_vendor);
        word("product", &n.expected_product);
        word("revision", &n.expected_revision);
      }
      const bool cia402 = is_cia402(n);
      if (!cia402)
        for (const char* key : {"mode", "quick_stop_option", "fault_reaction_option",
                                "abort_connection_option", "scaling", "homing"})
          if (auto v = dm.optional(key))
            v->problem("no CiA 402 key on a device of profile " +
                           std::to_string(*n.expected_device_type & 0xFFFF) + " (device_type " +
                           canopen::hex_text(*n.expected_device_type, 8) + ")",
                       key);
      if (auto v = cia402 ? dm.optional("mode") : std::nullopt) {
        const std::size_t k = v->choice({"csp", "csv", "cst"});
        dc.mode = k == 0   ? cia402::Mode::kCyclicPosition
                  : k == 1 ? cia402::Mode::kCyclicVelocity
                           : cia402::Mode::kCyclicTorque;
      }
      if (auto v = dm.optional("quick_stop_option"))
        dc.quick_stop_option = static_cast<std::int16_t>(v->integer(0, 8));
      if (auto v = dm.optional("fault_reaction_option"))
        dc.fault_reaction_option = static_cast<std::int16_t>(v->integer(0, 4));
      if (auto v = dm.optional("abort_connection_option"))
        dc.abort_connection_option = static_cast<std::int16_t>(v->integer(-32768, 3));
      if (auto h = dm.optional("heartbeat")) {
        MapReader hm(*h);
        if (auto v = hm.optional("producer")) n.heartbeat_producer_s = v->number_in(0, 65.535);
        if (auto v = hm.optional("timeout")) n.heartbeat_timeout_s = v->number_in(0, 65.535);
        if (auto v = hm.optional("master_timeout")) n.master_timeout_s = v->number_in(0, 65.535);
      }
      if (n.heartbeat_timeout_s > 0 && n.heartbeat_producer_s > 0 &&
          n.heartbeat_timeout_s <= n.heartbeat_producer_s)
        d.problem("heartbeat.timeout longer than heartbeat.producer",
                  std::to_string(n.heartbeat_timeout_s) +
                      " s <= " + std::to_string(n.heartbeat_producer_s) + " s");
      if (auto bt = dm.optional("boot")) {
        MapReader bm(*bt);
        if (auto v = bm.optional("boot_up_timeout")) n.timeouts.boot_up_s = v->positive();
        if (auto v = bm.optional("sdo_timeout")) n.timeouts.sdo_s = v->positive();
        if (auto v = bm.optional("sdo_retries"))
          n.timeouts.sdo_retries = static_cast<int>(v->integer(0, 10));
        if (auto v = bm.optional("operational_timeout")) n.timeouts.operational_s = v->positive();
      }
      if (auto sc = dm.optional("scaling")) {
        MapReader sm(*sc);
        const double two_pi = 2 * 3.14159265358979323846;
        const double cpr = sm.required("counts_per_rev").positive();
        dc.scaling.counts_per_rad = cpr / two_pi;
        dc.scaling.velocity_units_per_rad_s = cpr / two_pi;
        if (auto v = sm.optional("velocity_units_per_rev_s"))
          dc.scaling.velocity_units_per_rad_s = v->positive() / two_pi;
        dc.scaling.rated_torque_nm = sm.required("rated_torque").positive();
      }
      if (auto h = dm.optional("homing")) {
        // CiA 402 homing mode: speeds and acceleration at the motor (rad/s, rad/s²).
        MapReader hm(*h);
        cia402::HomingConfig hc;
        const std::size_t k = hm.required("method").choice({"33", "34", "35", "37"});
        hc.method = static_cast<std::int8_t>(k == 0 ? 33 : k == 1 ? 34 : k == 2 ? 35 : 37);
        hc.switch_speed = hm.required("speed").positive();
        hc.zero_speed = hc.switch_speed;
        if (auto v = hm.optional("zero_speed")) hc.zero_speed = v->positive();
        hc.acceleration = hm.required("acceleration").positive();
        if (auto v = hm.optional("offset"))
          hc.home_offset = static_cast<std::int32_t>(v->integer(-2147483648LL, 2147483647LL));
        dc.homing = hc;
      }
      if (auto r = dm.optional("rpdo")) n.rpdos = read_pdos(*r, canopen::PdoDirection::kRx, n.id);
      if (auto t = dm.optional("tpdo")) n.tpdos = read_pdos(*t, canopen::PdoDirection::kTx, n.id);
      try {
        if (cia402) n.extra_writes = cia402::drive_boot_writes(dc);
      } catch (const std::invalid_argument& ex) {
        d.problem("valid CiA 402 option codes", ex.what());
      }
      std::optional<cia408::ValveConfig> valve;
      if (auto v = dm.optional("valve")) {
        if (profile_of(n) != cia408::kProfile) {
          v->problem("a valve: key on a CiA 408 device only (device_type 0x…0198)",
                     "device_type " + canopen::hex_text(*n.expected_device_type, 8));
        } else {
          valve = read_valve(*v, n, &transducer_checks, bus.nodes.size());
          try {
            const auto w = cia408::valve_boot_writes(*valve);
            n.extra_writes.insert(n.extra_writes.end(), w.begin(), w.end());
          } catch (const std::invalid_argument& ex) {
            v->problem("a valid CiA 408 valve configuration", ex.what());
          }
        }
      }
      bus.nodes.push_back(std::move(n));
      drives.push_back(dc);
      valves.push_back(std::move(valve));
    }
    // A transducer on its own node: that node is on this bus and maps the position.
    for (const TransducerCheck& t : transducer_checks) {
      const cia408::TransducerConfig& tc = valves[t.valve]->transducer;
      const canopen::NodeConfig* encoder = nullptr;
      for (const canopen::NodeConfig& other : bus.nodes)
        if (other.id == tc.node) encoder = &other;
      if (!encoder)
        t.at.problem("an encoder node on bus " + bus.name, "no node " + std::to_string(tc.node));
      else if (!mapped(encoder->tpdos, tc.entry))
        t.at.problem("the transducer position " + pdo_entry_name(tc.entry) + " in a tpdo map of " +
                         encoder->name + " (node " + std::to_string(tc.node) + ")",
                     "not mapped");
    }
    cfg.buses.push_back(std::move(bus));
    cfg.drives.push_back(std::move(drives));
    cfg.valves.push_back(std::move(valves));
  }
  return cfg;
}

std::string pdo_entry_name(const canopen::PdoEntry& e) {
  if (const cia402::ProfileObject* o = cia402::find_object(e.index, e.sub);
      o && o->bits == e.bits && o->is_signed == e.is_signed)
    return std::string(o->name);
  if (const cia408::ProfileObject* o = cia408::find_object(e.index, e.sub);
      o && o->bits == e.bits && o->is_signed == e.is_signed)
    return std::string(o->name);
  const canopen::PdoEntry& pv = cia408::kEncoderPositionValue;
  if (pv.index == e.index && pv.sub == e.sub && pv.bits == e.bits && pv.is_signed == e.is_signed)
    return "position_value";
  return canopen::hex_text(e.index, 4) + ":" + std::to_string(e.sub) + "/" +
         std::to_string(e.bits) + (e.is_signed ? "s" : "");
}

bool is_cia402(const canopen::NodeConfig& node) {
  return profile_of(node) == 402;
}

std::uint16_t profile_of(const canopen::NodeConfig& node) {
  return node.expected_device_type ? static_cast<std::uint16_t>(*node.expected_device_type & 0xFFFF)
                                   : 402;
}

namespace {
CanopenConfig read_or_throw(const RobotFile& f) {
  f.throw_if_any();
  const std::optional<YamlNode> section = f.section("canopen");
  if (!section) {
    f.diagnostics().add(1, 1, "canopen", "a 'canopen:' section", "nothing");
    f.throw_if_any();
  }
  CanopenConfig c = read_canopen(*section);
  f.throw_if_any();
  return c;
}
}  // namespace

CanopenConfig load_canopen(const std::string& file) {
  return read_or_throw(RobotFile::open(file));
}

CanopenConfig load_canopen_string(const std::string& text, const std::string& name) {
  return read_or_throw(RobotFile::from_string(text, name));
}

}  // namespace jointd::config
