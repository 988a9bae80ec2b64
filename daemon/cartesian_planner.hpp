// Planning a Cartesian move (docs/cartesian.md): the command's segment, the tool's and the
// joints' limits for it, the path planned from a start pose at joints q (path_timing.hpp), and
// for a move sent while one runs, its blend into that one. One planner per thread that plans:
// the command port's plans a move before the loop takes it, so the cycle that takes it only
// copies the plan; the loop's own plans what the port could not (the arm moved meanwhile).
// Allocation-free.
#pragma once

#include "control/cartesian/blend.hpp"
#include "control/cartesian/path_timing.hpp"
#include "protocol/command.hpp"

namespace jointd::daemon {

// The command's segment from the tool pose `start` (world frame): kInvalidInput for a
// degenerate one (an arc through three points on a line, a zero angle, ...).
control::cartesian::Result cartesian_segment(const kin::Model& model, const protocol::Command& c,
                                             const Pose& start, control::cartesian::Segment& out);

// The tool's limits for c (the robot file's, or less where the command asks less) and the
// joints', all × scale. Asking more than the file's is refused (kToolLimit).
control::cartesian::Refusal cartesian_limits(const kin::Model& model, const protocol::Command& c,
                                             double scale,
                                             control::cartesian::CartesianLimits& tool,
                                             control::cartesian::JointRateLimits& joints);

// Where the next move starts on the running one's clock, and the zone it blends through.
struct Blend {
  double at = 0.0;      // the running move's time (its duration: no blend)
  double radius = 0.0;  // m (0: none)
};

class CartesianPlanner {
 public:
  explicit CartesianPlanner(const kin::Model& model);

  // c from the tool pose `start` at joints q, within the limits × scale.
  control::cartesian::Refusal plan(const protocol::Command& c, const Pose& start, const VectorJ& q,
                                   double scale, control::cartesian::PlannedPath& out);
  // c from rest at joints q.
  control::cartesian::Refusal plan_from(const protocol::Command& c, const VectorJ& q, double scale,
                                        control::cartesian::PlannedPath& out);
  // The blend of b (planned from a's end) into a, at a's time `now`, through at most `radius`:
  // at most half of either segment, halved up to three times until every joint keeps its
  // limits × scale through the overlap; none if a is past the zone already.
  Blend blend(const control::cartesian::PlannedPath& a, const control::cartesian::PlannedPath& b,
              double radius, double now, double scale);
  // c behind a running move a (at a's time `now`, a's command's blend radius): planned from a's
  // end into `out`, and on kOk its blend into a.
  control::cartesian::Refusal plan_after(const protocol::Command& c,
                                         const control::cartesian::PlannedPath& a, double radius,
                                         double now, double scale,
                                         control::cartesian::PlannedPath& out, Blend& blend);

  const control::cartesian::ArmIk& ik() const { return ik_; }

 private:
  bool within_limits(const control::cartesian::PlannedPath& a,
                     const control::cartesian::PlannedPath& b, double t, double scale);

  const kin::Model& model_;
  control::cartesian::ArmIk ik_;
  control::cartesian::PlanScratch scratch_;
  control::cartesian::PathPoint point_;
};

}  // namespace jointd::daemon
