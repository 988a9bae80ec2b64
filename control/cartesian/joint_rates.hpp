// The joints' rates along a path through the Jacobian: with x' and x'' the tool's derivatives
// with respect to the path parameter s ([point; rotation], base frame),
//   q' = J⁺ x',   q'' = J⁺ (x'' − J̇(q, q') q'),
// so that q̇ = q' ṡ and q̈ = q'' ṡ² + q' s̈ for any timing s(t). J⁺ is J⁻¹ for a 6-joint arm
// (damped by a vanishing λ so it stays finite at a singularity), the minimum-norm inverse of
// the point rows alone for position-only arms, or — for YG-1, whose closed-form IK holds the
// wrist — the inverse of the point rows with the wrist's pitch q2 + q3 + q4 and roll q5 held
// (two rows more: their rates zero). J̇q' is the tool's bias acceleration at joint rates q'
// (the outward recursion with q̈ = 0). Allocation-free.
#pragma once

#include <cstdint>

#include "kinematics/data.hpp"

namespace jointd::control::cartesian {

// Which rows of the tool's motion the joints follow.
enum class RateRows : std::uint8_t {
  kPose,           // point and rotation (6 joints)
  kPoint,          // the point, minimum-norm (fewer joints)
  kPointWristHeld, // the point, YG-1's wrist pitch q2 + q3 + q4 and roll q5 held
};

struct JointRates {
  VectorJ d1, d2;  // q', q''
};

// Runs forward kinematics and the Jacobian at q (data holds them afterwards).
void joint_rates(const kin::Model& model, kin::Data& data, const VectorJ& q, const Vector6& x1,
                 const Vector6& x2, RateRows rows, JointRates& out);

}  // namespace jointd::control::cartesian
