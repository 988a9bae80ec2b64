// The robot file's names of the PID parameters (LinuxCNC's), one table read by the file's loader
// (controller.pid.<drive>) and by the live parameters (jointctl param), so both accept and
// refuse a value the same way.
#pragma once

#include "control/pid/pid.hpp"

namespace jointd::control {

// What a key's value may be.
enum class PidRange {
  kAny,       // an offset or a gain whose sign the loop's model decides (bias, Dgain, FF0-FF2)
  kLimit,     // a limit or a band: >= 0
  kFeedback,  // Pgain, Igain: >= 0 — negative is positive feedback whatever the axis; a joint's
              // direction is its transmission's sign, set once (docs/bring-up.md)
};

struct PidKey {
  const char* name;                  // as in the file: "Pgain", "maxerrorI"
  double PidParameters::*member;
  PidRange range;
};

inline constexpr PidKey kPidKeys[] = {
    {"Pgain", &PidParameters::pgain, PidRange::kFeedback},
    {"Igain", &PidParameters::igain, PidRange::kFeedback},
    {"Dgain", &PidParameters::dgain, PidRange::kAny},
    {"bias", &PidParameters::bias, PidRange::kAny},
    {"FF0", &PidParameters::ff0, PidRange::kAny},
    {"FF1", &PidParameters::ff1, PidRange::kAny},
    {"FF2", &PidParameters::ff2, PidRange::kAny},
    {"deadband", &PidParameters::deadband, PidRange::kLimit},
    {"maxerror", &PidParameters::maxerror, PidRange::kLimit},
    {"maxerrorI", &PidParameters::maxerror_i, PidRange::kLimit},
    {"maxerrorD", &PidParameters::maxerror_d, PidRange::kLimit},
    {"maxcmdD", &PidParameters::maxcmd_d, PidRange::kLimit},
    {"maxcmdDD", &PidParameters::maxcmd_dd, PidRange::kLimit},
    {"maxoutput", &PidParameters::maxoutput, PidRange::kLimit},
};

}  // namespace jointd::control
