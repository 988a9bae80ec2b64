// jointctl commission --robot FILE: the commissioning walk-through on a live bus. Scans each bus
// of the file's canopen: section, reads every answering node's identity and configuration
// objects by SDO (uploads only: nothing is written, no NMT command is sent, nothing moves),
// compares them with the file's drive entries and prints the differences and the YAML that would
// match the drives. Exit 0: no difference; 1: differences; 2: usage or config error.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/interrupt.hpp"
#include "config/canopen_loader.hpp"
#include "config/canopen_writer.hpp"
#include "config/eds_drive_entry.hpp"
#include "drivers/can/bus_uri.hpp"
#include "drivers/canopen/scanner.hpp"
#include "drivers/canopen/sdo_abort.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "drivers/cia402/objects.hpp"
#include "tools/canopen_io.hpp"
#include "tools/commands.hpp"
#include "tools/json.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

namespace {

constexpr double kTwoPi = 6.283185307179586;

// s and spaces up to `width` characters (UTF-8: "N·m" is three), at least one space.
std::string padded(const std::string& s, std::size_t width) {
  std::size_t chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  return s + std::string(chars < width ? width - chars : 1, ' ');
}

// The objects read from each CiA 402 drive (and from every node: 0x1017).
struct ObjectRead {
  std::uint16_t index;
  std::uint8_t sub;
  bool is_signed;
  const char* what;
};
constexpr ObjectRead kReads[] = {
    {0x1017, 0, false, "heartbeat producer time (ms)"},
    {cia402::obj::kSupportedDriveModes, 0, false, "supported drive modes"},
    {0x608F, 1, false, "position encoder resolution: increments"},
    {0x608F, 2, false, "position encoder resolution: motor revolutions"},
    {0x6091, 1, false, "gear ratio: motor revolutions"},
    {0x6091, 2, false, "gear ratio: shaft revolutions"},
    {0x6092, 1, false, "feed constant: feed"},
    {0x6092, 2, false, "feed constant: shaft revolutions"},
    {0x6076, 0, false, "rated torque (mN·m)"},
    {0x6072, 0, false, "max torque (per mille of rated)"},
    {0x607D, 1, true, "software position limit min"},
    {0x607D, 2, true, "software position limit max"},
    {0x605A, 0, true, "quick stop option code"},
    {0x605E, 0, true, "fault reaction option code"},
    {0x6007, 0, true, "abort connection option code"},
    {0x6085, 0, false, "quick stop deceleration"},
};

struct Value {
  bool ok = false;
  std::int64_t v = 0;
  std::string why;  // when not ok
};

struct NodeFacts {
  canopen::ScanEntry scan;
  std::map<std::uint32_t, Value> values;  // (index << 8 | sub)
  const Value& at(std::uint16_t index, std::uint8_t sub) const {
    static const Value none{false, 0, "not read"};
    const auto it = values.find((std::uint32_t{index} << 8) | sub);
    return it == values.end() ? none : it->second;
  }
  std::optional<std::int64_t> get(std::uint16_t index, std::uint8_t sub) const {
    const Value& x = at(index, sub);
    return x.ok ? std::optional<std::int64_t>(x.v) : std::nullopt;
  }
};

// One SDO upload to completion (or interrupt).
Value read_object(can::Bus& bus, std::uint8_t node, const ObjectRead& r,
                  const canopen::SdoTiming& timing) {
  canopen::SdoClient c(node, timing);
  c.upload(r.index, r.sub, steady_ns());
  run_transfer(bus, c, [&] { wait_for_traffic(bus); });
  Value out;
  if (c.state() != canopen::SdoState::kDone) {
    out.why = c.state() == canopen::SdoState::kAborted
                  ? std::string(canopen::sdo_abort_text(c.abort_code()))
                  : std::string("no answer");
    return out;
  }
  const auto d = c.data();
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < d.size() && i < 8; ++i) u |= std::uint64_t{d[i]} << (8 * i);
  if (r.is_signed && !d.empty() && d.size() < 8) {
    const std::uint64_t m = std::uint64_t{1} << (8 * d.size() - 1);
    out.v = static_cast<std::int64_t>((u ^ m) - m);
  } else {
    out.v = static_cast<std::int64_t>(u);
  }
  out.ok = true;
  return out;
}

config::DriveFactors factors_of(const NodeFacts& f) {
  return {f.get(0x608F, 1), f.get(0x608F, 2), f.get(0x6091, 1), f.get(0x6091, 2),
          f.get(0x6092, 1), f.get(0x6092, 2), f.get(0x6076, 0)};
}

std::string mode_words(std::int64_t modes) {
  std::string s;
  const std::pair<int, const char*> bits[] = {{0, "pp"}, {2, "pv"},  {3, "tq"},  {5, "homing"},
                                              {6, "ip"}, {7, "csp"}, {8, "csv"}, {9, "cst"}};
  for (const auto& [bit, word] : bits)
    if ((modes >> bit) & 1) s += std::string(s.empty() ? "" : " ") + word;
  return s.empty() ? "none" : s;
}

int mode_bit(cia402::Mode m) {
  return m == cia402::Mode::kCyclicVelocity ? 8 : m == cia402::Mode::kCyclicTorque ? 9 : 7;
}

struct Report {
  std::ostringstream text;  // the table
  std::vector<std::string> differences;
  std::ostringstream yaml;  // suggested entries
  json::Value nodes = json::Value::array();
};

// Compares one drive entry with what its node said; adds the corrected entry when they differ.
void compare(const canopen::NodeConfig& file_node, const cia402::DriveConfig& file_drive,
             const NodeFacts& f, Report& r) {
  canopen::NodeConfig node = file_node;
  cia402::DriveConfig drive = file_drive;
  const std::string who = "node " + std::to_string(node.id) + " (" + node.name + ")";
  std::size_t before = r.differences.size();
  auto differ = [&](const std::string& key, const std::string& drive_says,
                    const std::string& file_says) {
    r.differences.push_back(who + ": " + key + ": the drive says " + drive_says + ", the file " +
                            file_says);
  };
  auto row = [&](const std::string& what, const std::string& drive_says,
                 const std::string& file_says, bool ok) {
    r.text << "  " << padded(what, 32) << padded(drive_says, 36) << padded(file_says, 24)
           << (ok ? "ok" : "DIFFERS") << "\n";
  };
  const canopen::ScanEntry& s = f.scan;
  r.text << who << ": \"" << s.device_name << "\"\n";
  const std::uint32_t expected = node.expected_device_type.value_or(0);
  const bool type_ok = !node.expected_device_type || (s.device_type & node.device_type_mask) ==
                                                         (expected & node.device_type_mask);
  row("device type (0x1000)", hex(s.device_type, 8),
      node.expected_device_type ? hex(expected, 8) : "-", type_ok);
  if (!type_ok) {
    differ("device_type", hex(s.device_type, 8), hex(expected, 8));
    node.expected_device_type = s.device_type;
  }
  const auto ident = [&](const char* key, std::optional<std::uint32_t>* expect, std::uint32_t got) {
    if (!s.has_identity) return;
    const bool ok = !*expect || **expect == got;
    row(std::string("identity.") + key, hex(got, 8), *expect ? hex(**expect, 8) : "-", ok);
    if (!ok) {
      differ(std::string("identity.") + key, hex(got, 8), hex(**expect, 8));
      *expect = got;
    }
  };
  ident("vendor", &node.expected_vendor, s.vendor);
  ident("product", &node.expected_product, s.product);
  ident("revision", &node.expected_revision, s.revision);
  if (const auto hb = f.get(0x1017, 0))
    row("heartbeat (0x1017)", std::to_string(*hb) + " ms now",
        config::yaml_number(node.heartbeat_producer_s * 1000) + " ms at boot", true);
  const bool is402 = config::is_cia402(file_node) && (s.device_type & 0xFFFF) == 402;
  if (is402) {
    const char* mode = drive.mode == cia402::Mode::kCyclicVelocity ? "csv"
                       : drive.mode == cia402::Mode::kCyclicTorque ? "cst"
                                                                   : "csp";
    if (const auto modes = f.get(cia402::obj::kSupportedDriveModes, 0)) {
      const bool ok = (*modes >> mode_bit(drive.mode)) & 1;
      row("modes (0x6502)", mode_words(*modes), std::string("mode: ") + mode, ok);
      if (!ok) differ("mode", "it supports " + mode_words(*modes), std::string("uses ") + mode);
    } else {
      row("modes (0x6502)", "unreadable: " + f.at(0x6502, 0).why, std::string("mode: ") + mode,
          true);
    }
    const double file_cpr = drive.scaling.counts_per_rad * kTwoPi;
    const config::DriveFactors factors = factors_of(f);
    if (const auto cpr = config::counts_per_rev(factors)) {
      std::string from = factors.feed ? "0x6092/0x6091" : "0x608F";
      const bool ok = std::abs(*cpr - file_cpr) <= 1e-9 * std::abs(*cpr);
      row("counts_per_rev", config::yaml_number(*cpr) + " (" + from + ")",
          config::yaml_number(file_cpr), ok);
      if (!ok) {
        differ("scaling.counts_per_rev", config::yaml_number(*cpr) + " (" + from + ")",
               config::yaml_number(file_cpr));
        drive.scaling.counts_per_rad = *cpr / kTwoPi;
        drive.scaling.velocity_units_per_rad_s = *cpr / kTwoPi;
      }
    } else {
      row("counts_per_rev", "unchecked: no 0x608F/0x6092", config::yaml_number(file_cpr), true);
    }
    if (const auto rated = config::rated_torque_nm(factors)) {
      const bool ok = std::abs(*rated - drive.scaling.rated_torque_nm) < 0.0005;
      row("rated torque (0x6076)", config::yaml_number(*rated) + " N·m",
          config::yaml_number(drive.scaling.rated_torque_nm) + " N·m", ok);
      if (!ok) {
        differ("scaling.rated_torque", config::yaml_number(*rated) + " N·m (0x6076)",
               config::yaml_number(drive.scaling.rated_torque_nm) + " N·m");
        drive.scaling.rated_torque_nm = *rated;
      }
    } else {
      row("rated torque (0x6076)", "unchecked: " + f.at(0x6076, 0).why,
          config::yaml_number(drive.scaling.rated_torque_nm) + " N·m", true);
    }
    if (const auto max = f.get(0x6072, 0))
      row("max torque (0x6072)",
          std::to_string(*max) + " ‰ = " +
              config::yaml_number(static_cast<double>(*max) * 1e-3 *
                                  drive.scaling.rated_torque_nm) +
              " N·m",
          "-", true);
    if (const auto lo = f.get(0x607D, 1), hi = f.get(0x607D, 2); lo && hi)
      row("limits (0x607D)", "[" + std::to_string(*lo) + ", " + std::to_string(*hi) + "]", "-",
          true);
    // Option codes: the file's are written at boot; shown so the difference is known.
    const auto option = [&](std::uint16_t index, const char* key,
                            const std::optional<std::int16_t>& file_value) {
      if (const auto v = f.get(index, 0))
        row(std::string(key) + " (" + hex(index, 4) + ")", std::to_string(*v) + " now",
            file_value ? std::to_string(*file_value) + " at boot" : "-", true);
    };
    option(0x605A, "quick_stop_option", drive.quick_stop_option);
    option(0x605E, "fault_reaction_option", drive.fault_reaction_option);
    option(0x6007, "abort_connection", drive.abort_connection_option);
    if (const auto v = f.get(0x6085, 0))
      row("quick stop decel (0x6085)", std::to_string(*v) + " units/s² now", "-", true);
  }
  json::Value j = json::Value::object();
  j["node"] = node.id;
  j["name"] = node.name;
  j["device_type"] = hex(s.device_type, 8);
  j["differences"] = r.differences.size() - before;
  r.nodes.push_back(j);
  if (r.differences.size() != before) config::write_drive_entry(r.yaml, node, drive, 8);
}

// A node that answered but is not in the file: the entry it would need.
void suggest_new(const NodeFacts& f, Report& r) {
  const canopen::ScanEntry& s = f.scan;
  r.differences.push_back("node " + std::to_string(s.node) + ": on the bus (device type " +
                          hex(s.device_type, 8) + ", \"" + s.device_name + "\"), not in the file");
  r.text << "node " << static_cast<int>(s.node) << ": \"" << s.device_name << "\" device type "
         << hex(s.device_type, 8) << ": not in the file\n";
  canopen::NodeConfig n;
  cia402::DriveConfig d;
  n.name = "node" + std::to_string(s.node);
  n.id = s.node;
  n.expected_device_type = s.device_type;
  if (s.has_identity) {
    n.expected_vendor = s.vendor;
    n.expected_product = s.product;
    n.expected_revision = s.revision;
  }
  std::vector<std::string> notes = {"node " + std::to_string(s.node) +
                                    ": name it after its joint or motor; PDO maps are jointd's "
                                    "defaults — check them with jointctl canopen eds"};
  if ((s.device_type & 0xFFFF) == 402) {
    const config::DriveFactors factors = factors_of(f);
    if (const auto cpr = config::counts_per_rev(factors))
      d.scaling.counts_per_rad = d.scaling.velocity_units_per_rad_s = *cpr / kTwoPi;
    else
      notes.push_back("PLACEHOLDER counts_per_rev: the drive has no 0x608F / 0x6092");
    if (const auto rated = config::rated_torque_nm(factors))
      d.scaling.rated_torque_nm = *rated;
    else
      notes.push_back("PLACEHOLDER rated_torque: the drive has no 0x6076");
    if (const auto modes = f.get(cia402::obj::kSupportedDriveModes, 0)) {
      for (auto m : {cia402::Mode::kCyclicTorque, cia402::Mode::kCyclicVelocity,
                     cia402::Mode::kCyclicPosition})
        if ((*modes >> mode_bit(m)) & 1) d.mode = m;
    }
    const std::uint16_t target = d.mode == cia402::Mode::kCyclicVelocity ? 0x60FF
                                 : d.mode == cia402::Mode::kCyclicTorque ? 0x6071
                                                                         : 0x607A;
    canopen::PdoConfig rx, tx;
    rx.direction = canopen::PdoDirection::kRx;
    tx.direction = canopen::PdoDirection::kTx;
    rx.entries = {{0x6040, 0, 16, false},
                  {target, 0, static_cast<std::uint8_t>(target == 0x6071 ? 16 : 32), true}};
    tx.entries = {{0x6041, 0, 16, false}, {0x6064, 0, 32, true}, {0x6077, 0, 16, true}};
    n.rpdos = {rx};
    n.tpdos = {tx};
  }
  config::write_drive_entry(r.yaml, n, d, 8, notes);
}

}  // namespace

int run_commission(cli::Args& args, std::istream& in, std::ostream& out, std::ostream& err) {
  (void)in;
  const cli::InterruptScope interrupt;
  const std::string robot = robot_path_option(args);
  const auto bus_override = args.option("--bus");
  const bool as_json = args.flag("--json");
  const double timeout = args.number_option("--timeout", 0.1);
  if (!(timeout > 0 && timeout <= 10)) throw cli::UsageError("--timeout must be in (0, 10] seconds");
  std::vector<std::uint8_t> candidates;
  if (auto n = args.option("--nodes")) candidates = parse_nodes(*n);
  args.finish();
  const config::CanopenConfig cfg = config::load_canopen(robot);  // ConfigError: exit 2
  if (bus_override && cfg.buses.size() != 1)
    throw cli::UsageError("--bus overrides the bus of a single-bus file; " + robot + " has " +
                     std::to_string(cfg.buses.size()));
  const canopen::SdoTiming timing{static_cast<std::int64_t>(timeout * 1e9), 1};
  Report r;
  for (std::size_t b = 0; b < cfg.buses.size(); ++b) {
    const canopen::BusConfig& bc = cfg.buses[b];
    const std::string uri = bus_override ? *bus_override : bc.uri;
    std::string e;
    const std::unique_ptr<can::Bus> bus = can::open_bus(uri, &e);
    if (!bus) throw cli::UsageError("bus " + bc.name + " (" + uri + "): " + e);
    canopen::ScanOptions so;
    so.nodes = candidates;
    so.timing = timing;
    so.timing.retries = 0;
    canopen::Scanner scan(so);
    while (!scan.finished() && !cli::InterruptScope::requested()) {
      const std::int64_t now = steady_ns();
      can::CanFrame f;
      while (bus->receive(f, now) == can::BusResult::kOk) scan.on_frame(f, now);
      scan.step(now, *bus);
      if (!scan.finished()) wait_for_traffic(*bus);
    }
    if (cli::InterruptScope::requested()) {
      err << "commission: interrupted\n";
      return 1;
    }
    const auto found = scan.results();
    r.text << "bus " << bc.name << " (" << uri << "): " << found.size() << " of "
           << scan.candidates() << " nodes answered\n";
    std::vector<bool> in_file(found.size(), false);
    for (std::size_t k = 0; k < bc.nodes.size(); ++k) {
      const canopen::NodeConfig& node = bc.nodes[k];
      std::size_t i = 0;
      while (i < found.size() && found[i].node != node.id) ++i;
      if (i == found.size()) {
        r.differences.push_back("node " + std::to_string(node.id) + " (" + node.name +
                                "): in the file, but it did not answer on " + bc.name +
                                " (0x1000 read timed out)");
        r.text << "node " << static_cast<int>(node.id) << " (" << node.name << "): no answer\n";
        continue;
      }
      in_file[i] = true;
      NodeFacts f;
      f.scan = found[i];
      for (const ObjectRead& o : kReads) {
        if (o.index >= 0x6000 && (f.scan.device_type & 0xFFFF) != 402) continue;
        f.values[(std::uint32_t{o.index} << 8) | o.sub] = read_object(*bus, node.id, o, timing);
      }
      compare(node, cfg.drives[b][k], f, r);
    }
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (in_file[i]) continue;
      NodeFacts f;
      f.scan = found[i];
      for (const ObjectRead& o : kReads)
        if (o.index < 0x6000 || (f.scan.device_type & 0xFFFF) == 402)
          f.values[(std::uint32_t{o.index} << 8) | o.sub] =
              read_object(*bus, f.scan.node, o, timing);
      suggest_new(f, r);
    }
  }
  if (as_json) {
    json::Value j = json::Value::object();
    j["robot"] = robot;
    j["nodes"] = r.nodes;
    json::Value d = json::Value::array();
    for (const std::string& s : r.differences) d.push_back(s);
    j["differences"] = d;
    j["suggested_yaml"] = r.yaml.str();
    out << json::dump(j) << "\n";
  } else {
    out << r.text.str();
    if (r.differences.empty()) {
      out << "no differences: the drives match " << robot << "\n";
    } else {
      out << "\n"
          << r.differences.size() << " difference" << (r.differences.size() == 1 ? "" : "s")
          << ":\n";
      for (const std::string& s : r.differences) out << "  " << s << "\n";
      out << "\nsuggested YAML (canopen: buses: - drives: entries that would match):\n"
          << r.yaml.str();
    }
  }
  return r.differences.empty() ? 0 : 1;
}

}  // namespace jointd::tools
