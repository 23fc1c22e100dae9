// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Cost of one tank-flow RK4 step (4 BEM stages) and of one stage's parts vs resolution, for
// the reference tank (l = 1.73 m, fill 0.6 m) in forced sway at T = 1.3 s.
// The counter "RTF" is the real-time factor at dt = T/24 (see tank_convergence for accuracy).
#include <benchmark/benchmark.h>

#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace {

svs::TankConfig benchTank(int markers) {
  svs::TankConfig c;
  c.breadth_m = 1.73;
  c.height_m = 1.2;
  c.fill_depth_m = 0.6;
  c.numerics.free_surface_nodes = markers;
  return c;
}

svs::PrescribedMotion benchMotion() {
  svs::PrescribedMotionConfig pm;
  pm.sway.push_back({-0.01, 1.3, 0.0});
  pm.ramp_time_s = 1.3;
  return svs::PrescribedMotion(pm);
}

void BM_TankStep(benchmark::State& state) {
  const int markers = static_cast<int>(state.range(0));
  svs::PrescribedTankSimulation sim(benchTank(markers), 9.80665, benchMotion());
  const double dt = 1.3 / 24;
  for (int i = 0; i < 24; ++i) sim.step(dt);  // past the ramp
  for (auto _ : state) sim.step(dt);
  state.counters["RTF"] =
      benchmark::Counter(dt * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TankStep)->Arg(13)->Arg(17)->Arg(21)->Arg(25)->Arg(33)->Arg(49)->Unit(benchmark::kMillisecond);

void BM_TankStageWithLoads(benchmark::State& state) {
  const int markers = static_cast<int>(state.range(0));
  svs::TankFlow flow(benchTank(markers), 9.80665);
  const svs::TankState s = flow.calmState();
  // Two poses in turn: TankFlow::evaluate returns the last stage's result for bitwise the same
  // inputs, and every timed stage must be solved.
  const svs::TankFrame frames[2] = {
      svs::TankFrame(benchMotion().at(2.0), flow.config().position_B),
      svs::TankFrame(benchMotion().at(2.01), flow.config().position_B)};
  svs::TankStateRate rate;
  int i = 0;
  for (auto _ : state) {
    const svs::TankFrame& frame = frames[i++ & 1];
    flow.evaluate(s, frame, &rate);
    benchmark::DoNotOptimize(flow.loads(frame));
  }
}
BENCHMARK(BM_TankStageWithLoads)->Arg(13)->Arg(25)->Arg(49)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
