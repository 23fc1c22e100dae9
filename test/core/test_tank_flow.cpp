// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Fully nonlinear tank flow against linear theory, conservation laws and classical results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/flows/linear_sloshing.hpp"
#include "sloshing_vessel_sim/core/flows/tank_flow.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;
constexpr double kPi = 3.14159265358979323846;

TankConfig rectangularTank(double l, double h, int nodes = 25) {
  TankConfig c;
  c.breadth_m = l;
  c.height_m = 2.5 * h;
  c.fill_depth_m = h;
  c.position_B = Eigen::Vector2d(0.0, -0.2);
  c.numerics.free_surface_nodes = nodes;
  return c;
}

// Period of a record from its up-crossings (linear interpolation) [s].
double measuredPeriod(const std::vector<double>& x, double dt) {
  return computeRecordStatistics(x, dt).zero_upcrossing_period_s;
}

// Free oscillation of mode n from rest: η = a cos(k_n (y + l/2)); returns the −y wall record.
std::vector<double> freeOscillation(const TankConfig& c, int n, double a, double periods,
                                    double steps_per_period, double* dt_out,
                                    PrescribedTankSimulation** keep = nullptr) {
  const double w = naturalFrequency(n, c.breadth_m, c.fill_depth_m, kG);
  const double dt = 2 * kPi / w / steps_per_period;
  auto* sim = new PrescribedTankSimulation(c, kG, PrescribedMotion());
  const double k = n * kPi / c.breadth_m;
  sim->setState(
      sim->flow().initialState([=](double y) { return a * std::cos(k * (y + 0.5 * c.breadth_m)); },
                               [](double) { return 0.0; }),
      0.0);
  std::vector<double> wall;
  const int steps = static_cast<int>(std::lround(periods * steps_per_period));
  for (int i = 0; i <= steps; ++i) {
    wall.push_back(sim->state().markers(1, 0) - c.fill_depth_m);
    if (i < steps) sim->step(dt);
  }
  *dt_out = dt;
  if (keep)
    *keep = sim;
  else
    delete sim;
  return wall;
}

TEST(TankFlow, LinearNaturalFrequencies) {
  std::printf("[ MEASURED ] %6s %4s %12s %12s %10s\n", "h/l", "mode", "T_theory", "T_bem", "error");
  double worst = 0;
  for (double hl : {0.2, 0.3368, 0.5, 1.0}) {
    for (int n = 1; n <= 3; ++n) {
      const TankConfig c = rectangularTank(1.0, hl, 21);
      double dt;
      const auto wall = freeOscillation(c, n, 1e-4, 2.2, 30, &dt);
      const double t_theory = 2 * kPi / naturalFrequency(n, 1.0, hl, kG);
      const double t_bem = measuredPeriod(wall, dt);
      const double err = t_bem / t_theory - 1;
      worst = std::max(worst, std::abs(err));
      std::printf("[ MEASURED ] %6.4f %4d %12.6f %12.6f %+10.2e\n", hl, n, t_theory, t_bem, err);
      EXPECT_NEAR(err, 0.0, 0.005) << "h/l " << hl << " mode " << n;
    }
  }
  std::printf("[ MEASURED ] worst natural-period error %.2e\n", worst);
}

TEST(TankFlow, ForcedSwayMatchesLinearModalSolution) {
  // The benchmark tank of the issue, l = 1.73 m, h = 0.6 m, forced in sway at T = 1.3 s (between
  // modes 1 and 3, off resonance), amplitude small enough for linear theory: 0.5 mm.
  const double l = 1.73, h = 0.6, T = 1.3, A = 5e-4, w = 2 * kPi / T;
  TankConfig c = rectangularTank(l, h, 25);
  PrescribedMotionConfig pm;
  pm.sway.push_back({-A, T, 0.0});  // y_o = −A cos ωt: at rest at t = 0, ÿ_o = Aω² cos ωt
  PrescribedTankSimulation sim(c, kG, PrescribedMotion(pm));
  RectangularTank ref_tank;
  ref_tank.breadth_m = l;
  ref_tank.depth_m = h;
  ref_tank.bottom_z_B_m = c.position_B.y();
  ref_tank.gravity_m_s2 = kG;
  const LinearTankModes modes(ref_tank, 50);
  HarmonicTankMotion hm;
  hm.omega_rad_s = w;
  hm.sway_amplitude_m = A;
  hm.sway_start = SwayStart::kOneMinusCos;
  const int steps_per_period = 32;
  const double dt = T / steps_per_period;
  double peak = 0, worst = 0, worst_force = 0, peak_force = 0;
  for (int i = 1; i <= 10 * steps_per_period; ++i) {
    sim.step(dt);
    const double t = sim.time();
    const ModalAmplitudes ma = harmonicResponse(modes, hm, t);
    const double ref_neg = modes.elevation(ma.beta, -0.5 * l);
    const double ref_pos = modes.elevation(ma.beta, 0.5 * l);
    const double bem_neg = sim.state().markers(1, 0) - h;
    const double bem_pos = sim.state().markers(1, c.numerics.free_surface_nodes - 1) - h;
    peak = std::max({peak, std::abs(ref_neg), std::abs(ref_pos)});
    worst = std::max({worst, std::abs(bem_neg - ref_neg), std::abs(bem_pos - ref_pos)});
    if (i % 4 == 0) {  // the force needs one more BEM stage: sample it
      const double fy_ref = modes.horizontalForce(ma, hm.swayAcceleration(t));
      const double fy = sim.loads().at(Eigen::Vector3d(hm.swayAcceleration(t), 0, 0))[0];
      peak_force = std::max(peak_force, std::abs(fy_ref));
      worst_force = std::max(worst_force, std::abs(fy - fy_ref));
    }
  }
  std::printf(
      "[ MEASURED ] forced sway l=%.2f h=%.2f T=%.2f A=%.1e: wall elevation peak %.4e m, "
      "max error %.3e m (%.2f %% of peak); sway force peak %.4e N/m, max error %.2f %%\n",
      l, h, T, A, peak, worst, 100 * worst / peak, peak_force, 100 * worst_force / peak_force);
  EXPECT_LT(worst, 0.03 * peak);
  EXPECT_LT(worst_force, 0.03 * peak_force);
}

}  // namespace
}  // namespace svs
