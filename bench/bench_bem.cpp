// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Cost of one tank-flow BEM stage (docs/bem.md §10): refit of every segment, assembly of the
// influence matrices, LU factorisation, solves. The geometry is the tank of the product target:
// breadth 1.73 m, fill depth 0.6 m, wavy free surface, node counts chosen as TankFlow does
// (free-surface markers n_fs, same spacing on bottom and walls). The free surface and the wall
// tops alternate between two wave phases so that every iteration sees moved nodes, as in a real
// Runge-Kutta stage (the bottom does not move).
//
// Build (from the package root):
//   g++ -std=c++17 -O3 -DNDEBUG -Wall -Wextra -Wpedantic -Iinclude -I/usr/include/eigen3
//     src/core/geometry/bspline_curve.cpp src/core/bem/quadrature.cpp
//     src/core/bem/boundary_mesh.cpp src/core/bem/laplace_bem.cpp bench/bench_bem.cpp
//     -lbenchmark -lpthread -o /tmp/perf/bench_bem
//   /tmp/perf/bench_bem --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
//
// Arguments of every benchmark: n_fs (free-surface nodes). The counter "N" is the number of
// distinct boundary points (unknowns); n_fs = 15, 23, 34, 46, 61 give N ~ 40, 60, 90, 120, 160.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sloshing_vessel_sim/core/bem/laplace_bem.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// "min" next to mean/median/stddev: on a shared machine the minimum over repetitions is the most
// reproducible figure (noise only ever adds time).
double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
constexpr double kBreadth = 1.73;
constexpr double kDepth = 0.6;

int nodesFor(double length, double spacing, int minimum) {
  return std::max(minimum, static_cast<int>(std::lround(length / spacing)) + 1);
}

// Bottom, right wall, free surface, left wall (counter-clockwise), bottom at z = 0.
struct Tank {
  int n_fs, n_wall, n_bottom;
  svs::LaplaceBemModel model;
  svs::BoundaryMesh mesh;
  svs::LaplaceBemData data;
  Eigen::Matrix2Xd bottom, wall_r[2], fs[2], wall_l[2];
  Eigen::VectorXd phi, q;

  static std::vector<svs::BoundarySegmentSpec> specs(int n_fs) {
    const double ds = kBreadth / (n_fs - 1);
    const int nw = nodesFor(kDepth, ds, 5);
    const int nb = nodesFor(kBreadth, ds, 5);
    using svs::BoundaryCondition;
    return {{nb, BoundaryCondition::kNeumann, "bottom"},
            {nw, BoundaryCondition::kNeumann, "wall +y"},
            {n_fs, BoundaryCondition::kDirichlet, "free surface"},
            {nw, BoundaryCondition::kNeumann, "wall -y"}};
  }
  static svs::LaplaceBemConfig config() {
    svs::LaplaceBemConfig c;
    c.compute_residual = false;  // as in TankFlow (hot path)
    return c;
  }
  static Eigen::Matrix2Xd line(int n, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    Eigen::Matrix2Xd x(2, n);
    for (int k = 0; k < n; ++k) x.col(k) = a + (b - a) * (static_cast<double>(k) / (n - 1));
    return x;
  }
  explicit Tank(int nfs)
      : n_fs(nfs),
        n_wall(specs(nfs)[1].num_nodes),
        n_bottom(specs(nfs)[0].num_nodes),
        model(config(), specs(nfs)),
        mesh(svs::makeBoundaryMesh(model)),
        data(model) {
    const double a = 0.5 * kBreadth;
    bottom = line(n_bottom, {-a, 0.0}, {a, 0.0});
    for (int v = 0; v < 2; ++v) {
      const double phase = 0.7 * v;
      fs[v].resize(2, n_fs);
      for (int k = 0; k < n_fs; ++k) {
        const double y = a - kBreadth * k / (n_fs - 1);  // right to left
        fs[v](0, k) = y;
        fs[v](1, k) = kDepth + 0.04 * std::cos(kPi * (y + a) / kBreadth + phase) +
                      0.01 * std::sin(3 * kPi * (y + a) / kBreadth - phase);
      }
      wall_r[v] = line(n_wall, {a, 0.0}, fs[v].col(0));
      wall_l[v] = line(n_wall, fs[v].col(n_fs - 1), {-a, 0.0});
    }
    setNodes(0);
    phi.setZero(model.numPhi());
    q.setZero(model.numQ());
    for (int s = 0; s < 4; ++s) {
      for (int k = 0; k < model.numNodes(s); ++k) {
        const Eigen::Vector2d x = mesh.curve(s).nodes().col(k);
        phi(model.phiIndex(s, k)) = std::cos(1.8 * x.x()) * std::cosh(1.8 * x.y());
        q(model.qIndex(s, k)) = 0.1 * x.x();
      }
    }
  }
  void setNodes(int v) {
    mesh.setSegmentNodes(0, bottom);
    mesh.setSegmentNodes(1, wall_r[v]);
    mesh.setSegmentNodes(2, fs[v]);
    mesh.setSegmentNodes(3, wall_l[v]);
  }
};

void setCounters(benchmark::State& state, const Tank& t) {
  state.counters["N"] = t.model.numPhi();
}

void BM_Refit(benchmark::State& state) {
  Tank t(static_cast<int>(state.range(0)));
  int v = 0;
  for (auto _ : state) {
    v ^= 1;
    t.setNodes(v);
    benchmark::ClobberMemory();
  }
  setCounters(state, t);
}

void BM_Assemble(benchmark::State& state) {
  Tank t(static_cast<int>(state.range(0)));
  // Two meshes so that the refit is not timed but the geometry still changes every iteration.
  Tank t2(static_cast<int>(state.range(0)));
  t2.setNodes(1);
  int v = 0;
  for (auto _ : state) {
    v ^= 1;
    svs::assembleInfluenceMatrices(t.model, v ? t2.mesh : t.mesh, &t.data);
    benchmark::DoNotOptimize(t.data.A.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, t);
}

void BM_Factorise(benchmark::State& state) {
  Tank t(static_cast<int>(state.range(0)));
  svs::assembleInfluenceMatrices(t.model, t.mesh, &t.data);
  for (auto _ : state) {
    const svs::BemFactorisationReport r = svs::factoriseSystem(t.model, &t.data);
    benchmark::DoNotOptimize(r.pivot_ratio);
    benchmark::ClobberMemory();
  }
  setCounters(state, t);
}

void BM_Solve(benchmark::State& state) {
  Tank t(static_cast<int>(state.range(0)));
  svs::assembleInfluenceMatrices(t.model, t.mesh, &t.data);
  svs::factoriseSystem(t.model, &t.data);
  for (auto _ : state) {
    const svs::BemSolveReport r = svs::solveBoundaryValues(t.model, &t.data, t.phi, t.q);
    benchmark::DoNotOptimize(r.ok);
    benchmark::ClobberMemory();
  }
  setCounters(state, t);
}

#ifndef SVS_BENCH_BEM_BEFORE_FAR_FIELD  // define to build against sources without that field
// Assembly at n_fs = 34 for far_field_tolerance = 10^-arg(1) (arg(1) = 0: adaptive order off).
void BM_AssembleTolerance(benchmark::State& state) {
  svs::LaplaceBemConfig c = Tank::config();
  c.far_field_tolerance = state.range(1) > 0 ? std::pow(10.0, -static_cast<double>(state.range(1))) : 0.0;
  const std::vector<svs::BoundarySegmentSpec> specs = Tank::specs(static_cast<int>(state.range(0)));
  Tank t(static_cast<int>(state.range(0)));
  svs::LaplaceBemModel model(c, specs);
  svs::LaplaceBemData data(model);
  for (auto _ : state) {
    svs::assembleInfluenceMatrices(model, t.mesh, &data);
    benchmark::DoNotOptimize(data.A.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, t);
}
BENCHMARK(BM_AssembleTolerance)
    ->Args({34, 0})
    ->Args({34, 13})
    ->Args({34, 11})
    ->Args({34, 9})
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", minimum);
#endif

// The whole stage as TankFlow runs it: refit all segments, assemble, factorise, 1 + 4 solves.
void BM_Stage(benchmark::State& state) {
  Tank t(static_cast<int>(state.range(0)));
  int v = 0;
  for (auto _ : state) {
    v ^= 1;
    t.setNodes(v);
    svs::assembleInfluenceMatrices(t.model, t.mesh, &t.data);
    svs::factoriseSystem(t.model, &t.data);
    for (int k = 0; k < 5; ++k) svs::solveBoundaryValues(t.model, &t.data, t.phi, t.q);
    benchmark::DoNotOptimize(t.q.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, t);
}

#define SVS_BEM_SIZES                                                                      \
  Arg(15)->Arg(23)->Arg(34)->Arg(46)->Arg(61)->Unit(benchmark::kMicrosecond)->ComputeStatistics( \
      "min", minimum)
BENCHMARK(BM_Refit)->SVS_BEM_SIZES;
BENCHMARK(BM_Assemble)->SVS_BEM_SIZES;
BENCHMARK(BM_Factorise)->SVS_BEM_SIZES;
BENCHMARK(BM_Solve)->SVS_BEM_SIZES;
BENCHMARK(BM_Stage)->SVS_BEM_SIZES;

}  // namespace

BENCHMARK_MAIN();
