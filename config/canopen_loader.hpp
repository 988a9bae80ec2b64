// Reads the `canopen:` section of a jointd config into the plain structs drivers/ takes
// (canopen::BusConfig with its nodes, cia402::DriveConfig per node). Every problem is reported
// with file:line:col and key path; nothing is half-accepted.
//
// canopen:
//   cycle_rate: 500                    # Hz, the loop rate the bus budget is checked against
//   buses:
//     - name: can0
//       uri: udp://127.0.0.1:15001?local=15000   # socketcan://can0, loopback://NAME
//       bitrate: 1000000                # optional (default 1 Mbit/s)
//       data_bitrate: 0                 # optional, CAN FD data phase
//       master_node_id: 127             # optional
//       sync_counter: 0                 # optional SYNC counter overflow (0 = none, 2..240)
//       master_heartbeat: 0.05          # optional, s (0 = off)
//       load_ceiling: 0.8               # optional, refuse configs above this bus load
//       tpdo_timeout_syncs: 3           # optional, SYNCs a drive's TPDOs may miss in a row
//       drives:
//         - name: joint1
//           node: 1
//           device_type: 0x00020192     # optional: checked at boot (profile bits by default)
//           identity: {vendor: 0x000004D2, product: 0x6A73, revision: 0x00010000}  # optional,
//                                        # 0x1018:1..3, compared by jointctl commission
//           mode: csp                   # csp | csv | cst
//           quick_stop_option: 2        # optional 0x605A (0..8)
//           fault_reaction_option: 2    # optional 0x605E (0..4)
//           abort_connection_option: 1  # optional 0x6007
//           heartbeat: {producer: 0.05, timeout: 0.15, master_timeout: 0.15}   # optional, s
//           boot: {boot_up_timeout: 2, sdo_timeout: 0.1, sdo_retries: 2, operational_timeout: 1}
//           scaling: {counts_per_rev: 131072, velocity_units_per_rev_s: 131072, rated_torque: 2.4}
//           rpdo:
//             - {number: 1, transmission_type: 1, map: [controlword, target_position]}
//           tpdo:
//             - {number: 1, map: [statusword, position_actual, torque_actual]}
// Map entries are object names (controlword, statusword, mode, mode_display, position_actual,
// velocity_actual, torque_actual, current_actual, target_position, target_velocity,
// target_torque, velocity_offset, torque_offset, error_code, following_error, digital_inputs)
// or raw "0xINDEX:SUB/BITS" (append "s" for signed, e.g. "0x2001:0/16s").
// A device whose device_type is not a CiA 402 one (profile bits other than 402, e.g. a CiA 408
// valve, 0x0198) is booted at the CiA 301 layer only (NMT, PDO mapping, heartbeats): the CiA 402
// keys (mode, *_option, scaling, homing) are refused on it, and no CiA 402 object is written.
// A CiA 408 valve with a `valve:` key is a valve drive (drivers/cia408/valve.hpp;
// docs/hydraulics.md):
//         - name: lift
//           node: 1
//           device_type: 0x00010198     # profile 408
//           valve:
//             control_mode: spool_closed_loop   # spool_open_loop | spool_closed_loop |
//             axis_position spool_full_scale: 16384           # the INT16 set point at 100 % spool
//             (required) hold_spool: 0                     # optional, -1..1: the spool in HOLD
//             (0x6314:1) set_point: spool_set_point        # optional: the RPDO entry carrying the
//             set point
//                                               # (default spool_set_point; axis_demand in mode 9)
//             spool_actual: spool_actual        # optional: the TPDO entry with the actual spool
//             transducer: {counts_per_metre: 100000, zero: 0,   # or counts_per_rad (a motor)
//                          node: 11,             # optional: a separate encoder node (CiA 406)
//                          position: axis_position_actual}  # the TPDO entry with the position
//                                               # (default axis_position_actual, or position_value
//                                               # on an encoder node)
//           rpdo: [{number: 1, map: [device_control_word, spool_set_point]}]
//           tpdo: [{number: 1, map: [device_status_word, spool_actual, axis_position_actual]}]
// The map names of the valve's objects are cia408::kObjects' (spool_set_point, spool_actual,
// axis_position_actual, axis_demand, ...), position_value the CiA 406 encoder's 0x6004.
#pragma once

#include <string>
#include <vector>

#include "config/yaml_node.hpp"
#include "drivers/canopen/node_config.hpp"
#include "drivers/cia402/drive.hpp"
#include "drivers/cia408/valve.hpp"

namespace jointd::config {

struct CanopenConfig {
  double cycle_rate_hz = 0;
  std::vector<canopen::BusConfig> buses;
  // drives[b][k]: the CiA 402 settings of buses[b].nodes[k] (also in its extra_writes).
  std::vector<std::vector<cia402::DriveConfig>> drives;
  // valves[b][k]: the CiA 408 settings of buses[b].nodes[k] when it is a valve (also in its
  // extra_writes), nullopt otherwise.
  std::vector<std::vector<std::optional<cia408::ValveConfig>>> valves;
};

CanopenConfig read_canopen(const YamlNode& section);
// The loader's name for a mapped object ("controlword"), or its raw "0xINDEX:SUB/BITS[s]" form:
// what a map: entry says for it.
std::string pdo_entry_name(const canopen::PdoEntry& e);
// Whether the node is a CiA 402 drive (device_type profile bits 402).
bool is_cia402(const canopen::NodeConfig& node);
// The device type's profile number (0x1000 low word; 402 when the file gives none).
std::uint16_t profile_of(const canopen::NodeConfig& node);
// Reads `canopen:` from a file; throws ConfigError listing every problem.
CanopenConfig load_canopen(const std::string& file);
CanopenConfig load_canopen_string(const std::string& text, const std::string& name = "<string>");

}  // namespace jointd::config
