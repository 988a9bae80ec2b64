// Jogging the tool (docs/cartesian.md, "Jogging the tool"): a twist [v; ω] — the tool point's
// velocity and the tool's angular velocity, in the base frame or the tool frame — reached and
// left jerk-limited within the tool's limits. Each cycle the reference pose advances by the
// twist; IK near the previous cycle's joints (the jog's branch) gives q, the Jacobian q̇. Where
// a joint would pass 95 % of its velocity limit, or its acceleration limit, the twist is scaled
// down for that cycle: near a singularity the joints, not the tool, bound the speed, and the
// tool slows on its line instead of leaving it. A tool-frame twist turns with the tool.
// Allocation-free, bounded time (two Jacobians and one IK per cycle).
#pragma once

#include "control/cartesian/arm_ik.hpp"
#include "control/cartesian/joint_rates.hpp"
#include "control/cartesian/path_timing.hpp"

namespace jointd::control::cartesian {

enum class TwistFrame : std::uint8_t { kBase, kTool };

struct TwistJogState {
  Pose reference;               // where the tool is meant to be (base frame)
  VectorJ q, qd;                // the last cycle's joints and their rates
  kin::IkFlags branch;
  Vector6 twist = Vector6::Zero();       // now, base frame
  Vector6 twist_rate = Vector6::Zero();  // its derivative (the ramp's acceleration)
  Vector6 target = Vector6::Zero();      // asked, in `frame`
  TwistFrame frame = TwistFrame::kBase;
  bool stopping = false;        // the target is zero from now on
};

enum class JogStep : std::uint8_t {
  kMoving,
  kStopped,  // stopping, and at rest
  kFailed,   // the IK lost the reference pose (out of reach, a branch change, a joint's range,
             // a jump past a joint's speed): out.ik says why; brake the joints as they are
};

struct JogOutput {
  VectorJ q, qd, qdd;
  double scale = 1.0;      // the share of the ramped twist the joints allowed this cycle
  int limiting_joint = -1;
  IkStep ik;
};

struct JogScratch {
  explicit JogScratch(const kin::Model& model) : data(model) {}
  kin::Data data;
  kin::IkSolutions ik;
  JointRates rates;
};

// Starts at rest at joints q.
void start_twist_jog(const kin::Model& model, const ArmIk& ik, const VectorJ& q,
                     JogScratch& scratch, TwistJogState& state);

// One cycle of length dt towards state.target (zero once stopping).
JogStep twist_jog_step(const kin::Model& model, const ArmIk& ik, const CartesianLimits& tool,
                       const JointRateLimits& joints, double dt, TwistJogState& state,
                       JogScratch& scratch, JogOutput& out);

}  // namespace jointd::control::cartesian
