// A rig drive node described by a vendor's EDS (`drives: plants: drives: - {name, eds: FILE}`): the
// dictionary, identity, device type, default values and default PDO maps from the file
// (DriveNodeOptions::dictionary), and — on a CiA 402 drive — the scaling the device's own objects
// say (0x608F / 0x6091 / 0x6092, 0x6076), so a robot file that disagrees with the drive is
// mis-scaled on the rig as it would be on the real one.
#pragma once

#include <cstdint>
#include <string>

#include "config/eds_loader.hpp"
#include "rig/node/drive_node.hpp"

namespace jointd::rig {

// Fills o from the EDS for node id o->node. Objects of types the rig's dictionary cannot hold
// (REAL, 64-bit, domains) are left out; throws std::invalid_argument if the EDS lists more
// objects than a node holds.
void apply_eds(const config::Eds& eds, DriveNodeOptions* o);

}  // namespace jointd::rig
