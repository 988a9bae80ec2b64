// Why a Cartesian move cannot be done, said before it starts: the reason, where on the path
// (the sample point and its position) and which joint. Plain data, so the real-time cycle can
// carry it in an ack; describe() writes the sentence into a caller's buffer (no allocation).
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace jointd::control::cartesian {

enum class Result : std::uint8_t {
  kOk,
  kInvalidInput,     // NaN / inf, a degenerate arc (three points on a line, zero radius), ...
  kUnreachable,      // a pose on the path no branch reaches
  kSingularity,      // the path crosses the base axis singularity (wrist centre on joint 1's axis)
  kWristSingularity, // the path runs through a wrist singularity (the joints cannot follow at all)
  kJointLimit,       // a joint's position range on the path
  kCoupledLimit,     // a coupled limit on the path (joint = the limit's index)
  kBranchChange,     // the path needs another IK branch (an elbow / arm / wrist flip) part-way
  kPlannerRefused,   // the path parameter's jerk-limited profile could not be planned
  kToolLimit,        // the command asks more than the tool's limit (joint = which: ToolLimitKey)
  kPositionOnly,     // an angular velocity for an arm that moves the tool point only (< 6 joints)
};

// The tool limit a kToolLimit refusal is about (Refusal::joint).
enum ToolLimitKey : int { kToolSpeed, kToolAcceleration, kToolJerk, kJogSpeed, kJogAngularSpeed };

const char* to_string(Result r);

struct Refusal {
  Result result = Result::kOk;
  int point = -1;       // sample point on the path (0 = the start), −1: none
  int points = 0;       // samples on the path (the last one is the end pose)
  double s = 0.0;       // path parameter there (m, or rad for a rotation on the spot)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the tool point there (base frame)
  int joint = -1;       // the joint (0-based) or coupled limit the reason is about
  double value = 0.0, limit = 0.0;  // kToolLimit: what the command asked, the tool's limit
  bool ok() const { return result == Result::kOk; }
};

// The refusal of a command asking `asked` where the tool's limit (key) is `limit`.
Refusal tool_limit_refusal(ToolLimitKey key, double asked, double limit);

// The reason as a sentence ("point 12 of 64 on the path, (0.612, 0.000, 0.300) m: out of
// reach"); joint names may be null (joints numbered from 1). Returns buf.
const char* describe(const Refusal& r, const char* const* joint_names, int joint_count, char* buf,
                     std::size_t size);

}  // namespace jointd::control::cartesian
