// Valve units ↔ SI, once, at the CAN edge. The spool set point and actual value are INT16
// fractions of full stroke in the device's own scale: `spool_full_scale` is the value at 100 %
// (16384 is common, but the device's unit/prefix entries decide: the configuration says, jointd
// never assumes). Spool values here are per unit (−1..1 of full stroke). The transducer's axis
// position is INT32 counts: counts_per_unit per metre (or rad), zero_counts at joint position 0.
// Conversions to device units round to nearest and saturate (spool at ±full scale: the valve
// cannot open further, and a wild command never wraps into the opposite sign).
#pragma once

#include <cstdint>

namespace jointd::cia408 {

struct ValveScaling {
  double spool_full_scale = 0.0;  // INT16 value at 100 % spool (1 .. 32767; 0 = not configured)
  double counts_per_unit = 0.0;   // transducer counts per metre (prismatic) or rad
  std::int64_t zero_counts = 0;   // transducer reading at joint position 0
};

std::int16_t spool_to_set_point(const ValveScaling& s, double per_unit);
double set_point_to_spool(const ValveScaling& s, std::int64_t value);
std::int32_t position_to_counts(const ValveScaling& s, double position);
double counts_to_position(const ValveScaling& s, std::int64_t counts);

}  // namespace jointd::cia408
