// The controller's Cartesian motion (docs/cartesian.md): a move_linear / move_circular command
// turned into a planned path segment (control/cartesian/path_timing.hpp) from the joints at
// rest, then followed one cycle at a time (path_follower.hpp) — path point → IK in the move's
// branch → joint setpoints with q̇, q̈ through the Jacobian — and, on a stop or a fault, braked
// on the path; or a jog_cartesian command's twist (twist_jog.hpp), ramped to zero on a stop.
// Planning and following allocate nothing (all scratch is built here, once).
#pragma once

#include "control/cartesian/path_follower.hpp"
#include "control/cartesian/twist_jog.hpp"
#include "daemon/cartesian_planner.hpp"
#include "protocol/command.hpp"

namespace jointd::daemon {

class CartesianMotion {
 public:
  explicit CartesianMotion(const kin::Model& model);

  // Plans c from joints q at rest, within the tool's and the joints' limits scaled by `scale`
  // (the command's speed_scale × the operator's override); on kOk the move is active and
  // step() follows it.
  control::cartesian::Refusal start(const protocol::Command& c, const VectorJ& q, double scale);
  // The next move while one runs (one at a time): planned from the running one's end, and
  // blended into it through the running move's blend_radius (halved until the joints keep
  // their limits through the blend, or none) — otherwise started from that end at once.
  control::cartesian::Refusal queue(const protocol::Command& c, double scale);
  // The same, planned before (the command port's CartesianPlanner): the plan is copied.
  void start_planned(const protocol::Command& c, const control::cartesian::PlannedPath& path);
  void queue_planned(const protocol::Command& c, const control::cartesian::PlannedPath& path,
                     const Blend& blend);
  bool can_queue() const;
  // The id of a move that ended in the last step() while the next one took over (0: none).
  std::uint64_t take_finished() {
    const std::uint64_t id = finished_id_;
    finished_id_ = 0;
    return id;
  }
  // The id of a queued move a stop ended before it could finish (0: none).
  std::uint64_t take_dropped() {
    const std::uint64_t id = dropped_id_;
    dropped_id_ = 0;
    return id;
  }
  std::uint64_t current_id() const { return current_id_; }
  double blend_used() const { return blend_used_; }  // the queued move's zone, as taken (m)
  // A jog_cartesian command: from joints q at rest, or a new twist for the running jog.
  control::cartesian::Refusal jog(const protocol::Command& c, const VectorJ& q, double scale);
  bool active() const { return active_; }
  bool jogging() const { return active_ && jogging_; }
  // The running jog's command (same twist, frame and scale: a deadman renewal).
  bool same_jog(const protocol::Command& c, double scale) const;
  void clear() { active_ = false; }
  // From now on, brake the path parameter to rest on the path (a jog: its twist to zero).
  void stop();
  // One cycle. kBrakeJoints (a jog): a joint's range ahead, or the IK lost the reference
  // (out.ik): brake the joints where they are.
  control::cartesian::FollowResult step(double dt, control::cartesian::FollowOutput& out);

  const control::cartesian::PlannedPath& path() const { return paths_[cur_]; }
  double time() const { return jogging_ ? jog_time_ : states_[cur_].time; }
  // The jog's share of its twist the joints allowed in the last cycle, and the joint bounding it.
  const control::cartesian::JogOutput& jog_output() const { return jog_out_; }

 private:
  const kin::Model& model_;
  CartesianPlanner planner_;  // the loop's own: moves the command port could not plan
  control::cartesian::FollowScratch follow_;
  void begin(const protocol::Command& c);
  void enqueue(const protocol::Command& c, const Blend& blend);
  control::cartesian::FollowResult step_blended(double dt, control::cartesian::FollowOutput& out);

  // Two slots: the running move (cur_) and the next one.
  control::cartesian::PlannedPath paths_[2];
  control::cartesian::FollowState states_[2];
  int cur_ = 0;
  bool has_next_ = false, next_started_ = false;
  double blend_at_ = 0.0;       // on the running move's clock: when the next one starts
  double blend_radius_ = 0.0;   // the running move's zone (its command's blend_radius)
  double next_blend_radius_ = 0.0;
  double blend_used_ = 0.0;     // the zone the queued move blends through
  std::uint64_t current_id_ = 0, next_id_ = 0, finished_id_ = 0, dropped_id_ = 0;
  control::cartesian::JogScratch jog_scratch_;
  control::cartesian::TwistJogState jog_state_;
  control::cartesian::JogOutput jog_out_;
  control::cartesian::CartesianLimits jog_tool_;
  control::cartesian::JointRateLimits jog_joints_;
  protocol::Command jog_command_;
  double jog_scale_ = 1.0, jog_time_ = 0.0;
  bool active_ = false, jogging_ = false;
};

}  // namespace jointd::daemon
