// CANopen configuration as plain structs: what config/ builds from YAML and what the master,
// the boot sequence and the bus budget read. Times in seconds (SI).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "drivers/canopen/pdo.hpp"
#include "drivers/canopen/sdo_write.hpp"

namespace jointd::canopen {

// Per-step limits of the boot sequence (config: boot.timeouts).
struct BootTimeouts {
  double boot_up_s = 2.0;  // reset communication → boot-up message
  double sdo_s = 0.1;      // each SDO request → response
  int sdo_retries = 2;
  double operational_s = 1.0;  // NMT start → heartbeat "operational"
};

struct NodeConfig {
  std::string name;  // e.g. "joint1"
  std::uint8_t id = 0;
  // 0x1000 device type the node must report; nullopt = not checked. Only the low 16 bits
  // (profile number, 0x0192 for CiA 402) are compared when expected_device_type_mask says so.
  std::optional<std::uint32_t> expected_device_type;
  std::uint32_t device_type_mask = 0x0000FFFF;
  // 0x1018:1..3 the file expects (identity: in the drive entry). Compared by jointctl
  // commission; the boot does not check them.
  std::optional<std::uint32_t> expected_vendor, expected_product, expected_revision;
  std::vector<PdoConfig> rpdos;
  std::vector<PdoConfig> tpdos;
  double heartbeat_producer_s = 0.05;  // the node's 0x1017
  double heartbeat_timeout_s = 0.15;   // master watching this node (0 = not watched)
  double master_timeout_s = 0.15;      // the node watching the master, 0x1016:1 (0 = off)
  std::vector<SdoWrite> extra_writes;  // profile-specific objects (CiA 402: 0x6060, 0x605A, ...)
  BootTimeouts timeouts;
};

struct BusConfig {
  std::string name = "can0";
  std::string uri = "loopback://can0";
  std::uint32_t bitrate = 1'000'000;
  std::uint32_t data_bitrate = 0;  // CAN FD data phase; 0 = classic bus
  std::uint8_t master_node_id = 127;
  std::uint8_t sync_counter_overflow = 0;  // 0 = SYNC without counter
  double master_heartbeat_s = 0.05;        // master's heartbeat producer
  double load_ceiling = 0.80;              // refuse configurations above this bus load
  // A drive whose TPDOs miss more than this many SYNCs in a row (once they flowed) is a
  // communication fault: CiA 402 drives answer every SYNC, so a few is already abnormal.
  std::uint32_t tpdo_timeout_syncs = 3;
  std::vector<NodeConfig> nodes;
};

}  // namespace jointd::canopen
