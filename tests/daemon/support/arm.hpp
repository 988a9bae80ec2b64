// The controller against the rig a shipped robot file describes, in one process, lock-step in
// virtual time (the in-process loopback bus: the rig sees only frames): boot, enable, send a
// command and wait for its ack, cycle until something holds. Shared by the controller's tests
// (controller_test.cpp, controller_fault_matrix_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "daemon/controller.hpp"
#include "daemon/in_process_rig.hpp"

namespace jointd::daemon {

// The whole text of a file (a robot file to derive a variant from).
inline std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string robot_file(const std::string& name) {
  return std::string(JOINTD_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

struct Arm {
  // `name`: a shipped robot ("puma560", "yg1") or a path ending in .yaml.
  explicit Arm(const std::string& name, const std::vector<rig::FaultSpec>& faults = {})
      : rig(file_of(name), faults),
        controller(load_controller_config(file_of(name)), rig.controller_buses()) {}

  static std::string file_of(const std::string& name) {
    return name.size() > 5 && name.ends_with(".yaml") ? name : robot_file(name);
  }

  bool boot() {
    controller.start_boot(rig.now_ns());
    for (int k = 0; k < 5000; ++k) {
      if (controller.boot_step(rig.now_ns())) return controller.boot_ok();
      rig.step(0.001);
    }
    return false;
  }
  void cycle() {
    controller.cycle(rig.now_ns());
    rig.step(controller.period());
    drain();
  }
  // Cycles until pred holds (true) or n cycles passed (false).
  bool run_until(const std::function<bool()>& pred, int n) {
    for (int k = 0; k < n; ++k) {
      if (pred()) return true;
      cycle();
    }
    return pred();
  }
  void drain() {
    protocol::Event e;
    while (controller.pop_event(e)) events.push_back(e);
    protocol::CommandAck a;
    while (controller.pop_ack(a)) acks.push_back(a);
  }
  // Submits and cycles until its ack (a reset_fault is answered once it took or failed).
  protocol::CommandAck send(protocol::Command c, int max_cycles = 300) {
    c.id = ++next_id;
    if (auto refused = controller.submit(c)) return *refused;
    for (int k = 0; k < max_cycles; ++k) {
      cycle();
      for (const protocol::CommandAck& a : acks)
        if (a.id == c.id) return a;
    }
    ADD_FAILURE() << "no ack for command " << c.id;
    return {};
  }
  protocol::Command kind(protocol::CommandKind k) const {
    protocol::Command c;
    c.kind = k;
    c.dofs = controller.config().robot.nq;
    return c;
  }
  protocol::Command move_to(const VectorJ& q, double scale = 1.0) const {
    protocol::Command c = kind(protocol::CommandKind::kMoveJoints);
    for (int j = 0; j < q.size(); ++j) c.positions[static_cast<std::size_t>(j)] = q[j];
    c.speed_scale = scale;
    return c;
  }
  bool enable() {
    if (!send(kind(protocol::CommandKind::kEnable)).accepted()) return false;
    return run_until([&] { return controller.state() == protocol::ControllerState::kActive; }, 500);
  }
  VectorJ measured() const {
    const protocol::Status& s = controller.status();
    VectorJ q(s.dofs);
    for (int j = 0; j < s.dofs; ++j) q[j] = s.joints[static_cast<std::size_t>(j)].position;
    return q;
  }
  VectorJ setpoint() const {
    const protocol::Status& s = controller.status();
    VectorJ q(s.dofs);
    for (int j = 0; j < s.dofs; ++j)
      q[j] = s.joints[static_cast<std::size_t>(j)].setpoint_position;
    return q;
  }
  // The rig's true joint angles and speeds (the coupled arm plant).
  VectorJ truth() { return rig.rig().arm()->state().q; }
  VectorJ truth_velocity() { return rig.rig().arm()->state().qd; }
  bool saw(protocol::EventKind k,
           protocol::ControllerState to = protocol::ControllerState::kUnconfigured) const {
    for (const protocol::Event& e : events)
      if (e.kind == k && (k != protocol::EventKind::kStateChanged || e.to == to)) return true;
    return false;
  }

  InProcessRig rig;
  Controller controller;
  std::vector<protocol::Event> events;
  std::vector<protocol::CommandAck> acks;
  std::uint64_t next_id = 0;
};

// Distance from q to the polyline through the path's points (joint space, Euclidean).
inline double distance_to_path(const std::vector<VectorJ>& path, const VectorJ& q) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const VectorJ d = path[i + 1] - path[i];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - path[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (q - (path[i] + t * d)).norm());
  }
  return best;
}

}  // namespace jointd::daemon
