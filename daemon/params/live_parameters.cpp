#include "daemon/params/live_parameters.hpp"

#include <algorithm>
#include <filesystem>

#include "cli/suggest.hpp"
#include "config/diagnostics.hpp"
#include "controller_config/servo_gains.hpp"

namespace jointd::daemon {

namespace {

std::string sentence(std::string path, std::string expected, std::string found) {
  return config::Problem{"", 0, 0, std::move(path), std::move(expected), std::move(found)}
      .sentence();
}

std::string format(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The key path of a PID parameter's drive map: where the file's loader reports its rules.
std::string drive_path(const ParamSpec& p) { return p.name.substr(0, p.name.rfind('.')); }

}  // namespace

LiveParameters::LiveParameters(const ControllerConfig& config)
    : config_(config),
      started_(tunables_of(config)),
      current_(started_),
      table_(param_table(config)),
      // Absolute, as of jointd's start: jointctl param save reads it from another directory.
      file_(config.file.empty()
                ? std::string()
                : std::filesystem::absolute(config.file).lexically_normal().string()) {}

std::optional<ParamChange> LiveParameters::prepare(std::string_view name, std::string_view text,
                                                   std::string& why) const {
  const auto spec = std::find_if(table_.begin(), table_.end(),
                                 [&](const ParamSpec& p) { return p.name == name; });
  if (spec == table_.end()) {
    std::vector<std::string> names;
    for (const ParamSpec& p : table_) names.push_back(p.name);
    why = "unknown parameter '" + std::string(name) + "'" + cli::did_you_mean(name, names) +
          " (jointctl param list names them)";
    return std::nullopt;
  }
  if (in_flight()) {
    why = "another parameter change is still being applied: try again";
    return std::nullopt;
  }
  // The value as the file's loader reads the same key: a YAML scalar through its accessor.
  config::Diagnostics diag("");
  double v = 0.0;
  try {
    const std::optional<YAML::Node> root = config::parse_yaml_string(std::string(text), diag);
    if (root) v = read_value(*spec, config::YamlNode(*root, spec->name, &diag));
    diag.throw_if_any();
  } catch (const config::ConfigError& e) {
    why = e.problems().front().sentence();
    return std::nullopt;
  }
  ParamChange change;
  change.values = current_;
  change.param = static_cast<int>(spec - table_.begin());
  change.previous = value(current_, *spec);
  slot(change.values, *spec) = v;
  change.at_rest_only = spec->at_rest_only;

  // The whole configuration with the change, checked as the file is.
  ControllerConfig c = config_;
  apply_tunables(change.values, c);
  const int j = spec->index;
  switch (spec->kind) {
    case ParamSpec::Kind::kPid: {
      const std::vector<PidProblem> problems = pid_problems(c, j);
      if (!problems.empty()) {
        why = sentence(drive_path(*spec), problems.front().expected, problems.front().found);
        return std::nullopt;
      }
      const auto mode = c.mode[static_cast<std::size_t>(j)];
      if (mode != control::servo::AxisMode::kVelocity && c.pid[static_cast<std::size_t>(j)].pgain == 0.0) {
        why = sentence(drive_path(*spec), pgain_required(mode), "Pgain 0");
        return std::nullopt;
      }
      change.values.pid[static_cast<std::size_t>(j)] = c.pid[static_cast<std::size_t>(j)];
      break;
    }
    case ParamSpec::Kind::kFollowingError:
    case ParamSpec::Kind::kMinFollowingError:
      if (c.supervisor.min_following_error[static_cast<std::size_t>(j)] >
          c.supervisor.following_error[static_cast<std::size_t>(j)]) {
        why = sentence("safety.min_following_error", kFollowingErrorOrder,
                       following_error_order_found(c.supervisor, j));
        return std::nullopt;
      }
      break;
    case ParamSpec::Kind::kVelocity:
    case ParamSpec::Kind::kAcceleration:
    case ParamSpec::Kind::kJerk:
      // Lower, or back up to the file's: the drives' quick-stop ramps (0x6085), the bus budget
      // and the motors' check were made at start for the file's values.
      if (v > value(started_, *spec)) {
        why = sentence(spec->name,
                       "at most " + format(value(started_, *spec)) +
                           ", the value jointd started with (the drives' quick-stop ramps were "
                           "set for it at boot: a higher limit needs a restart)",
                       format(v));
        return std::nullopt;
      }
      break;
    case ParamSpec::Kind::kFeedforward:
    case ParamSpec::Kind::kSpeedOverride:
      break;
  }
  // Every loop stable by the book's models, as jointd's start-up demands (startup.cpp).
  const std::vector<std::string> unstable = unstable_loops(servo_gains(c));
  if (!unstable.empty()) {
    why = unstable.front();
    return std::nullopt;
  }
  change.value = value(change.values, *spec);
  return change;
}

void LiveParameters::begin(std::uint64_t id, const ParamChange& change) {
  pending_id_ = id;
  pending_ = change;
}

void LiveParameters::on_ack(const protocol::CommandAck& ack) {
  if (pending_id_ == 0 || ack.id != pending_id_) return;
  pending_id_ = 0;
  if (!ack.accepted()) return;
  current_ = pending_.values;
  apply_tunables(current_, config_);
  ++version_;
  list_changed_ = true;
}

protocol::ParamList LiveParameters::list() const {
  protocol::ParamList l;
  l.file = file_;
  l.version = version_;
  for (const ParamSpec& p : table_) l.entries.push_back({p.name, value(current_, p), p.unit, p.at_rest_only});
  return l;
}

bool LiveParameters::take_list(protocol::ParamList& out) {
  if (!list_changed_) return false;
  list_changed_ = false;
  out = list();
  return true;
}

}  // namespace jointd::daemon
