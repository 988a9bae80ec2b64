#include "rig/plants/encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace jointd::rig {
namespace {

TEST(Encoder, QuantisesToCountsPerRevolution) {
  const EncoderParams p{4096, 0.0, 1};
  EncoderState s = make_encoder_state(p);
  EXPECT_EQ(encoder_counts(p, s, 0.0), 0);
  EXPECT_EQ(encoder_counts(p, s, 2.0 * std::numbers::pi), 4096);
  EXPECT_EQ(encoder_counts(p, s, -1e-9), -1);  // floor, not truncation
  const double step = 2.0 * std::numbers::pi / 4096;
  EXPECT_EQ(encoder_counts(p, s, 10.5 * step), 10);
  EXPECT_NEAR(encoder_angle(p, 10), 10 * step, 1e-15);
  // Round trip error below one count.
  for (double a = -7.0; a < 7.0; a += 0.013) {
    const double back = encoder_angle(p, encoder_counts(p, s, a));
    EXPECT_GE(a - back, -1e-12);
    EXPECT_LT(a - back, step);
  }
}

TEST(Encoder, IncrementalStartsAtASeededUnknownCount) {
  EncoderParams p{4096, 0.0, 3};
  EXPECT_EQ(encoder_power_on_offset(p), 0) << "absolute";
  p.incremental = true;
  const std::int64_t a = encoder_power_on_offset(p);
  EXPECT_EQ(encoder_power_on_offset(p), a) << "deterministic";
  EXPECT_NE(a, 0);
  EXPECT_LE(std::abs(a), std::int64_t{1} << 24);
  p.seed = 4;
  EXPECT_NE(encoder_power_on_offset(p), a) << "another seed, another offset";
}

TEST(Encoder, IndexPulseOncePerRevolutionAtItsAngle) {
  EncoderParams p{4096, 0.0, 1};
  p.incremental = true;
  p.index_angle = 0.5;
  const double rev = 2.0 * std::numbers::pi;
  double mark = 0;
  EXPECT_FALSE(encoder_index_crossed(p, 0.6, 0.5 + rev - 1e-9, &mark));
  ASSERT_TRUE(encoder_index_crossed(p, 0.6, 0.5 + rev + 1e-9, &mark));
  EXPECT_NEAR(mark, 0.5 + rev, 1e-12);
  ASSERT_TRUE(encoder_index_crossed(p, 0.6, 0.4, &mark)) << "moving negative";
  EXPECT_NEAR(mark, 0.5, 1e-12);
  ASSERT_TRUE(encoder_index_crossed(p, -3 * rev + 0.6, -3 * rev + 0.4, &mark));
  EXPECT_NEAR(mark, -3 * rev + 0.5, 1e-9);
  ASSERT_TRUE(encoder_index_crossed(p, 0.4, 0.4 + 3 * rev, &mark)) << "the nearest of several";
  EXPECT_NEAR(mark, 0.5, 1e-12);
  EXPECT_FALSE(encoder_index_crossed(p, 0.7, 0.7, &mark));
}

TEST(Encoder, NoiseIsSeededAndHasTheConfiguredSpread) {
  const EncoderParams p{1 << 20, 3.0, 42};
  EncoderState a = make_encoder_state(p), b = make_encoder_state(p);
  EncoderState c = make_encoder_state(EncoderParams{1 << 20, 3.0, 43});
  double sum = 0.0, sum2 = 0.0;
  int differ = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const auto ra = encoder_counts(p, a, 1.0);
    EXPECT_EQ(ra, encoder_counts(p, b, 1.0));
    if (encoder_counts(p, c, 1.0) != ra) ++differ;
    const double dev = static_cast<double>(ra) - 1.0 * (1 << 20) / (2.0 * std::numbers::pi);
    sum += dev;
    sum2 += dev * dev;
  }
  EXPECT_GT(differ, n / 2);
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 3.0, 0.15);    // + quantisation (1/√12) barely adds
  EXPECT_NEAR(mean, -0.5, 0.1);  // floor shifts by half a count on average
}

}  // namespace
}  // namespace jointd::rig
