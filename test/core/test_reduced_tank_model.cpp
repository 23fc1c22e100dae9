// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// The reduced tank model (the fallback of a tank whose BEM cannot continue) against linear
// sloshing theory (docs/linear_sloshing.md) and against the fully nonlinear BEM at small
// amplitude.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"
#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"
#include "sloshing_vessel_sim/core/tank/reduced_tank_model.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;

TankConfig referenceTank() {
  TankConfig c;
  c.breadth_m = 1.73;
  c.height_m = 1.0;
  c.fill_depth_m = 0.6;
  c.position_B = Eigen::Vector2d(0.0, -0.3);
  c.numerics.free_surface_nodes = 25;
  return c;
}

RectangularTank analytic(const TankConfig& c) {
  RectangularTank t;
  t.breadth_m = c.breadth_m;
  t.depth_m = c.fill_depth_m;
  t.bottom_y_B_m = c.position_B.x();
  t.bottom_z_B_m = c.position_B.y();
  t.density_kg_m3 = c.liquid_density_kg_m3;
  t.gravity_m_s2 = kG;
  return t;
}

// One RK4 step of the reduced model under a prescribed motion.
void rk4(const ReducedTankModel& m, const PrescribedMotion& motion, double t, double dt,
         ReducedTankModel::State* x) {
  const auto f = [&](double tt, const ReducedTankModel::State& xx) {
    return m.rate(xx, motion.at(tt));
  };
  const ReducedTankModel::State k1 = f(t, *x);
  const ReducedTankModel::State k2 = f(t + 0.5 * dt, *x + 0.5 * dt * k1);
  const ReducedTankModel::State k3 = f(t + 0.5 * dt, *x + 0.5 * dt * k2);
  const ReducedTankModel::State k4 = f(t + dt, *x + dt * k3);
  *x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
}

TEST(ReducedTankModel, MassesAddUpToTheLiquidAndTheFrozenSurfaceIsTheHighFrequencyMass) {
  const TankConfig c = referenceTank();
  TankFlow flow(c, kG);
  const ReducedTankModel m(&flow, c.calmLiquidArea());
  const LinearTankModes modes(analytic(c), 50);
  double sum = 0;
  for (int i = 0; i < ReducedTankModel::kModes; ++i) {
    sum += m.modalMass(i);
    EXPECT_NEAR(m.frequency(i), modes.frequency(i), 1e-12 * modes.frequency(i));
  }
  const double m_l = 1000.0 * c.breadth_m * c.fill_depth_m;
  const double frozen = -m.frozenInertia()(0, 0);
  std::printf("[ MEASURED ] frozen-surface sway mass %.3f kg/m (analytic %.3f), + modal masses "
              "%.3f of m_l %.1f\n",
              frozen, modes.highFrequencySwayMass(), (frozen + sum) / m_l, m_l);
  EXPECT_NEAR(frozen, modes.highFrequencySwayMass(), 2e-3 * m_l);  // the BEM's own accuracy
  EXPECT_NEAR(frozen + sum, m_l, 3e-3 * m_l);                     // + 8-mode truncation
  EXPECT_NEAR(-m.frozenInertia()(1, 1), m_l, 1e-3 * m_l);         // heave: all of the liquid
}

TEST(ReducedTankModel, StaticHeelGivesTheQuasiStaticMoment) {
  // At a small steady heel the modes sit at ξ_n = −g sin α / ω_n² and the load is the weight of
  // the liquid with its free surface level: M(α) of docs/linear_sloshing.md (weight shift and
  // the free-surface part ρ g l³/12 α), F_y = 0, F_z = −m g.
  const TankConfig c = referenceTank();
  TankFlow flow(c, kG);
  const ReducedTankModel m(&flow, c.calmLiquidArea());
  const double alpha = 0.02;
  ReducedTankModel::State x = ReducedTankModel::State::Zero();
  for (int i = 0; i < ReducedTankModel::kModes; ++i)
    x[i] = -kG * std::sin(alpha) / (m.frequency(i) * m.frequency(i));
  PlanarMotion pose;
  pose.q[2] = alpha;
  const AffineLoad l = m.loads(x, pose);
  const RectangularTank t = analytic(c);
  const double ref = quasiStaticRollMoment(t, alpha), ref0 = quasiStaticRollMoment(t, 0.0);
  std::printf("[ MEASURED ] heel 0.02 rad: moment change %.4f N m/m, quasi-static %.4f\n",
              l.f0.z() - ref0, ref - ref0);
  EXPECT_NEAR(l.f0.z() - ref0, ref - ref0, 2e-3 * std::abs(ref - ref0));
  EXPECT_NEAR(l.f0.x(), 0.0, 1e-9 * m.liquidMass() * kG);
  EXPECT_NEAR(l.f0.y(), -m.liquidMass() * kG, 1e-9 * m.liquidMass() * kG);
  EXPECT_TRUE(m.rate(x, pose).norm() < 1e-12);  // at rest
}

TEST(ReducedTankModel, SteadySwayForceIsTheEffectiveMassOfLinearTheory) {
  // Prescribed sway y = A sin ωt through the first mode (ω = 0.8 ω_1 and 1.2 ω_1) with porous
  // damping: after the transient, F_y = −M(ω) ÿ with M(ω) = m_l + 2ρ Σ P_n ω²/(k_n²(ω_n² − ω² +
  // 2iξ_n ω_n ω)) (LinearTankModes::swayEffectiveMass, 50 modes, the same ξ_n).
  TankConfig c = referenceTank();
  c.dissipation = DissipationMode::kMu;
  c.mu_s_m = 0.02;
  TankFlow flow(c, kG);
  const ReducedTankModel m(&flow, c.calmLiquidArea());
  LinearTankModes modes(analytic(c), 50);
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(modes.size());
  for (int i = 0; i < modes.size(); ++i)
    xi[i] = i < ReducedTankModel::kModes
                ? m.dampingRatio(i)
                : porousWallDampingRatio(2 * i + 1, c.breadth_m, c.fill_depth_m, c.mu_s_m, kG);
  modes.setDampingRatios(xi);
  EXPECT_GT(m.dampingRatio(0), 0.02);
  for (const double ratio : {0.8, 1.2}) {
    const double w = ratio * m.frequency(0), T = 2 * kPi / w, A = 1e-3;
    PrescribedMotionConfig pm;
    pm.sway.push_back({A, T, -0.5 * kPi});  // A cos(ωt − π/2) = A sin ωt
    const PrescribedMotion motion(pm);
    ReducedTankModel::State x = ReducedTankModel::State::Zero();
    const int spp = 200, periods = 80;
    const double dt = T / spp;
    std::complex<double> fit = 0;
    for (int i = 0; i < periods * spp; ++i) {
      const double t = i * dt;
      if (i >= (periods - 20) * spp) {
        const PlanarMotion mo = motion.at(t);
        const double fy = m.loads(x, mo).at(mo.a).x();
        fit += fy * std::exp(std::complex<double>(0, -w * t)) * (2.0 / (20 * spp));
      }
      rk4(m, motion, t, dt, &x);
    }
    // ÿ = −Aω² sin ωt = Re[i A ω² e^{iωt}]: F_y = Re[−M i A ω² e^{iωt}].
    const std::complex<double> ref = -modes.swayEffectiveMass(w) * std::complex<double>(0, A * w * w);
    std::printf("[ MEASURED ] sway at %.1f w1: F_y amplitude %.5f N/m, phase %.5f; linear theory "
                "%.5f, %.5f\n",
                ratio, std::abs(fit), std::arg(fit), std::abs(ref), std::arg(ref));
    EXPECT_NEAR(std::abs(fit - ref), 0.0, 5e-3 * std::abs(ref));
  }
}

TEST(ReducedTankModel, ForcedRollLoadAgreesWithTheBemAtSmallAmplitude) {
  // Roll α = α0 sin ωt about the body origin 0.3 m above the tank bottom, ω = 0.7 ω_1,
  // α0 = 0.01 rad: the nonlinear BEM and the reduced model from the same calm start give the
  // same sway force and roll moment (linear regime), within the BEM's discretisation and the
  // modal truncation.
  const TankConfig c = referenceTank();
  TankFlow flow_for_model(c, kG);
  const ReducedTankModel m(&flow_for_model, c.calmLiquidArea());
  const double w = 0.7 * m.frequency(0), T = 2 * kPi / w;
  PrescribedMotionConfig pm;
  pm.roll.push_back({0.01, T, -0.5 * kPi});
  pm.ramp_time_s = T;
  const PrescribedMotion motion(pm);
  PrescribedTankSimulation bem(c, kG, motion);
  ReducedTankModel::State x = ReducedTankModel::State::Zero();
  const int spp = 40, periods = 6;
  const double dt = T / spp;
  double worst_fy = 0, worst_mx = 0, peak_fy = 0, peak_mx = 0;
  const double m0 = quasiStaticRollMoment(analytic(c), 0.0);
  for (int i = 1; i <= periods * spp; ++i) {
    for (int s = 0; s < 4; ++s) rk4(m, motion, (i - 1) * dt + s * dt / 4, dt / 4, &x);
    bem.step(dt);
    const PlanarMotion mo = motion.at(i * dt);
    const Eigen::Vector3d fr = m.loads(x, mo).at(mo.a), fb = bem.loads().at(mo.a);
    worst_fy = std::max(worst_fy, std::abs(fr.x() - fb.x()));
    worst_mx = std::max(worst_mx, std::abs(fr.z() - fb.z()));
    peak_fy = std::max(peak_fy, std::abs(fb.x()));
    peak_mx = std::max(peak_mx, std::abs(fb.z() - m0));
  }
  std::printf("[ MEASURED ] forced roll 0.01 rad at 0.7 w1, 6 periods: reduced vs BEM F_y %.3e of "
              "peak %.4f N/m, M_x %.3e of peak %.4f N m/m\n",
              worst_fy / peak_fy, peak_fy, worst_mx / peak_mx, peak_mx);
  EXPECT_LT(worst_fy, 0.01 * peak_fy);
  EXPECT_LT(worst_mx, 0.01 * peak_mx);
}

}  // namespace
}  // namespace svs

namespace svs {
namespace {

TEST(ReducedTankModel, TheSurfaceItHandsBackCarriesItsEnergyToTheBem) {
  // A first-mode wave at its crossing (all kinetic) and at its crest (all potential), handed
  // to the BEM as markers and Φ: the BEM's kinetic energy ½ρ∮ΦΦ_n and the elevation match the
  // model's. Then the BEM's projection gives the model state back.
  const TankConfig c = referenceTank();
  TankFlow flow(c, kG);
  const ReducedTankModel m(&flow, c.calmLiquidArea());
  ReducedTankModel::State x = ReducedTankModel::State::Zero();
  const double a = 0.02;  // wall amplitude [m]
  const double p1 = 4 * std::tanh(kPi / c.breadth_m * c.fill_depth_m) / kPi;  // P_1 = 4 tanh/(kl)
  x[ReducedTankModel::kModes] = -a * m.frequency(0) / p1;  // β̇_1 = a ω_1
  const PlanarMotion rest;
  const TankState s = m.surface(x, rest, flow.numMarkers());
  TankStateRate r;
  const TankFrame frame(rest, c.position_B);
  flow.setReferenceVolume(s);
  flow.evaluate(s, frame, &r);
  const TankDiagnostics d = flow.diagnostics(s, frame);
  std::printf("[ MEASURED ] first mode handed back: BEM kinetic energy %.5f J/m, model %.5f\n",
              d.kinetic_energy_J_m, m.energy(x));
  EXPECT_NEAR(d.kinetic_energy_J_m, m.energy(x), 0.01 * m.energy(x));
  const ReducedTankModel::State back = m.project(s, rest);
  EXPECT_NEAR(back[ReducedTankModel::kModes], x[ReducedTankModel::kModes],
              0.01 * std::abs(x[ReducedTankModel::kModes]));
}

// docs/openfoam_comparison.md's resonant cases: l 1.73 m, H 1 m, h 0.6 m, 33 markers, no
// damping, sway of amplitude A at T = 1.668 s (T1), ramp 2T, Δt = 0.025 s. A run gives the
// largest |F_y| of the rows (a row whose loads fail the physical-state checks counts as
// unsolved) and the time on the reduced model.
struct ForcedRun {
  double max_fy = 0, max_fy_reduced = 0, reduced_time = 0;
  int unsolved = 0;  // a step can end in a state only the next step finds unsolvable
};

TankConfig resonantForcedTank() {
  TankConfig c;
  c.name = "tank1";
  c.breadth_m = 1.73;
  c.height_m = 1.0;
  c.fill_depth_m = 0.6;
  c.numerics.free_surface_nodes = 33;
  return c;
}

PrescribedMotion resonantForcedSway(double amplitude) {
  PrescribedMotionConfig pm;
  pm.sway.push_back({amplitude, 1.668, -0.5 * kPi});
  pm.ramp_time_s = 3.336;
  return PrescribedMotion(pm);
}

ForcedRun runForced(PrescribedTankSimulation* sim, const PrescribedMotion& motion, int steps) {
  ForcedRun r;
  for (int i = 0; i < steps; ++i) {
    sim->step(0.025);
    double fy = 0;
    try {
      fy = sim->loads().at(motion.at(sim->time()).a).x();
    } catch (const std::runtime_error&) {
      ++r.unsolved;
      continue;
    }
    EXPECT_TRUE(std::isfinite(fy)) << "t = " << sim->time();
    r.max_fy = std::max(r.max_fy, std::abs(fy));
    if (sim->onReducedModel()) {
      r.max_fy_reduced = std::max(r.max_fy_reduced, std::abs(fy));
      r.reduced_time += 0.025;
    }
  }
  return r;
}

}  // namespace

TEST(TankFallback, TheVolumeCheckCarriesTheResonantForcedTankOnItsBem) {
  // The resonant forced case with the defaults: the stages whose folding surface enclosed more
  // or less liquid than the tank holds are refused and recovered (numerics.volume_tolerance),
  // so the BEM carries all 20 s (before the check it could not continue at 9.125 s), and its
  // force stays below interFoam's largest |F_y| of the case (6592 N/m, slams included).
  const PrescribedMotion motion = resonantForcedSway(0.03);
  PrescribedTankSimulation sim(resonantForcedTank(), kG, motion);
  const ForcedRun r = runForced(&sim, motion, 800);
  std::printf("[ MEASURED ] forced resonant sway A 3 cm, defaults: %zu model switch(es), %d "
              "recoveries, %d roof contacts, max |F_y| %.0f N/m (interFoam 6592), volume error "
              "%.2e\n",
              sim.flow().modelSwitches().size(), sim.flow().events().recoveries,
              sim.flow().events().roof_contact, r.max_fy, sim.diagnostics().volume_error);
  EXPECT_TRUE(sim.flow().modelSwitches().empty());
  EXPECT_GT(sim.flow().events().recoveries, 0);  // the check acted
  EXPECT_LT(r.max_fy, 6592.0);
  EXPECT_GT(r.max_fy, 1500.0);  // a resonant slosh (interFoam's first harmonic: 4040 N/m)
  EXPECT_EQ(r.unsolved, 0);
}

TEST(TankFallback, AForcedTankWhoseBemCannotGoOnContinuesOnItsReducedModel) {
  // The resonant forced case at A = 4 cm, 24 s: the BEM cannot continue at about 17 s even with
  // the physical-state checks' recoveries. With `fallback: stop` that is an error naming the
  // tank; by default the tank goes on on its reduced model, the switch in its log with the time
  // and the reason, and the force stays that of a liquid in this tank: on the reduced model below
  // interFoam's largest |F_y| of the same case, 6787 N/m (docs/openfoam_comparison.md,
  // resonant_sway_a4), and on the BEM within the liquid-load bound m (g + |a|) (its one spike
  // above interFoam, −9573 N/m at 11.65 s, is a roof-clip artefact, reported there).
  const TankConfig c = resonantForcedTank();
  const PrescribedMotion motion = resonantForcedSway(0.04);
  TankConfig stop = c;
  stop.fallback = TankFallbackMode::kStop;
  PrescribedTankSimulation stopping(stop, kG, motion);
  double stopped_at = -1;
  try {
    for (int i = 0; i < 960; ++i) stopping.step(0.025);
  } catch (const std::runtime_error& e) {
    stopped_at = stopping.time();
    EXPECT_NE(std::string(e.what()).find("tank 'tank1'"), std::string::npos) << e.what();
  }
  ASSERT_GT(stopped_at, 5.0);
  PrescribedTankSimulation sim(c, kG, motion);
  const ForcedRun r = runForced(&sim, motion, 960);
  const std::vector<TankModelSwitch>& log = sim.flow().modelSwitches();
  ASSERT_FALSE(log.empty());
  std::printf("[ MEASURED ] fallback, forced resonant sway A 4 cm: BEM stops at %.3f s; switched "
              "at %.3f s, %zu switch(es), %.2f s on the reduced model; max |F_y| %.0f N/m (on the "
              "reduced model %.0f; interFoam 6787), %d unsolvable row(s)\n",
              stopped_at, log.front().time_s, log.size(), r.reduced_time, r.max_fy,
              r.max_fy_reduced, r.unsolved);
  EXPECT_TRUE(log.front().to_reduced);
  EXPECT_NEAR(log.front().time_s, stopped_at, 0.05);
  EXPECT_NE(log.front().reason.find("tank 'tank1'"), std::string::npos) << log.front().reason;
  EXPECT_GT(r.reduced_time, 5.0);
  EXPECT_GT(r.max_fy_reduced, 1000.0);  // the liquid still sloshes
  EXPECT_LT(r.max_fy_reduced, 6787.0);
  const double mass = 1000.0 * c.breadth_m * c.fill_depth_m;
  const double a_max = 0.04 * std::pow(2 * kPi / 1.668, 2);  // the sway's peak acceleration
  EXPECT_LT(r.max_fy, mass * (kG + a_max));
  EXPECT_LE(r.unsolved, 1);  // the state the switch replaced
}

}  // namespace svs
