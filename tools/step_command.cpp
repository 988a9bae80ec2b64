// jointctl step --joint J --amplitude A [--mode position|velocity] [--duration S]
//               [--output FILE.csv|.mcap] [--robot FILE|NAME] [--json] [DDS options]
// A step test on an enabled arm at rest (docs/jointctl.md): the controller steps one joint's
// setpoint past the planner (CommandKind::kStep; every supervision stays on), the per-cycle
// recorder (jointd/record) gives the response, control/tuning/step_response measures it — rise
// time, overshoot, settling time, steady-state error, period, the ω0 / ξ they imply — and the
// same figures of what the book's model of that axis predicts (controller_config/servo_gains.hpp,
// at the pose of the step): (4-22)'s ω0 (4-24) / ξ (4-25) for a DC axis, (4-37) from ω_h / ζ_h and
// K_v for a hydraulic one. Exit status: 0 measured, 1 refused, faulted or not measurable, 2 usage
// error / no answer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "cli/joint_option.hpp"
#include "config/robot_loader.hpp"
#include "control/tuning/step_response.hpp"
#include "controller_config/controller_config.hpp"
#include "controller_config/param_table.hpp"
#include "controller_config/servo_gains.hpp"
#include "controller_config/tunables.hpp"
#include "protocol/command.hpp"
#include "protocol/dds/convert.hpp"
#include "protocol/dds/record_convert.hpp"
#include "tools/commands.hpp"
#include "tools/dds_json.hpp"
#include "tools/json.hpp"
#include "tools/record_file.hpp"
#include "tools/robot_input.hpp"

namespace jointd::tools {

namespace {

namespace tuning = control::tuning;
using Loop = daemon::AxisGains::Loop;

std::string fmt(double v, const char* f = "%.4g") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

json::Value figures_json(const tuning::StepFigures& f) {
  json::Value o = json::Value::object();
  const auto opt = [](const std::optional<double>& v) { return v ? json::Value(*v) : json::Value(); };
  o["initial"] = f.initial;
  o["target"] = f.target;
  o["final"] = f.final;
  o["steady_state_error"] = f.steady_state_error;
  o["rise_time"] = opt(f.rise_time);
  o["overshoot"] = f.overshoot;
  o["peak_time"] = f.peak_time;
  o["settling_time"] = opt(f.settling_time);
  o["settled"] = f.settled_in_record;
  o["period"] = opt(f.period);
  o["omega0"] = opt(f.omega0);
  o["xi"] = opt(f.xi);
  return o;
}

// What the model of the axis says, at the pose of the step.
struct Model {
  std::string loop;        // "PD torque", "P voltage", "hydraulic P", or empty: none
  std::string gains_from;  // "controller.pid.j1"
  std::string note;        // why there is no prediction
  std::string gains = "file";  // "jointd/params": the running values, or "file"
  std::string gains_note;      // why the file's gains
  json::Value params = json::Value::object();
  std::optional<tuning::StepFigures> predicted;  // normalised: a unit step from 0
};

std::string_view loop_name(Loop l) {
  switch (l) {
    case Loop::kDcVoltage:
      return "P voltage";
    case Loop::kDcTorque:
      return "PD torque";
    case Loop::kHydraulic:
      return "hydraulic P";
    case Loop::kVelocity:
      return "P -> csv";
    case Loop::kDrive:
      return "drive (csp)";
    case Loop::kNone:
      break;
  }
  return "none";
}

Model axis_model(const daemon::ControllerConfig& c, int joint, const VectorJ& pose,
                 protocol::StepMode mode, double duration) {
  Model m;
  const std::vector<daemon::AxisGains> rows = daemon::servo_gains(c, &pose);
  const daemon::AxisGains& r = rows.at(static_cast<std::size_t>(joint));
  m.loop = loop_name(r.loop);
  m.gains_from = r.source;
  // The model's response, fine enough that sampling adds nothing to its figures.
  const double dt = std::min(1e-4, c.period / 10.0);
  if (r.dc) {
    m.params["J_motor"] = r.dc->J;
    m.params["K"] = r.dc->K;
    m.params["C"] = r.dc->C;
    m.params["omega0"] = r.dc->omega0;
    m.params["xi"] = r.dc->xi;
    // A velocity step reaches the torque loop's D term too (D on φ̇_d − φ̇): a zero at
    // −K/K_D. The book's voltage loop is P only.
    const double tau_z =
        mode == protocol::StepMode::kVelocity && r.loop == Loop::kDcTorque && r.dc->K > 0
            ? r.dc_gains.K_D / r.dc->K
            : 0.0;
    m.params["tau_z"] = tau_z;
    m.predicted =
        tuning::analyse_step(tuning::dc_loop_step(r.dc->omega0, r.dc->xi, tau_z, duration, dt),
                             0.0, 1.0);
  } else if (r.hydraulic && r.has_velocity_gain) {
    const tuning::HydraulicLoop& h = *r.hydraulic;
    m.params["omega_h"] = h.plant.omega_h;
    m.params["zeta_h"] = h.plant.zeta_h;
    m.params["K_v"] = h.K_v;
    m.params["K_v_limit"] = h.K_v_limit;
    if (mode == protocol::StepMode::kPosition)
      m.predicted = tuning::analyse_step(
          tuning::hydraulic_loop_step(h.plant.omega_h, h.plant.zeta_h, h.K_v, duration, dt), 0.0,
          1.0);
    else
      m.note = "(4-37) is the position loop's: no velocity-step prediction";
  } else if (r.loop == Loop::kDrive) {
    m.note = "drive " + r.drive + " closes its own loop (csp): its gains are not jointd's";
  } else if (r.loop == Loop::kVelocity) {
    m.note = "P -> csv: first order, bandwidth " + fmt(r.velocity_bandwidth) + " rad/s";
    m.params["bandwidth"] = r.velocity_bandwidth;
  } else {
    m.note = daemon::kNoAxisModel;
  }
  return m;
}

// One table row: the measured figure and the model's (scaled to the step where it has units).
void row(std::ostream& out, const char* what, const std::optional<double>& measured,
         const std::optional<double>& model, const char* unit, const char* f = "%.4g") {
  out << "  " << std::left << std::setw(22) << what << std::setw(16)
      << (measured ? fmt(*measured, f) + " " + unit : std::string("-"))
      << (model ? fmt(*model, f) + " " + unit : std::string("-")) << '\n';
}

void print_text(std::ostream& out, const std::string& label, const json::Value& head,
                const tuning::StepFigures& f, const Model& m, const std::string& unit) {
  out << "step " << label << ", " << json::find(head, "mode")->get<std::string>()
      << " " << fmt(json::find(head, "amplitude")->get<double>()) << " " << unit << " from "
      << fmt(f.initial, "%.6g") << ", " << json::find(head, "samples")->get<double>() << " samples at "
      << fmt(1.0 / json::find(head, "cycle_period")->get<double>(), "%.0f") << " Hz\n";
  out << "  " << std::left << std::setw(22) << "" << std::setw(16) << "measured"
      << "model (" << m.loop
      << (m.gains_from.empty() ? "" : ", " + m.gains_from + " from " + m.gains) << ")\n";
  const tuning::StepFigures* p = m.predicted ? &*m.predicted : nullptr;
  const double amp = f.target - f.initial;
  row(out, "rise time 10-90 %", f.rise_time, p ? p->rise_time : std::nullopt, "s");
  row(out, "overshoot", 100 * f.overshoot, p ? std::optional(100 * p->overshoot) : std::nullopt,
      "%");
  row(out, "settling time 2 %", f.settling_time, p ? p->settling_time : std::nullopt, "s");
  row(out, "steady-state error", f.steady_state_error,
      p ? std::optional(amp * p->steady_state_error) : std::nullopt, unit.c_str());
  row(out, "period", f.period, p ? p->period : std::nullopt, "s");
  const json::Value* w0 = json::find(m.params, "omega0");
  const json::Value* xi = json::find(m.params, "xi");
  row(out, "omega0", f.omega0, w0 ? std::optional(w0->get<double>()) : std::nullopt, "rad/s");
  row(out, "xi", f.xi, xi ? std::optional(xi->get<double>()) : std::nullopt, "");
  if (const json::Value* wh = json::find(m.params, "omega_h"))
    out << "  hydraulic: omega_h " << fmt(wh->get<double>()) << " rad/s, zeta_h "
        << fmt(json::find(m.params, "zeta_h")->get<double>()) << ", K_v "
        << fmt(json::find(m.params, "K_v")->get<double>()) << " 1/s (limit "
        << fmt(json::find(m.params, "K_v_limit")->get<double>()) << ")\n";
  if (!f.settled_in_record) out << "  not settled within the record: give a longer --duration\n";
  if (!m.note.empty()) out << "  model: " << m.note << '\n';
  if (!m.gains_note.empty()) out << "  model: " << m.gains_note << '\n';
}

// jointd/params, once: the values jointd runs with (a `param set` since start-up shows there)
// and the robot file it runs.
std::optional<protocol::ParamList> running_params(DdsClient& client, const DdsCommandOptions& o) {
  client.open_params();
  jointd_msgs::ParamList msg;
  if (!client.next_params(msg, std::min(o.deadline(), Clock::now() + std::chrono::seconds(2))))
    return std::nullopt;
  return dds::from_msg(msg);
}

// The running values written into the file's configuration, so the model is of the loop being
// stepped. Empty when they were applied, else why the file's values stay.
std::string with_live_values(const std::optional<protocol::ParamList>& live,
                             daemon::ControllerConfig& c) {
  if (!live) return "no jointd/params within 2 s: the file's gains";
  daemon::Tunables t = daemon::tunables_of(c);
  for (const daemon::ParamSpec& p : daemon::param_table(c)) {
    const auto e = std::find_if(live->entries.begin(), live->entries.end(),
                                [&](const protocol::ParamEntry& x) { return x.name == p.name; });
    if (e == live->entries.end())
      return p.name + " is not among jointd's parameters (not the file it runs?): the file's gains";
    daemon::slot(t, p) = e->value;
  }
  daemon::apply_tunables(t, c);
  return "";
}

}  // namespace

int run_step(cli::Args& args, std::istream&, std::ostream& out, std::ostream& err) {
  DdsCommandOptions o = read_dds_options(args);
  // The robot file first: an unreadable one is the error to report, whatever else is missing.
  const std::optional<std::string> robot = args.option("--robot");
  std::optional<std::string> robot_path;
  if (robot) robot_path = tools::robot_path(*robot);
  const std::string joint_text = args.required_option("--joint");
  const double amplitude = args.number_option("--amplitude", NAN);
  const std::string mode_text = args.option("--mode").value_or("position");
  const std::optional<std::string> output = args.option("--output");
  const bool as_json = args.flag("--json");
  protocol::StepMode mode = protocol::StepMode::kPosition;
  if (mode_text == "velocity")
    mode = protocol::StepMode::kVelocity;
  else if (mode_text != "position")
    throw cli::UsageError("--mode: expected position or velocity, found '" + mode_text + "'");
  const double duration =
      args.number_option("--duration", mode == protocol::StepMode::kVelocity ? 0.5 : 2.0);
  args.finish();
  if (!std::isfinite(amplitude) || amplitude == 0.0)
    throw cli::UsageError("--amplitude: expected a finite number other than 0 (required)");
  if (!(duration > 0.0 && duration <= protocol::kMaxStepDuration))
    throw cli::UsageError("--duration: expected seconds in (0, " + fmt(protocol::kMaxStepDuration) +
                     "], found " + fmt(duration));
  if (output && !is_record_extension(*output))
    throw cli::UsageError("--output " + *output + ": the format comes from the extension, .csv or .mcap");
  int status = 0;
  const std::unique_ptr<DdsClient> connected = connect(o, true, "step", out, err, status);
  if (!connected) return status;
  DdsClient& client = *connected;
  if (!client.wait_ready_for_commands(o.deadline())) {
    err << "jointctl step: " << o.no_answer() << client.silence_hint() << '\n';
    return 2;
  }
  const protocol::ControllerInfo info = *client.info();
  const int n = static_cast<int>(info.joint_names.size());
  const int j = cli::joint_index("--joint", joint_text, info.joint_names);
  const auto k = static_cast<std::size_t>(j);
  // The model: the file given, else the file jointd runs (jointd/params names it), else the
  // shipped robot of the controller's name, if any.
  const std::optional<protocol::ParamList> live = running_params(client, o);
  if (!robot_path && live && !live->file.empty() && std::filesystem::exists(live->file))
    robot_path = live->file;
  if (!robot_path) {
    const std::string p = config::resolve_robot_path(info.robot);
    if (std::filesystem::exists(p)) robot_path = p;
  }
  std::optional<daemon::ControllerConfig> config;
  std::string model_note, live_model_note;
  if (robot_path) {
    config = daemon::load_controller_config(*robot_path);  // ConfigError: exit 2
    if (config->robot.nq != n)
      throw cli::UsageError("--robot " + *robot_path + ": " + std::to_string(config->robot.nq) +
                       " joints, the controller has " + std::to_string(n));
    live_model_note = with_live_values(live, *config);
  } else {
    model_note = "no robot file for '" + info.robot + "': give --robot for the model's figures";
  }
  for (const auto deadline = o.deadline(); !client.record_matched();) {
    if (Clock::now() >= deadline) {
      err << "jointctl step: jointd on DDS domain " << o.participant.domain_id
          << " publishes no jointd/record (a jointd without the recorder?)\n";
      return 2;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::unique_ptr<RecordWriter> writer;
  if (output) {
    try {
      writer = open_record_writer(*output, info, select_signals(info, ""));
    } catch (const std::exception& e) {
      err << "jointctl step: " << e.what() << '\n';
      return 2;
    }
  }
  // A sample from after the reader matched: what the loop does now, before the step goes out.
  jointd_msgs::RecordBatch batch;
  std::deque<protocol::RecordSample> before;  // the last samples before the step
  std::vector<protocol::RecordSample> during;
  while (before.empty()) {
    if (!client.next_record_batch(batch, o.deadline())) {
      err << "jointctl step: no samples from jointd within " << o.timeout_s << " s\n";
      return 2;
    }
    for (const auto& m : batch.samples()) before.push_back(dds::from_msg(m));
  }

  protocol::Command c;
  c.kind = protocol::CommandKind::kStep;
  c.id = fresh_command_id();
  c.step_joint = j;
  c.step_amplitude = amplitude;
  c.step_mode = mode;
  c.step_duration = duration;
  client.send(dds::to_msg(c));
  const std::optional<jointd_msgs::CommandAck> ack = client.wait_ack(c.id, o.deadline());
  if (!ack) {
    err << "jointctl step: jointd on DDS domain " << o.participant.domain_id
        << " did not answer the step (command " << c.id << ") within " << o.timeout_s << " s\n";
    return 2;
  }
  if (!ack->accepted()) {
    out << json::dump(ack_json(*ack)) << '\n';
    return 1;
  }
  // The samples: from the cycle that took the step until the step's window closed (the motion
  // leaves `stepping`) or a fault.
  const auto stepping = static_cast<std::uint8_t>(protocol::MotionState::kStepping);
  const auto fault = static_cast<std::uint8_t>(protocol::ControllerState::kFault);
  bool done = false, faulted = false;
  std::uint64_t missing = 0;
  std::optional<protocol::RecordSample> fault_sample;
  while (!done) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(o.timeout_s));
    if (!client.next_record_batch(batch, deadline)) {
      err << "jointctl step: the record stopped for " << o.timeout_s << " s during the step\n";
      return 2;
    }
    for (const auto& m : batch.samples()) {
      const protocol::RecordSample s = dds::from_msg(m);
      const std::uint64_t last =
          during.empty() ? before.back().cycle : during.back().cycle;
      if (s.cycle > last + 1) missing += s.cycle - last - 1;
      if (during.empty() && s.motion != stepping) {
        if (s.state == fault) {
          faulted = true;
          fault_sample = s;
          done = true;
          break;
        }
        before.push_back(s);
        while (before.size() > 50) before.pop_front();
        continue;
      }
      if (s.state == fault) {
        faulted = true;
        fault_sample = s;
      }
      if (s.motion != stepping || faulted) {
        done = true;
        break;
      }
      during.push_back(s);
    }
  }
  if (writer) {
    // Time 0 is the step; the samples before it come first.
    const std::int64_t t0 = during.empty() ? before.back().stamp_ns : during.front().stamp_ns;
    for (const protocol::RecordSample& s : before)
      writer->write(s, static_cast<double>(s.stamp_ns - t0) * 1e-9, 0);
    for (const protocol::RecordSample& s : during)
      writer->write(s, static_cast<double>(s.stamp_ns - t0) * 1e-9, 0);
    try {
      writer->finish();
    } catch (const std::exception& e) {
      err << "jointctl step: " << e.what() << '\n';
      return 1;
    }
  }
  const bool velocity = mode == protocol::StepMode::kVelocity;
  const auto value = [&](const protocol::RecordSample& s) {
    return velocity ? s.joints[k].velocity : s.joints[k].position;
  };
  // Before the step: the joint at rest (the mean of the last samples: one encoder count does
  // not make the start). The target: the setpoint the step set.
  double initial = 0.0;
  const std::size_t pre = std::min<std::size_t>(before.size(), 20);
  for (std::size_t i = before.size() - pre; i < before.size(); ++i) initial += value(before[i]);
  initial /= static_cast<double>(pre);
  std::vector<tuning::StepSample> samples;
  const std::int64_t t0 = during.empty() ? 0 : during.front().stamp_ns;
  for (const protocol::RecordSample& s : during)
    samples.push_back({static_cast<double>(s.stamp_ns - t0) * 1e-9, value(s)});
  const double target =
      during.empty() ? initial
                     : (velocity ? during.front().joints[k].setpoint_velocity
                                 : during.front().joints[k].setpoint_position);

  json::Value head = json::Value::object();
  head["id"] = c.id;
  head["joint"] = j + 1;
  head["name"] = info.joint_names[k];
  head["mode"] = mode_text;
  head["amplitude"] = amplitude;
  head["samples"] = static_cast<double>(during.size());
  head["missing_cycles"] = static_cast<double>(missing);
  head["cycle_period"] = info.cycle_period_s;
  if (output) head["output"] = *output;
  if (faulted) {
    head["error"] = "the arm faulted during the step (state fault, " +
                    std::string(protocol::to_string(
                        static_cast<protocol::FaultKind>(fault_sample ? fault_sample->fault : 0))) +
                    "): see jointctl events";
    out << json::dump(head) << '\n';
    return 1;
  }
  const std::optional<tuning::StepFigures> f = tuning::analyse_step(samples, initial, target);
  if (!f) {
    head["error"] = "too few samples of the step (" + std::to_string(samples.size()) +
                    "): give a longer --duration";
    out << json::dump(head) << '\n';
    return 1;
  }
  VectorJ pose(n);
  for (int i = 0; i < n; ++i) pose[i] = before.back().joints[static_cast<std::size_t>(i)].position;
  Model m;
  if (config) {
    m = axis_model(*config, j, pose, mode, duration);
    m.gains = live_model_note.empty() ? "jointd/params" : "file";
    m.gains_note = live_model_note;
  } else {
    m.note = model_note;
  }
  const std::string unit = std::string(
      config && config->robot.joints[k].type != kin::JointType::kRevolute ? "m" : "rad") +
      (velocity ? "/s" : "");
  if (as_json) {
    json::Value o2 = head;
    o2["unit"] = unit;
    o2["measured"] = figures_json(*f);
    json::Value model = json::Value::object();
    model["loop"] = m.loop.empty() ? json::Value() : json::Value(m.loop);
    model["gains_from"] = m.gains_from;
    if (config) model["gains"] = m.gains;
    if (!m.gains_note.empty()) model["gains_note"] = m.gains_note;
    if (robot_path) model["robot"] = *robot_path;
    for (const auto& [key, v] : m.params.items()) model[key] = v;
    model["predicted"] = m.predicted ? figures_json(*m.predicted) : json::Value();
    if (!m.note.empty()) model["note"] = m.note;
    o2["model"] = std::move(model);
    out << json::dump(o2) << '\n';
  } else {
    print_text(out, "joint " + std::to_string(j + 1) + " (" + info.joint_names[k] + ")", head, *f,
               m, unit);
    if (missing > 0) out << "  " << missing << " cycles missing from the record\n";
    if (output) out << "  record: " << *output << '\n';
  }
  if (missing > 0) err << "jointctl step: " << missing << " cycles missing from the record\n";
  return 0;
}

}  // namespace jointd::tools
