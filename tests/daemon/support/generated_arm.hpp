// A family of small arms written the way a user writes one from docs/robot-description.md and
// the canopen: section's reference (config/canopen_loader.hpp): 1–6 joints, random modified-DH
// geometry, limits, link masses, reducers of either sign (or no transmission:), drive scalings,
// csp or csv drives on one loopback:// bus (the in-process rig), no drives: plants: — the rig
// derives the plant. Efforts cover gravity and the acceleration limit with margin (a file whose
// joints cannot hold the arm would not be a usable file); rated torques a third to a fifth of the
// motor's peak, as drive makers size them.
#pragma once

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace jointd::daemon {

struct GeneratedArm {
  std::string yaml;
  int joints = 0;
  std::vector<double> target;  // a reachable target (joint units), away from the limits
};

inline GeneratedArm generate_arm(unsigned seed) {
  std::mt19937 rng(seed);
  const auto uni = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const auto chance = [&](double p) { return uni(0, 1) < p; };
  GeneratedArm g;
  const int n = std::uniform_int_distribution<int>(1, 6)(rng);
  g.joints = n;
  struct J {
    bool prismatic;
    double alpha_deg, a, d, lo, hi, vel, acc, mass, bx, by, bz, cx, cy, cz, ratio;
  };
  std::vector<J> js(static_cast<std::size_t>(n));
  for (J& j : js) {
    j.prismatic = chance(0.15);
    const double alphas[] = {0, 90, -90};
    j.alpha_deg = alphas[std::uniform_int_distribution<int>(0, 2)(rng)];
    j.a = chance(0.5) ? uni(0.05, 0.5) : 0.0;
    j.d = chance(0.5) ? uni(0.05, 0.4) : 0.0;
    if (j.prismatic) {
      j.lo = -uni(0.05, 0.3);
      j.hi = uni(0.05, 0.3);
      j.vel = uni(0.1, 0.5);
      j.acc = uni(0.5, 3);
    } else {
      j.lo = -uni(30, 170) * M_PI / 180;
      j.hi = uni(30, 170) * M_PI / 180;
      j.vel = uni(0.5, 3);
      j.acc = uni(2, 10);
    }
    j.mass = uni(0.3, 8);
    j.bx = uni(0.05, 0.4), j.by = uni(0.05, 0.4), j.bz = uni(0.05, 0.4);
    j.cx = uni(-0.15, 0.15), j.cy = uni(-0.15, 0.15), j.cz = uni(-0.15, 0.15);
    j.ratio = chance(0.5) ? 0.0 : (chance(0.5) ? 1 : -1) * uni(5, 150);
  }
  const bool reducers = chance(0.7);
  // Effort: 3 × (gravity of everything beyond the joint at its farthest reach + the distal mass
  // accelerated at the limit at that reach) + a little, so the motors always have headroom.
  std::vector<double> effort(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    double m = 0, reach = 0;
    for (int i = k; i < n; ++i) {
      const J& j = js[static_cast<std::size_t>(i)];
      m += j.mass;
      reach += j.a + j.d + std::abs(j.cx) + std::abs(j.cy) + std::abs(j.cz) + 0.5 * j.bx +
               0.5 * j.by + 0.5 * j.bz + (j.prismatic ? j.hi : 0.0);
    }
    const J& j = js[static_cast<std::size_t>(k)];
    effort[static_cast<std::size_t>(k)] =
        j.prismatic ? 3 * m * (9.81 + j.acc) + 5 : 3 * m * reach * (9.81 + reach * j.acc) + 2;
  }

  char b[512];
  std::string y = "name: gen" + std::to_string(seed) + "\njoints:\n";
  for (int k = 0; k < n; ++k) {
    const J& j = js[static_cast<std::size_t>(k)];
    const double s = j.prismatic ? 1.0 : 180 / M_PI;
    const char* u = j.prismatic ? "" : " deg";
    std::snprintf(b, sizeof b,
                  "  - name: j%d\n    type: %s\n    alpha: %g deg\n    a: %.4f\n    d: %.4f\n"
                  "    limits: {min: %.3f%s, max: %.3f%s, velocity: %.3f, acceleration: %.3f, "
                  "jerk: %.1f, effort: %.2f}\n"
                  "    link: {mass: %.3f, com: [%.3f, %.3f, %.3f], box: {x: %.3f, y: %.3f, z: %.3f}}\n",
                  k + 1, j.prismatic ? "prismatic" : "revolute", j.alpha_deg, j.a, j.d, j.lo * s, u,
                  j.hi * s, u, j.vel, j.acc, 10 * j.acc, effort[static_cast<std::size_t>(k)],
                  j.mass, j.cx, j.cy, j.cz, j.bx, j.by, j.bz);
    y += b;
    g.target.push_back(uni(0.2, 0.8) * (chance(0.5) ? j.lo : j.hi));
  }
  std::vector<double> ratio(static_cast<std::size_t>(n), 1.0);
  if (reducers) {
    y += "transmission:\n  motors:\n";
    for (int k = 0; k < n; ++k) {
      const J& j = js[static_cast<std::size_t>(k)];
      double r = j.ratio != 0 ? j.ratio : (chance(0.5) ? 1 : -1) * uni(5, 150);
      if (j.prismatic) r = (r > 0 ? 1 : -1) * uni(200, 2000);  // rad per m: a screw's
      ratio[static_cast<std::size_t>(k)] = r;
      std::snprintf(b, sizeof b,
                    "    - encoder: {type: absolute, counts_per_rev: 4096}\n"
                    "      element: {type: reducer, ratio: %.4f}\n",
                    r);
      y += b;
    }
  }
  y += "canopen:\n  cycle_rate: 250\n  buses:\n    - name: can0\n      uri: loopback://gen\n"
       "      drives:\n";
  const double cprs[] = {4096, 131072, 1048576};
  for (int k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const bool csv = chance(0.25);
    const double peak = effort[kk] / std::abs(ratio[kk]);
    // A direct-drive axis needs a fine encoder (a linear scale): the coarse ones would step by
    // more than the encoder-jump check allows (--check-config refuses that, tested below).
    const int cpr = std::abs(ratio[kk]) == 1.0 ? 2 : std::uniform_int_distribution<int>(0, 2)(rng);
    std::snprintf(b, sizeof b,
                  "        - name: j%d\n          node: %d\n          mode: %s\n"
                  "          scaling: {counts_per_rev: %g, rated_torque: %.4g}\n"
                  "          rpdo:\n"
                  "            - {number: 1, transmission_type: 1, map: [controlword, %s]}\n"
                  "          tpdo:\n"
                  "            - {number: 1, transmission_type: 1, map: [statusword, "
                  "position_actual%s]}\n",
                  k + 1, k + 1, csv ? "csv" : "csp",
                  cprs[cpr], peak / uni(3, 5),
                  csv ? "target_velocity" : "target_position",
                  csv ? "" : ", torque_actual");
    y += b;
  }
  g.yaml = y;
  return g;
}

}  // namespace jointd::daemon
