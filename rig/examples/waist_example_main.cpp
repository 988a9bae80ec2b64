// waist_example [OUT_DIR] [ROBOT_YAML]: the book's waist example (ch. 4 §5.7) reproduced. Writes
// one panels CSV per figure into OUT_DIR (default: the current directory), which `jointctl plot` draws
// (matplotlib, tools/plot_record.py), and prints the figures as a Markdown table.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "config/robot_loader.hpp"
#include "rig/waist/waist_example.hpp"

using namespace jointd;
using namespace jointd::rig;

namespace {

std::vector<double> scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v);
  for (double& x : out) x *= k;
  return out;
}

// One column of a panels CSV: "PANEL|UNIT|LABEL" (tools/plot_record.py) and its samples.
struct Column {
  std::string name;
  std::vector<double> y;
};

// "# TITLE", then time and the columns, one row per sample. False on a write error, columns of
// another length than t, or a name the CSV would split (the names are written unquoted).
bool write_panels_csv(const std::string& path, const std::string& title,
                      const std::vector<double>& t, const std::vector<Column>& columns) {
  for (const Column& c : columns)
    if (c.y.size() != t.size() || c.name.find_first_of(",\"\n") != std::string::npos) return false;
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "# %s\ntime", title.c_str());
  for (const Column& c : columns) std::fprintf(f, ",%s", c.name.c_str());
  std::fputc('\n', f);
  for (std::size_t k = 0; k < t.size(); ++k) {
    std::fprintf(f, "%.9g", t[k]);
    for (const Column& c : columns) std::fprintf(f, ",%.9g", c.y[k]);
    std::fputc('\n', f);
  }
  return std::fclose(f) == 0;
}

bool write_run(const std::string& file, const std::string& title, const WaistRun& r) {
  // θ_m − i·θ_R: the flexspline's wind-up on the motor side, rad — the vibration made visible.
  std::vector<double> twist(r.t.size());
  for (std::size_t k = 0; k < twist.size(); ++k) twist[k] = r.theta_m[k] - 100.0 * r.theta_r[k];
  return write_panels_csv(
      file, title, r.t,
      {{"motor angle|rad|θ_m", r.theta_m},
       {"arm angle|rad|θ_R nominal", r.theta_r_nominal},
       {"arm angle|rad|θ_R", r.theta_r},
       {"flexspline wind-up (motor side)|rad|θ_m − i·θ_R", twist},
       {"tool deflection δ|mm|δ", scaled(r.delta, 1e3)}});
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : ".";
  const std::string robot = argc > 2 ? argv[2] : config::resolve_robot_path("arcwelder5");
  try {
    std::filesystem::create_directories(out);
    const kin::Model arm = config::load_robot_model(robot);
    WaistCase base;
    WaistCase smooth = base;
    smooth.profile.jerk_time = 0.5 * base.profile.t1;
    WaistCase kp2 = base;
    kp2.params.motor_stiffness *= 2.0;
    WaistCase kh2 = base;
    kh2.params.flexspline.stiffness *= 2.0;
    const WaistRun r_base = run_waist_example(arm, base);
    const WaistRun r_smooth = run_waist_example(arm, smooth);
    const WaistRun r_kp2 = run_waist_example(arm, kp2);
    const WaistRun r_kh2 = run_waist_example(arm, kh2);
    if (r_base.t.empty() || r_smooth.t.empty() || r_kp2.t.empty() || r_kh2.t.empty()) {
      std::fprintf(stderr, "waist_example: the path left the arm's reach (inverse kinematics)\n");
      return 1;
    }
    if (r_smooth.t != r_base.t || r_kp2.t != r_base.t || r_kh2.t != r_base.t) {
      std::fprintf(stderr, "waist_example: the cases were sampled at different times\n");
      return 1;
    }
    bool ok = write_run(out + "/waist_trapezoid.csv",
                        "Waist, the book's trapezoid speed profile (ch. 4 §5.7)", r_base);
    ok = write_run(out + "/waist_jerk_limited.csv",
                   "Waist, jerk-limited speed profile (same phases and duration)", r_smooth) &&
         ok;
    // δ (mm) and its vibration part (δ minus its one-period moving average, mm).
    const std::string d = "tool deflection δ|mm|", v = "vibration part of δ|mm|";
    ok = write_panels_csv(out + "/waist_delta_trapezoid_vs_jerk_limited.csv",
                          "Waist: tool deflection, trapezoid vs jerk-limited profile", r_base.t,
                          {{d + "trapezoid", scaled(r_base.delta, 1e3)},
                           {d + "jerk-limited", scaled(r_smooth.delta, 1e3)},
                           {v + "trapezoid", scaled(r_base.vibration_part, 1e3)},
                           {v + "jerk-limited", scaled(r_smooth.vibration_part, 1e3)}}) &&
         ok;
    ok = write_panels_csv(out + "/waist_sensitivity.csv",
                          "Waist: tool deflection with twice the stiffness K_H or K_P", r_base.t,
                          {{d + "book's parameters", scaled(r_base.delta, 1e3)},
                           {d + "2 × K_H", scaled(r_kh2.delta, 1e3)},
                           {d + "2 × K_P", scaled(r_kp2.delta, 1e3)},
                           {v + "book's parameters", scaled(r_base.vibration_part, 1e3)},
                           {v + "2 × K_H", scaled(r_kh2.vibration_part, 1e3)},
                           {v + "2 × K_P", scaled(r_kp2.vibration_part, 1e3)}}) &&
         ok;
    if (!ok) {
      std::fprintf(stderr, "waist_example: could not write the CSVs into %s\n", out.c_str());
      return 1;
    }
    std::printf(
        "| case | f1 Hz | f2 Hz | vibration mm | at 0 | at t1 | at t2 | at t3 | max δ mm |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    auto row = [](const char* name, const WaistRun& r) {
      std::printf("| %s | %.2f | %.2f | %.4f | %.4f | %.4f | %.4f | %.4f | %.3f |\n", name, r.f1,
                  r.f2, r.vibration * 1e3, r.vibration_at[0] * 1e3, r.vibration_at[1] * 1e3,
                  r.vibration_at[2] * 1e3, r.vibration_at[3] * 1e3, r.max_delta * 1e3);
    };
    row("trapezoid (book)", r_base);
    row("jerk-limited", r_smooth);
    row("trapezoid, 2 x K_P", r_kp2);
    row("trapezoid, 2 x K_H", r_kh2);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "waist_example: %s\n", e.what());
    return 2;
  }
}
