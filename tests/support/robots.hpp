// Shipped robot models and random joint vectors for tests.
#pragma once

#include <random>
#include <string>

#include "config/robot_loader.hpp"
#include "kinematics/model.hpp"

namespace jointd::test {

inline kin::Model shipped_robot(const std::string& name) {
  return config::load_robot_model(std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name +
                                  ".yaml");
}

// Uniform within the joint limits.
inline VectorJ random_q(const kin::Model& m, std::mt19937_64& rng, double margin = 0.0) {
  VectorJ q(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    const auto& l = m.joints[static_cast<std::size_t>(i)].limits;
    std::uniform_real_distribution<double> d(l.position_min + margin, l.position_max - margin);
    q[i] = d(rng);
  }
  return q;
}

// Uniform in the joint box shrunk by margin, rejecting samples outside the coupled limits
// (the configurations the arm can actually take, e.g. YG-1's parallelogram angles).
inline VectorJ random_feasible_q(const kin::Model& m, std::mt19937_64& rng, double margin = 0.0) {
  for (;;) {
    const VectorJ q = random_q(m, rng, margin);
    bool ok = true;
    for (const kin::CoupledLimit& c : m.coupled_limits) {
      const double v = c.coefficients.dot(q);
      ok = ok && v >= c.min + margin && v <= c.max - margin;
    }
    if (ok) return q;
  }
}

inline VectorJ random_vector(int n, std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> d(-scale, scale);
  VectorJ v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

}  // namespace jointd::test
