#include "rig/plants/encoder.hpp"

#include <cmath>
#include <numbers>

namespace jointd::rig {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  x += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = x;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in (0, 1): never 0, so log() below is finite.
double uniform01(std::uint64_t& x) {
  return (static_cast<double>(splitmix64(x) >> 11) + 0.5) * 0x1.0p-53;
}

}  // namespace

EncoderState make_encoder_state(const EncoderParams& p) {
  return EncoderState{p.seed};
}

double encoder_gaussian(EncoderState& s) {
  const double u1 = uniform01(s.rng);
  const double u2 = uniform01(s.rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::int64_t encoder_counts(const EncoderParams& p, EncoderState& s, double angle) {
  const double noise = p.noise_counts > 0.0 ? p.noise_counts * encoder_gaussian(s) : 0.0;
  if (p.counts_per_rev <= 0) return static_cast<std::int64_t>(std::floor(angle * 1e6 + noise));
  const double counts = angle * static_cast<double>(p.counts_per_rev) / (2.0 * std::numbers::pi);
  return static_cast<std::int64_t>(std::floor(counts + noise));
}

std::int64_t encoder_power_on_offset(const EncoderParams& p) {
  if (!p.incremental) return 0;
  std::uint64_t x = p.seed ^ 0x5DEECE66Dull;  // a stream apart from the noise's
  constexpr std::int64_t kSpan = std::int64_t{1} << 25;
  return static_cast<std::int64_t>(splitmix64(x) % static_cast<std::uint64_t>(kSpan)) - kSpan / 2;
}

bool encoder_index_crossed(const EncoderParams& p, double from, double to, double* mark) {
  constexpr double kRev = 2.0 * std::numbers::pi;
  const double k_from = std::floor((from - p.index_angle) / kRev);
  const double k_to = std::floor((to - p.index_angle) / kRev);
  if (k_to > k_from) {
    *mark = p.index_angle + kRev * (k_from + 1.0);
    return true;
  }
  if (k_to < k_from) {
    *mark = p.index_angle + kRev * k_from;
    return true;
  }
  return false;
}

double encoder_angle(const EncoderParams& p, std::int64_t counts) {
  if (p.counts_per_rev <= 0) return static_cast<double>(counts) * 1e-6;
  return static_cast<double>(counts) * 2.0 * std::numbers::pi /
         static_cast<double>(p.counts_per_rev);
}

}  // namespace jointd::rig
