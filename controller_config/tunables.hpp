// What a running controller lets a client change between two cycles (jointctl param set): the
// PID gains, the feed-forward fraction, the speed override, the following-error limits and the
// joints' velocity / acceleration / jerk limits. A plain fixed-size struct: prepared and checked
// off the loop (live_parameters.hpp), then handed over whole and applied between two cycles, so
// a change is never half applied.
#pragma once

#include <array>

#include "control/pid/pid.hpp"
#include "controller_config/controller_config.hpp"

namespace jointd::daemon {

struct Tunables {
  std::array<control::PidParameters, kMaxJoints> pid{};  // per motor
  double feedforward = 1.0;
  double speed_override = 1.0;
  // per joint
  std::array<double, kMaxJoints> following_error{}, min_following_error{};
  std::array<double, kMaxJoints> velocity{}, acceleration{}, jerk{};
};

// A checked change (live_parameters.hpp) as the loop is handed it: the whole new set, and what
// changed in it (for the event).
struct ParamChange {
  Tunables values;
  int param = -1;  // index into param_table() (Event.joint of kParamChanged)
  double previous = 0.0, value = 0.0;
  bool at_rest_only = false;
};

Tunables tunables_of(const ControllerConfig& c);
// Writes t into c, with what follows from it (the supervisor's speed limit and its encoder-jump
// bound). Allocates nothing: the loop calls it.
void apply_tunables(const Tunables& t, ControllerConfig& c);

}  // namespace jointd::daemon
