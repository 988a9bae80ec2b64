#include "control/safety/reaction.hpp"

namespace jointd::control::safety {

ReactionTable default_reactions() {
  ReactionTable t;
  for (Reaction& r : t.by_kind) r = {1, true};
  t[FaultKind::kTransmission] = {0, false};
  t[FaultKind::kEnableTimeout] = {0, false};
  t[FaultKind::kPlanner] = {1, false};
  t[FaultKind::kHoming] = {1, false};  // the homing drive moves on its own: its ramp stops it
  return t;
}

std::string_view describe(const Reaction& r) {
  if (r.category == 0) return "category 0: power off at once";
  if (r.category == 1)
    return r.path ? "category 1: stop on the path, then power off"
                  : "category 1: drives' quick stop, then power off";
  return r.path ? "category 2: stop on the path, hold" : "category 2: drives' quick stop, hold";
}

}  // namespace jointd::control::safety
