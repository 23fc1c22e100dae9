// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Cost of incident-wave kinematics vs number of components and points (the outer flow
// evaluates φ_I, ∇φ_I, φ_t on every hull node at every stage).
#include <benchmark/benchmark.h>

#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

namespace {

void BM_Kinematics(benchmark::State& state) {
  svs::SeaStateConfig c;
  c.type = svs::SeaStateType::kIrregular;
  c.components = static_cast<int>(state.range(0));
  c.spectrum.hs_m = 0.04;
  c.spectrum.tp_s = 1.4;
  const svs::IncidentWaveField f(c, 0.0);
  const Eigen::Index n = state.range(1);
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(n, -0.5, 0.5);
  const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(n, -0.2, 0.0);
  svs::WaveKinematics k;
  double t = 20.0;
  for (auto _ : state) {
    f.kinematics(y, z, t, &k);
    benchmark::DoNotOptimize(k.phi.data());
    t += 0.01;
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * n);
}
BENCHMARK(BM_Kinematics)->Args({20, 64})->Args({200, 64})->Args({200, 256})->Args({1000, 64});

}  // namespace

BENCHMARK_MAIN();
