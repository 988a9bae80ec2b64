// Cartesian moves on the PUMA 560 (docs/cartesian.md): planning a line and an arc (sampling
// the path with IK and the joints' rates, the path parameter's profile), and one cycle's
// setpoint (path point → IK → Jacobian and its bias → q, q̇, q̈) beside the joint planner's;
// a Cartesian jog's cycle and a blended cycle (two paths composed).
#include <benchmark/benchmark.h>

#include <string>

#include "config/robot_loader.hpp"
#include "control/cartesian/blend.hpp"
#include "control/cartesian/path_follower.hpp"
#include "control/cartesian/twist_jog.hpp"
#include "control/planner/planner.hpp"
#include "kinematics/forward_kinematics.hpp"

namespace {

using namespace jointd;
using namespace jointd::control::cartesian;

struct Puma {
  kin::Model model =
      config::load_robot_model(std::string(JOINTD_SOURCE_DIR) + "/config/robots/puma560.yaml");
  ArmIk ik = make_arm_ik(model);
  VectorJ q0 = (VectorJ(6) << 0.2, -0.5, 0.6, 0.1, 0.7, 0.2).finished();
  Pose start;
  JointRateLimits joints;
  Puma() {
    kin::Data d(model);
    start = kin::tool_pose(model, d, q0);
    joints.dofs = 6;
    for (int j = 0; j < 6; ++j) {
      const auto k = static_cast<std::size_t>(j);
      joints.velocity[k] = model.joints[k].limits.velocity;
      joints.acceleration[k] = model.joints[k].limits.acceleration;
      joints.jerk[k] = model.joints[k].limits.jerk;
    }
  }
  Segment line() const {
    Segment g;
    Pose end = start;
    end.p += Eigen::Vector3d(0.15, 0.2, -0.1);
    make_line(start, end, g);
    return g;
  }
  Segment arc() const {
    Segment g;
    make_arc_centre(start, start.p + Eigen::Vector3d(-0.1, 0.05, 0), Eigen::Vector3d::UnitZ(), 1.2,
                    start.R, Orientation::kFollowPath, g);
    return g;
  }
};

void plan(benchmark::State& state, const Puma& p, const Segment& g, const VectorJ& q0,
          const CartesianLimits& limits = {}) {
  PlanScratch scratch(p.model);
  PlannedPath path;
  for (auto _ : state) {
    const Refusal r = plan_path(p.model, p.ik, g, q0, p.joints, limits, scratch, path);
    benchmark::DoNotOptimize(r);
  }
  state.counters["samples"] = scratch.samples.count;
  state.counters["length_m"] = g.length;
  state.counters["zones"] = path.zones.count;
}

void BM_PlanLine(benchmark::State& state) {
  Puma p;
  plan(state, p, p.line(), p.q0);
}
void BM_PlanArc(benchmark::State& state) {
  Puma p;
  plan(state, p, p.arc(), p.q0);
}
// A line past a wrist singularity (q5 down to 0.04): the joints' speed varies along it, so the
// samples are grouped into speed zones (the most there are) and s planned through them.
void BM_PlanLinePastWristSingularity(benchmark::State& state) {
  Puma p;
  const VectorJ q0 = (VectorJ(6) << 0.0, -0.6, 0.2, 0.1, 0.4, 0.0).finished();
  VectorJ q1 = q0;
  q1[2] += 0.6;
  kin::Data d(p.model);
  Segment g;
  Pose end = kin::tool_pose(p.model, d, q0);
  end.p = kin::tool_pose(p.model, d, q1).p;
  make_line(kin::tool_pose(p.model, d, q0), end, g);
  CartesianLimits limits;
  limits.speed = 0.25;
  plan(state, p, g, q0, limits);
}

// One cycle's Cartesian setpoint, cycling over the whole line (restarting at its end).
void BM_CartesianSetpoint(benchmark::State& state) {
  Puma p;
  PlanScratch scratch(p.model);
  PlannedPath path;
  plan_path(p.model, p.ik, p.line(), p.q0, p.joints, {}, scratch, path);
  FollowState fs;
  FollowScratch fscratch(p.model);
  FollowOutput out;
  start_follow(path, fs);
  for (auto _ : state) {
    if (follow_step(p.model, p.ik, path, 0.004, fs, fscratch, out) != FollowResult::kMoving)
      start_follow(path, fs);
    benchmark::DoNotOptimize(out.q);
  }
}

// One cycle of a Cartesian jog at 0.1 m/s along x with a turn about z (restarting from q0
// every 2 s of jog time): the ramp, two Jacobians, the IK.
void BM_CartesianJogStep(benchmark::State& state) {
  Puma p;
  JogScratch scratch(p.model);
  TwistJogState js;
  JogOutput out;
  CartesianLimits tool;
  int k = 0;
  for (auto _ : state) {
    if (k++ % 500 == 0) {
      start_twist_jog(p.model, p.ik, p.q0, scratch, js);
      js.target << 0.1, 0, 0, 0, 0, 0.2;
    }
    twist_jog_step(p.model, p.ik, tool, p.joints, 0.004, js, scratch, out);
    benchmark::DoNotOptimize(out.q);
  }
}

// One cycle in a blend: two path parameters, two path points composed, IK, rates.
void BM_BlendedSetpoint(benchmark::State& state) {
  Puma p;
  PlanScratch scratch(p.model);
  PlannedPath a, b;
  plan_path(p.model, p.ik, p.line(), p.q0, p.joints, {}, scratch, a);
  Segment second;
  Pose end = a.segment.end;
  end.p += Eigen::Vector3d(0.0, -0.15, 0.0);
  make_line(a.segment.end, end, second);
  plan_path(p.model, p.ik, second, a.q_end, p.joints, {}, scratch, b);
  FollowScratch fs(p.model);
  FollowState sa, sb;
  FollowOutput oa, ob;
  PathMotion ma, mb, m;
  VectorJ q = a.q_end;
  const double t0 = time_to_go(a, 0.03);
  for (auto _ : state) {
    sa.time = t0;
    sb.time = 0.0;
    advance_path(a, 0.004, sa, oa);
    advance_path(b, 0.004, sb, ob);
    path_motion(a.segment, oa.s, oa.sd, oa.sdd, fs.point, ma);
    path_motion(b.segment, ob.s, ob.sd, ob.sdd, fs.point, mb);
    compose(ma, mb, b.segment.start, m);
    solve_near(p.model, fs.data, p.ik, a.branch, m.pose, q, fs.ik);
    joint_rates(p.model, fs.data, q, m.xd, m.xdd, p.ik.rows, fs.rates);
    benchmark::DoNotOptimize(fs.rates.d1);
  }
}

// The joint-space setpoint it replaces: the planner's update() over a 6-joint move.
void BM_JointSetpoint(benchmark::State& state) {
  control::planner::Planner planner(0.004);
  control::planner::InputParameter in;
  in.dofs = 6;
  for (int j = 0; j < 6; ++j) {
    const auto k = static_cast<std::size_t>(j);
    in.target_position[k] = 0.5 * (j + 1) * (j % 2 ? -1 : 1);
    in.max_velocity[k] = 2.5;
    in.max_acceleration[k] = 5;
    in.max_jerk[k] = 50;
  }
  control::planner::OutputParameter out;
  const control::planner::InputParameter start = in;
  for (auto _ : state) {
    if (planner.update(in, out) == control::planner::Result::kFinished)
      in = start;
    else
      out.pass_to_input(in);
    benchmark::DoNotOptimize(out.new_position);
  }
}

BENCHMARK(BM_PlanLine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanArc)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanLinePastWristSingularity)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CartesianSetpoint)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CartesianJogStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BlendedSetpoint)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_JointSetpoint)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
