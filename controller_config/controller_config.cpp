#include "controller_config/controller_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config/robot_loader.hpp"
#include "control/pid/pid_keys.hpp"
#include "config/transmission_loader.hpp"
#include "drivers/can/bus_uri.hpp"

namespace jointd::daemon {
namespace {

using control::servo::AxisMode;

bool maps(const std::vector<canopen::PdoConfig>& pdos, std::uint16_t index) {
  for (const auto& p : pdos)
    for (const auto& e : p.entries)
      if (e.index == index) return true;
  return false;
}

// controller.pid.<drive>: LinuxCNC's pid names (control/pid/pid_keys.hpp).
control::PidParameters read_pid(const config::YamlNode& node) {
  control::PidParameters p;
  config::MapReader r(node);
  for (const control::PidKey& k : control::kPidKeys)
    if (auto v = r.optional(k.name)) p.*k.member = read_pid_value(k, *v);
  r.finish();
  return p;
}

void read_controller(const config::YamlNode& node, ControllerConfig& c,
                     std::vector<std::pair<std::string, config::YamlNode>>& pid_nodes,
                     std::optional<config::YamlNode>& homing_order) {
  config::MapReader r(node);
  if (auto v = r.optional("feedforward")) c.feedforward = v->number_in(0.0, 1.0);
  if (auto v = r.optional("speed_override")) c.speed_override = v->number_in(0.01, 1.0);
  if (auto v = r.optional("velocity_filter")) c.velocity_filter = v->non_negative();
  if (auto v = r.optional("enable_timeout")) c.enable_timeout = v->positive();
  if (auto v = r.optional("jog_timeout")) c.jog_timeout = v->positive();
  if (auto b = r.optional("brakes")) {
    config::MapReader br(*b);
    if (auto v = br.optional("control"))
      c.brake_control = v->choice({"drive", "controller"}) == 0
                            ? ControllerConfig::BrakeControl::kDrive
                            : ControllerConfig::BrakeControl::kController;
    if (auto v = br.optional("release_delay")) c.brake_release_delay = v->number_in(0.0, 5.0);
    if (auto v = br.optional("engage_delay")) c.brake_engage_delay = v->number_in(0.0, 5.0);
    br.finish();
  }
  if (auto h = r.optional("homing")) {
    config::MapReader hr(*h);
    if (auto v = hr.optional("order")) homing_order = *v;
    if (auto v = hr.optional("on_enable")) c.home_on_enable = v->boolean();
    if (auto v = hr.optional("timeout")) c.homing_timeout = v->positive();
    hr.finish();
  }
  if (auto v = r.optional("pid")) {
    if (v->is_map()) {
      for (const auto& kv : v->raw())
        pid_nodes.emplace_back(
            kv.first.as<std::string>(),
            config::YamlNode(kv.second, v->path() + "." + kv.first.as<std::string>(), nullptr));
    } else {
      (void)v->element(0);  // reports "expected a map"
    }
  }
  r.finish();
}

// One value for every joint, or a list of one per joint; each > 0.
void read_per_joint(const config::YamlNode& v, int n, std::array<double, kMaxJoints>& out) {
  if (v.is_sequence()) {
    const std::vector<double> e = v.numbers(static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < e.size() && j < kMaxJoints; ++j) out[j] = e[j];
    for (std::size_t j = 0; j < e.size() && j < v.size(); ++j)
      if (!(e[j] > 0)) (void)v.element(j).positive();  // reports the element
  } else {
    const double e = v.positive();
    for (int j = 0; j < n; ++j) out[static_cast<std::size_t>(j)] = e;
  }
}

// The YAML words for canopen::EmcyClass, by its value.
constexpr const char* kEmcyClassWords[] = {
    "no_error",       "generic",        "current",           "voltage",    "temperature",
    "device_hardware", "device_software", "additional_modules", "monitoring", "communication",
    "protocol",       "external",       "additional_functions", "device_specific", "reserved"};

// {category: 0|1|2, path: bool} into r (path false by default with category 0); the keys a
// fault kind adds (emcy_classes, drives) are handed back where asked for.
void read_reaction(const config::YamlNode& v, control::safety::Reaction& r,
                   std::optional<config::YamlNode>* classes = nullptr,
                   std::optional<config::YamlNode>* drives = nullptr) {
  config::MapReader rr(v);
  if (auto c = rr.optional("category")) r.category = static_cast<std::uint8_t>(c->integer(0, 2));
  if (auto p = rr.optional("path")) {
    r.path = p->boolean();
    if (r.path && r.category == 0)
      p->problem("path: false with category 0 (power is removed at once: no stop to shape)",
                 "path: true");
  } else if (r.category == 0) {
    r.path = false;
  }
  if (classes != nullptr) *classes = rr.optional("emcy_classes");
  if (drives != nullptr) *drives = rr.optional("drives");
  rr.finish();
}

// <kind>.drives: {<drive name>: {category, path}} into c.reaction_by_drive[kind].
void read_drive_reactions(const config::YamlNode& node, control::safety::FaultKind kind,
                          const control::safety::Reaction& base, ControllerConfig& c) {
  if (!node.is_map()) {
    (void)node.element(0);  // reports "expected a map"
    return;
  }
  std::vector<std::string> names;
  for (const DriveBinding& d : c.drives) names.push_back(c.canopen.buses[d.bus].nodes[d.node].name);
  config::MapReader dr(node);
  for (std::size_t m = 0; m < names.size(); ++m)
    if (auto w = dr.optional(names[m])) {
      control::safety::Reaction r = base;
      read_reaction(*w, r);
      c.reaction_by_drive[static_cast<std::size_t>(kind)][m] = r;
    }
  dr.finish();  // a name that is no drive's: named, with the nearest drive's
}

// safety.reactions.<fault kind>: {category: 0|1|2, path: bool}; drive_fault may add
// emcy_classes: {<class>: {category, path}}; communication and drive_fault may add
// drives: {<drive>: {category, path}}.
void read_reactions(const config::YamlNode& node, control::safety::ReactionTable& t,
                    ControllerConfig& c) {
  if (!node.is_map()) {
    (void)node.element(0);  // reports "expected a map"
    return;
  }
  std::vector<std::string> names;
  for (std::size_t k = 1; k < control::safety::kFaultKindCount; ++k)
    names.emplace_back(control::safety::to_string(static_cast<control::safety::FaultKind>(k)));
  config::MapReader kinds(node);
  for (const std::string& name : names) {
    auto v = kinds.optional(name);
    if (!v) continue;
    control::safety::FaultKind kind{};
    control::safety::fault_kind_from_string(name, kind);
    control::safety::Reaction& r = t[kind];
    std::optional<config::YamlNode> classes, drives;
    const bool per_node = kind == control::safety::FaultKind::kDriveFault ||
                          kind == control::safety::FaultKind::kCommunication;
    read_reaction(*v, r, kind == control::safety::FaultKind::kDriveFault ? &classes : nullptr,
                  per_node ? &drives : nullptr);
    if (drives) read_drive_reactions(*drives, kind, r, c);
    if (!classes) continue;
    if (!classes->is_map()) {
      (void)classes->element(0);  // reports "expected a map"
      continue;
    }
    config::MapReader cr(*classes);
    for (std::size_t k = 1; k < std::size(kEmcyClassWords); ++k)
      if (auto w = cr.optional(kEmcyClassWords[k])) {
        control::safety::Reaction by_class = r;
        read_reaction(*w, by_class);
        c.drive_fault_by_emcy_class[k] = by_class;
      }
    cr.finish();
  }
  kinds.finish();
}

void read_safety(const config::YamlNode& node, ControllerConfig& c) {
  config::MapReader r(node);
  auto& s = c.supervisor;
  const int n = c.robot.nq;
  bool min_given = false;
  if (auto v = r.optional("following_error")) read_per_joint(*v, n, s.following_error);
  if (auto v = r.optional("min_following_error")) {
    read_per_joint(*v, n, s.min_following_error);
    min_given = true;
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      if (s.min_following_error[k] > s.following_error[k])
        v->problem(kFollowingErrorOrder, following_error_order_found(s, j));
    }
  }
  if (!min_given) s.min_following_error = s.following_error;
  if (auto v = r.optional("position_margin")) s.position_margin = v->non_negative();
  if (auto v = r.optional("velocity_margin")) s.velocity_margin = v->non_negative();
  if (auto v = r.optional("max_consecutive_overruns"))
    s.max_consecutive_overruns = static_cast<int>(v->integer(0, 1'000'000));
  if (auto v = r.optional("max_cycle_gap")) s.max_cycle_gap = v->non_negative();
  if (auto v = r.optional("reactions")) read_reactions(*v, c.reactions, c);
  if (auto v = r.optional("drive_position_limits")) c.drive_position_limits = v->boolean();
  r.finish();
}

// The drives' own stop, derived from the file's joint limits where the drive's entry does not
// set it: a quick-stop ramp (0x6085) at least as steep as the steepest motor deceleration the
// planner's limits imply, so a drive braking alone from any planned state stops no later than
// the planner would have; software position limits (0x607D) at the image of the joint box
// widened by twice the supervisor's position margin, so the drive itself never carries a
// joint far past its range; quick-stop option 6 (ramp, then stay in quick stop active: the
// controller decides when power goes off). The position limits only with
// safety.drive_position_limits: true — a drive clamps its target into them, so an arm parked
// outside its range (which jointd lets the operator move back) would be pulled to the limit.
void derive_drive_stops(ControllerConfig& c, config::Diagnostics& diag) {
  const int n = c.robot.nq;
  const double margin = 2.0 * c.supervisor.position_margin;
  VectorJ lo(n), hi(n);
  for (int j = 0; j < n; ++j) {
    const kin::JointLimits& l = c.robot.joints[static_cast<std::size_t>(j)].limits;
    lo[j] = l.position_min - margin;
    hi[j] = l.position_max + margin;
  }
  // Corners of the joint box (and its centre): the motor map is linear or monotone per joint
  // (reducers, couplings, linkages), so its extremes over the box are at corners.
  const int corners = n <= 10 ? 1 << n : 1;
  VectorJ phi_min = VectorJ::Constant(n, INFINITY), phi_max = VectorJ::Constant(n, -INFINITY);
  VectorJ decel = VectorJ::Zero(n);
  VectorJ q(n), phi(n), phi_h(n);
  for (int k = 0; k <= corners; ++k) {
    for (int j = 0; j < n; ++j)
      q[j] = k == corners ? 0.5 * (lo[j] + hi[j]) : ((k >> j) & 1) ? hi[j] : lo[j];
    if (transmission::motor_position(c.drive_train, q, phi) != transmission::Result::kOk) continue;
    phi_min = phi_min.cwiseMin(phi);
    phi_max = phi_max.cwiseMax(phi);
    // Motor deceleration for every joint braking at its limit: Σ_j |∂φ_m/∂q_j|·A_j, the
    // steepest over the samples (a linkage's ratio changes along its stroke).
    VectorJ here = VectorJ::Zero(n);
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, hi[j] - lo[j]);
      VectorJ qh = q;
      qh[j] += q[j] + h <= hi[j] ? h : -h;
      if (transmission::motor_position(c.drive_train, qh, phi_h) != transmission::Result::kOk)
        continue;
      const double a = c.robot.joints[static_cast<std::size_t>(j)].limits.acceleration;
      here += ((phi_h - phi) / h).cwiseAbs() * a;
    }
    decel = decel.cwiseMax(here);
  }
  for (int m = 0; m < n; ++m) {
    const DriveBinding& d = c.drives[static_cast<std::size_t>(m)];
    if (d.bus >= c.canopen.drives.size() || d.node >= c.canopen.drives[d.bus].size()) continue;
    // A valve has no quick-stop ramp or position limits to write: it stops by HOLD, its boot
    // writes are the valve's own (canopen_loader).
    if (d.valve) continue;
    cia402::DriveConfig& dc = c.canopen.drives[d.bus][d.node];
    if (!dc.quick_stop_option) dc.quick_stop_option = 6;
    // Homing on an incremental encoder's mark: the drive reads the mark's motor angle there
    // (the transmission's home_position), plus the drive entry's own offset in counts.
    if (dc.homing && static_cast<std::size_t>(m) < c.drive_train.motors.size()) {
      const transmission::Encoder& e = c.drive_train.motors[static_cast<std::size_t>(m)].encoder;
      if (e.kind == transmission::EncoderKind::kIncremental)
        dc.homing->home_offset += static_cast<std::int32_t>(
            std::lround(e.offset * dc.scaling.counts_per_rad));
    }
    if (!dc.quick_stop_deceleration && decel[m] > 0) dc.quick_stop_deceleration = decel[m];
    if (c.drive_position_limits && !dc.position_limits && phi_min[m] <= phi_max[m])
      dc.position_limits = cia402::PositionLimits{phi_min[m], phi_max[m]};
    try {
      auto& writes = c.canopen.buses[d.bus].nodes[d.node].extra_writes;
      writes = cia402::drive_boot_writes(dc);
      if (c.brake_control == ControllerConfig::BrakeControl::kController)
        writes.push_back(canopen::sdo_write_value(0x60FE, 2, 1u, 4,
                                                  "digital outputs mask: the brake (0x60FE:2)"));
    } catch (const std::invalid_argument& e) {
      diag.add(1, 1, "canopen.buses[" + std::to_string(d.bus) + "].drives[" +
                         std::to_string(d.node) + "]",
               "quick-stop ramp and position limits the drive can take", e.what());
    }
  }
}

}  // namespace

double read_pid_value(const control::PidKey& key, const config::YamlNode& node) {
  switch (key.range) {
    case control::PidRange::kAny:
      return node.number();
    case control::PidRange::kLimit:
      return node.non_negative();
    case control::PidRange::kFeedback:
      break;
  }
  const double v = node.number();
  if (v < 0.0)
    node.problem(std::string("a number >= 0 (a negative ") + key.name +
                     " feeds the error back with the wrong sign and the axis runs away; a joint "
                     "that moves the wrong way gets its transmission's sign flipped: "
                     "docs/bring-up.md, Direction checks)",
                 node.describe());
  return v;
}

const char* pgain_required(AxisMode mode) {
  return mode == AxisMode::kTorque
             ? "gains for a cst drive (jointd closes its position loop): at least Pgain"
             : "gains for a valve in a spool mode (jointd closes its position loop): at least "
               "Pgain";
}

std::vector<PidProblem> pid_problems(ControllerConfig& c, int motor) {
  std::vector<PidProblem> out;
  const auto m = static_cast<std::size_t>(motor);
  if (c.mode[m] == AxisMode::kSpool) {
    // The output is the spool, per unit of its stroke: it saturates at ±1 whatever is asked,
    // so the integrator's anti-wind-up must know that bound.
    double& maxoutput = c.pid[m].maxoutput;
    if (maxoutput > 1.0)
      out.push_back({"maxoutput at most 1 for a valve (the spool's full stroke)",
                     std::to_string(maxoutput)});
    if (maxoutput == 0.0) maxoutput = 1.0;
  }
  const char* bad = control::pid_parameter_problem(c.pid[m]);
  if (*bad != '\0') out.push_back({"usable PID parameters", bad});
  return out;
}

void derive_step_bounds(ControllerConfig& c) {
  auto& s = c.supervisor;
  // A sample's timing on the drive's grid reads 0.75–1.34× the true step: 1.5× the fastest
  // allowed step between two samples is no motion.
  for (int j = 0; j < c.robot.nq; ++j) {
    const auto k = static_cast<std::size_t>(j);
    s.max_step[k] = 1.5 * s.max_velocity[k] * (1.0 + s.velocity_margin) * c.period;
  }
}

std::string following_error_order_found(const control::safety::SupervisorModel& s, int j) {
  const auto k = static_cast<std::size_t>(j);
  return std::to_string(s.min_following_error[k]) + " > " + std::to_string(s.following_error[k]) +
         " on joint " + std::to_string(j + 1);
}

ControllerConfig load_controller_config(const std::string& file_or_name,
                                        const std::optional<std::string>& bus_uri) {
  ControllerConfig c;
  c.file = config::resolve_robot_path(file_or_name);
  c.robot = config::load_robot_model(c.file);
  const int n = c.robot.nq;
  if (auto t = config::load_transmission(c.file, c.robot)) {
    c.drive_train = *t;
    c.has_transmission = true;
  } else {
    c.drive_train = transmission::identity_transmission(n);
  }

  // Defaults the safety section may override: a following error of 0.1 rad (0.01 m), the
  // joints' own limits, a small overshoot allowance.
  auto& s = c.supervisor;
  s.n = n;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const kin::Joint& joint = c.robot.joints[k];
    s.position_min[k] = joint.limits.position_min;
    s.position_max[k] = joint.limits.position_max;
    s.max_velocity[k] = joint.limits.velocity;
    s.following_error[k] = joint.type == kin::JointType::kRevolute ? 0.1 : 0.01;
  }
  s.min_following_error = s.following_error;
  s.position_margin = 0.01;
  s.velocity_margin = 0.25;
  s.max_consecutive_overruns = 10;

  config::Diagnostics diag(c.file);
  const std::optional<YAML::Node> root = config::parse_yaml_file(c.file, diag);
  if (c.robot.coupled_limits.size() > static_cast<std::size_t>(s.kMaxCoupled))
    diag.add(1, 1, "coupled_limits", "at most " + std::to_string(s.kMaxCoupled) + " coupled limits",
             std::to_string(c.robot.coupled_limits.size()));
  for (const kin::CoupledLimit& l : c.robot.coupled_limits) {
    if (s.coupled_count == s.kMaxCoupled) break;
    const auto k = static_cast<std::size_t>(s.coupled_count++);
    for (int j = 0; j < n; ++j)
      s.coupled_coefficients[k][static_cast<std::size_t>(j)] = l.coefficients[j];
    s.coupled_min[k] = l.min;
    s.coupled_max[k] = l.max;
  }
  if (root) c.plants = rig::read_plant_config(config::YamlNode(*root, "", &diag), c.robot);
  diag.throw_if_any();
  const auto top = [&](const char* key) -> std::optional<config::YamlNode> {
    if (!root || !root->IsMap() || !(*root)[key]) return std::nullopt;
    return config::YamlNode((*root)[key], key, &diag);
  };
  const auto problem = [&](const config::YamlNode& at, std::string expected, std::string found) {
    diag.add(at.line(), at.column(), at.path(), std::move(expected), std::move(found));
  };

  const auto can_node = top("canopen");
  if (!can_node) {
    diag.add(1, 1, "canopen", "a canopen: section (the drives jointd controls)", "none");
    diag.throw_if_any();
  }
  c.canopen = config::read_canopen(*can_node);
  diag.throw_if_any();
  if (bus_uri) {
    std::string why;
    if (c.canopen.buses.size() != 1)
      diag.add(can_node->line(), can_node->column(), "canopen.buses",
               "one bus (--bus overrides the bus of a single-bus config)",
               std::to_string(c.canopen.buses.size()) + " buses");
    else if (!can::parse_bus_uri(*bus_uri, &why))
      diag.add(0, 0, "--bus", "a bus URI", *bus_uri + " (" + why + ")");
    else
      c.canopen.buses[0].uri = *bus_uri;
    diag.throw_if_any();
  }
  c.period = c.canopen.cycle_rate_hz > 0 ? 1.0 / c.canopen.cycle_rate_hz : 0.004;

  // Bind drives to motors by name: the motor's own name, else the joint of the same index.
  c.drives.assign(static_cast<std::size_t>(n), DriveBinding{});
  std::vector<std::string> bound_by(static_cast<std::size_t>(n));
  for (std::size_t b = 0; b < c.canopen.buses.size(); ++b) {
    const auto& bus = c.canopen.buses[b];
    for (std::size_t k = 0; k < bus.nodes.size(); ++k) {
      const auto& node = bus.nodes[k];
      const std::string path =
          "canopen.buses[" + std::to_string(b) + "].drives[" + std::to_string(k) + "]";
      const std::optional<cia408::ValveConfig>& valve = c.canopen.valves[b][k];
      // Whether this node is named for motor m: the motor's own name, or its joint's.
      const auto names_motor = [&](int m) {
        const auto mk = static_cast<std::size_t>(m);
        return (mk < c.drive_train.motors.size() && !c.drive_train.motors[mk].name.empty() &&
                c.drive_train.motors[mk].name == node.name) ||
               c.robot.joints[mk].name == node.name;
      };
      int motor = -1;
      for (int m = 0; m < n; ++m)
        if (names_motor(m)) motor = m;
      // A valve for no joint of the arm (a gripper's): booted with its valve settings, not
      // driven by the loop.
      if (valve && motor < 0) continue;
      if (!config::is_cia402(node) && !valve) {
        // A device of another profile without a valve: key (an encoder node, a valve jointd
        // does not drive) is booted with its bus at the CiA 301 layer (NMT, PDO maps,
        // heartbeat times) but turns no motor.
        for (int m = 0; m < n; ++m)
          if (names_motor(m))
            diag.add(can_node->line(), can_node->column(), path + ".device_type",
                     "a CiA 402 drive, or a CiA 408 valve with a valve: key, for motor " +
                         std::to_string(m + 1) + " (" + node.name + ")",
                     "profile " + std::to_string(*node.expected_device_type & 0xFFFF));
        continue;
      }
      if (motor < 0) {
        diag.add(can_node->line(), can_node->column(), path + ".name",
                 "the name of a motor or joint of " + c.robot.name, node.name);
        continue;
      }
      const auto mk = static_cast<std::size_t>(motor);
      if (!bound_by[mk].empty()) {
        diag.add(can_node->line(), can_node->column(), path + ".name", "one drive per motor",
                 node.name + " (motor " + std::to_string(motor + 1) + " is already driven by " +
                     bound_by[mk] + ")");
        continue;
      }
      bound_by[mk] = node.name;
      DriveBinding& d = c.drives[mk];
      d.bus = b;
      d.node = k;
      if (valve) {
        // A valve axis: jointd's PID on the piston transducer drives the spool (spool modes),
        // or the valve closes the loop itself on the demand jointd sends (axis position).
        d.valve = true;
        d.has_velocity = false;
        if (valve->transducer.source == cia408::TransducerSource::kNode)
          for (std::size_t e = 0; e < bus.nodes.size(); ++e)
            if (bus.nodes[e].id == valve->transducer.node) d.transducer_node = e;
        if (cia408::takes_spool_set_point(valve->mode)) {
          c.mode[mk] = AxisMode::kSpool;
          c.pid[mk].maxoutput = 1.0;  // full stroke: the integrator stops there (no wind-up)
        } else {
          c.mode[mk] = AxisMode::kPosition;
        }
        continue;
      }
      d.has_velocity = maps(node.tpdos, 0x606C);
      const cia402::DriveConfig& dc = c.canopen.drives[b][k];
      const auto need = [&](std::uint16_t index, const char* what) {
        if (!maps(node.rpdos, index))
          diag.add(can_node->line(), can_node->column(), path + ".rpdo",
                   std::string("a mapping with ") + what + " (mode " +
                       std::string(cia402::to_string(dc.mode)) + ")",
                   "none");
      };
      need(0x6040, "controlword");
      if (!maps(node.tpdos, 0x6041))
        diag.add(can_node->line(), can_node->column(), path + ".tpdo", "a mapping with statusword",
                 "none");
      if (!maps(node.tpdos, 0x6064))
        diag.add(can_node->line(), can_node->column(), path + ".tpdo",
                 "a mapping with position_actual", "none");
      if (c.brake_control == ControllerConfig::BrakeControl::kController)
        need(0x60FE, "digital_outputs (controller.brakes.control: controller)");
      if (dc.homing) {
        // Homing switches the mode in the cycle and waits for the drive to show it.
        need(0x6060, "mode (homing: is configured)");
        if (!maps(node.tpdos, 0x6061))
          diag.add(can_node->line(), can_node->column(), path + ".tpdo",
                   "a mapping with mode_display (homing: is configured)", "none");
      }
      switch (dc.mode) {
        case cia402::Mode::kCyclicPosition:
          c.mode[mk] = AxisMode::kPosition;
          need(0x607A, "target_position");
          break;
        case cia402::Mode::kCyclicVelocity:
          c.mode[mk] = AxisMode::kVelocity;
          need(0x60FF, "target_velocity");
          c.pid[mk].pgain = 20.0;  // 1/s: a 50 ms position time constant over the drive's loop
          c.pid[mk].ff1 = 1.0;
          break;
        case cia402::Mode::kCyclicTorque:
          c.mode[mk] = AxisMode::kTorque;
          need(0x6071, "target_torque");
          break;
        default:
          diag.add(can_node->line(), can_node->column(), path + ".mode",
                   "a cyclic mode jointd closes a loop through (csp, csv, cst)",
                   std::string(cia402::to_string(dc.mode)));
      }
    }
  }
  for (int m = 0; m < n; ++m)
    if (bound_by[static_cast<std::size_t>(m)].empty()) {
      const auto mk = static_cast<std::size_t>(m);
      const std::string motor_name =
          mk < c.drive_train.motors.size() ? c.drive_train.motors[mk].name : std::string();
      diag.add(can_node->line(), can_node->column(), "canopen.buses", "a drive for every motor",
               "none for motor " + std::to_string(m + 1) +
                   (motor_name.empty() ? "" : " (" + motor_name + ")") + " / joint " +
                   c.robot.joints[mk].name);
    }

  std::vector<std::pair<std::string, config::YamlNode>> pid_nodes;
  std::optional<config::YamlNode> homing_order;
  if (auto node = top("controller")) read_controller(*node, c, pid_nodes, homing_order);
  // Homing order: drive names; the motors whose drive homes, in the file's order by default.
  const auto drive_name = [&](int m) -> const std::string& {
    const DriveBinding& d = c.drives[static_cast<std::size_t>(m)];
    return c.canopen.buses[d.bus].nodes[d.node].name;
  };
  const auto homes = [&](int m) {
    const DriveBinding& d = c.drives[static_cast<std::size_t>(m)];
    return c.canopen.drives[d.bus][d.node].homing.has_value();
  };
  if (homing_order) {
    for (std::size_t i = 0; i < homing_order->size(); ++i) {
      const config::YamlNode e = homing_order->element(i);
      const std::string name = e.string();
      int motor = -1;
      for (int m = 0; m < n; ++m)
        if (!bound_by[static_cast<std::size_t>(m)].empty() && drive_name(m) == name) motor = m;
      if (motor < 0 || !homes(motor))
        problem(e, "the name of a drive with a homing: entry", name);
      else if (std::find(c.homing_order.begin(), c.homing_order.end(), motor) !=
               c.homing_order.end())
        problem(e, "each drive once", name + " again");
      else
        c.homing_order.push_back(motor);
    }
  }
  for (int m = 0; m < n; ++m)
    if (!bound_by[static_cast<std::size_t>(m)].empty() && homes(m) &&
        std::find(c.homing_order.begin(), c.homing_order.end(), m) == c.homing_order.end())
      c.homing_order.push_back(m);
  for (const auto& [name, raw] : pid_nodes) {
    const config::YamlNode node(raw.raw(), raw.path(), &diag);
    int motor = -1;
    for (int m = 0; m < n; ++m) {
      const auto& d = c.drives[static_cast<std::size_t>(m)];
      if (!bound_by[static_cast<std::size_t>(m)].empty() &&
          c.canopen.buses[d.bus].nodes[d.node].name == name)
        motor = m;
    }
    if (motor < 0) {
      problem(node, "the name of a drive", name);
      continue;
    }
    // Refused, not ignored: a csp drive closes its own position loop and jointd sends it target
    // positions, so gains there would do nothing while the file says they tune the arm.
    if (c.mode[static_cast<std::size_t>(motor)] == AxisMode::kPosition) {
      problem(node, "PID gains only for csv or cst drives (a csp drive closes its own position "
                    "loop; jointd's PID is not used there)",
              "drive " + name + " in mode csp");
      continue;
    }
    c.pid[static_cast<std::size_t>(motor)] = read_pid(node);
    for (const PidProblem& p : pid_problems(c, motor)) problem(node, p.expected, p.found);
  }
  for (int m = 0; m < n; ++m) {
    const auto mk = static_cast<std::size_t>(m);
    if ((c.mode[mk] == AxisMode::kTorque || c.mode[mk] == AxisMode::kSpool) &&
        c.pid[mk].pgain == 0.0 && !bound_by[mk].empty())
      diag.add(can_node->line(), can_node->column(), "controller.pid." + bound_by[mk],
               pgain_required(c.mode[mk]), "none");
  }
  if (auto node = top("safety")) read_safety(*node, c);
  diag.throw_if_any();
  derive_step_bounds(c);
  derive_drive_stops(c, diag);
  diag.throw_if_any();
  return c;
}

}  // namespace jointd::daemon
