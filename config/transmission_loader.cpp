#include "config/transmission_loader.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "config/robot_file.hpp"
#include "kinematics/transmission/coupling.hpp"
#include "kinematics/transmission/reducer.hpp"
#include "kinematics/transmission/transmission_limits.hpp"

namespace jointd::config {

namespace {

namespace tr = jointd::transmission;

constexpr std::int64_t kMaxTeeth = 100000;

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}
std::string deg(double rad) {
  return num(rad * 180.0 / std::numbers::pi) + " deg";
}

int read_direction(const YamlNode& n) {
  const std::int64_t d = n.integer(-1, 1);
  if (d == 0) {
    n.problem("a direction of 1 or -1", n.describe());
    return 1;
  }
  return static_cast<int>(d);
}

int read_teeth(MapReader& r, std::string_view key) {
  return static_cast<int>(r.required(key).integer(1, kMaxTeeth));
}

tr::Encoder read_encoder(const YamlNode& node) {
  tr::Encoder e;
  MapReader r(node);
  if (!r.valid()) return e;
  const std::size_t kind = r.required("type").choice({"absolute", "incremental"});
  e.kind = kind == 0 ? tr::EncoderKind::kAbsolute : tr::EncoderKind::kIncremental;
  e.counts_per_rev = r.required("counts_per_rev").integer(1, std::int64_t{1} << 40);
  if (auto d = r.optional("direction")) e.direction = read_direction(*d);
  if (e.kind == tr::EncoderKind::kAbsolute) {
    if (auto o = r.optional("zero_offset")) e.offset = o->angle();
  } else {
    e.offset = r.required("home_position").angle();
  }
  return e;
}

tr::MotorLimits read_motor_limits(const YamlNode& node) {
  tr::MotorLimits l;
  MapReader r(node);
  if (auto v = r.optional("velocity")) l.velocity = v->positive();
  if (auto a = r.optional("acceleration")) l.acceleration = a->positive();
  if (auto t = r.optional("torque")) l.torque = t->positive();
  return l;
}

double read_reduction(const YamlNode& n) {
  const double r = n.number();
  if (r == 0.0 && n.is_scalar()) n.problem("a nonzero reduction ratio", n.describe());
  return r == 0.0 ? 1.0 : r;
}

// One stage as a speed ratio ω_out/ω_in; appends a few words to `what`.
double read_stage(const YamlNode& stage, std::string& what) {
  MapReader r(stage);
  if (!r.valid()) return 1.0;
  static constexpr std::string_view kKinds[] = {"ratio",     "harmonic_drive", "rv",
                                                "gear_pair", "chain",          "belt"};
  int found = 0;
  double k = 1.0;
  for (std::string_view kind : kKinds) {
    if (!r.has(kind)) continue;
    ++found;
    YamlNode n = *r.optional(kind);
    if (kind == "ratio") {
      const double red = read_reduction(n);
      k = tr::speed_ratio_from_reduction(red);
      what += "ratio " + num(red);
      continue;
    }
    MapReader s(n);
    if (!s.valid()) continue;
    if (kind == "harmonic_drive") {
      const int zg = read_teeth(s, "flexspline_teeth");
      YamlNode zb_node = s.required("circular_spline_teeth");
      const int zb = static_cast<int>(zb_node.integer(1, kMaxTeeth));
      if (zb <= zg) {
        zb_node.problem("more circular-spline than flexspline teeth (ΔZ = Z_b − Z_g > 0)",
                        zb_node.describe());
        continue;
      }
      k = tr::harmonic_drive_speed_ratio(zg, zb);
      what += "harmonic drive " + num(-1.0 / k);
    } else if (kind == "rv") {
      const int z1 = read_teeth(s, "z1"), z2 = read_teeth(s, "z2");
      const int z3 = read_teeth(s, "z3");
      YamlNode z4_node = s.required("z4");
      const int z4 = static_cast<int>(z4_node.integer(1, kMaxTeeth));
      if (z4 == z3) {
        z4_node.problem("a pin count Z4 different from the RV gear's Z3", z4_node.describe());
        continue;
      }
      const double i = tr::rv_reduction(z1, z2, z3, z4);
      if (i == 0.0) {
        n.problem("tooth counts with a nonzero RV ratio", "ratio 0");
        continue;
      }
      k = 1.0 / i;
      what += "RV " + num(i);
    } else if (kind == "gear_pair") {
      const int z1 = read_teeth(s, "driving_teeth"), z2 = read_teeth(s, "driven_teeth");
      bool internal = false;
      if (auto in = s.optional("internal")) internal = in->boolean();
      k = tr::gear_pair_speed_ratio(z1, z2, internal);
      what += "gears " + std::to_string(z1) + ":" + std::to_string(z2);
    } else {
      const int z1 = read_teeth(s, "driving_teeth"), z2 = read_teeth(s, "driven_teeth");
      k = tr::chain_speed_ratio(z1, z2);
      what += std::string(kind) + " " + std::to_string(z1) + ":" + std::to_string(z2);
    }
  }
  if (found != 1) {
    stage.problem("exactly one of ratio, harmonic_drive, rv, gear_pair, chain, belt",
                  std::to_string(found) + " of them");
  }
  return k;
}

tr::ActuatorElement read_reducer(MapReader& r, std::string& what) {
  tr::ActuatorElement e;
  e.kind = tr::ElementKind::kLinear;
  double k = 1.0;
  what = "reducer (";
  const bool has_ratio = r.has("ratio"), has_stages = r.has("stages");
  if (has_ratio == has_stages) {
    r.required(has_ratio ? "ratio" : "stages")
        .problem("either 'ratio' or 'stages' in a reducer", has_ratio ? "both" : "neither");
    (void)r.optional("ratio");
    (void)r.optional("stages");
  } else if (has_ratio) {
    const double red = read_reduction(*r.optional("ratio"));
    k = tr::speed_ratio_from_reduction(red);
    what += "ratio " + num(red);
  } else {
    const YamlNode stages = *r.optional("stages");
    const std::vector<YamlNode> list = stages.elements();
    if (stages.is_sequence() && list.empty()) stages.problem("at least one stage", "none");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i > 0) what += ", ";
      k *= read_stage(list[i], what);
    }
  }
  if (auto d = r.optional("direction")) k *= read_direction(*d);
  if (auto o = r.optional("offset")) e.linear.offset = o->angle();
  e.linear.speed_ratio = k;
  what += ")";
  return e;
}

tr::ActuatorElement read_linkage(MapReader& r, std::string& what) {
  tr::ActuatorElement e;
  e.kind = tr::ElementKind::kLinkage;
  tr::TriangleLinkage& l = e.linkage;
  const std::size_t actuator = r.required("actuator").choice({"ball_screw", "hydraulic_cylinder"});
  if (actuator == 0) {
    const double lead = r.required("lead").positive();
    double revs = 1.0;
    if (auto m = r.optional("motor_revs_per_screw_rev")) revs = m->positive();
    l.length_per_unit = lead > 0 && revs > 0 ? lead / (2.0 * std::numbers::pi * revs) : 1.0;
    what = "ball-screw linkage";
  } else {
    l.length_per_unit = 1.0;
    what = "hydraulic-cylinder linkage";
  }
  const std::size_t geometry = r.required("geometry").choice({"fig_2_19", "fig_2_20"});
  if (geometry == 0) {
    l.side_c = r.required("BC").positive();
    l.side_d = r.required("BD").positive();
    const double ab = r.required("AB").positive();
    const double ac = r.required("AC").non_negative();
    const double omega = r.required("Omega").angle();
    l.angle_offset = std::atan2(ac, ab) + omega - std::numbers::pi;
    what += " (fig. 2-19)";
  } else {
    l.side_c = r.required("GF").positive();
    l.side_d = r.required("HF").positive();
    const double ge = r.required("GE").non_negative();
    const double fe = r.required("FE").positive();
    double offset = 0.0;
    if (auto o = r.optional("offset")) offset = o->angle();
    l.angle_offset = std::atan2(ge, fe) + offset;
    what += " (fig. 2-20)";
  }
  l.length_offset = r.required("s0").positive();
  const YamlNode stroke = r.required("stroke");
  const std::vector<double> s = stroke.numbers(2);
  if (s.size() == 2 && stroke.is_sequence()) {
    l.stroke_min = s[0];
    l.stroke_max = s[1];
    const double lo = std::fabs(l.side_c - l.side_d), hi = l.side_c + l.side_d;
    if (!(s[0] > 0.0 && s[0] < s[1])) {
      stroke.problem("a stroke [min, max] with 0 < min < max (m)",
                     "[" + num(s[0]) + ", " + num(s[1]) + "]");
    } else if (!(s[0] > lo && s[1] < hi)) {
      stroke.problem("a stroke strictly between the dead centres |" +
                         std::string(geometry ? "GF−HF" : "BC−BD") + "| = " + num(lo) + " m and " +
                         (geometry ? "GF+HF" : "BC+BD") + " = " + num(hi) + " m",
                     "[" + num(s[0]) + ", " + num(s[1]) + "]");
    }
  }
  return e;
}

// A joint reference: a 1-based joint number or a joint name; -1 after a problem.
int read_joint_ref(const YamlNode& n, const kin::Model& model) {
  if (!n.is_scalar()) {
    n.problem("a joint number or name", n.describe());
    return -1;
  }
  const std::string s = n.raw().Scalar();
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    if (model.joints[i].name == s) return static_cast<int>(i);
  }
  const std::int64_t k = n.integer(1, model.nq);
  return static_cast<int>(k) - 1;
}

std::string matrix_text(const MatrixJ& m) {
  std::string s = "[";
  for (int i = 0; i < m.rows(); ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < m.cols(); ++j) s += (j ? ", " : "") + num(m(i, j));
    s += "]";
  }
  return s + "]";
}

// Reads the coupling blocks into c (n×n, identity outside the blocks).
void read_coupling(const YamlNode& node, const kin::Model& model, MatrixJ& c) {
  const int n = model.nq;
  std::vector<int> owner(static_cast<std::size_t>(n), -1);
  const std::vector<YamlNode> blocks = node.elements();
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    MapReader r(blocks[b]);
    if (!r.valid()) continue;
    const std::size_t type = r.required("type").choice(
        {"parallelogram_chain", "bevel_differential", "offset_wrist", "concurrent_wrist",
         "double_offset_wrist", "scara_wrist", "matrix"});
    static constexpr int kSizes[] = {4, 2, 3, 3, 3, 3, 0};
    static constexpr int kTeeth[] = {0, 0, 6, 10, 4, 0, 0};
    const YamlNode joints_node = r.required("joints");
    std::vector<int> joints;
    for (const YamlNode& j : joints_node.elements()) joints.push_back(read_joint_ref(j, model));
    if (joints_node.is_missing()) continue;
    const int m = kSizes[type] ? kSizes[type] : static_cast<int>(joints.size());
    if (static_cast<int>(joints.size()) != m || m == 0 || m > n) {
      joints_node.problem(kSizes[type] ? std::to_string(m) + " joints for this coupling"
                                       : "1.." + std::to_string(n) + " joints",
                          std::to_string(joints.size()) + " entries");
      continue;
    }
    bool joints_ok = true;
    for (int j : joints) {
      if (j < 0) {
        joints_ok = false;
      } else if (std::count(joints.begin(), joints.end(), j) > 1) {
        joints_node.problem("each joint once in a coupling block",
                            "joint " + std::to_string(j + 1) + " twice");
        joints_ok = false;
        break;
      } else if (owner[static_cast<std::size_t>(j)] >= 0) {
        joints_node.problem("each joint in at most one coupling block",
                            "joint " + std::to_string(j + 1) + " also in coupling[" +
                                std::to_string(owner[static_cast<std::size_t>(j)]) + "]");
        joints_ok = false;
      }
    }
    MatrixJ block;
    switch (type) {
      case 0:
        block = tr::parallelogram_chain_block(r.required("differential_ratio").number());
        break;
      case 1: {
        const int za = read_teeth(r, "za"), zb = read_teeth(r, "zb");
        block = tr::bevel_differential_block(za, zb);
        break;
      }
      case 2:
      case 3:
      case 4: {
        const YamlNode zn = r.required("z");
        std::vector<int> z;
        for (const YamlNode& t : zn.elements())
          z.push_back(static_cast<int>(t.integer(1, kMaxTeeth)));
        if (static_cast<int>(z.size()) != kTeeth[type]) {
          if (!zn.is_missing())
            zn.problem(
                std::to_string(kTeeth[type]) + " tooth counts Z1..Z" + std::to_string(kTeeth[type]),
                std::to_string(z.size()) + " entries");
          continue;
        }
        block = type == 2   ? tr::offset_wrist_block(z)
                : type == 3 ? tr::concurrent_wrist_block(z)
                            : tr::double_offset_wrist_block(z);
        break;
      }
      case 5:
        block = tr::scara_wrist_block();
        break;
      default: {
        const YamlNode rows = r.required("rows");
        const std::vector<YamlNode> rl = rows.elements();
        if (static_cast<int>(rl.size()) != m) {
          if (!rows.is_missing())
            rows.problem(std::to_string(m) + " rows of " + std::to_string(m) + " numbers",
                         std::to_string(rl.size()) + " rows");
          continue;
        }
        block.resize(m, m);
        for (int i = 0; i < m; ++i) {
          const std::vector<double> row =
              rl[static_cast<std::size_t>(i)].numbers(static_cast<std::size_t>(m));
          for (int j = 0; j < m; ++j) block(i, j) = row[static_cast<std::size_t>(j)];
        }
      }
    }
    const Eigen::FullPivLU<MatrixJ> lu(block);
    if (!lu.isInvertible()) {
      blocks[b].problem(
          "an invertible coupling matrix (a singular coupling cannot be driven)",
          "determinant " + num(block.determinant() + 0.0) + " of " + matrix_text(block));
      continue;
    }
    if (!joints_ok) continue;
    for (int i = 0; i < m; ++i) {
      owner[static_cast<std::size_t>(joints[static_cast<std::size_t>(i)])] = static_cast<int>(b);
      for (int j = 0; j < m; ++j) {
        c(joints[static_cast<std::size_t>(i)], joints[static_cast<std::size_t>(j)]) = block(i, j);
      }
    }
  }
}

// Checks every linkage over its drive-angle range: clear of dead centres and inside its stroke.
void check_linkage_ranges(const tr::Transmission& t, const kin::Model& model,
                          const std::vector<YamlNode>& element_nodes) {
  const std::vector<tr::Interval> ranges = tr::drive_angle_ranges(t, model);
  for (int j = 0; j < t.n; ++j) {
    const tr::ActuatorElement& e = t.elements[static_cast<std::size_t>(j)];
    if (e.kind != tr::ElementKind::kLinkage) continue;
    const tr::TriangleLinkage& l = e.linkage;
    const YamlNode& node = element_nodes[static_cast<std::size_t>(j)];
    const double g_lo = ranges[static_cast<std::size_t>(j)].min - l.angle_offset;
    const double g_hi = ranges[static_cast<std::size_t>(j)].max - l.angle_offset;
    if (g_lo < kLinkageDeadCentreMargin || g_hi > std::numbers::pi - kLinkageDeadCentreMargin) {
      node.problem("the joint range clear of the linkage's dead centres (included angle within [" +
                       deg(kLinkageDeadCentreMargin) + ", " +
                       deg(std::numbers::pi - kLinkageDeadCentreMargin) + "])",
                   "included angle from " + deg(g_lo) + " to " + deg(g_hi) +
                       " over the joint range (drive angle " +
                       deg(ranges[static_cast<std::size_t>(j)].min) + " to " +
                       deg(ranges[static_cast<std::size_t>(j)].max) + ")");
      continue;
    }
    const double s_lo = tr::linkage_length(l, g_lo), s_hi = tr::linkage_length(l, g_hi);
    if (s_lo < l.stroke_min || s_hi > l.stroke_max) {
      node.problem(
          "the joint range inside the actuator stroke [" + num(l.stroke_min) + ", " +
              num(l.stroke_max) + "] m",
          "actuator length from " + num(s_lo) + " to " + num(s_hi) + " m over the joint range");
    }
  }
}

}  // namespace

std::optional<tr::Transmission> read_transmission(const YamlNode& section,
                                                  const kin::Model& model) {
  Diagnostics* diag = section.diagnostics();
  const std::size_t problems_before = diag ? diag->size() : 0;
  const auto failed = [&] { return diag != nullptr && diag->size() != problems_before; };

  const int n = model.nq;
  if (n < 1 || n > kMaxJoints || static_cast<int>(model.joints.size()) != n) {
    section.problem("a robot model with 1.." + std::to_string(kMaxJoints) + " joints",
                    std::to_string(n) + " joints");
    return std::nullopt;
  }
  tr::Transmission t = tr::identity_transmission(n);
  std::vector<YamlNode> element_nodes;
  {
    MapReader top(section);
    if (!top.valid()) return std::nullopt;
    const YamlNode motors_node = top.required("motors");
    const std::vector<YamlNode> motors = motors_node.elements();
    if (motors_node.is_sequence() && static_cast<int>(motors.size()) != n) {
      motors_node.problem("one motor per joint (" + std::to_string(n) + " entries)",
                          std::to_string(motors.size()) + " entries");
    }
    for (std::size_t j = 0; j < motors.size() && static_cast<int>(j) < n; ++j) {
      tr::MotorInfo& info = t.motors[j];
      MapReader m(motors[j]);
      element_nodes.push_back(YamlNode::missing(motors[j].path() + ".element", diag));
      if (!m.valid()) continue;
      info.name = model.joints[j].name;
      if (auto nm = m.optional("name")) info.name = nm->string();
      info.encoder = read_encoder(m.required("encoder"));
      if (auto lim = m.optional("limits")) info.limits = read_motor_limits(*lim);
      if (auto k = m.optional("stiffness")) t.stiffness[j] = k->positive();
      const YamlNode en = m.required("element");
      element_nodes.back() = en;
      MapReader er(en);
      if (!er.valid()) continue;
      const std::size_t type = er.required("type").choice({"reducer", "linkage"});
      t.elements[j] = type == 0 ? read_reducer(er, info.element) : read_linkage(er, info.element);
    }
    MatrixJ c = MatrixJ::Identity(n, n);
    if (auto cn = top.optional("coupling")) read_coupling(*cn, model, c);
    if (auto q0 = top.optional("q0")) {
      const std::vector<double> v = q0->angles(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) t.q0[i] = v[static_cast<std::size_t>(i)];
    }
    if (!tr::set_coupling(t, c)) {
      section.problem("an invertible overall coupling matrix", matrix_text(c));
    }
    top.finish();
  }
  if (failed()) return std::nullopt;
  check_linkage_ranges(t, model, element_nodes);
  if (failed()) return std::nullopt;
  return t;
}

std::optional<tr::Transmission> load_transmission(const std::string& file,
                                                  const kin::Model& model) {
  const RobotFile f = RobotFile::open(file);
  f.throw_if_any();
  const std::optional<YamlNode> section = f.section("transmission");
  if (!section) return std::nullopt;
  std::optional<tr::Transmission> t = read_transmission(*section, model);
  f.throw_if_any();
  return t;
}

}  // namespace jointd::config
