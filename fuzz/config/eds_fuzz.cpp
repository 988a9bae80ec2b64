// libFuzzer: a CiA 306 EDS file. Whatever the text, the loader either refuses it with problems
// that each name a place, or returns objects sorted and unique; an entry imported from it without
// problems must load back through the canopen loader and print the same (jointctl canopen eds's
// round trip); a rig node must take its dictionary without crashing.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "config/canopen_loader.hpp"
#include "config/canopen_writer.hpp"
#include "config/eds_drive_entry.hpp"
#include "config/eds_loader.hpp"
#include "rig/node/drive_node.hpp"
#include "rig/plants/dc_motor.hpp"
#include "rig/sim/eds_node.hpp"

namespace config = jointd::config;

namespace {
std::string section(const config::EdsDriveEntry& e) {
  std::ostringstream os;
  os << "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n      uri: loopback://f\n"
        "      drives:\n";
  config::write_drive_entry(os, e.node, e.drive, 8, e.comments);
  return os.str();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  config::Eds eds;
  try {
    eds = config::load_eds_string(text, "fuzz.eds");
  } catch (const config::ConfigError& e) {
    if (e.problems().empty()) std::abort();  // refused without saying why
    for (const config::Problem& p : e.problems())
      if (p.line < 1 || p.path.empty()) std::abort();  // a problem without its place
    return 0;
  }
  for (std::size_t i = 1; i < eds.objects.size(); ++i) {
    const auto& a = eds.objects[i - 1];
    const auto& b = eds.objects[i];
    if (a.index > b.index || (a.index == b.index && a.sub >= b.sub)) std::abort();
  }
  for (std::uint8_t node : {1, 126}) {  // 127 is the master's
    const config::EdsDriveEntry e = config::drive_entry_from_eds(eds, {"j1", node, std::nullopt});
    if (!e.problems.empty()) continue;
    const std::string text1 = section(e);
    config::CanopenConfig c;
    try {
      c = config::load_canopen_string(text1, "imported.yaml");
    } catch (const config::ConfigError&) {
      std::abort();  // an entry without problems that the loader refuses
    }
    config::EdsDriveEntry again = e;
    again.node = c.buses[0].nodes[0];
    again.drive = c.drives[0][0];
    if (section(again) != text1) std::abort();  // not the same entry back
  }
  jointd::rig::DriveNodeOptions o;
  try {
    jointd::rig::apply_eds(eds, &o);
  } catch (const std::invalid_argument&) {
    return 0;  // more objects than a node holds: named, refused
  }
  jointd::rig::DcMotorAxis plant(jointd::rig::DcMotorParams{},
                                 jointd::rig::CurrentLoopParams{1.0, 1000.0}, 0.0);
  jointd::rig::DriveNode n(o, plant);
  (void)n.od().size();
  return 0;
}
