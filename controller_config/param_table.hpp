// The live parameters of one controller by name: which field of Tunables each is, its unit, how
// its value is checked (as the robot file's loader checks the same key), and whether it may
// change while the arm moves. Names are the robot file's key paths with drive and joint names:
//   controller.pid.<drive>.<Pgain|Igain|...|maxoutput>  (drives whose loop jointd closes)
//   controller.feedforward, controller.speed_override
//   safety.following_error.<joint>, safety.min_following_error.<joint>
//   joints.<joint>.limits.<velocity|acceleration|jerk>
#pragma once

#include <string>
#include <vector>

#include "config/yaml_node.hpp"
#include "control/pid/pid_keys.hpp"
#include "controller_config/tunables.hpp"

namespace jointd::daemon {

struct ParamSpec {
  enum class Kind : std::uint8_t {
    kPid,
    kFeedforward,
    kSpeedOverride,
    kFollowingError,
    kMinFollowingError,
    kVelocity,
    kAcceleration,
    kJerk,
  };
  std::string name;
  Kind kind = Kind::kFeedforward;
  int index = -1;                        // the motor (kPid) or the joint
  const control::PidKey* pid = nullptr;  // kPid
  std::string unit;
  // Refused while the arm moves: the motion under way was planned and is supervised with the
  // old limits. Gains, the feed-forward fraction and the override may change at any time.
  bool at_rest_only = false;
  // Where it stands in the robot file (config/yaml_edit paths; "[name=j1]" picks a joint), for
  // `jointctl param save`. file_per_joint: the key holds one value for every joint, or a list of
  // one per joint (safety.following_error), not this parameter alone.
  std::vector<std::string> file_path;
  bool file_per_joint = false;
};

std::vector<ParamSpec> param_table(const ControllerConfig& c);

double& slot(Tunables& t, const ParamSpec& p);
double value(const Tunables& t, const ParamSpec& p);

// The value as the loader reads this key from the file: the same accessor, so a refusal reads
// the same ("controller.feedforward: expected a number in [0, 1], found 2"). Problems go to
// node's diagnostics.
double read_value(const ParamSpec& p, const config::YamlNode& node);

}  // namespace jointd::daemon
