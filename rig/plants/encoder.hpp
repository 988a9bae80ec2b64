// Shaft encoder: quantisation to counts per revolution and optional Gaussian noise from a seeded
// generator (splitmix64 + Box–Muller), so every run with the same seed reads the same counts.
#pragma once

#include <cstdint>

namespace jointd::rig {

struct EncoderParams {
  std::int64_t counts_per_rev = 0;  // 0: ideal (no quantisation)
  double noise_counts = 0.0;        // standard deviation of the reading noise, counts
  std::uint64_t seed = 1;
  // Incremental (A/B + index): counts from an unknown value at power-on, one index pulse per
  // revolution at index_angle + 2πk. Absolute: counts from the shaft's zero.
  bool incremental = false;
  double index_angle = 0.0;  // rad
};

struct EncoderState {
  std::uint64_t rng = 1;
};

EncoderState make_encoder_state(const EncoderParams& p);

// Counts for a shaft angle (rad): floor(angle·cpr/2π + noise). For cpr = 0 the result is the
// angle in micro-radians (a stand-in that keeps the interface integral).
std::int64_t encoder_counts(const EncoderParams& p, EncoderState& s, double angle);

// The angle a count reading stands for (the lower edge of the count's interval).
double encoder_angle(const EncoderParams& p, std::int64_t counts);

// The count an incremental encoder's counter is off by from power-on (unknown to the drive,
// fixed by the seed, within ±2²⁴ counts); 0 for an absolute encoder.
std::int64_t encoder_power_on_offset(const EncoderParams& p);

// Whether the shaft passed an index pulse moving from angle `from` to `to` (either direction);
// *mark is the pulse's angle (the nearest to `from` when it passed several).
bool encoder_index_crossed(const EncoderParams& p, double from, double to, double* mark);

// A standard normal deviate from the state (exposed for tests).
double encoder_gaussian(EncoderState& s);

}  // namespace jointd::rig
