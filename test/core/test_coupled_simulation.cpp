// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Coupled body + tank dynamics against closed-form oscillators and linear sloshing theory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "sloshing_vessel_sim/core/body/planar_motion.hpp"
#include "sloshing_vessel_sim/core/coupling/coupled_simulation.hpp"
#include "sloshing_vessel_sim/core/hull/hydrostatics.hpp"
#include "sloshing_vessel_sim/core/hull/wetted_surface.hpp"
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;

// Holds the body in heave (a buoyancy-like constant plus a stiff spring) so sway/roll tests
// do not fall: F_z = m_total g − k_z z − c_z ż.
BodyLoad heaveSupport(double total_mass, double kz, double cz) {
  return [=](double, const PlanarMotion& m) {
    return Eigen::Vector3d(0.0, total_mass * kG - kz * m.q[1] - cz * m.v[1], 0.0);
  };
}

// Max error over 5 periods of the moored body's free decay, against the closed form.
double dampedSwayError(int steps_per_period) {
  RigidBodyConfig b;
  b.mass_kg_m = 2000.0;
  b.roll_inertia_kgm2_m = 500.0;
  const double k = 8000.0, c = 400.0, y0 = 0.1;
  CoupledSimulation sim(b, {}, kG, CouplingConfig());
  sim.addLoad("mooring", [=](double, const PlanarMotion& m) {
    return Eigen::Vector3d(-k * m.q[0] - c * m.v[0], 0.0, 0.0);
  });
  sim.addLoad("support", heaveSupport(b.mass_kg_m, 1e5, 0.0));
  sim.setState(Eigen::Vector3d(y0, 0, 0), Eigen::Vector3d::Zero(), 0.0);
  const double wn = std::sqrt(k / b.mass_kg_m), zeta = c / (2 * std::sqrt(k * b.mass_kg_m));
  const double wd = wn * std::sqrt(1 - zeta * zeta), dt = 2 * kPi / wn / steps_per_period;
  double worst = 0;
  for (int i = 0; i < 5 * steps_per_period; ++i) {
    sim.step(dt);
    const double t = sim.time();
    const double ref =
        y0 * std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
    worst = std::max(worst, std::abs(sim.pose()[0] - ref));
  }
  return worst / y0;
}

TEST(CoupledSimulation, DampedSwayOscillatorConvergesAtFourthOrder) {
  const double e50 = dampedSwayError(50), e100 = dampedSwayError(100);
  std::printf(
      "[ MEASURED ] damped sway oscillator, 5 periods: max rel. error %.2e (T/50), %.2e "
      "(T/100), observed order %.2f\n",
      e50, e100, std::log2(e50 / e100));
  // RK4: global error ≈ N (ωΔt)⁵/120 = 6.6e-5 at T/50 (ζ = 0.05 makes it a little smaller).
  EXPECT_LT(e50, 7e-5);
  EXPECT_NEAR(std::log2(e50 / e100), 4.0, 0.3);
}

TEST(CoupledSimulation, TheTimeAfterManyStepsIsTheirCountTimesTheStep) {
  // The outer flow keeps its memory's time as steps · dt and refuses a step that begins more
  // than 1e-6 dt away from it. A running sum t += 0.05 drifted 5e-8 s by t = 13 074 s and
  // stopped a 24 h soak there. 300 000 steps (15 000 s) of a supported body: the time is n · dt
  // to the rounding of one product.
  RigidBodyConfig b;
  CoupledSimulation sim(b, {}, kG, CouplingConfig());
  sim.addLoad("support", heaveSupport(b.mass_kg_m, 1e5, 0.0));
  sim.setState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0);
  const double dt = 0.05;
  const long n = 300000;
  for (long i = 0; i < n; ++i) sim.step(dt);
  std::printf("[ MEASURED ] after %ld steps of %.2f s: time - n dt = %.3e s\n", n, dt,
              sim.time() - n * dt);
  EXPECT_NEAR(sim.time(), n * dt, 1e-9);
  sim.step(0.025);  // a new step length rebases the count
  EXPECT_NEAR(sim.time(), n * dt + 0.025, 1e-9);
}

TEST(CoupledSimulation, RollWithOffsetCentreOfGravityTurnsAboutG) {
  // A pure restoring couple −k α, sway free, heave held: the CoG cannot move sideways, so the
  // body rolls about G with ω² = k / I_G (not k / (I_G + m z_G²)) — checks the mass matrix.
  RigidBodyConfig b;
  b.mass_kg_m = 1500.0;
  b.cog_B = Eigen::Vector2d(0.0, 0.4);
  b.roll_inertia_kgm2_m = 300.0;
  const double kr = 2.0e4, a0 = 1e-3;
  CoupledSimulation sim(b, {}, kG, CouplingConfig());
  sim.addLoad("roll spring", [=](double, const PlanarMotion& m) {
    // The weight's moment about o (m g z_G sin α) is cancelled so only the couple acts.
    return Eigen::Vector3d(0.0, 0.0, -kr * m.q[2] - b.mass_kg_m * kG * 0.4 * std::sin(m.q[2]));
  });
  sim.addLoad("support", heaveSupport(b.mass_kg_m, 1e7, 0.0));
  sim.setState(Eigen::Vector3d(0, 0, a0), Eigen::Vector3d::Zero(), 0.0);
  const double T = 2 * kPi * std::sqrt(b.roll_inertia_kgm2_m / kr), dt = T / 60;
  double prev = a0, first = -1, last = -1;
  int crossings = 0;
  for (int i = 0; i < 60 * 6; ++i) {
    sim.step(dt);
    const double x = sim.pose()[2];
    if (prev < 0 && x >= 0) {
      const double tc = sim.time() - dt * x / (x - prev);
      if (first < 0) first = tc;
      last = tc;
      ++crossings;
    }
    prev = x;
  }
  const double T_sim = (last - first) / (crossings - 1);
  std::printf(
      "[ MEASURED ] roll about G: period %.6f s vs sqrt(I_G/k) theory %.6f s (rel %.1e); "
      "about o would be %.6f s\n",
      T_sim, T, T_sim / T - 1,
      2 * kPi * std::sqrt((b.roll_inertia_kgm2_m + b.mass_kg_m * 0.16) / kr));
  EXPECT_NEAR(T_sim / T, 1.0, 1e-4);
}

// A moored body carrying the benchmark tank (l = 1.73 m, h = 0.6 m), forced in sway by
// F0 cos ωt (ramped); steady amplitude by a least-squares harmonic fit over the last periods.
struct SwayRao {
  double amplitude, linear;
};

SwayRao coupledSway(double omega, double zeta_tank, CouplingMethod method, double body_mass,
                    CouplingStatistics* stats = nullptr) {
  // A soft mooring (k ≪ ω²(m + m_l)) keeps the linear prediction well conditioned: with a
  // stiff one, k − ω²(m + M) nearly cancels and amplifies 1 % in M into 4 % in Y. Body damping
  // is strong enough that the coupled system's free transients die within the run.
  const double l = 1.73, h = 0.6, F0 = 20.0, k = 5.0e3, c_body = 3000.0;
  TankConfig t;
  t.breadth_m = l;
  t.height_m = 1.2;
  t.fill_depth_m = h;
  t.position_B = Eigen::Vector2d(0.0, -0.3);
  t.numerics.free_surface_nodes = 17;
  t.dissipation = DissipationMode::kDampingRatio;
  t.damping_ratio = zeta_tank;
  RigidBodyConfig b;
  b.mass_kg_m = body_mass;
  b.roll_inertia_kgm2_m = 1e9;  // roll effectively locked: a pure sway test
  CouplingConfig cc;
  cc.method = method;
  cc.cross_check = stats != nullptr;
  CoupledSimulation sim(b, {t}, kG, cc);
  const double ml = 1000.0 * l * h, T = 2 * kPi / omega, ramp = 3 * T;
  sim.addLoad("mooring", [=](double, const PlanarMotion& m) {
    return Eigen::Vector3d(-k * m.q[0] - c_body * m.v[0], 0.0, 0.0);
  });
  // Heave held by a spring soft enough for the step (ω_z Δt ≈ 0.6): ω_z = 5.6 rad/s.
  sim.addLoad("support", heaveSupport(body_mass + ml, 1e5, 2e4));
  sim.addLoad("force", [=](double tt, const PlanarMotion&) {
    const double r = tt < ramp ? 0.5 * (1 - std::cos(kPi * tt / ramp)) : 1.0;
    return Eigen::Vector3d(r * F0 * std::cos(omega * tt), 0.0, 0.0);
  });
  // At the tank mode with ζ₁ = 1 % the tank's own transient (time constant 1/(ζ₁ω₁) = 27 s)
  // decides the run length: 60 s there (measured −8 % at 30 s, −0.1 % at 60 s), 30 s elsewhere.
  const double w1 = naturalFrequency(1, l, h, kG);
  const double dt = T / 24,
               t_end = std::abs(omega / w1 - 1) < 0.05 && zeta_tank < 0.02 ? 60.0 : 30.0;
  double sc = 0, ss = 0, scc = 0, sss = 0, scs = 0;
  while (sim.time() < t_end) {
    sim.step(dt);
    if (sim.time() > t_end - 5 * T) {  // fit y = A cos + B sin over whole periods
      const double cs = std::cos(omega * sim.time()), sn = std::sin(omega * sim.time());
      const double y = sim.pose()[0];
      sc += y * cs, ss += y * sn, scc += cs * cs, sss += sn * sn, scs += cs * sn;
    }
  }
  const double det = scc * sss - scs * scs;
  const double A = (sc * sss - ss * scs) / det, B = (ss * scc - sc * scs) / det;
  // Linear theory: [k − ω²(m + M_tank(ω)) + iωc] Y = F0, with the tank's modal damping from the
  // porous-wall formula per mode (the same ζ_n the BEM's μ produces).
  RectangularTank rt;
  rt.breadth_m = l;
  rt.depth_m = h;
  rt.bottom_z_B_m = -0.3;
  rt.gravity_m_s2 = kG;
  LinearTankModes modes(rt, 50);
  const double mu = porousWallCoefficientForDampingRatio(zeta_tank, l, h, kG);
  Eigen::VectorXd xi(modes.size());
  for (int i = 0; i < modes.size(); ++i)
    xi[i] = std::min(0.9, porousWallDampingRatio(modes.modeNumber(i), l, h, mu, kG));
  modes.setDampingRatios(xi);
  const std::complex<double> M = modes.swayEffectiveMass(omega);
  const std::complex<double> Y =
      F0 / (k - omega * omega * (body_mass + M) + std::complex<double>(0, omega * c_body));
  if (stats) *stats = sim.statistics();
  return {std::hypot(A, B), std::abs(Y)};
}

TEST(CoupledSimulation, SwayWithTankMatchesLinearTheoryAndDipsAtTheTankMode) {
  const double w1 = naturalFrequency(1, 1.73, 0.6, kG);
  std::printf("[ MEASURED ] %8s %8s %12s %12s %8s\n", "w/w1", "zeta1", "Y_bem [m]", "Y_lin [m]",
              "error");
  double at_mode[2] = {0, 0};
  int idx = 0;
  for (double zeta : {0.01, 0.05}) {
    for (double r : {0.8, 1.0, 1.25}) {
      if (zeta > 0.01 && r != 1.0) continue;  // the fill-in only needs the mode frequency
      const SwayRao s = coupledSway(r * w1, zeta, CouplingMethod::kModeDecomposition, 2000.0);
      std::printf("[ MEASURED ] %8.3f %8.3f %12.4e %12.4e %+8.2f%%\n", r, zeta, s.amplitude,
                  s.linear, 100 * (s.amplitude / s.linear - 1));
      EXPECT_NEAR(s.amplitude / s.linear, 1.0, 0.05) << r << " " << zeta;
      if (r == 1.0) at_mode[idx++] = s.amplitude;
    }
  }
  // The dip at the tank mode is deep for weak dissipation and fills in as μ grows; without
  // the tank the same body would move F0/|k − ω²(m + m_l)| there.
  const double ml = 1000.0 * 1.73 * 0.6;
  const double rigid =
      20.0 / std::abs(std::complex<double>(5.0e3 - w1 * w1 * (2000.0 + ml), w1 * 3000.0));
  std::printf("[ MEASURED ] at w1: Y = %.3e (zeta 1%%), %.3e (zeta 5%%); frozen liquid %.3e m\n",
              at_mode[0], at_mode[1], rigid);
  EXPECT_LT(at_mode[0], 0.2 * rigid);
  EXPECT_GT(at_mode[1], 2.0 * at_mode[0]);
}

TEST(CoupledSimulation, IsitimfbAgreesWithModeDecompositionForALightBody) {
  // Liquid mass 1038 kg/m on a 400 kg/m body (72 % of the total): the explicit fixed point
  // would diverge; Aitken-relaxed ISITIMFB converges and matches mode decomposition.
  const double w1 = naturalFrequency(1, 1.73, 0.6, kG);
  CouplingStatistics st;
  const SwayRao md = coupledSway(0.9 * w1, 0.03, CouplingMethod::kModeDecomposition, 400.0);
  const SwayRao it = coupledSway(0.9 * w1, 0.03, CouplingMethod::kIsitimfb, 400.0, &st);
  std::printf(
      "[ MEASURED ] light body: Y_md %.6e, Y_isitimfb %.6e (rel %.1e), linear %.6e; "
      "ISITIMFB %.2f iterations/stage (max %d), max |a_it - a_md|/(|a|+g) %.1e\n",
      md.amplitude, it.amplitude, it.amplitude / md.amplitude - 1, md.linear, st.meanIterations(),
      st.max_iterations, st.max_cross_check_difference);
  EXPECT_NEAR(it.amplitude / md.amplitude, 1.0, 1e-6);
  EXPECT_LT(st.max_cross_check_difference, 1e-8);
  EXPECT_NEAR(md.amplitude / md.linear, 1.0, 0.05);
}

TEST(CoupledSimulation, SteadyHeelIncludesTheTankFreeSurfaceEffect) {
  // A floating box (B = 4 m, T = 1 m) with the reference tank inside, nonlinear hydrostatics on
  // the instantaneous wetted surface, a steady heeling moment ramped in, damped to rest.
  // Independent prediction (docs/method.md §8, small angle):
  // M0 = [ρg∇(z_B + BM) − m_s g z_G − K] α,
  // K = ρ_l g [l³/12 + l h (z_c + h/2)] the liquid's quasi-static moment (its l³/12 part is the
  // free-surface GM reduction ρ_l l³/(12ρ∇)).
  const double rho = 1025.0, B = 4.0, T = 1.0, l = 1.73, h = 0.6, zc = -0.8, zg = -0.3;
  HullConfig hc;
  hc.type = HullType::kBox;
  hc.breadth_m = B;
  hc.draught_m = T;
  hc.depth_m = 2.0;
  const HullSection hull(hc);
  TankConfig t;
  t.breadth_m = l;
  t.height_m = 1.2;
  t.fill_depth_m = h;
  t.position_B = Eigen::Vector2d(0.0, zc);
  t.numerics.free_surface_nodes = 17;
  const double ml = 1000.0 * l * h, ms = rho * B * T - ml;
  RigidBodyConfig b;
  b.mass_kg_m = ms;
  b.cog_B = Eigen::Vector2d(0.0, zg);
  b.roll_inertia_kgm2_m = ms * 1.5 * 1.5;
  CoupledSimulation sim(b, {t}, kG, CouplingConfig());
  sim.addLoad("hydrostatics", [&hull, rho](double, const PlanarMotion& m) {
    return hydrostaticLoad(computeWettedSurface(hull, m.q), rho, kG);
  });
  const double M0 = 300.0, ramp = 20.0;
  sim.addLoad("damping and moment", [=](double tt, const PlanarMotion& m) {
    const double r = tt < ramp ? 0.5 * (1 - std::cos(kPi * tt / ramp)) : 1.0;
    return Eigen::Vector3d(-3000.0 * m.v[0], -8000.0 * m.v[1], -6000.0 * m.v[2] + r * M0);
  });
  while (sim.time() < 45.0) sim.step(0.05);
  const double vol = B * T;
  const double K = 1000.0 * kG * (l * l * l / 12 + l * h * (zc + h / 2));
  const double c_hyd = rho * kG * vol * (-T / 2 + B * B / (12 * T));
  const double alpha_ref = M0 / (c_hyd - ms * kG * zg - K);
  const double alpha_frozen = M0 / (c_hyd - ms * kG * zg - 1000.0 * kG * l * h * (zc + h / 2));
  std::printf(
      "[ MEASURED ] steady heel under %.0f N m/m: %.5f deg (BEM), %.5f deg (hydrostatic "
      "theory with free-surface effect), %.5f deg (frozen liquid); rel. error %.2e; "
      "roll rate %.1e rad/s\n",
      M0, sim.pose()[2] * 180 / kPi, alpha_ref * 180 / kPi, alpha_frozen * 180 / kPi,
      sim.pose()[2] / alpha_ref - 1, sim.velocity()[2]);
  EXPECT_NEAR(sim.pose()[2] / alpha_ref, 1.0, 0.01);
  EXPECT_GT(std::abs(alpha_ref / alpha_frozen - 1), 0.05);  // the effect is resolved
}

TEST(CoupledSimulation, BallastTransferBetweenSideTanksGivesTheStaticHeel) {
  // Two side tanks in a floating box; 0.04 m² of liquid pumped from the −y tank to the +y tank
  // over 4 s, then the body settles. Independent static equilibrium: Newton on the total roll
  // moment of the exact heeled-box hydrostatics, the dry weight and each tank's quasi-static
  // liquid moment (linear_sloshing, with the new fill depths).
  const double rho = 1025.0, B = 4.0, T = 1.0, l = 1.2, h0 = 0.4, yc = 1.2, zc = -0.8, zg = -0.3;
  HullConfig hc;
  hc.type = HullType::kBox;
  hc.breadth_m = B;
  hc.draught_m = T;
  hc.depth_m = 2.0;
  const HullSection hull(hc);
  std::vector<TankConfig> tanks(2);
  for (int k = 0; k < 2; ++k) {
    tanks[k].name = k == 0 ? "port_neg" : "port_pos";
    tanks[k].breadth_m = l;
    tanks[k].height_m = 1.0;
    tanks[k].fill_depth_m = h0;
    tanks[k].position_B = Eigen::Vector2d(k == 0 ? -yc : yc, zc);
    tanks[k].numerics.free_surface_nodes = 13;
    tanks[k].dissipation = DissipationMode::kDampingRatio;
    tanks[k].damping_ratio = 0.05;
  }
  const double ml = 2 * 1000.0 * l * h0, ms = rho * B * T - ml;
  RigidBodyConfig b;
  b.mass_kg_m = ms;
  b.cog_B = Eigen::Vector2d(0.0, zg);
  b.roll_inertia_kgm2_m = ms * 1.5 * 1.5;
  CoupledSimulation sim(b, tanks, kG, CouplingConfig());
  sim.addLoad("hydrostatics", [&hull, rho](double, const PlanarMotion& m) {
    return hydrostaticLoad(computeWettedSurface(hull, m.q), rho, kG);
  });
  sim.addLoad("damping", [](double, const PlanarMotion& m) {
    return Eigen::Vector3d(-3000.0 * m.v[0], -8000.0 * m.v[1], -6000.0 * m.v[2]);
  });
  const double Q = 0.01, dV = 0.04;
  while (sim.time() < 50.0) {
    const double q = sim.time() < dV / Q - 1e-9 ? Q : 0.0;
    sim.tank(0).setInflow(-q);
    sim.tank(1).setInflow(q);
    sim.step(0.05);
  }
  // Static reference.
  const auto moment = [&](double a) {
    double m = hydrostaticLoad(computeWettedSurface(hull, Eigen::Vector3d(0, 0, a)), rho, kG)[2];
    m += ms * kG * zg * std::sin(a);  // dry weight at G: −m g ρ_Gy, ρ_Gy = −sin α z_G
    for (int k = 0; k < 2; ++k) {
      RectangularTank rt;
      rt.breadth_m = l;
      rt.depth_m = h0 + (k == 0 ? -1 : 1) * dV / l;
      rt.bottom_y_B_m = k == 0 ? -yc : yc;
      rt.bottom_z_B_m = zc;
      rt.gravity_m_s2 = kG;
      m += quasiStaticRollMoment(rt, a);
    }
    return m;
  };
  double a = 0.0;
  for (int it = 0; it < 30; ++it) {
    const double da = 1e-7, f = moment(a);
    a -= f / ((moment(a + da) - moment(a - da)) / (2 * da));
  }
  std::printf(
      "[ MEASURED ] ballast transfer %.3f m^2 over %.1f m: static heel %.5f deg (BEM, "
      "pumped %.5f / %.5f m^2), %.5f deg (static equilibrium), rel. error %.2e\n",
      dV, 2 * yc, sim.pose()[2] * 180 / kPi, sim.tank(1).pumpedVolume(),
      -sim.tank(0).pumpedVolume(), a * 180 / kPi, sim.pose()[2] / a - 1);
  EXPECT_NEAR(sim.tank(1).pumpedVolume(), dV, 1e-9);
  EXPECT_NEAR(sim.pose()[2] / a, 1.0, 0.01);
}

}  // namespace
}  // namespace svs

namespace svs {
namespace {

// The IMU reading against a second method: the point's earth position r_o + R_EB(α) p_B
// differentiated twice by central differences along a prescribed motion with all three DOF
// moving, then f_B = R_EBᵀ (a_p − g). At rest it is (0, +g).
TEST(ImuReading, MatchesTheFiniteDifferenceOfTheMountPointsPath) {
  PrescribedMotionConfig pc;
  pc.sway = {{0.3, 2.1, 0.4}};
  pc.heave = {{0.2, 1.7, -0.3}};
  pc.roll = {{0.25, 2.9, 1.1}, {0.05, 1.3, 0.0}};
  const PrescribedMotion motion(pc);
  const Eigen::Vector2d p_B(0.8, 1.5);
  const double g = 9.80665, h = 1e-4;
  auto point = [&](double t) {
    const PlanarMotion m = motion.at(t);
    const double c = std::cos(m.q[2]), s = std::sin(m.q[2]);
    return Eigen::Vector2d(m.q[0] + c * p_B.x() - s * p_B.y(), m.q[1] + s * p_B.x() + c * p_B.y());
  };
  double worst = 0;
  for (double t : {0.3, 1.1, 2.45, 3.7}) {
    const PlanarMotion m = motion.at(t);
    const Eigen::Vector2d a_fd = (point(t + h) - 2.0 * point(t) + point(t - h)) / (h * h);
    const Eigen::Vector2d f_E = a_fd - Eigen::Vector2d(0.0, -g);
    const double c = std::cos(m.q[2]), s = std::sin(m.q[2]);
    const Eigen::Vector2d f_B(c * f_E.x() + s * f_E.y(), -s * f_E.x() + c * f_E.y());
    const ImuReading r = imuReading(m, p_B, g);
    worst = std::max(worst, (r.specific_force_B - f_B).norm());
    EXPECT_DOUBLE_EQ(r.roll_rad, m.q[2]);
    EXPECT_DOUBLE_EQ(r.roll_rate_rad_s, m.v[2]);
  }
  std::printf("[ MEASURED ] IMU specific force vs finite differences: max error %.2e m/s^2\n",
              worst);
  EXPECT_LT(worst, 1e-5);  // central differences, h = 1e-4 s: O(h² a'''') + round-off 1e-8/h²
  const ImuReading rest = imuReading(PlanarMotion(), p_B, g);
  EXPECT_DOUBLE_EQ(rest.specific_force_B.x(), 0.0);
  EXPECT_DOUBLE_EQ(rest.specific_force_B.y(), g);
}

}  // namespace
}  // namespace svs
