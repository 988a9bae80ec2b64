// The robot file's names of the PID parameters (LinuxCNC's), one table read by the file's loader
// (controller.pid.<drive>) and by the live parameters (jointctl param), so both accept and
// refuse a value the same way.
#pragma once

#include "control/pid/pid.hpp"

namespace jointd::control {

struct PidKey {
  const char* name;                  // as in the file: "Pgain", "maxerrorI"
  double PidParameters::*member;
  bool non_negative;                 // a limit or a band (>= 0); gains may be negative
};

inline constexpr PidKey kPidKeys[] = {
    {"Pgain", &PidParameters::pgain, false},         {"Igain", &PidParameters::igain, false},
    {"Dgain", &PidParameters::dgain, false},         {"bias", &PidParameters::bias, false},
    {"FF0", &PidParameters::ff0, false},             {"FF1", &PidParameters::ff1, false},
    {"FF2", &PidParameters::ff2, false},             {"deadband", &PidParameters::deadband, true},
    {"maxerror", &PidParameters::maxerror, true},    {"maxerrorI", &PidParameters::maxerror_i, true},
    {"maxerrorD", &PidParameters::maxerror_d, true}, {"maxcmdD", &PidParameters::maxcmd_d, true},
    {"maxcmdDD", &PidParameters::maxcmd_dd, true},   {"maxoutput", &PidParameters::maxoutput, true},
};

}  // namespace jointd::control
