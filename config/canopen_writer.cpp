#include "config/canopen_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config/canopen_loader.hpp"
#include "drivers/canopen/frame_text.hpp"

namespace jointd::config {

namespace {
constexpr double kTwoPi = 6.283185307179586;

void write_pdos(std::ostream& os, const std::string& pad, const char* key,
                const std::vector<canopen::PdoConfig>& pdos) {
  if (pdos.empty()) return;
  os << pad << key << ":\n";
  for (const canopen::PdoConfig& p : pdos) {
    os << pad << "  - {number: " << p.number;
    if (p.transmission_type != canopen::PdoConfig{}.transmission_type)
      os << ", transmission_type: " << static_cast<int>(p.transmission_type);
    if (p.cob_id != 0) os << ", cob_id: " << canopen::hex_text(p.cob_id, 3);
    os << ", map: [";
    for (std::size_t i = 0; i < p.entries.size(); ++i)
      os << (i ? ", " : "") << pdo_entry_name(p.entries[i]);
    os << "]}\n";
  }
}
}  // namespace

std::string yaml_number(double v) {
  char b[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    const double back = std::strtod(b, nullptr);
    if (back == v) break;
  }
  return b;
}

void write_drive_entry(std::ostream& os, const canopen::NodeConfig& n, const cia402::DriveConfig& d,
                       int indent, const std::vector<std::string>& comments) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string in = pad + "  ";
  for (const std::string& c : comments) os << pad << "# " << c << "\n";
  os << pad << "- name: " << n.name << "\n";
  os << in << "node: " << static_cast<int>(n.id) << "\n";
  if (n.expected_device_type)
    os << in << "device_type: " << canopen::hex_text(*n.expected_device_type, 8) << "\n";
  if (n.expected_vendor || n.expected_product || n.expected_revision) {
    os << in << "identity: {";
    const char* sep = "";
    const auto word = [&](const char* key, const std::optional<std::uint32_t>& v) {
      if (!v) return;
      os << sep << key << ": " << canopen::hex_text(*v, 8);
      sep = ", ";
    };
    word("vendor", n.expected_vendor);
    word("product", n.expected_product);
    word("revision", n.expected_revision);
    os << "}\n";
  }
  const bool cia402 = is_cia402(n);
  if (cia402) {
    const char* mode = d.mode == cia402::Mode::kCyclicVelocity ? "csv"
                       : d.mode == cia402::Mode::kCyclicTorque ? "cst"
                                                               : "csp";
    os << in << "mode: " << mode << "\n";
    if (d.quick_stop_option) os << in << "quick_stop_option: " << *d.quick_stop_option << "\n";
    if (d.fault_reaction_option)
      os << in << "fault_reaction_option: " << *d.fault_reaction_option << "\n";
    if (d.abort_connection_option)
      os << in << "abort_connection_option: " << *d.abort_connection_option << "\n";
  }
  os << in << "heartbeat: {producer: " << yaml_number(n.heartbeat_producer_s)
     << ", timeout: " << yaml_number(n.heartbeat_timeout_s)
     << ", master_timeout: " << yaml_number(n.master_timeout_s) << "}\n";
  const canopen::BootTimeouts defaults;
  const canopen::BootTimeouts& t = n.timeouts;
  if (t.boot_up_s != defaults.boot_up_s || t.sdo_s != defaults.sdo_s ||
      t.sdo_retries != defaults.sdo_retries || t.operational_s != defaults.operational_s)
    os << in << "boot: {boot_up_timeout: " << yaml_number(t.boot_up_s)
       << ", sdo_timeout: " << yaml_number(t.sdo_s) << ", sdo_retries: " << t.sdo_retries
       << ", operational_timeout: " << yaml_number(t.operational_s) << "}\n";
  if (cia402) {
    // Per revolution, as the file says it (x / 2π · 2π may miss the integer by an ulp).
    const auto per_rev = [](double per_rad) {
      const double v = per_rad * kTwoPi, r = std::round(v);
      return std::abs(v - r) <= 1e-9 * std::max(1.0, std::abs(v)) ? r : v;
    };
    const double cpr = per_rev(d.scaling.counts_per_rad);
    const double vpr = per_rev(d.scaling.velocity_units_per_rad_s);
    os << in << "scaling: {counts_per_rev: " << yaml_number(cpr);
    if (std::abs(vpr - cpr) > 1e-9 * std::abs(cpr))
      os << ", velocity_units_per_rev_s: " << yaml_number(vpr);
    os << ", rated_torque: " << yaml_number(d.scaling.rated_torque_nm) << "}\n";
    if (d.homing) {
      const cia402::HomingConfig& h = *d.homing;
      os << in << "homing: {method: " << static_cast<int>(h.method)
         << ", speed: " << yaml_number(h.switch_speed);
      if (h.zero_speed != h.switch_speed) os << ", zero_speed: " << yaml_number(h.zero_speed);
      os << ", acceleration: " << yaml_number(h.acceleration);
      if (h.home_offset != 0) os << ", offset: " << h.home_offset;
      os << "}\n";
    }
  }
  write_pdos(os, in, "rpdo", n.rpdos);
  write_pdos(os, in, "tpdo", n.tpdos);
}

}  // namespace jointd::config
