// The PUMA 560 with its canopen: drives imported from the EDS corpus by the jointctl program
// (j1-j3 the Acme AX-402, j4-j6 the Nordhaven NDS 2, a PV-408 valve as node 10) and its rig
// serving each node from the EDS: the file the EDS and commission process tests run on.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/subprocess.hpp"

namespace jointd::test {

inline std::string corpus(const std::string& eds) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/eds/" + eds;
}

// jointctl canopen eds FILE --name NAME --node N, as printed (empty if it failed).
inline std::string imported_entry(const std::string& jointctl, const std::string& eds,
                                  const std::string& name, int node) {
  const RunResult r = run_program(
      {jointctl, "canopen", "eds", corpus(eds), "--name", name, "--node", std::to_string(node)});
  return r.exit_code == 0 ? r.out : std::string();
}

struct ImportedArm {
  std::string text;
  std::string entries[7];  // as jointctl printed them: j1..j6, valve1
};

// `uri` is jointd's end of the bus.
inline ImportedArm imported_arm(const std::string& jointctl, const std::string& uri) {
  ImportedArm a;
  std::ifstream in(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml");
  std::stringstream s;
  s << in.rdbuf();
  const std::string puma = s.str();
  std::ostringstream y;
  y << puma.substr(0, puma.find("canopen:")) << "canopen:\n  cycle_rate: 250\n  buses:\n"
    << "    - name: can0\n      uri: " << uri << "\n      master_heartbeat: 0.01\n"
    << "      drives:\n";
  const char* eds[7] = {"acme-ax402.eds",     "acme-ax402.eds",     "acme-ax402.eds",
                        "nordhaven-nds2.eds", "nordhaven-nds2.eds", "nordhaven-nds2.eds",
                        "pv408-valve.eds"};
  const char* names[7] = {"j1", "j2", "j3", "j4", "j5", "j6", "valve1"};
  for (int k = 0; k < 7; ++k) {
    a.entries[k] = imported_entry(jointctl, eds[k], names[k], k < 6 ? k + 1 : 10);
    std::istringstream lines(a.entries[k]);
    for (std::string line; std::getline(lines, line);) y << "        " << line << "\n";
  }
  // The rig's nodes from the same EDS files, in puma560's drives: plants: (after its axes).
  std::string text = y.str();
  std::string rig_drives = "    drives:\n";
  for (int k = 0; k < 7; ++k)
    rig_drives += "      - {name: " + std::string(names[k]) + ", eds: " + corpus(eds[k]) + "}\n";
  text.insert(text.find("\ncanopen:") + 1, rig_drives);
  a.text = text;
  return a;
}

}  // namespace jointd::test
