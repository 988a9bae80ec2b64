// Rig plant speed: simulated seconds per wall second (the counter sim_rate, "× real time") for
// the 6-axis PUMA 560 with flexible joints and DC motors (config/robots/puma560.yaml's
// drives.plants), one 1 ms rig cycle per iteration at the configured 0.25 ms substep, in
// virtual time (no pacing). Goal: ≥ 20× real time. Also the pieces: one forward-dynamics call,
// one hydraulic axis cycle, the waist's two-mass step.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "rig/plants/plant_loader.hpp"
#include "kinematics/forward_dynamics.hpp"
#include "rig/plants/arm_plant.hpp"
#include "rig/plants/flexible_joint.hpp"
#include "rig/plants/hydraulic_arm.hpp"
#include "rig/plants/hydraulic_servo.hpp"

namespace {

using namespace jointd;

std::string robot(const char* name) {
  return std::string(JOINTD_BENCH_SOURCE_DIR) + "/config/robots/" + name + ".yaml";
}

void BM_FlexiblePuma560Cycle(benchmark::State& state) {
  kin::Model model;
  const rig::PlantConfig cfg = rig::load_plant_config(robot("puma560"), &model);
  rig::ArmPlant plant(model);
  rig::apply_plant_config(cfg, plant);
  VectorJ q0(6);
  q0 << 0.1, -0.8, 1.2, 0.2, 0.5, -0.3;
  rig::ArmPlantState s = rig::make_arm_state(plant, q0);
  rig::ArmCommand hold;
  rig::holding_currents(plant, q0, hold);
  const double cycle = 1e-3;
  long k = 0;
  for (auto _ : state) {
    rig::ArmCommand cmd = hold;
    const double w = std::sin(6.283 * 0.5 * k * cycle);
    for (int j = 0; j < 6; ++j) cmd.amplifier[static_cast<std::size_t>(j)].value += 0.5 * w;
    if (rig::arm_plant_advance(plant, s, cmd, cycle) != rig::PlantResult::kOk) {
      state.SkipWithError("plant step failed");
      break;
    }
    benchmark::DoNotOptimize(s.q.data());
    ++k;
  }
  state.counters["sim_rate"] = benchmark::Counter(static_cast<double>(state.iterations()) * cycle,
                                                  benchmark::Counter::kIsRate);
  state.counters["substeps_per_cycle"] = std::ceil(cycle / plant.substep - 1e-9);
}
BENCHMARK(BM_FlexiblePuma560Cycle)->Unit(benchmark::kMicrosecond);

void BM_Puma560ForwardDynamics(benchmark::State& state) {
  kin::Model model;
  rig::load_plant_config(robot("puma560"), &model);
  kin::Data data(model);
  VectorJ q(6), qd(6), tau(6), qdd(6);
  q << 0.1, -0.8, 1.2, 0.2, 0.5, -0.3;
  qd.setConstant(0.3);
  tau.setConstant(1.0);
  for (auto _ : state) {
    kin::forward_dynamics(model, data, q, qd, tau, qdd);
    benchmark::DoNotOptimize(qdd.data());
  }
}
BENCHMARK(BM_Puma560ForwardDynamics)->Unit(benchmark::kNanosecond);

void BM_HydraulicAxisCycle(benchmark::State& state) {
  const rig::PlantConfig cfg = rig::load_plant_config(robot("hydraulic2"));
  const rig::HydraulicServoParams& p = cfg.axes[0].hydraulic;
  rig::HydraulicServoState s = rig::hydraulic_centred_state(p);
  const int sub = static_cast<int>(std::ceil(1e-3 / cfg.substep - 1e-9));
  long k = 0;
  for (auto _ : state) {
    const double cmd = 0.2 * std::sin(6.283 * 0.5 * k * 1e-3);
    for (int i = 0; i < sub; ++i) rig::hydraulic_servo_step(p, s, {cmd, 4000.0}, 1e-3 / sub);
    benchmark::DoNotOptimize(s.position);
    ++k;
  }
  state.counters["sim_rate"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HydraulicAxisCycle)->Unit(benchmark::kMicrosecond);

void BM_Hydraulic2ArmCycle(benchmark::State& state) {
  kin::Model model;
  const rig::PlantConfig cfg = rig::load_plant_config(robot("hydraulic2"), &model);
  rig::HydraulicArmPlant plant(model);
  rig::apply_plant_config(cfg, plant);
  rig::HydraulicArmState s = rig::make_hydraulic_arm_state(plant, VectorJ::Zero(2));
  long k = 0;
  for (auto _ : state) {
    rig::HydraulicArmCommand cmd;
    cmd.valve[0] = 0.1 * std::sin(6.283 * 0.5 * k * 1e-3);
    cmd.valve[1] = 0.1 * std::cos(6.283 * 0.5 * k * 1e-3);
    if (rig::hydraulic_arm_advance(plant, s, cmd, 1e-3) != rig::PlantResult::kOk) {
      state.SkipWithError("plant step failed");
      break;
    }
    benchmark::DoNotOptimize(s.q.data());
    ++k;
  }
  state.counters["sim_rate"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Hydraulic2ArmCycle)->Unit(benchmark::kMicrosecond);

void BM_WaistTwoMassStep(benchmark::State& state) {
  rig::TwoMassParams p;
  p.motor_inertia = 5.56e-3;
  p.motor_damping = 0.142;
  p.motor_stiffness = 50;
  p.flexspline = {1.27e6, 76.2, 100};
  p.arm_inertia = 28.1;
  rig::TwoMassState s;
  for (auto _ : state) {
    rig::two_mass_step(p, s, {1.0, 0.0, 0.0}, 1e-4);
    benchmark::DoNotOptimize(s.arm_angle);
  }
}
BENCHMARK(BM_WaistTwoMassStep)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
