// The live parameters of a running controller as clients see them (jointd/params, `jointctl
// param list`): one entry per parameter, with its value now, and the robot file it came from.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace jointd::protocol {

struct ParamEntry {
  std::string name;   // the robot file's key path: "controller.pid.j1.Pgain"
  double value = 0.0;
  std::string unit;   // "rad", "rad/s", "" (a gain's unit is its loop's)
  bool at_rest_only = false;  // refused while the arm moves
};

struct ParamList {
  std::string file;           // the robot file jointd started with
  std::uint64_t version = 0;  // +1 per change taken by the loop
  std::vector<ParamEntry> entries;
};

}  // namespace jointd::protocol
