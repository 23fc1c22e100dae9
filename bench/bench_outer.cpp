// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Cost of the mean-position outer flow (docs/outer_flow.md §7) for the box B = 2 m, T = 1 m
// (model scale), Δt = 0.05 s, default numerics (panel_clustering 0.5, uniform tail on).
// Panel count N via max_panel_length_m = 4 m / N (contour length 4 m): N = 20, 40, 80; memory
// length T_mem = K Δt with K = 100, 200, 400 (5, 10, 20 s). Accuracy vs N: outer_convergence.
//
//   BM_OuterStep/N/K        one step = predict() + advance(a) with a harmonic sway + heave
//                           acceleration and the full memory window active: the stepper is
//                           warmed past K steps and, untimed, put back to that state every
//                           kRestoreEvery steps, so the O(n) uniform-tail sum stays short
//                           (≤ kRestoreEvery + 1 terms; counter tail_terms).
//   BM_OuterTailStep/N/K/n  the same step after n steps (also restored every kRestoreEvery):
//                           the uniform tail then adds a scalar sum of n − K terms (two log1p
//                           each) per step, which a long run pays.
//   BM_OuterStepSingle/N/K  BM_OuterStep with memory_precision kSingle.
//   BM_OuterStepVessel/N/K  BM_OuterStep with the vessel defaults (vesselOuterFlowDefaults():
//                           quadratic B-spline elements, the extended lid, the Bohman window,
//                           single precision) on N spans; kernels built on every core.
//   BM_OuterSetup/N/K       OuterFlowModel construction (Rankine matrices, LU, memory kernels).
//   BM_PosedStepSystem/N    OuterFlowModel::posedStepSystem() of the same box with the extended
//                           lid (vessel default) for panels translated by a sway: the per-stage
//                           cost of outer_flow.instantaneous_surface: body_exact (panel
//                           integrals of the (N+M)² Rankine system, one LU and its inverse).
//   BM_ExactStep/N/K        one step of the `exact` memory mode (ExactOuterFlow) of the same
//                           box in harmonic sway (the panels translated with the body), after
//                           K warm-up steps: Rankine assembly + LU on S(t), the lag-0 kernels,
//                           and the memory over the K stored surfaces by direct kernel
//                           evaluation (counter kernel_evals per step).
//   BM_ExactStepBspline/N/K the same with outer_flow.hull_elements quadratic_bspline (the basis
//                           rebuilt on S(t) every step; N + 6 unknowns on the box).
//
// Counters: panels, memory_steps (K), kernel_MB (W^D and W^S streamed per step: 2 N² K values),
// RTF (real-time factor Δt / step time), tail_terms (mean number of uniform-tail terms per
// timed step).
//
//   .build/ws/build/.../bench_outer --benchmark_min_time=0.2s
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/outer/exact_outer_flow.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.05;
constexpr double kPeriod = 2.8;  // ω²B/2g = 0.51
constexpr int kRestoreEvery = 32;

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// The model variants the step benchmarks time.
enum Variant { kDouble = 0, kSingle = 1, kVessel = 2 };

svs::OuterFlowConfig benchConfig(int panels, int memory_steps, int variant) {
  svs::OuterFlowConfig c =
      variant == kVessel ? svs::vesselOuterFlowDefaults() : svs::OuterFlowConfig();
  if (variant == kSingle) c.memory_precision = svs::MemoryPrecision::kSingle;
  if (variant == kVessel) c.setup_threads = 0;  // the build is not timed
  c.time_step_s = kDt;
  c.memory_length_s = memory_steps * kDt;
  c.max_panel_length_m = 4.0 / panels;
  return c;
}

std::vector<Eigen::Vector2d> box() { return {{1.0, 0.0}, {1.0, -1.0}, {-1.0, -1.0}, {-1.0, 0.0}}; }

// Models are shared between the repeated calls of a step benchmark (setup takes 0.1–3 s).
std::shared_ptr<const svs::OuterFlowModel> cachedModel(int panels, int memory_steps,
                                                       int variant = kDouble) {
  static std::map<std::tuple<int, int, int>, std::shared_ptr<const svs::OuterFlowModel>> cache;
  auto& m = cache[{panels, memory_steps, variant}];
  if (!m)
    m = std::make_shared<const svs::OuterFlowModel>(benchConfig(panels, memory_steps, variant),
                                                    box());
  return m;
}

// Harmonic sway and heave, amplitude 0.01 m (the heave part keeps the uniform tail non-zero).
Eigen::Vector3d acceleration(double t) {
  const double w = 2 * kPi / kPeriod;
  return {-0.01 * w * w * std::sin(w * t), -0.01 * w * w * std::cos(w * t), 0.0};
}

void warm(svs::OuterFlowStepper& st, int steps) {
  while (st.steps() < steps) st.advance(acceleration(st.time() + kDt));
}

// A stepper after `steps` steps from rest; built from the longest cached run of the same model
// (warming to n costs O(n²) tail terms, ~10 s at n = 20000).
const svs::OuterFlowStepper& warmedStepper(int panels, int memory_steps, int steps,
                                           int variant = kDouble) {
  static std::map<std::tuple<int, int, int, int>, svs::OuterFlowStepper> cache;
  const auto key = std::make_tuple(panels, memory_steps, steps, variant);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  svs::OuterFlowStepper st(cachedModel(panels, memory_steps, variant));
  for (const auto& [k, s] : cache)
    if (std::get<0>(k) == panels && std::get<1>(k) == memory_steps && std::get<2>(k) <= steps &&
        std::get<3>(k) == variant && s.steps() > st.steps())
      st = s;
  warm(st, steps);
  return cache.emplace(key, st).first->second;
}

void timedStep(svs::OuterFlowStepper& st, int memory_steps, double& tail_terms) {
  const svs::OuterForceSplit split = st.predict();
  benchmark::DoNotOptimize(split.memory_force.data());
  const Eigen::Vector3d f = st.advance(acceleration(st.time() + kDt));
  benchmark::DoNotOptimize(f.data());
  tail_terms += std::max(0, st.steps() - memory_steps);  // terms summed for the next step
}

void setCounters(benchmark::State& state, const svs::OuterFlowModel& m, double tail_terms) {
  const double n = m.panelCount(), k = m.memorySteps();
  const double bytes =
      m.config().memory_precision == svs::MemoryPrecision::kSingle ? sizeof(float) : sizeof(double);
  const double it = static_cast<double>(state.iterations());
  state.counters["panels"] = n;
  state.counters["memory_steps"] = k;
  state.counters["kernel_MB"] = 2.0 * n * n * k * bytes / 1e6;  // streamed per step
  state.counters["tail_terms"] = tail_terms / it;
  state.counters["RTF"] = benchmark::Counter(kDt * it, benchmark::Counter::kIsRate);
}

// Times steps from `start` on, restoring `start` (untimed) every kRestoreEvery steps so that the
// step count, and with it the uniform-tail length, stays within kRestoreEvery of start's.
void timeSteps(benchmark::State& state, const svs::OuterFlowStepper& start, int memory_steps,
               int variant = kDouble) {
  svs::OuterFlowStepper st = start;
  double tail_terms = 0;
  int since_restore = 0;
  for (auto _ : state) {
    if (++since_restore > kRestoreEvery) {
      state.PauseTiming();
      st = start;
      since_restore = 1;
      state.ResumeTiming();
    }
    timedStep(st, memory_steps, tail_terms);
  }
  setCounters(state, *cachedModel(static_cast<int>(state.range(0)), memory_steps, variant),
              tail_terms);
}

void BM_OuterStep(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1));
  timeSteps(state, warmedStepper(panels, K, K + 1), K);
}
BENCHMARK(BM_OuterStep)
    ->ArgsProduct({{20, 40, 80}, {100, 200, 400}})
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", minimum);

// The same step with outer.memory_precision = kSingle (lag weights and histories in float).
void BM_OuterStepSingle(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1));
  timeSteps(state, warmedStepper(panels, K, K + 1, kSingle), K, kSingle);
}
BENCHMARK(BM_OuterStepSingle)
    ->ArgsProduct({{40, 80}, {200, 400}})
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", minimum);

// The same step with the vessel defaults (B-splines, lid, window, single precision).
void BM_OuterStepVessel(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1));
  timeSteps(state, warmedStepper(panels, K, K + 1, kVessel), K, kVessel);
}
BENCHMARK(BM_OuterStepVessel)
    ->ArgsProduct({{20, 40, 80}, {200, 400}})
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", minimum);

void BM_OuterTailStep(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1));
  timeSteps(state, warmedStepper(panels, K, static_cast<int>(state.range(2))), K);
}
BENCHMARK(BM_OuterTailStep)
    ->ArgsProduct({{20, 40}, {200}, {1000, 5000, 20000}})
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", minimum);

void BM_OuterSetup(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1));
  const svs::OuterFlowConfig c = benchConfig(panels, K, false);
  int n = 0, k = 0;
  for (auto _ : state) {
    const svs::OuterFlowModel m(c, box());
    benchmark::DoNotOptimize(m.stepAddedMass().data());
    n = m.panelCount();
    k = m.memorySteps();
  }
  state.counters["panels"] = n;
  state.counters["memory_steps"] = k;
  state.counters["kernel_MB"] = 2.0 * n * n * (k + 1.0) * sizeof(double) / 1e6;
}
BENCHMARK(BM_OuterSetup)
    ->ArgsProduct({{20, 40, 80}, {100, 200, 400}})
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);

// The mean panels of the box translated by the sway y (the body-exact surface of a box in sway).
svs::OuterPanels swayedPanels(const svs::OuterPanels& mean, double y) {
  std::vector<Eigen::Vector2d> nodes;
  for (int j = 0; j < mean.size(); ++j) nodes.emplace_back(mean.start_E.col(j));
  nodes.emplace_back(mean.end_E.col(mean.size() - 1));
  for (auto& x : nodes) x.x() += y;
  return svs::panelsFromNodes(nodes, Eigen::Vector2d(y, 0.0));
}

void BM_PosedStepSystem(benchmark::State& state) {
  const int panels = static_cast<int>(state.range(0));
  svs::OuterFlowConfig c = benchConfig(panels, 20, false);
  c.irregular_frequency_removal = svs::IrregularFrequencyRemoval::kExtendedLid;
  c.fine_kernel_time_s = 1.0;
  const svs::OuterFlowModel model(c, box());
  const svs::OuterPanels posed = swayedPanels(model.panels(), 0.01);
  for (auto _ : state) {
    const svs::OuterStepSystem s = model.posedStepSystem(posed, Eigen::Vector2d(0.01, 0.0));
    benchmark::DoNotOptimize(s.added_mass.data());
  }
  state.counters["panels"] = model.panelCount();
  state.counters["system"] = model.systemSize();
}
BENCHMARK(BM_PosedStepSystem)->Arg(20)->Arg(40)->Arg(80)->Unit(benchmark::kMicrosecond);

void exactStep(benchmark::State& state, svs::HullElements elements) {
  const int panels = static_cast<int>(state.range(0)), K = static_cast<int>(state.range(1));
  svs::OuterFlowConfig c = benchConfig(panels, K, false);
  c.hull_elements = elements;
  const svs::OuterFlowModel model(c, box());
  const svs::OuterPanels& mean = model.panels();
  svs::ExactOuterFlow flow(model);
  const double w = 2 * kPi / kPeriod;
  auto step = [&]() {
    const double t = flow.time() + kDt;
    const double y = 0.05 * std::sin(w * t);
    const svs::ExactSurface s = flow.surfaceAt(swayedPanels(mean, y), Eigen::Vector3d(y, 0, 0));
    const Eigen::Vector3d v(0.05 * w * std::cos(w * t), 0.0, 0.0);
    return flow.advance(s, s.elements.modes * v).total;
  };
  while (flow.steps() < K) step();
  for (auto _ : state) {
    const Eigen::Vector3d f = step();
    benchmark::DoNotOptimize(f.data());
  }
  std::size_t evals = 0;  // kernel evaluations of one step: lag 0 and lags 1 … K
  for (int k = 0; k <= K; ++k) evals += svs::lagSamples(c, k).size();
  evals *= static_cast<std::size_t>(flow.unknownCount()) *
           (mean.size() * c.space_gauss_points + 2);
  state.counters["panels"] = mean.size();
  state.counters["unknowns"] = flow.unknownCount();
  state.counters["memory_steps"] = K;
  state.counters["kernel_evals"] = static_cast<double>(evals);
  state.counters["ns_per_eval"] = benchmark::Counter(
      static_cast<double>(evals) * static_cast<double>(state.iterations()) * 1e-9,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["RTF"] = benchmark::Counter(kDt * static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}
void BM_ExactStep(benchmark::State& state) { exactStep(state, svs::HullElements::kConstant); }
void BM_ExactStepBspline(benchmark::State& state) {
  exactStep(state, svs::HullElements::kQuadraticBspline);
}
BENCHMARK(BM_ExactStep)
    ->ArgsProduct({{10, 20, 40}, {25, 50, 100}})
    ->Args({40, 200})
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);
BENCHMARK(BM_ExactStepBspline)
    ->ArgsProduct({{10, 20}, {25, 100}})
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", minimum);

}  // namespace

BENCHMARK_MAIN();
