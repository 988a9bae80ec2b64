// Shared pieces of the transmission tests: random samples inside a robot's ranges and
// finite-difference references.
#pragma once

#include <random>
#include <vector>

#include "kinematics/model.hpp"
#include "kinematics/transmission/transmission.hpp"
#include "kinematics/transmission/transmission_limits.hpp"
#include "tests/support/robots.hpp"

namespace jointd::transmission::test {

// Uniform in the joint box, rejecting samples outside the coupled limits.
inline VectorJ sample_joints(const kin::Model& model, std::mt19937_64& rng) {
  return jointd::test::random_feasible_q(model, rng);
}

inline VectorJ sample_in(const std::vector<Interval>& ranges, std::mt19937_64& rng) {
  VectorJ v = VectorJ::Zero(static_cast<int>(ranges.size()));
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    v[static_cast<int>(i)] =
        std::uniform_real_distribution<double>(ranges[i].min, ranges[i].max)(rng);
  }
  return v;
}

inline VectorJ random_vector(int n, double scale, std::mt19937_64& rng) {
  VectorJ v = VectorJ::Zero(n);
  for (int i = 0; i < n; ++i) v[i] = std::uniform_real_distribution<double>(-scale, scale)(rng);
  return v;
}

// Central differences of q(φ); false if a probe leaves the valid range.
inline bool fd_jacobian(const Transmission& t, const VectorJ& phi, double h, MatrixJ& out) {
  out.resize(t.n, t.n);
  for (int j = 0; j < t.n; ++j) {
    VectorJ p = phi, m = phi, qp, qm;
    p[j] += h;
    m[j] -= h;
    if (joint_position(t, p, qp) != Result::kOk || joint_position(t, m, qm) != Result::kOk) {
      return false;
    }
    out.col(j) = (qp - qm) / (2 * h);
  }
  return true;
}

}  // namespace jointd::transmission::test
