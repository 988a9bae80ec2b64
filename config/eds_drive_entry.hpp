// From a vendor's EDS to the drive entry of the robot file (jointctl canopen eds): the device
// type and identity, the PDO maps jointd needs built from objects the EDS marks PDO-mappable
// (the EDS's default maps when they already carry them), the mode among those 0x6502 supports,
// and the scaling from 0x608F / 0x6091 / 0x6092 / 0x6076. What the EDS says beyond that (default
// maps, limits, option codes, values it does not give) becomes comments; what makes the device
// unusable for jointd becomes problems naming file:line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "config/eds_loader.hpp"
#include "drivers/canopen/node_config.hpp"
#include "drivers/cia402/drive.hpp"

namespace jointd::config {

struct EdsEntryOptions {
  std::string name = "drive1";
  std::uint8_t node = 1;
  std::optional<cia402::Mode> mode;  // default: csp, csv, cst, the first the drive supports
};

struct EdsDriveEntry {
  canopen::NodeConfig node;
  cia402::DriveConfig drive;
  std::vector<std::string> comments;  // one line each, printed as "# ..." above the entry
  std::vector<std::string> problems;  // "FILE:LINE: ..." — jointd cannot run it as described
};

// A default PDO of the EDS (0x1400+k / 0x1600+k, 0x1800+k / 0x1A00+k, k = number - 1).
struct EdsPdo {
  canopen::PdoConfig pdo;  // entries and transmission type as the EDS's defaults say
  bool enabled = false;    // COB-ID bit 31 clear by default
  std::uint32_t cob_id = 0;
};
std::vector<EdsPdo> eds_default_pdos(const Eds& eds, canopen::PdoDirection dir, std::uint8_t node,
                                     std::vector<std::string>* problems);

// The CiA 402 factor group as a drive's objects give it (from its EDS defaults, or read from
// the drive by SDO), and what follows for the robot file's scaling.
struct DriveFactors {
  std::optional<std::int64_t> encoder_increments, encoder_revolutions;  // 0x608F:1 / :2
  std::optional<std::int64_t> gear_motor, gear_shaft;                   // 0x6091:1 / :2
  std::optional<std::int64_t> feed, feed_revolutions;                   // 0x6092:1 / :2
  std::optional<std::int64_t> rated_torque_mnm;                         // 0x6076
};
// Position units per motor revolution (the entry's counts_per_rev): the feed per shaft
// revolution over the gear ratio when 0x6092 is given, else 0x608F's increments per revolution.
std::optional<double> counts_per_rev(const DriveFactors& f);
// 0x6076 in N·m, when the drive gives a positive value.
std::optional<double> rated_torque_nm(const DriveFactors& f);
DriveFactors eds_drive_factors(const Eds& eds, std::uint8_t node);

EdsDriveEntry drive_entry_from_eds(const Eds& eds, const EdsEntryOptions& options);

}  // namespace jointd::config
