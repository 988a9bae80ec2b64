#include "config/rig_loader.hpp"

#include <cmath>

#include "config/diagnostics.hpp"
#include "config/plant_loader.hpp"
#include "config/yaml_node.hpp"

namespace jointd::config {

namespace {

void read_number(MapReader& m, std::string_view key, double* out, bool positive) {
  if (auto n = m.optional(key)) *out = positive ? n->positive() : n->non_negative();
}

// `eds: FILE` relative to the robot file's folder; its problems (file:line) become this key's.
void read_eds(const YamlNode& key, const std::string& base_dir, RigDrive* d) {
  const std::string path = key.string();
  if (path.empty()) return;
  const std::string file = path.front() == '/' || base_dir.empty() ? path : base_dir + "/" + path;
  try {
    d->eds = std::make_shared<const Eds>(load_eds(file));
  } catch (const ConfigError& e) {
    std::string found;
    for (const Problem& p : e.problems()) found += (found.empty() ? "" : "; ") + p.str();
    key.problem("a valid EDS file", found);
  }
}

void read_drive(const YamlNode& node, RigConfig& cfg, const std::string& base_dir) {
  MapReader m(node);
  if (!m.valid()) return;
  const std::string name = m.required("name").string();
  RigDrive* d = nullptr;
  for (RigDrive& x : cfg.drives)
    if (x.name == name) d = &x;
  if (!d) {
    std::string known;
    for (const RigDrive& x : cfg.drives) {
      if (!known.empty()) known.append(", ");
      known.append(x.name);
    }
    node.problem("the name of a drive in canopen: (" + known + ")", name);
    return;
  }
  if (auto p = m.optional("plant"))
    d->plant = p->choice({"dc_motor", "hydraulic"}) == 1 ? RigDrive::Plant::kHydraulic
                                                         : RigDrive::Plant::kDcMotor;
  if (auto motor = m.optional("motor")) {
    MapReader mm(*motor);
    if (mm.valid()) {
      read_number(mm, "resistance", &d->motor.resistance, true);
      read_number(mm, "inductance", &d->motor.inductance, false);
      read_number(mm, "torque_constant", &d->motor.torque_constant, true);
      read_number(mm, "back_emf_constant", &d->motor.back_emf_constant, false);
      read_number(mm, "inertia", &d->motor.rotor_inertia, true);
      read_number(mm, "friction", &d->motor.viscous_friction, false);
      read_number(mm, "current_limit", &d->motor.current_limit, true);
      read_number(mm, "voltage_limit", &d->motor.voltage_limit, true);
    }
  }
  if (auto loop = m.optional("current_loop")) {
    MapReader lm(*loop);
    if (lm.valid()) {
      read_number(lm, "kp", &d->current_loop.kp, false);
      read_number(lm, "ki", &d->current_loop.ki, false);
    }
  }
  if (auto v = m.optional("load_torque")) d->load_torque = v->number();
  read_number(m, "max_torque", &d->max_torque, true);
  if (auto loops = m.optional("loops")) {
    MapReader lm(*loops);
    if (lm.valid()) {
      read_number(lm, "position_p", &d->position_p, false);
      read_number(lm, "velocity_p", &d->velocity_p, false);
      read_number(lm, "velocity_i", &d->velocity_i, false);
    }
  }
  read_number(m, "encoder_noise", &d->encoder_noise, false);
  if (auto e = m.optional("eds")) read_eds(*e, base_dir, d);
  // The same map as drives: plants: axes take (valve dynamics, chambers, leakage, friction).
  if (auto h = m.optional("hydraulic")) d->hydraulic = read_hydraulic(*h);
}

RigConfig read_rig(const YAML::Node& root, Diagnostics& diag, const std::string& base_dir) {
  RigConfig cfg;
  if (!root.IsMap() || !root["canopen"]) {
    diag.add(1, 1, "canopen", "a 'canopen:' section naming the drives", "nothing");
    return cfg;
  }
  cfg.canopen = read_canopen(YamlNode(root["canopen"], "canopen", &diag));
  for (std::size_t b = 0; b < cfg.canopen.buses.size(); ++b)
    for (std::size_t k = 0; k < cfg.canopen.buses[b].nodes.size(); ++k) {
      RigDrive d;
      d.name = cfg.canopen.buses[b].nodes[k].name;
      d.bus = b;
      d.node = k;
      // Default plant: a motor whose continuous torque is the drive's rated torque.
      if (b < cfg.canopen.drives.size() && k < cfg.canopen.drives[b].size()) {
        const double rated = cfg.canopen.drives[b][k].scaling.rated_torque_nm;
        d.max_torque = 3.0 * rated;
        d.motor.current_limit = d.max_torque / d.motor.torque_constant;
      }
      cfg.drives.push_back(d);
    }
  if (root["rig"]) {
    const YamlNode section(root["rig"], "rig", &diag);
    MapReader m(section);
    if (m.valid()) {
      if (auto s = m.optional("step")) cfg.step_s = s->number_in(1e-6, 0.01);
      if (auto e = m.optional("incremental_encoders"))
        cfg.incremental_unreferenced = e->choice({"homed", "unreferenced"}) == 1;
      if (auto drives = m.optional("drives"))
        for (const YamlNode& d : drives->elements()) read_drive(d, cfg, base_dir);
    }
  }
  return cfg;
}

}  // namespace

RigConfig load_rig(const std::string& file) {
  Diagnostics diag(file);
  const std::optional<YAML::Node> root = parse_yaml_file(file, diag);
  diag.throw_if_any();
  const std::size_t slash = file.rfind('/');
  RigConfig c = read_rig(*root, diag, slash == std::string::npos ? "." : file.substr(0, slash));
  diag.throw_if_any();
  return c;
}

RigConfig load_rig_string(const std::string& text, const std::string& name) {
  Diagnostics diag(name);
  const std::optional<YAML::Node> root = parse_yaml_string(text, diag);
  diag.throw_if_any();
  RigConfig c = read_rig(*root, diag, "");
  diag.throw_if_any();
  return c;
}

}  // namespace jointd::config
