#include "control/tuning/structural_resonance.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jointd::control::tuning {
namespace {

TEST(StructuralResonance, LowestModeAndTheHalfRule) {
  // The book's waist: K_H = 1.27e6 N·m/rad at the output, i = 100: 127 N·m/rad at the motor.
  const double k = 1.27e6 / 1e4, J = 30.0 / 1e4;
  EXPECT_NEAR(lowest_mechanical_mode(k, J), std::sqrt(1.27e6 / 30.0), 1e-9);
  const double w = lowest_mechanical_mode(k, J);
  EXPECT_TRUE(resonance_margin(w, 0.5 * w).ok);
  EXPECT_FALSE(resonance_margin(w, 0.51 * w).ok);
  EXPECT_NEAR(resonance_margin(w, 0.25 * w).ratio, 4.0, 1e-12);
  EXPECT_TRUE(std::isinf(lowest_mechanical_mode(0.0, J)));  // rigid
  EXPECT_TRUE(resonance_margin(lowest_mechanical_mode(0.0, J), 100.0).ok);
}

}  // namespace
}  // namespace jointd::control::tuning
