// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Fully nonlinear tank flow against linear theory, conservation laws and classical results.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"
#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;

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

// Standing wave of the first mode released from rest: η = a cos(k(y + l/2)), Φ = 0.
PrescribedTankSimulation* standingWave(double l, double hl, double ka, int nodes) {
  TankConfig c = rectangularTank(l, hl * l, nodes);
  auto* sim = new PrescribedTankSimulation(c, kG, PrescribedMotion());
  const double k = kPi / l, a = ka / k;
  sim->setState(sim->flow().initialState([=](double y) { return a * std::cos(k * (y + 0.5 * l)); },
                                         [](double) { return 0.0; }),
                0.0);
  return sim;
}

TEST(TankFlow, StandingWaveConservesVolumeAndEnergyOverFiftyPeriods) {
  std::unique_ptr<PrescribedTankSimulation> sim(standingWave(1.0, 0.5, 0.1, 21));
  const double T = 2 * kPi / naturalFrequency(1, 1.0, 0.5, kG);
  const int spp = 30;
  const TankDiagnostics d0 = sim->diagnostics();
  const double e0 = d0.kinetic_energy_J_m + d0.potential_energy_J_m;
  // Energy relative to the calm state's potential energy: E − E_calm is the wave energy.
  TankConfig calm_cfg = rectangularTank(1.0, 0.5, 21);
  PrescribedTankSimulation calm(calm_cfg, kG, PrescribedMotion());
  const TankDiagnostics dc = calm.diagnostics();
  const double e_calm = dc.kinetic_energy_J_m + dc.potential_energy_J_m;
  const double wave_energy0 = e0 - e_calm;
  double worst_volume = 0, worst_energy = 0;
  for (int p = 1; p <= 50; ++p) {
    for (int i = 0; i < spp; ++i) sim->step(T / spp);
    const TankDiagnostics d = sim->diagnostics();
    worst_volume = std::max(worst_volume, std::abs(d.volume_error));
    worst_energy = std::max(
        worst_energy,
        std::abs((d.kinetic_energy_J_m + d.potential_energy_J_m - e_calm) / wave_energy0 - 1));
  }
  std::printf(
      "[ MEASURED ] standing wave ka=0.1 h/l=0.5, 50 periods, 21 markers, T/30: wave energy "
      "%.4e J/m (linear theory %.4e), max volume drift %.2e, max energy drift %.2e, "
      "events %d\n",
      wave_energy0, standingWaveEnergy(0.1 / kPi, 1.0, 1000.0, kG), worst_volume, worst_energy,
      sim->flow().events().total());
  EXPECT_LT(worst_volume, 1e-3);
  EXPECT_LT(worst_energy, 5e-3);
  EXPECT_NEAR(wave_energy0 / standingWaveEnergy(0.1 / kPi, 1.0, 1000.0, kG), 1.0, 0.02);
  EXPECT_EQ(sim->flow().events().total(), 0);
}

// Projection of the free surface on the first mode, (2/l)∫ η cos(k(y + l/2)) dy (trapezoid over
// the markers): removes the even modes that a pure-cosine start excites at second order.
double modeOneAmplitude(const TankState& s, double l, double h) {
  const double k = kPi / l;
  double sum = 0;
  for (int i = 1; i < s.markers.cols(); ++i) {
    const double y0 = s.markers(0, i - 1), y1 = s.markers(0, i);
    const double f0 = (s.markers(1, i - 1) - h) * std::cos(k * (y0 + 0.5 * l));
    const double f1 = (s.markers(1, i) - h) * std::cos(k * (y1 + 0.5 * l));
    sum += 0.5 * (f0 + f1) * (y1 - y0);
  }
  return 2.0 / l * sum;
}

TEST(TankFlow, NonlinearPeriodShiftFollowsTadjbakhshKeller) {
  // ω/ω0 − 1 from the mode-1 projection over 14 periods (a pure-cosine start also excites
  // free even modes; over 6 periods their beating still biased the shallow case by ~20 %). The
  // discretisation's own linear period (ka = 0.005, where the TK shift is < 3e-6) is the baseline,
  // so the comparison isolates the nonlinear shift from the (small) linear period error of the
  // mesh.
  const auto shift = [](double hl, double ka) {
    std::unique_ptr<PrescribedTankSimulation> sim(standingWave(1.0, hl, ka, 21));
    const double T0 = 2 * kPi / naturalFrequency(1, 1.0, hl, kG);
    const int spp = 24, periods = 14;
    std::vector<double> a1;
    for (int i = 0; i <= periods * spp; ++i) {
      a1.push_back(modeOneAmplitude(sim->state(), 1.0, hl));
      if (i < periods * spp) sim->step(T0 / spp);
    }
    return T0 / measuredPeriod(a1, T0 / spp) - 1.0;
  };
  std::printf("[ MEASURED ] %5s %5s %12s %12s %12s\n", "h/l", "ka", "shift_TK", "shift_bem",
              "linear_base");
  for (double hl : {0.5, 0.25}) {
    const double base = shift(hl, 0.005);
    for (double ka : {0.05, 0.1, 0.15}) {
      const double shift_bem = shift(hl, ka) - base;
      const double shift_tk = tadjbakhshKellerFrequencyRatio(kPi, ka / kPi, hl) - 1.0;
      std::printf("[ MEASURED ] %5.2f %5.2f %+12.3e %+12.3e %+12.3e\n", hl, ka, shift_tk, shift_bem,
                  base);
      // Third-order theory: its O((ka)⁴) remainder grows as the depth decreases (Ursell
      // number (ka)/(kh)³ = 0.3 at h/l = 0.25, ka = 0.15): measured 5 % there.
      EXPECT_NEAR(shift_bem, shift_tk, 0.1 * std::abs(shift_tk) + 5e-5) << hl << " " << ka;
    }
  }
}

// Peaks of |x| by parabolic interpolation: (time, |value|).
std::vector<std::pair<double, double>> absolutePeaks(const std::vector<double>& x, double dt) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double a = std::abs(x[i - 1]), b = std::abs(x[i]), c = std::abs(x[i + 1]);
    if (b > a && b >= c) {
      const double den = a - 2 * b + c, s = den != 0 ? 0.5 * (a - c) / den : 0.0;
      out.emplace_back((static_cast<double>(i) + s) * dt, b - 0.25 * (a - c) * s);
    }
  }
  return out;
}

TEST(TankFlow, PorousWallFreeDecayMatchesDampingRatio) {
  const double l = 1.73, h = 0.6;
  const double T1 = 2 * kPi / naturalFrequency(1, l, h, kG);
  std::printf("[ MEASURED ] %10s %12s %12s %10s\n", "zeta_1", "mu [s/m]", "zeta_bem", "error");
  for (double zeta : {0.005, 0.01, 0.03}) {
    TankConfig c = rectangularTank(l, h, 21);
    c.dissipation = DissipationMode::kDampingRatio;
    c.damping_ratio = zeta;
    PrescribedTankSimulation sim(c, kG, PrescribedMotion());
    const double k = kPi / l, a = 2e-3;
    sim.setState(sim.flow().initialState([=](double y) { return a * std::cos(k * (y + 0.5 * l)); },
                                         [](double) { return 0.0; }),
                 0.0);
    const int spp = 24;
    std::vector<double> a1;
    for (int i = 0; i <= 5 * spp; ++i) {
      a1.push_back(modeOneAmplitude(sim.state(), l, h));
      if (i < 5 * spp) sim.step(T1 / spp);
    }
    // Least-squares slope of ln|peak| against time: −ζ ω₁ (ζ ≪ 1).
    const auto peaks = absolutePeaks(a1, T1 / spp);
    double st = 0, sy = 0, stt = 0, sty = 0;
    for (const auto& p : peaks) {
      st += p.first, sy += std::log(p.second), stt += p.first * p.first,
          sty += p.first * std::log(p.second);
    }
    const double n = static_cast<double>(peaks.size());
    const double slope = (n * sty - st * sy) / (n * stt - st * st);
    const double zeta_bem = -slope * T1 / (2 * kPi);
    std::printf("[ MEASURED ] %10.4f %12.4e %12.5f %+10.2e\n", zeta, sim.flow().dissipationMu(),
                zeta_bem, zeta_bem / zeta - 1);
    ASSERT_GE(peaks.size(), 8u);
    EXPECT_NEAR(zeta_bem / zeta, 1.0, 0.05) << "zeta " << zeta;
    EXPECT_LT(std::abs(sim.diagnostics().volume_error), 1e-4);
  }
}

TEST(TankFlow, SlowRollMomentEqualsQuasiStaticValue) {
  // Roll about the body origin, tank bottom 0.3 m below it; T = 15 T1, ramped over one period.
  const double l = 1.73, h = 0.6, alpha0 = 0.01;
  TankConfig c = rectangularTank(l, h, 21);
  c.position_B = Eigen::Vector2d(0.0, -0.3);
  const double T1 = 2 * kPi / naturalFrequency(1, l, h, kG), T = 15 * T1;
  PrescribedMotionConfig pm;
  pm.roll.push_back({alpha0, T, -0.5 * kPi});  // α = α0 sin(2πt/T)
  pm.ramp_time_s = T;
  const PrescribedMotion motion(pm);
  PrescribedTankSimulation sim(c, kG, motion);
  RectangularTank ref;
  ref.breadth_m = l;
  ref.depth_m = h;
  ref.bottom_z_B_m = -0.3;
  ref.gravity_m_s2 = kG;
  const int spp = 24;
  const double dt = T1 / spp;
  double worst = 0, peak = 0;
  while (sim.time() < 2 * T) {
    sim.step(dt);
    if (sim.time() > T && static_cast<int>(std::lround(sim.time() / dt)) % 6 == 0) {
      const PlanarMotion m = motion.at(sim.time());
      const double mx = sim.loads().at(m.a)[2];
      const double ref_m = quasiStaticRollMoment(ref, m.q[2]);
      peak = std::max(peak, std::abs(ref_m));
      worst = std::max(worst, std::abs(mx - ref_m));
    }
  }
  std::printf(
      "[ MEASURED ] slow roll alpha0=%.3f T=15 T1: quasi-static moment peak %.4e N m/m "
      "(K = %.4e N m/rad), max deviation %.2f %%\n",
      alpha0, peak, quasiStaticRollMomentCoefficient(ref), 100 * worst / peak);
  EXPECT_LT(worst, 0.02 * peak);
}

TEST(TankFlow, WallPressureForceEqualsMomentumRateNonlinear) {
  // Large sway near resonance (nonlinear): the force integrated from the Φ_t pressure must
  // equal −dP/dt + weight, P = ρ∮Φ n dS the liquid momentum (sway only: tank axes = earth).
  const double l = 1.73, h = 0.6, T = 1.5, A = 0.01;
  TankConfig c = rectangularTank(l, h, 25);
  PrescribedMotionConfig pm;
  pm.sway.push_back({-A, T, 0.0});
  pm.ramp_time_s = T;
  const PrescribedMotion motion(pm);
  PrescribedTankSimulation sim(c, kG, motion);
  const int spp = 48;
  const double dt = T / spp;
  std::vector<double> t, py, pz, fy, fz;
  for (int i = 0; i <= 5 * spp; ++i) {
    if (i >= 3 * spp) {
      const AffineLoad ld = sim.loads();
      const Eigen::Vector3d f = ld.at(motion.at(sim.time()).a);
      const TankDiagnostics d = sim.diagnostics();
      t.push_back(sim.time());
      py.push_back(d.momentum_B.x());
      pz.push_back(d.momentum_B.y());
      fy.push_back(f[0]);
      fz.push_back(f[1]);
    }
    sim.step(dt);
  }
  const double weight = 1000.0 * kG * l * h;
  double worst_y = 0, worst_z = 0, peak_y = 0, peak_z = 0;
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    const double dpy = (py[i + 1] - py[i - 1]) / (2 * dt), dpz = (pz[i + 1] - pz[i - 1]) / (2 * dt);
    peak_y = std::max(peak_y, std::abs(fy[i]));
    peak_z = std::max(peak_z, std::abs(fz[i] + weight));
    worst_y = std::max(worst_y, std::abs(fy[i] + dpy));
    worst_z = std::max(worst_z, std::abs(fz[i] + dpz + weight));
  }
  std::printf(
      "[ MEASURED ] momentum balance, sway A=%.3f T=%.2f, events %d: |F_y + dP_y/dt| max "
      "%.2f %% of peak F_y %.3e N/m; |F_z + dP_z/dt + m g| max %.3e N/m (dynamic F_z peak "
      "%.3e N/m)\n",
      A, T, sim.flow().events().total(), 100 * worst_y / peak_y, peak_y, worst_z, peak_z);
  EXPECT_LT(worst_y, 0.01 * peak_y);
  EXPECT_LT(worst_z, 0.05 * peak_z + 1e-3 * weight);
}

TEST(TankFlow, AStepAboveTheStabilityLimitIsSubSteppedAndMatchesASmallStep) {
  // A shallow tank (l 0.2 m, fill 0.02 m, 33 markers): the shortest wave the markers carry,
  // k = π/Δs, oscillates at ω = √(g k tanh kh) ≈ 70 rad/s, and RK4 needs ω dt ≤ 2√2: the
  // limit is 0.9·2√2/ω ≈ 0.036 s (measured without sub-steps: 0.038 s runs, 0.039 s grows).
  // A step of 0.06 s (T/40 of the forcing) diverged within 0.3 s before the tank sub-stepped.
  TankConfig c = rectangularTank(0.2, 0.02, 33);
  c.height_m = 0.1;
  const double k = kPi / (0.2 / 32), omega = std::sqrt(kG * k * std::tanh(k * 0.02));
  PrescribedTankSimulation probe(c, kG, PrescribedMotion());
  EXPECT_NEAR(probe.flow().stableTimeStep(), 0.9 * 2 * std::sqrt(2.0) / omega, 1e-12);
  PrescribedMotionConfig pm;
  pm.sway.push_back({-0.002, 2.43, 0.0});
  pm.ramp_time_s = 2.43;
  const auto run = [&](double dt, double t_end, TankEvents* ev) {
    PrescribedTankSimulation sim(c, kG, PrescribedMotion(pm));
    const int steps = static_cast<int>(std::lround(t_end / dt));
    for (int i = 0; i < steps; ++i) sim.step(dt);
    *ev = sim.flow().events();
    return sim.state().markers(1, 0) - 0.02;
  };
  TankEvents big, small;
  const double eta_big = run(0.06, 4.8, &big), eta_small = run(0.02, 4.8, &small);
  std::printf("[ MEASURED ] shallow tank at t = 4.8 s: wall elevation %.6e m (dt 0.06 s, %ld "
              "split steps), %.6e m (dt 0.02 s)\n",
              eta_big, big.stability_substeps, eta_small);
  EXPECT_EQ(big.stability_substeps, 80);  // every step split (into 2)
  EXPECT_EQ(small.stability_substeps, 0);
  EXPECT_EQ(big.recoveries, 0);
  EXPECT_GT(std::abs(eta_small), 1e-5);
  EXPECT_NEAR(eta_big, eta_small, 0.005 * std::abs(eta_small));
}

// The breaking absorber (docs/tank_flow.md §Breaking absorber) in a tank at rest without porous
// walls, l 1 m, h 0.5 m, 21 markers, Δt = T1/30: a standing wave ka = 0.1, with or without a
// sharp bump one marker spacing wide. What the absorber removes, ∫ ρ ν φ_n² dS dt, must be
// what the liquid's energy E = ½ρ∮ΦΦ_n + ρg∫Z dA loses.
struct AbsorberRun {
  double lost = 0, absorbed = 0, wave_energy = 0;
  int absorber_steps = 0;
  long substeps = 0;
};
AbsorberRun runWithAbsorber(double strength, double angle, double bump) {
  TankConfig c = rectangularTank(1.0, 0.5, 21);
  c.numerics.breaking_absorber = strength;
  c.numerics.breaking_angle = angle;
  PrescribedTankSimulation sim(c, kG, PrescribedMotion());
  const double k = kPi, a = 0.1 / k, ds = 1.0 / 20, y0 = 0.2;
  sim.setState(sim.flow().initialState(
                   [=](double y) {
                     return a * std::cos(k * (y + 0.5)) +
                            bump * std::exp(-std::pow((y - y0) / ds, 2));
                   },
                   [](double) { return 0.0; }),
               0.0);
  PrescribedTankSimulation calm(rectangularTank(1.0, 0.5, 21), kG, PrescribedMotion());
  const TankDiagnostics dc = calm.diagnostics(), d0 = sim.diagnostics();
  const double e_calm = dc.kinetic_energy_J_m + dc.potential_energy_J_m;
  const double e0 = d0.kinetic_energy_J_m + d0.potential_energy_J_m;
  const double T = 2 * kPi / naturalFrequency(1, 1.0, 0.5, kG);
  for (int i = 0; i < 60; ++i) sim.step(T / 30);
  const TankDiagnostics d1 = sim.diagnostics();
  AbsorberRun r;
  r.lost = e0 - (d1.kinetic_energy_J_m + d1.potential_energy_J_m);
  r.absorbed = sim.flow().absorbedEnergy();
  r.wave_energy = e0 - e_calm;
  r.absorber_steps = sim.flow().events().breaking_absorber;
  r.substeps = sim.flow().events().stability_substeps;
  return r;
}

TEST(TankFlow, TheBreakingAbsorberActsOnlyWhereTheSurfaceKinks) {
  const AbsorberRun smooth = runWithAbsorber(1.0, 0.35, 0.0),
                    bump = runWithAbsorber(1.0, 0.35, 0.02);
  std::printf("[ MEASURED ] breaking absorber, 2 periods: standing wave ka 0.1 flagged in %d "
              "steps; with a 2 cm bump one spacing wide in %d steps, absorbed %.2e J/m\n",
              smooth.absorber_steps, bump.absorber_steps, bump.absorbed);
  EXPECT_EQ(smooth.absorber_steps, 0);  // a resolved wave turns ~0.03 rad per marker
  EXPECT_EQ(smooth.absorbed, 0.0);
  EXPECT_GT(bump.absorber_steps, 0);
  EXPECT_GT(bump.absorbed, 0.0);
}

TEST(TankFlow, TheBreakingAbsorberRemovesTheEnergyItAccountsFor) {
  // breaking_angle 1e-6 flags every curved marker: the absorber acts on the whole wave, so
  // the energy it removes is far above the conservative run's drift.
  const AbsorberRun off = runWithAbsorber(0.0, 1e-6, 0.0), on = runWithAbsorber(0.2, 1e-6, 0.0),
                    strong = runWithAbsorber(5.0, 1e-6, 0.0);
  std::printf(
      "[ MEASURED ] breaking absorber everywhere, standing wave ka 0.1, 2 periods: wave energy "
      "%.4f J/m; off: lost %.2e J/m; c_b 0.2: lost %.4f, absorbed %.4f J/m; c_b 5: lost %.4f, "
      "absorbed %.4f J/m (%ld steps sub-stepped)\n",
      off.wave_energy, off.lost, on.lost, on.absorbed, strong.lost, strong.absorbed,
      strong.substeps);
  EXPECT_EQ(off.absorbed, 0.0);
  EXPECT_LT(std::abs(off.lost), 2e-3 * off.wave_energy);
  EXPECT_GT(on.absorbed, 0.1 * on.wave_energy);
  // The account closes to the drift of the conservative run plus the O(Δs²) of the lumped
  // surface quadrature of ∫ ρ ν φ_n² dS.
  EXPECT_NEAR(on.lost, on.absorbed, 0.02 * on.absorbed);
  // ν k Δt = 5·√(gπ/Δs)·T1/30 ≈ 5 > 2.5: stable only because the step is split
  // (stableTimeStep includes the absorber); the wave is then nearly all absorbed.
  EXPECT_GT(strong.substeps, 0);
  EXPECT_GT(strong.absorbed, 0.5 * strong.wave_energy);
  EXPECT_NEAR(strong.lost, strong.absorbed, 0.02 * strong.absorbed);
}

// The energy budget (docs/tank_flow.md §Energy budget): the liquid's energy E = ½ρ∮ΦΦ_n +
// ρg∫Z dA changes by the walls' work, ∫∫ −p ∂Φ/∂n dS dt with the stages' RK4 weights. The
// tank of config/prescribed_tank.yaml (l 1.73 m, h 0.6 m) swayed A = 1 cm at T = 1.3 s, no
// porous walls, 10 s at T/26: the largest |ΔE − W| over the run against the largest |ΔE|.
double energyBudgetResidual(int markers, double zeta, double* swing) {
  TankConfig c = rectangularTank(1.73, 0.6, markers);
  c.dissipation = DissipationMode::kDampingRatio;
  c.damping_ratio = zeta;
  PrescribedMotionConfig pm;
  pm.sway.push_back({-0.01, 1.3, 0.0});
  PrescribedTankSimulation sim(c, kG, PrescribedMotion(pm));
  const TankDiagnostics d0 = sim.diagnostics();
  const double e0 = d0.kinetic_energy_J_m + d0.potential_energy_J_m;
  double worst = 0;
  *swing = 0;
  for (int i = 0; i < 200; ++i) {
    sim.step(0.05);
    const TankDiagnostics d = sim.diagnostics();
    const double de = d.kinetic_energy_J_m + d.potential_energy_J_m - e0;
    *swing = std::max(*swing, std::abs(de));
    worst = std::max(worst, std::abs(de - sim.flow().wallWork()));
  }
  return worst;
}

TEST(TankFlow, TheLiquidsEnergyChangesByTheWallsWork) {
  double swing25 = 0, swing49 = 0, swing_porous = 0;
  const double r25 = energyBudgetResidual(25, 0.0, &swing25);
  const double r49 = energyBudgetResidual(49, 0.0, &swing49);
  const double r_porous = energyBudgetResidual(25, 0.01, &swing_porous);
  std::printf("[ MEASURED ] energy budget, forced sway A 1 cm T 1.3 s, 10 s: max |dE - W| = "
              "%.3e J/m (25 markers), %.3e J/m (49) of a swing of %.3f J/m; porous walls "
              "zeta 1 %%: %.3e J/m (the pressure neglects dq_d/dt)\n",
              r25, r49, swing25, r_porous);
  EXPECT_GT(swing25, 1.0);
  EXPECT_LT(r25, 1e-2 * swing25);
  EXPECT_LT(r49, 1e-2 * swing49);
  // It is discretisation error: it falls with the marker spacing like Δs² (the lumped wall
  // quadrature of the power; 0.5 would be first order).
  EXPECT_LT(r49, 0.35 * r25);
}

TEST(TankFlow, AFailedAttemptsNonFiniteWallPressureDoesNotFailTheRedoneStep) {
  // The porous-wall leakage of a stage uses the previous stage's wall pressure. A failed
  // attempt can leave it non-finite; the redone step (after restore and smoothing) must not
  // fail on it again. Before, every recovery of the default barge at H 0.2 m, T 2.4 s failed
  // with "a known boundary value is not finite" and the run stopped at t = 27.5 s (now 31 s).
  TankConfig c = rectangularTank(1.73, 0.6, 21);
  c.dissipation = DissipationMode::kMu;
  c.mu_s_m = 1e-3;
  PrescribedTankSimulation sim(c, kG, PrescribedMotion());
  TankFlow::Checkpoint cp = sim.flow().checkpoint();
  cp.attempt.wall_dynamic_pressure.setConstant(std::numeric_limits<double>::quiet_NaN());
  sim.flow().restore(cp);
  TankStateRate rate;
  const TankFrame frame(PlanarMotion(), c.position_B);
  ASSERT_NO_THROW(sim.flow().evaluate(sim.state(), frame, &rate));
  EXPECT_TRUE(rate.markers.allFinite());
  EXPECT_TRUE(rate.phi.allFinite());
}

TEST(TankFlow, ASolutionBeyondThePhysicalKineticEnergyIsRefused) {
  // Φ = A cos(k (y + l/2)) on a flat surface (first mode, k = π/l) carries the kinetic energy
  // ½ρ∫ΦΦ_n dy = ρ A² k tanh(kh) l / 4 (the mode's Dirichlet-to-Neumann factor k tanh kh). A
  // stage whose liquid holds more than 2 m g H relative to the tank is refused: at half the
  // limit it solves, at twice it throws naming the tank. (A diverging step accepted with
  // 10⁴–10⁶ J/m and forces of 10⁶ N/m, as in violent runs (docs/robustness.md), is refused so.)
  const double l = 1.73, h = 0.6;
  TankConfig c = rectangularTank(l, h, 33);
  c.height_m = 1.0;
  PrescribedTankSimulation sim(c, kG, PrescribedMotion());
  const double k = kPi / l, mass = 1000.0 * l * h, limit = 2.0 * mass * kG * c.height_m;
  const TankFrame frame(PlanarMotion(), c.position_B);
  for (const double fraction : {0.5, 2.0}) {
    const double amp = std::sqrt(4.0 * fraction * limit / (1000.0 * k * std::tanh(k * h) * l));
    const TankState s = sim.flow().initialState(
        [](double) { return 0.0; }, [=](double y) { return amp * std::cos(k * (y + 0.5 * l)); });
    TankStateRate r;
    if (fraction < 1) {
      ASSERT_NO_THROW(sim.flow().evaluate(s, frame, &r));
      const double ke = sim.flow().diagnostics(s, frame).kinetic_energy_J_m;
      EXPECT_NEAR(ke, fraction * limit, 0.01 * fraction * limit);
    } else {
      try {
        sim.flow().evaluate(s, frame, &r);
        FAIL() << "expected the stage to be refused";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("tank 'tank': the liquid's kinetic energy"),
                  std::string::npos)
            << e.what();
      }
    }
  }
}

TEST(TankFlow, ASolutionThatLostOrGainedLiquidIsRefused) {
  // The flat surface raised by δ holds l(h + δ) against the reference l h: a relative volume
  // error δ/h, exact on the node polygon. Within numerics.volume_tolerance (1 %) it solves, at
  // ±2 % it throws naming the tank and the volume; a steep resolved standing wave (ka = 0.3)
  // whose volume is right passes (its polygon area is within 1e-3 of the spline's).
  const double l = 1.73, h = 0.6, k = kPi / l;
  TankConfig c = rectangularTank(l, h, 33);
  c.height_m = 1.0;
  PrescribedTankSimulation sim(c, kG, PrescribedMotion());
  const TankFrame frame(PlanarMotion(), c.position_B);
  const auto zero = [](double) { return 0.0; };
  for (const double error : {0.005, -0.005, 0.02, -0.02}) {
    const TankState s = sim.flow().initialState([=](double) { return error * h; }, zero);
    TankStateRate r;
    if (std::abs(error) < c.numerics.volume_tolerance) {
      EXPECT_NO_THROW(sim.flow().evaluate(s, frame, &r)) << error;
      continue;
    }
    try {
      sim.flow().evaluate(s, frame, &r);
      ADD_FAILURE() << "expected the stage with volume error " << error << " to be refused";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("tank 'tank': the stage's liquid volume"),
                std::string::npos)
          << e.what();
    }
  }
  const TankState steep = sim.flow().initialState(
      [=](double y) { return 0.3 / k * std::cos(k * (y + 0.5 * l)); }, zero);
  TankStateRate r;
  EXPECT_NO_THROW(sim.flow().evaluate(steep, frame, &r));
}

TEST(TankFlow, ViolentResonantSloshingIsReportedNotFatal) {
  // Sway at the first natural period with 3 cm amplitude: the potential-flow model reaches
  // its limits (steep crests, roof contact). The run must continue, count the events, and
  // keep the volume.
  const double l = 1.73, h = 0.6;
  TankConfig c = rectangularTank(l, h, 25);
  c.height_m = 0.8;
  const double T1 = 2 * kPi / naturalFrequency(1, l, h, kG);
  PrescribedMotionConfig pm;
  pm.sway.push_back({-0.03, T1, 0.0});
  PrescribedTankSimulation sim(c, kG, PrescribedMotion(pm));
  double max_eta = 0;
  EXPECT_NO_THROW({
    for (int i = 0; i < 12 * 24; ++i) {
      sim.step(T1 / 24);
      max_eta = std::max({max_eta, std::abs(sim.state().markers(1, 0) - h),
                          std::abs(sim.state().markers(1, 24) - h)});
    }
  });
  const TankEvents& ev = sim.flow().events();
  const TankDiagnostics d = sim.diagnostics();
  std::printf(
      "[ MEASURED ] resonant sway A=0.03 m, 12 periods: max wall elevation %.3f m, events: "
      "roof %d, wall %d, steep %d, overturning %d, stage clips %d, recoveries %d "
      "(breaking %d), first at t = %.2f s; volume error %.2e\n",
      max_eta, ev.roof_contact, ev.wall_crossing, ev.steep_crest, ev.overturning, ev.stage_clip,
      ev.recoveries, ev.breaking_dissipation, ev.first_event_time_s, d.volume_error);
  EXPECT_GT(ev.total(), 0);
  EXPECT_GT(ev.first_event_time_s, 0.0);
  EXPECT_LT(std::abs(d.volume_error), 0.01);
  for (int i = 0; i < sim.state().markers.cols(); ++i)
    EXPECT_TRUE(std::isfinite(sim.state().phi[i]));
}

TEST(TankFlow, ChamferedTankConvergesAndConservesVolume) {
  // LNG-style lower chamfers: no closed-form frequency, so self-convergence: the first-mode
  // period with 17 and 33 markers must agree to 0.1 %; volume kept to 1e-5.
  const double l = 1.73, h = 0.6;
  double periods[2];
  int idx = 0;
  for (int nodes : {17, 33}) {
    TankConfig c = rectangularTank(l, h, nodes);
    c.lower_chamfer.width_m = 0.25;
    c.lower_chamfer.height_m = 0.25;
    double dt;
    PrescribedTankSimulation* sim = nullptr;
    const auto wall = freeOscillation(c, 1, 1e-3, 2.2, 30, &dt, &sim);
    std::unique_ptr<PrescribedTankSimulation> owner(sim);
    periods[idx++] = measuredPeriod(wall, dt);
    EXPECT_LT(std::abs(sim->diagnostics().volume_error), 1e-5);
  }
  const double T_rect = 2 * kPi / naturalFrequency(1, l, h, kG);
  std::printf(
      "[ MEASURED ] chamfered tank (0.25 m x 0.25 m): T1 = %.5f s (17 markers), %.5f s "
      "(33), rectangular %.5f s\n",
      periods[0], periods[1], T_rect);
  EXPECT_NEAR(periods[0] / periods[1], 1.0, 1e-3);
  EXPECT_GT(periods[1], T_rect);  // less liquid near the walls: a softer first mode
}

TEST(TankFlow, ChamferedTankDampingRatioIsCalibrated) {
  // No closed form for a chamfered tank: μ is calibrated at construction by a free decay; an
  // independent decay run (other amplitude, mode-1 projection, 6 periods) must measure ζ₁.
  const double l = 1.73, h = 0.6, zeta = 0.02;
  TankConfig c = rectangularTank(l, h, 17);
  c.lower_chamfer.width_m = 0.25;
  c.lower_chamfer.height_m = 0.25;
  c.dissipation = DissipationMode::kDampingRatio;
  c.damping_ratio = zeta;
  PrescribedTankSimulation sim(c, kG, PrescribedMotion());
  const double rect_mu = porousWallCoefficientForDampingRatio(zeta, l, h, kG);
  const double k = kPi / l, a = 4e-3;
  sim.setState(sim.flow().initialState([=](double y) { return a * std::cos(k * (y + 0.5 * l)); },
                                       [](double) { return 0.0; }),
               0.0);
  const double T1 = 1.673;  // ChamferedTankConvergesAndConservesVolume
  const int spp = 24;
  std::vector<double> a1;
  for (int i = 0; i <= 6 * spp; ++i) {
    a1.push_back(modeOneAmplitude(sim.state(), l, h));
    if (i < 6 * spp) sim.step(T1 / spp);
  }
  const auto peaks = absolutePeaks(a1, T1 / spp);
  const double zeta_bem = std::log(peaks.front().second / peaks.back().second) /
                          (2 * kPi / T1 * (peaks.back().first - peaks.front().first));
  std::printf(
      "[ MEASURED ] chamfered tank zeta_1 target %.4f: calibrated mu %.4e s/m (rectangular "
      "formula %.4e), measured zeta %.5f (%+.2f %%)\n",
      zeta, sim.flow().dissipationMu(), rect_mu, zeta_bem, 100 * (zeta_bem / zeta - 1));
  EXPECT_NEAR(zeta_bem / zeta, 1.0, 0.05);
}

TEST(TankFlow, BallastPumpDeliversTheIntegratedFlow) {
  // Q = 0.02 m²/s for 3 s, then 2 s without, while the tank sways 1 cm at T = 1.3 s: the BEM
  // liquid area must grow by ∫Q dt = 0.06 m² and the mean free-surface level by 0.06 / l.
  // (For a tank at rest the flow Φ = −(Q/l) z is reproduced exactly by the cubic panels.)
  const double l = 1.73, h = 0.6, Q = 0.02;
  PrescribedMotionConfig pm;
  pm.sway.push_back({-0.01, 1.3, 0.0});
  pm.ramp_time_s = 1.3;
  PrescribedTankSimulation sim(rectangularTank(l, h, 21), kG, PrescribedMotion(pm));
  const double v0 = sim.diagnostics().volume_m2;
  const double dt = 0.05;
  for (int i = 0; i < 100; ++i) {
    sim.flow().setInflow(i < 60 ? Q : 0.0);
    sim.step(dt);
  }
  const TankDiagnostics d = sim.diagnostics();
  double mean_z = 0;  // trapezoid mean of the surface height over the breadth
  for (int i = 1; i < sim.state().markers.cols(); ++i)
    mean_z += 0.5 * (sim.state().markers(1, i) + sim.state().markers(1, i - 1)) *
              (sim.state().markers(0, i) - sim.state().markers(0, i - 1));
  mean_z /= l;
  std::printf(
      "[ MEASURED ] ballast: pumped %.6f m^2 (integral of Q: %.6f), BEM volume change "
      "%.6f m^2 (rel %.1e), mean level %+.6f m (expected %+.6f), volume_error %.1e\n",
      sim.flow().pumpedVolume(), 3 * Q, d.volume_m2 - v0, (d.volume_m2 - v0) / (3 * Q) - 1,
      mean_z - h, 3 * Q / l, d.volume_error);
  EXPECT_NEAR(sim.flow().pumpedVolume(), 3 * Q, 1e-12);
  EXPECT_NEAR((d.volume_m2 - v0) / (3 * Q), 1.0, 1e-3);
  EXPECT_NEAR(mean_z - h, 3 * Q / l, 1e-4);
  EXPECT_LT(std::abs(d.volume_error), 1e-4);
}

TEST(TankFlow, BallastPumpRefusesToOverfillOrEmpty) {
  // Side walls 0.55 m, fill 0.5 m: filling stops once the calm-equivalent depth reaches
  // 0.55 − 2 % of 0.55 = 0.539 m, i.e. after 0.039 m² (to within one step's Q·dt).
  TankConfig c = rectangularTank(1.0, 0.5, 17);
  c.height_m = 0.55;
  PrescribedTankSimulation sim(c, kG, PrescribedMotion());
  const double Q = 0.05, dt = 0.05;
  int refused_at = -1;
  for (int i = 0; i < 40; ++i) {
    if (sim.flow().setInflow(Q) == 0.0 && refused_at < 0) refused_at = i;
    sim.step(dt);
  }
  std::printf("[ MEASURED ] ballast limit: pumping refused after %.4f m^2 (limit 0.039 m^2)\n",
              sim.flow().pumpedVolume());
  EXPECT_GT(refused_at, 0);
  EXPECT_NEAR(sim.flow().pumpedVolume(), 0.039, Q * dt);
  EXPECT_EQ(sim.flow().events().ballast_limit, 1);  // counted once per refusal episode
  EXPECT_EQ(sim.flow().setInflow(-Q), -Q);          // pumping out is allowed
}

TEST(TankFlow, BallastPumpStopsWhenALiquidWallDriesInAHeeledTank) {
  // Fill 0.1 m in a 1 m tank, the free surface tilted by 0.15 rad relative to the tank (a
  // heeled vessel at rest): the contact at the lower wall is 0.1 − 0.5 tan 0.15 = 0.024 m
  // deep while the calm-equivalent depth is 0.1 m. Emptying is refused from the state (2 % of
  // the 1 m side wall = 0.02 m is reached first at that wall), not from the calm depth.
  TankConfig c = rectangularTank(1.0, 0.1, 17);
  c.height_m = 1.0;
  TankFlow flow(c, kG);
  const double slope = std::tan(0.15);
  const TankState tilted = flow.initialState([&](double y) { return -slope * y; },
                                             [](double) { return 0.0; });
  flow.setReferenceVolume(tilted);  // as the drivers do: the calm-equivalent depth is 0.1 m
  const double lowest = std::min(tilted.markers(1, 0), tilted.markers(1, 16));
  EXPECT_NEAR(lowest, 0.1 - 0.5 * slope, 1e-9);
  EXPECT_EQ(flow.setInflow(-0.01), -0.01);  // calm-equivalent depth alone: allowed
  // Deeper tilt: the lower contact at 0.1 − 0.5 tan 0.17 = 0.0143 m < 0.02 m.
  const TankState drier = flow.initialState([&](double y) { return -std::tan(0.17) * y; },
                                            [](double) { return 0.0; });
  EXPECT_EQ(flow.setInflow(-0.01, tilted), -0.01);  // 0.024 m: still above the margin
  EXPECT_EQ(flow.setInflow(-0.01, drier), 0.0);     // refused
  EXPECT_EQ(flow.events().ballast_limit, 1);
  EXPECT_EQ(flow.setInflow(0.01, drier), 0.01);     // filling is allowed
}

}  // namespace
}  // namespace svs
