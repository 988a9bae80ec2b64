#include "drivers/cia408/scaling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jointd::cia408 {

std::int16_t spool_to_set_point(const ValveScaling& s, double per_unit) {
  if (std::isnan(per_unit)) return 0;
  const double v = std::nearbyint(std::clamp(per_unit, -1.0, 1.0) * s.spool_full_scale);
  return static_cast<std::int16_t>(std::clamp(v, -32768.0, 32767.0));
}

double set_point_to_spool(const ValveScaling& s, std::int64_t value) {
  return static_cast<double>(value) / s.spool_full_scale;
}

std::int32_t position_to_counts(const ValveScaling& s, double position) {
  if (std::isnan(position)) return static_cast<std::int32_t>(s.zero_counts);
  const double v =
      std::nearbyint(position * s.counts_per_unit + static_cast<double>(s.zero_counts));
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::clamp(v, lo, hi));
}

double counts_to_position(const ValveScaling& s, std::int64_t counts) {
  return static_cast<double>(counts - s.zero_counts) / s.counts_per_unit;
}

}  // namespace jointd::cia408
