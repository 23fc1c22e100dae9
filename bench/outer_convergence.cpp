// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Panel convergence of the mean-position outer flow (docs/outer_flow.md §5.1, §7): forced heave
// and sway of the box B = 2 m, T = 1 m at ω²B/2g = 0.5135 (56 steps of Δt = 0.05 s per period,
// T_mem = 15 s with the uniform tail), added mass a and damping b from svs::radiationImpedance
// (forced run: ramp 3 periods, 14 periods, least-squares Fourier fit over the last 2).
// N ≈ 10, 20, 40, 80, 160 panels (max_panel_length_m = 4 m / N; the box gives 11 for "10").
// Prints a, b, their change relative to the finest mesh and relative to a Richardson limit
// (from the last three meshes), and the smallest N whose a and b (heave and sway) are
// all within 1 % of the finest mesh. Also prints setup time and ms per step on this machine.
//
//   outer_convergence [tolerance]     (default 0.01)
#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

namespace {

using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;
constexpr double kB = 2.0, kT = 1.0;

struct Coefficients {
  double a = 0, b = 0;  // a/(ρBT), b/(ρBTω)
};

// The forced-run protocol of svs::radiationImpedance (ramp 3 periods, 14 periods, fit over the
// last 2), at ω = 2π/(steps_per_period Δt); its wall time is added to wall_s.
Coefficients runHarmonic(const std::shared_ptr<const svs::OuterFlowModel>& model, int mode,
                         int steps_per_period, double& wall_s) {
  const double omega = 2 * kPi / (steps_per_period * model->config().time_step_s);
  const auto t0 = std::chrono::steady_clock::now();
  const cd z = svs::radiationImpedance(model, mode, omega)[mode];  // ω²a − iωb
  wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double area = kB * kT;
  return {z.real() / (omega * omega) / (kRho * area), -z.imag() / omega / (kRho * area * omega)};
}

}  // namespace

int main(int argc, char** argv) {
  const double tol = argc > 1 ? std::atof(argv[1]) : 0.01;
  const int M = 56;  // steps per period
  const double dt = 0.05, g = svs::TransientGreenFunction::kStandardGravity;
  const double omega = 2 * kPi / (M * dt);
  std::printf("box B=%.0f T=%.0f, dt=%.2f s, T_mem=15 s (uniform tail), w^2B/2g=%.4f\n", kB, kT, dt,
              omega * omega * kB / (2 * g));
  std::printf("%5s %5s | %9s %9s | %9s %9s | %8s %8s\n", "N_req", "N", "heave a", "heave b",
              "sway a", "sway b", "setup s", "ms/step");
  const std::vector<int> requested = {10, 20, 40, 80, 160};
  std::vector<int> panels;
  std::vector<Coefficients> heave, sway;
  for (int nr : requested) {
    svs::OuterFlowConfig c;
    c.time_step_s = dt;
    c.memory_length_s = 15.0;
    c.max_panel_length_m = 4.0 / nr;
    c.density_kg_m3 = kRho;
    const auto model = std::make_shared<const svs::OuterFlowModel>(
        c,
        std::vector<Eigen::Vector2d>{{kB / 2, 0.0}, {kB / 2, -kT}, {-kB / 2, -kT}, {-kB / 2, 0.0}});
    double wall = 0;
    heave.push_back(runHarmonic(model, 1, M, wall));
    sway.push_back(runHarmonic(model, 0, M, wall));
    panels.push_back(model->panelCount());
    std::printf("%5d %5d | %9.5f %9.5f | %9.5f %9.5f | %8.2f %8.3f\n", nr, panels.back(),
                heave.back().a, heave.back().b, sway.back().a, sway.back().b, model->setupSeconds(),
                1e3 * wall / (2 * 14 * M));
    std::fflush(stdout);
  }
  const int nf = static_cast<int>(panels.size()) - 1;
  const Coefficients& hf = heave[nf];
  const Coefficients& sf = sway[nf];
  std::printf("\nrelative to the finest mesh (N=%d):\n", panels[nf]);
  std::printf("%5s | %9s %9s | %9s %9s | %s\n", "N", "heave a", "heave b", "sway a", "sway b",
              "max");
  int n_ok = -1;
  for (int i = 0; i < nf; ++i) {
    const double e[4] = {heave[i].a / hf.a - 1, heave[i].b / hf.b - 1, sway[i].a / sf.a - 1,
                         sway[i].b / sf.b - 1};
    double emax = 0;
    for (double v : e) emax = std::max(emax, std::abs(v));
    std::printf("%5d | %+9.2e %+9.2e | %+9.2e %+9.2e | %.2e\n", panels[i], e[0], e[1], e[2], e[3],
                emax);
    // Smallest N from which on every finer mesh is also within the tolerance.
    if (emax <= tol) {
      if (n_ok < 0) n_ok = panels[i];
    } else {
      n_ok = -1;
    }
  }
  // Richardson: with the observed ratio r of the last two differences, the limit is
  // f_inf ≈ f_nf + (f_nf − f_nf−1)/(r − 1); every mesh's error is then estimated against it.
  auto extrapolate = [&](const std::vector<Coefficients>& v, bool damping) {
    auto f = [&](int i) { return damping ? v[i].b : v[i].a; };
    const double r = (f(nf - 1) - f(nf - 2)) / (f(nf) - f(nf - 1));
    return std::make_pair(r, r > 1 ? f(nf) + (f(nf) - f(nf - 1)) / (r - 1) : f(nf));
  };
  const auto ha = extrapolate(heave, false), hb = extrapolate(heave, true);
  const auto sa = extrapolate(sway, false), sb = extrapolate(sway, true);
  std::printf(
      "\nrelative to the Richardson limit (ratio of the last two differences r = %.2f %.2f"
      " %.2f %.2f; limit %.5f %.5f %.5f %.5f):\n",
      ha.first, hb.first, sa.first, sb.first, ha.second, hb.second, sa.second, sb.second);
  int n_ok_rich = -1;
  for (int i = 0; i <= nf; ++i) {
    const double e[4] = {heave[i].a / ha.second - 1, heave[i].b / hb.second - 1,
                         sway[i].a / sa.second - 1, sway[i].b / sb.second - 1};
    double emax = 0;
    for (double v : e) emax = std::max(emax, std::abs(v));
    std::printf("%5d | %+9.2e %+9.2e | %+9.2e %+9.2e | %.2e\n", panels[i], e[0], e[1], e[2], e[3],
                emax);
    if (emax <= tol) {
      if (n_ok_rich < 0) n_ok_rich = panels[i];
    } else {
      n_ok_rich = -1;
    }
  }
  if (n_ok_rich > 0)
    std::printf("N for %.1f %% vs the Richardson limit: %d\n", 100 * tol, n_ok_rich);
  if (n_ok > 0)
    std::printf("\nN for %.1f %% (a and b, heave and sway, vs N=%d): %d\n", 100 * tol, panels[nf],
                n_ok);
  else
    std::printf("\nno coarser mesh within %.1f %% of N=%d\n", 100 * tol, panels[nf]);
  return 0;
}
