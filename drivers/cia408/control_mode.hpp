// CiA 408 control modes (0x6043) — what the valve's own electronics close. jointd drives the
// three a position axis needs: the spool open or closed loop (jointd closes the position loop,
// output = spool set point) and axis position control (the valve closes the loop on its
// transducer, jointd sends the position demand, as CSP on CiA 402).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace jointd::cia408 {

enum class ControlMode : std::int8_t {
  kNone = 0,
  kSpoolOpenLoop = 1,
  kSpoolClosedLoop = 2,
  kPressureFlow = 5,
  kAxisVelocity = 7,
  kAxisPosition = 9,
  kFlow = 13,
};

// The robot file's words: "spool_open_loop", "spool_closed_loop", "axis_position".
inline constexpr std::string_view kModeNames[] = {"spool_open_loop", "spool_closed_loop",
                                                  "axis_position"};
std::string_view to_string(ControlMode m);
// One of kModeNames; nullopt otherwise.
std::optional<ControlMode> mode_from_name(std::string_view name);
// The valve takes a spool set point (modes 1, 2) rather than an axis demand (9).
inline bool takes_spool_set_point(ControlMode m) {
  return m == ControlMode::kSpoolOpenLoop || m == ControlMode::kSpoolClosedLoop;
}

}  // namespace jointd::cia408
