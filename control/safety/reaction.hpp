// How the controller stops for each kind of fault: an IEC 60204-1 stop category and whether
// the stop keeps to the planned path.
//   category 0  remove power now (drives disabled, brakes engage at once)
//   category 1  controlled stop with power, then remove it (disable, brakes in)
//   category 2  controlled stop, power kept (the arm holds where it stopped)
// A controlled stop on the path is the controller's (path_stop.hpp: every joint, coupled ones
// together, decelerated along the trajectory); otherwise, and for any drive that can no longer
// be commanded (silent node, bus off, drive in fault), it is the drive's own quick stop (its
// 0x605A option with the 0x6085 ramp, written at boot from the file's limits).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "control/safety/fault_kind.hpp"

namespace jointd::control::safety {

struct Reaction {
  std::uint8_t category = 1;  // 0, 1, 2
  bool path = true;           // controlled stop along the path (category 1 and 2)
};

struct ReactionTable {
  std::array<Reaction, kFaultKindCount> by_kind{};
  const Reaction& operator[](FaultKind f) const { return by_kind[static_cast<std::size_t>(f)]; }
  Reaction& operator[](FaultKind f) { return by_kind[static_cast<std::size_t>(f)]; }
};

// The defaults: category 1 on the path for whatever leaves the position trustworthy (a drive
// or node lost, a limit, following error, the loop late, an operator's quick stop); category
// 0 where the position itself is in doubt (transmission) or nothing moves yet (enable
// timeout); a planner failure has no path left, so the drives' own ramps stop it.
ReactionTable default_reactions();

// "category 1, on the path" / "category 0 (power off)" / "category 2, drives' quick stop".
std::string_view describe(const Reaction& r);

}  // namespace jointd::control::safety
