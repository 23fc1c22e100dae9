// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Accuracy vs cost of the tank flow for the benchmark case of issue 3: tank l = 1.73 m,
// h = 0.6 m, forced sway A cos(2πt/T) at T = 1.3 s, ramped over one period, 10 periods.
// Each resolution's wall-elevation history is compared with a fine reference (65 markers,
// T/96); the real-time factor is simulated time over wall time on one core.
//
//   tank_convergence [amplitude_m]     (default 0.01)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace {

struct Run {
  std::vector<double> t, eta_neg, eta_pos;
  double wall_s = 0;
  int boundary_nodes = 0;
};

Run simulate(int markers, int steps_per_period, double amplitude) {
  const double l = 1.73, h = 0.6, T = 1.3;
  svs::TankConfig c;
  c.breadth_m = l;
  c.height_m = 1.2;
  c.fill_depth_m = h;
  c.numerics.free_surface_nodes = markers;
  svs::PrescribedMotionConfig pm;
  pm.sway.push_back({-amplitude, T, 0.0});
  pm.ramp_time_s = T;
  svs::PrescribedTankSimulation sim(c, 9.80665, svs::PrescribedMotion(pm));
  Run r;
  const double dt = T / steps_per_period;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 1; i <= 10 * steps_per_period; ++i) {
    sim.step(dt);
    r.t.push_back(sim.time());
    r.eta_neg.push_back(sim.state().markers(1, 0) - h);
    r.eta_pos.push_back(sim.state().markers(1, markers - 1) - h);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

// Reference value at time t by cubic (Catmull–Rom) interpolation of the fine record.
double sample(const Run& ref, const std::vector<double>& v, double t) {
  const double dt = ref.t[1] - ref.t[0];
  const double x = (t - ref.t[0]) / dt;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 1, static_cast<int>(v.size()) - 3);
  const double u = x - i;
  const double p0 = v[i - 1], p1 = v[i], p2 = v[i + 1], p3 = v[i + 2];
  return p1 + 0.5 * u * (p2 - p0 + u * (2 * p0 - 5 * p1 + 4 * p2 - p3 + u * (3 * (p1 - p2) + p3 - p0)));
}

}  // namespace

int main(int argc, char** argv) {
  const double amplitude = argc > 1 ? std::atof(argv[1]) : 0.01;
  std::printf("tank l=1.73 m h=0.6 m, forced sway A=%.4f m T=1.3 s, 10 periods\n", amplitude);
  const Run ref = simulate(65, 96, amplitude);
  double peak = 0;
  for (std::size_t i = 0; i < ref.t.size(); ++i)
    peak = std::max({peak, std::abs(ref.eta_neg[i]), std::abs(ref.eta_pos[i])});
  std::printf("reference: 65 markers, T/96: peak wall elevation %.5f m, %.1f s wall time\n", peak,
              ref.wall_s);
  std::printf("%8s %6s %14s %12s %12s %10s\n", "markers", "T/dt", "max err/peak", "ms/step",
              "RTF", "<1%?");
  for (int spp : {24, 32}) {
    for (int n : {13, 17, 21, 25, 33, 41}) {
      const Run r = simulate(n, spp, amplitude);
      double err = 0;
      for (std::size_t i = 0; i < r.t.size(); ++i) {
        err = std::max(err, std::abs(r.eta_neg[i] - sample(ref, ref.eta_neg, r.t[i])));
        err = std::max(err, std::abs(r.eta_pos[i] - sample(ref, ref.eta_pos, r.t[i])));
      }
      const double steps = 10.0 * spp;
      std::printf("%8d %6d %14.3e %12.3f %12.1f %10s\n", n, spp, err / peak,
                  1e3 * r.wall_s / steps, 13.0 / r.wall_s, err / peak < 0.01 ? "yes" : "no");
    }
  }
  return 0;
}
