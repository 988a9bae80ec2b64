// Valve units: the spool scale is the configuration's (10000 and 16384 both), rounding to nearest
// and saturating at full stroke; the transducer's counts with their zero.
#include "drivers/cia408/scaling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jointd::cia408 {
namespace {

TEST(ValveScaling, SpoolSetPointInTheConfiguredScale) {
  const ValveScaling moog{16384, 1, 0}, percent{10000, 1, 0};
  EXPECT_EQ(spool_to_set_point(moog, 1.0), 16384);
  EXPECT_EQ(spool_to_set_point(percent, 1.0), 10000);
  EXPECT_EQ(spool_to_set_point(percent, -0.25), -2500);
  EXPECT_EQ(spool_to_set_point(percent, 0.12346), 1235);  // nearest
  EXPECT_DOUBLE_EQ(set_point_to_spool(percent, 2500), 0.25);
  EXPECT_DOUBLE_EQ(set_point_to_spool(moog, -8192), -0.5);
  // Beyond full stroke the valve cannot open further; nothing wraps.
  EXPECT_EQ(spool_to_set_point(percent, 7.0), 10000);
  EXPECT_EQ(spool_to_set_point(percent, -1e9), -10000);
  EXPECT_EQ(spool_to_set_point(ValveScaling{32767, 1, 0}, -1.0), -32767);
  EXPECT_EQ(spool_to_set_point(percent, std::nan("")), 0);
}

TEST(ValveScaling, TransducerCountsWithTheirZero) {
  const ValveScaling s{16384, 100000, 50000};  // 10 µm counts, 50000 at q = 0
  EXPECT_EQ(position_to_counts(s, 0.0), 50000);
  EXPECT_EQ(position_to_counts(s, -0.25), 25000);
  EXPECT_EQ(position_to_counts(s, 0.000014), 50001);
  EXPECT_DOUBLE_EQ(counts_to_position(s, 80000), 0.3);
  EXPECT_EQ(position_to_counts(s, 1e9), 2147483647);
  EXPECT_EQ(position_to_counts(s, -1e9), -2147483647 - 1);
}

}  // namespace
}  // namespace jointd::cia408
