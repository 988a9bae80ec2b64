// The controller's Cartesian move (docs/cartesian.md): a move_linear / move_circular command
// turned into a planned path segment (control/cartesian/path_timing.hpp) from the joints at
// rest, then followed one cycle at a time (path_follower.hpp) — path point → IK in the move's
// branch → joint setpoints with q̇, q̈ through the Jacobian — and, on a stop or a fault, braked
// on the path. Planning and following allocate nothing (all scratch is built here, once).
#pragma once

#include "control/cartesian/path_follower.hpp"
#include "daemon/api/command.hpp"

namespace jointd::daemon {

// The command's segment from the tool pose `start` (world frame): kInvalidInput for a
// degenerate one (an arc through three points on a line, a zero angle, ...).
control::cartesian::Result cartesian_segment(const kin::Model& model, const Command& c,
                                             const Pose& start,
                                             control::cartesian::Segment& out);

class CartesianMotion {
 public:
  explicit CartesianMotion(const kin::Model& model);

  // Plans c from joints q at rest, within the joints' limits scaled by c.speed_scale; on kOk
  // the move is active and step() follows it.
  control::cartesian::Refusal start(const Command& c, const VectorJ& q);
  bool active() const { return active_; }
  void clear() { active_ = false; }
  // From now on, brake the path parameter to rest on the path.
  void stop() { state_.stopping = true; }
  control::cartesian::FollowResult step(double dt, control::cartesian::FollowOutput& out);

  const control::cartesian::PlannedPath& path() const { return path_; }
  double time() const { return state_.time; }

 private:
  const kin::Model& model_;
  control::cartesian::ArmIk ik_;
  control::cartesian::PlanScratch plan_;
  control::cartesian::FollowScratch follow_;
  control::cartesian::PlannedPath path_;
  control::cartesian::FollowState state_;
  bool active_ = false;
};

}  // namespace jointd::daemon
