#include "control/cartesian/path_timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kinematics/forward_kinematics.hpp"
#include "kinematics/joint_limits.hpp"

namespace jointd::control::cartesian {
namespace {

// A joint step between neighbouring samples this large is a flip, not motion along the path.
constexpr double kMaxJointStep = 1.0;  // rad

Refusal refusal(Result r, int point, int points, double s, const Eigen::Vector3d& p,
                int joint = -1) {
  Refusal f;
  f.result = r;
  f.point = point;
  f.points = points;
  f.s = s;
  f.position = p;
  f.joint = joint;
  return f;
}

// Groups the sample intervals into speed zones. An interval's speed is the lower of its two
// samples'; starting from one zone per interval, the neighbours whose merging costs the least
// time (the faster one's length run at the slower one's speed: ℓ·(1/v_slow − 1/v_fast)) are
// merged until at most planner::kMaxSpeedZones are left — equal speeds (the tool's own limit
// along most of a path) first, at no cost.
void speed_zones(PathSamples& S, planner::SpeedZones& zones) {
  auto& first = S.zone_first;  // the sample each zone starts at; first[count]: the last sample
  auto& speed = S.zone_speed;
  int count = 0;
  for (int i = 0; i + 1 < S.count; ++i) {  // equal neighbours in one zone from the start
    const auto k = static_cast<std::size_t>(i);
    const double v = std::min(S.speed[k], S.speed[k + 1]);
    if (count > 0 && speed[static_cast<std::size_t>(count - 1)] == v) continue;
    first[static_cast<std::size_t>(count)] = i;
    speed[static_cast<std::size_t>(count++)] = v;
  }
  first[static_cast<std::size_t>(count)] = S.count - 1;
  const auto length = [&](int z) {
    return S.s[static_cast<std::size_t>(first[static_cast<std::size_t>(z + 1)])] -
           S.s[static_cast<std::size_t>(first[static_cast<std::size_t>(z)])];
  };
  const auto cost = [&](int z) {  // of merging zones z and z + 1
    const double a = speed[static_cast<std::size_t>(z)], b = speed[static_cast<std::size_t>(z + 1)];
    const int faster = a > b ? z : z + 1;
    return length(faster) * (1.0 / std::min(a, b) - 1.0 / std::max(a, b));
  };
  while (count > 1) {
    int best = 0;
    double least = cost(0);
    for (int z = 1; z + 1 < count; ++z) {
      const double c = cost(z);
      if (c < least) {
        least = c;
        best = z;
      }
    }
    if (count <= planner::kMaxSpeedZones && least > 0.0) break;
    const auto b = static_cast<std::size_t>(best);
    speed[b] = std::min(speed[b], speed[b + 1]);
    for (auto z = b + 1; z < static_cast<std::size_t>(count); ++z) {
      first[z] = first[z + 1];
      speed[z] = speed[z + 1];
    }
    --count;
  }
  zones.count = count;
  for (int z = 0; z < count; ++z) {
    const auto k = static_cast<std::size_t>(z);
    zones.zone[k].end = S.s[static_cast<std::size_t>(first[k + 1])];
    zones.zone[k].speed = speed[k];
  }
}

// A zone's acceleration and jerk of s: what each joint has left at the zone's speed, on the
// zone's samples (both its ends).
void zone_rates(const PathSamples& S, const JointRateLimits& joints, int n, int z, double A,
                double J, bool trapezoid, planner::SpeedZones& zones) {
  planner::SpeedZone& zone = zones.zone[static_cast<std::size_t>(z)];
  const double V = zone.speed;
  const int from = S.zone_first[static_cast<std::size_t>(z)];
  const int to = S.zone_first[static_cast<std::size_t>(z + 1)];
  for (int i = from; i <= to; ++i) {
    const auto k = static_cast<std::size_t>(i);
    for (int j = 0; j < n; ++j) {
      const double d1 = std::abs(S.d1[k][j]), d2 = std::abs(S.d2[k][j]);
      if (d1 <= 0) continue;
      const double a = kJointLimitShare * joints.acceleration[static_cast<std::size_t>(j)];
      A = std::min(A, (a - d2 * V * V) / d1);
    }
  }
  if (trapezoid) {
    J = 1000.0 * A;  // the acceleration steps within a millisecond
  } else {
    for (int i = from; i <= to; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const auto next = static_cast<std::size_t>(std::min(i + 1, S.count - 1));
      const auto prev = static_cast<std::size_t>(std::max(i - 1, 0));
      const double ds = S.s[next] - S.s[prev];
      for (int j = 0; j < n; ++j) {
        const double d1 = std::abs(S.d1[k][j]), d2 = std::abs(S.d2[k][j]);
        const double d3 = ds > 0 ? std::abs(S.d2[next][j] - S.d2[prev][j]) / ds : 0.0;
        if (d1 <= 0) continue;
        const double jl = kJointLimitShare * joints.jerk[static_cast<std::size_t>(j)];
        // q⃛ = q'''ṡ³ + 3q''ṡs̈ + q's⃛: what the first two leave (at least a quarter).
        const double left = std::max(0.25 * jl, jl - d3 * V * V * V - 3 * d2 * V * A);
        J = std::min(J, left / d1);
      }
    }
  }
  zone.acceleration = A;
  zone.jerk = J;
}

}  // namespace

Refusal plan_path(const kin::Model& model, const ArmIk& ik, const Segment& segment,
                  const VectorJ& q_start, const JointRateLimits& joints,
                  const CartesianLimits& limits, PlanScratch& scratch, PlannedPath& out) {
  const int n = model.nq;
  out.segment = segment;
  out.q_start = q_start;
  out.limiting_joint = out.limiting_point = -1;
  kin::Data& data = scratch.data;
  const double L = segment.length;
  const int points =
      std::clamp(static_cast<int>(std::ceil(L / kPathSampleSpacing)), 32, kMaxPathSamples) + 1;
  if (!(L > 0) || !std::isfinite(L))
    return refusal(Result::kInvalidInput, -1, points, 0, segment.start.p);
  out.branch = branch_of(model, data, ik, q_start, scratch.ik);
  // The end pose first: out of reach there is said of the end, not of where the path leaves.
  if (ik.puma) {
    kin::puma560_ik(model, *ik.puma, segment.end, &q_start, scratch.ik);
    if (scratch.ik.count == 0) {
      const kin::IkSolutions& s = scratch.ik;
      const bool limit = s.result == kin::IkResult::kOutsideJointLimits && s.limiting_joint >= 0;
      const bool coupled = limit && s.limiting_joint >= n;
      return refusal(
          limit ? (coupled ? Result::kCoupledLimit : Result::kJointLimit) : Result::kUnreachable,
          points - 1, points, L, segment.end.p,
          limit ? (coupled ? s.limiting_joint - n : s.limiting_joint) : -1);
    }
  }

  // Joint 1's axis (fixed in the base: frame 1's z through its origin) and, for the PUMA, the
  // shoulder offset the wrist centre keeps from it.
  kin::forward_kinematics(model, data, q_start);
  const Eigen::Vector3d axis_point = data.oMi[1].p, axis_dir = data.oMi[1].R.col(2);
  const double offset = ik.puma ? std::abs(ik.puma->d3) : 0.0;

  PathSamples& S = scratch.samples;
  S.count = points;
  PathPoint pt;
  VectorJ q = q_start;
  for (int i = 0; i < points; ++i) {
    const double s = L * i / (points - 1);
    evaluate(segment, s, pt);
    const auto k = static_cast<std::size_t>(i);
    S.s[k] = s;
    // The wrist centre (the flange origin) for this pose: on joint 1's axis the waist turns
    // without bound.
    const Eigen::Vector3d flange = pt.pose.p - pt.pose.R * model.tool.R.transpose() * model.tool.p;
    const Eigen::Vector3d r = flange - axis_point;
    const double rho2 = (r - axis_dir * axis_dir.dot(r)).squaredNorm();
    if (std::sqrt(std::max(0.0, rho2 - offset * offset)) < kBaseAxisClearance)
      return refusal(Result::kSingularity, i, points, s, pt.pose.p);
    const VectorJ previous = q;
    const IkStep step = solve_near(model, data, ik, out.branch, pt.pose, q, scratch.ik);
    if (step.result != Result::kOk)
      return refusal(step.result, i, points, s, pt.pose.p, step.joint);
    if (i > 0) {
      int jumped = -1;
      for (int j = 0; j < n && jumped < 0; ++j)
        if (std::abs(q[j] - previous[j]) > kMaxJointStep) jumped = j;
      if (jumped >= 0) {
        // The continuous solution, without the limits: outside them, it is a joint limit (a
        // wrist turning past its stop), not a flip of the branch.
        VectorJ continued = previous;
        const IkStep free =
            solve_near(ik.unlimited, data, ik, out.branch, pt.pose, continued, scratch.ik);
        const bool continuous = free.result == Result::kOk &&
                                (continued - previous).cwiseAbs().maxCoeff() <= kMaxJointStep;
        const int stop = continuous ? kin::first_joint_outside_limits(model, continued) : -1;
        if (stop >= 0) return refusal(Result::kJointLimit, i, points, s, pt.pose.p, stop);
        const bool wrist = n >= 6 && std::abs(q[4]) < 0.1;
        return refusal(wrist ? Result::kWristSingularity : Result::kBranchChange, i, points, s,
                       pt.pose.p, jumped);
      }
    }
    joint_rates(model, data, q, pt.d1, pt.d2, ik.rows, scratch.rates);
    S.q[k] = q;
    S.d1[k] = scratch.rates.d1;
    S.d2[k] = scratch.rates.d2;
  }

  // The Cartesian bounds of s (metres along the point's path, or radians on the spot).
  double V, A, J;
  if (segment.rotation_only) {
    V = limits.angular_speed;
    A = limits.angular_acceleration;
    J = limits.angular_jerk;
  } else {
    V = limits.speed;
    A = limits.acceleration;
    J = limits.jerk;
    const double turn = segment.rotation_angle / L;  // rad per metre
    if (turn > 1e-12) {
      V = std::min(V, limits.angular_speed / turn);
      A = std::min(A, limits.angular_acceleration / turn);
      J = std::min(J, limits.angular_jerk / turn);
    }
  }
  const double requested = V;
  // Speed per sample: every joint's velocity, and its centripetal part q''ṡ² within half its
  // acceleration.
  double slowest = V;
  for (int i = 0; i < points; ++i) {
    const auto k = static_cast<std::size_t>(i);
    S.speed[k] = V;
    for (int j = 0; j < n; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      const double d1 = std::abs(S.d1[k][j]), d2 = std::abs(S.d2[k][j]);
      const double v = kJointLimitShare * joints.velocity[jj];
      const double a = kJointLimitShare * joints.acceleration[jj];
      double bound = d1 > 0 ? v / d1 : std::numeric_limits<double>::infinity();
      if (d2 > 0) bound = std::min(bound, std::sqrt(0.5 * a / d2));
      S.speed[k] = std::min(S.speed[k], bound);
      if (bound < slowest) {
        slowest = bound;
        out.limiting_joint = j;
        out.limiting_point = i;
      }
    }
  }
  if (slowest < kMinSpeedShare * requested) {
    const int i = out.limiting_point;
    evaluate(segment, S.s[static_cast<std::size_t>(i)], pt);
    return refusal(Result::kWristSingularity, i, points, S.s[static_cast<std::size_t>(i)],
                   pt.pose.p, out.limiting_joint);
  }
  out.limited_speed = slowest;
  speed_zones(S, out.zones);
  for (int z = 0; z < out.zones.count; ++z)
    zone_rates(S, joints, n, z, A, J, limits.trapezoid, out.zones);
  const planner::Result r = planner::plan_zoned(out.zones, out.timing);
  if (planner::is_error(r)) return refusal(Result::kPlannerRefused, -1, points, 0, segment.start.p);
  out.duration = out.timing.duration;
  out.q_end = S.q[static_cast<std::size_t>(points - 1)];
  return {};
}

}  // namespace jointd::control::cartesian
