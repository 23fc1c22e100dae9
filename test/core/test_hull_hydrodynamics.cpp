// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// The outer flow in the coupled equations of motion: free heave and roll decay against the
// Cummins (frequency-domain) solution of the same outer flow, and the heave and the coupled
// sway–roll responses in regular waves against the linear prediction from the same outer flow's
// own added mass, damping and excitation (issues 4 and 5); a barge with a large tank and a
// shallow tank against rigid bodies of the same mass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "sloshing_vessel_sim/core/coupling/coupled_simulation.hpp"
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;
constexpr double kRho = 1025.0;
constexpr double kB = 2.0, kT = 1.0;  // box B/T = 2
constexpr double kDt = 0.05;

HullHydrodynamicsConfig boxHydro() {
  HullHydrodynamicsConfig c;
  c.hull.type = HullType::kBox;
  c.hull.breadth_m = kB;
  c.hull.draught_m = kT;
  c.hull.depth_m = 2.0;
  c.outer.time_step_s = kDt;
  c.outer.memory_length_s = 10.0;
  // Cut off: the checks here (Haskind, reciprocity, the drift force's momentum balance, …) hold
  // for the untruncated memory, and 10 s (22 √(B/g)) is converged to 0.1 % cut off (§4) but
  // biased by 1–3 % with the Bohman window (§4.1), which test_outer_flow tests on its own.
  c.outer.memory_window = MemoryWindow::kNone;
  // Double precision: several checks here compare two runs or two schemes to rounding (1e-9 and
  // below), which the single-precision memory sum (the vessel default, ~1e-6) would blur.
  c.outer.memory_precision = MemoryPrecision::kDouble;
  c.outer.max_panel_length_m = 0.1;  // 40 panels
  c.outer.density_kg_m3 = kRho;
  c.outer.gravity_m_s2 = kG;
  return c;
}

// The box floats at its draught: mass ρBT, G half-way to the keel (GM = B²/12T − T/2 + T/2).
RigidBodyConfig boxBody() {
  RigidBodyConfig b;
  b.mass_kg_m = kRho * kB * kT;
  b.cog_B = Eigen::Vector2d(0.0, -0.5 * kT);
  b.roll_inertia_kgm2_m = b.mass_kg_m * 0.25;
  return b;
}

// Regular deep-water waves of amplitude `amp` [m] and period [s], ramped in over two periods.
SeaStateConfig regularSea(double amp, double period) {
  SeaStateConfig sea;
  sea.type = SeaStateType::kRegular;
  sea.height_m = 2 * amp;
  sea.period_s = period;
  sea.ramp_time_s = 2 * period;
  sea.gravity_m_s2 = kG;
  return sea;
}

// x(t) ≈ p0 + p1 τ + p2 τ² + Re(X e^{iωt}) over the samples; returns X.
std::complex<double> harmonicAmplitude(const std::vector<double>& t, const std::vector<double>& x,
                                       double omega) {
  return HarmonicAnalysis(t, omega, 2).amplitude(x);
}

// Column k of the radiation impedance at ω, Z_jk = F_j / X_k = ω² a_jk − iω b_jk, by a forced
// run of an independent stepper on the same model (core/outer/hydrodynamic_coefficients).
Eigen::Vector3cd radiationImpedance(const HullHydrodynamics& hydro, int k, double omega) {
  return svs::radiationImpedance(hydro.sharedOuterModel(), k, omega);
}

// Added mass and damping (a_kk, b_kk) of mode k at ω.
std::pair<double, double> radiationCoefficients(const HullHydrodynamics& hydro, int k,
                                                double omega) {
  const std::complex<double> z = radiationImpedance(hydro, k, omega)[k];
  return {z.real() / (omega * omega), -z.imag() / omega};
}

// The sea's loads for a coupled run: hydrostatics (+ Froude–Krylov in waves) on the body-exact
// wetted surface, the scattered + radiated part as an accelerated load.
void attachSea(CoupledSimulation* sim, HullHydrodynamics* hydro, bool waves) {
  sim->addLoad("hydrostatic", [hydro](double t, const PlanarMotion& m) {
    return hydro->pressureLoads(t, m.q).hydrostatic;
  });
  if (waves)
    sim->addLoad("froude_krylov", [hydro](double t, const PlanarMotion& m) {
      const FroudeKrylovLoad& fk = hydro->pressureLoads(t, m.q).froude_krylov;
      return Eigen::Vector3d(fk.linear + fk.quadratic);
    });
  sim->addAcceleratedLoad("radiation_diffraction", hydro);
}

// Excitation (F_y, F_z, M_o) on the fixed section in `waves` (regular, amplitude A):
// Froude–Krylov (linear) + diffraction, complex amplitudes at ω.
// On the outer-flow model of `hydro` (built for `config`), which is not rebuilt.
Eigen::Vector3cd waveExcitation(const HullHydrodynamics& hydro,
                                const HullHydrodynamicsConfig& config,
                                const IncidentWaveField& waves, double omega) {
  return 0.5 * waves.activeConfig().height_m *
         svs::waveExcitation(config, hydro.sharedOuterModel(), omega,
                             waves.activeConfig().direction);
}

struct DecayMeasurement {
  double period_s = 0, log_decrement = 0;
};

// Residual of x ≈ p0 + p1 t + e^{−σt}(A cos ω t + B sin ω t) with the linear part solved.
double decayFitResidual(const std::vector<double>& t, const std::vector<double>& x, double sigma,
                        double omega) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e = std::exp(-sigma * t[i]);
    a.row(i) << 1.0, t[i], e * std::cos(omega * t[i]), e * std::sin(omega * t[i]);
    b[i] = x[i];
  }
  return (a * a.colPivHouseholderQr().solve(b) - b).squaredNorm();
}

// Damped period 2π/ω_d and logarithmic decrement 2πσ/ω_d of x ≈ p0 + p1 t + e^{−σt}(A cos ω t
// + B sin ω t): coarse grid over σ ∈ [0, 0.6], ω ∈ [w_lo, w_hi], then coordinate descent.
DecayMeasurement fitDecay(const std::vector<double>& t, const std::vector<double>& x, double w_lo,
                          double w_hi) {
  double best_s = 0, best_w = 0, best = 1e300;
  for (double sg = 0.0; sg <= 0.6; sg += 0.02)
    for (double w = w_lo; w <= w_hi; w += 0.02) {
      const double r = decayFitResidual(t, x, sg, w);
      if (r < best) best = r, best_s = sg, best_w = w;
    }
  for (double h = 0.01; h > 1e-7; h *= 0.5)
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& [ds, dw] : {std::pair{h, 0.0}, {-h, 0.0}, {0.0, h}, {0.0, -h}}) {
        const double r = decayFitResidual(t, x, best_s + ds, best_w + dw);
        if (r < best) best = r, best_s += ds, best_w += dw, moved = true;
      }
    }
  DecayMeasurement d;
  d.period_s = 2 * kPi / best_w;
  d.log_decrement = 2 * kPi * best_s / best_w;
  return d;
}

// Heave free decay from z0, fitted by a damped cosine on a slowly varying offset (in 2-D the
// heave memory has a slow 1/t part that shifts the mean) over 0.5 … 4.5 cycles: damped period
// 2π/ω_d and logarithmic decrement 2πσ/ω_d.
DecayMeasurement heaveDecay(CouplingMethod method, double* cross_check, double* mean_iterations,
                            std::vector<double>* times = nullptr,
                            const HullHydrodynamicsConfig& config = boxHydro(), double z0 = 0.01,
                            long* fallbacks = nullptr) {
  HullHydrodynamics hydro(config, nullptr);
  CouplingConfig cc;
  cc.method = method;
  cc.cross_check = cross_check != nullptr;
  CoupledSimulation sim(boxBody(), {}, kG, cc);
  attachSea(&sim, &hydro, false);
  sim.setState(Eigen::Vector3d(0, z0, 0), Eigen::Vector3d::Zero(), 0.0);
  std::vector<double> t, z;
  for (int n = 0; n < 250; ++n) {
    sim.step(kDt);
    if (sim.time() >= 1.35 && sim.time() <= 12.2) {  // ≈ 0.5 … 4.5 cycles of 2.7 s
      t.push_back(sim.time());
      z.push_back(sim.pose()[1]);
    }
    EXPECT_LT(std::abs(sim.pose()[0]) + std::abs(sim.pose()[2]), 1e-9) << "symmetric: heave only";
  }
  DecayMeasurement d = fitDecay(t, z, 1.8, 2.8);
  if (times) *times = t;
  if (cross_check) *cross_check = sim.statistics().max_cross_check_difference;
  if (mean_iterations) *mean_iterations = sim.statistics().meanIterations();
  if (fallbacks) *fallbacks = hydro.bodyExactFallbacks();
  return d;
}

// Free decay of the linear system M ẍ = f_flow + f_springs from x(0) = x0 at rest, computed in
// the frequency domain, independently of the time stepping and of the coupling scheme: the
// decay is x0 minus the response to the step load C x0 switched on at t = 0,
//   x(t) = x0 − (2/π) ∫₀^∞ Re[H(ω) C x0] sin(ωt)/ω dω,   H = [−ω²M − Z(ω) + iωD + C]⁻¹,
// with Z(ω) = ω²A(ω) − iωB(ω) the model's radiation impedance from one impulse run per mode
// (unit acceleration in the first step; Z = −ω² Σ h_m e^{−iωmΔt}, the transfer function a forced
// run measures, docs/outer_flow.md §5.7), so the frequency dependence of A and B is kept: this
// is the Cummins-equation solution, not a single-frequency estimate. `modes` picks the degrees
// of freedom (the others are held); D and C are the mooring/hydrostatic damping and stiffness.
class LinearDecayReference {
 public:
  LinearDecayReference(const HullHydrodynamics& hydro, std::vector<int> modes,
                       const Eigen::Matrix3d& mass, const Eigen::Matrix3d& damping,
                       const Eigen::Matrix3d& stiffness)
      : modes_(std::move(modes)), dt_(hydro.outerModel().config().time_step_s) {
    const int n = static_cast<int>(modes_.size());
    mass_.resize(n, n);
    damping_.resize(n, n);
    stiffness_.resize(n, n);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        mass_(r, c) = mass(modes_[r], modes_[c]);
        damping_(r, c) = damping(modes_[r], modes_[c]);
        stiffness_(r, c) = stiffness(modes_[r], modes_[c]);
      }
    const int ns = 1600;  // 80 s: the memory (10 s + tail) has died out
    h_.assign(ns, Eigen::MatrixXd::Zero(n, n));
    for (int c = 0; c < n; ++c) {
      OuterFlowStepper stepper(hydro.sharedOuterModel());
      for (int s = 0; s < ns; ++s) {
        Eigen::Vector3d acc = Eigen::Vector3d::Zero();
        acc[modes_[c]] = s == 0 ? 1.0 : 0.0;
        const Eigen::Vector3d f = stepper.advance(acc);
        for (int r = 0; r < n; ++r) h_[s](r, c) = f[modes_[r]];
      }
    }
  }

  /// x(t) at each of `times` (all degrees of freedom; held ones are 0).
  std::vector<Eigen::Vector3d> decay(const Eigen::Vector3d& x0,
                                     const std::vector<double>& times) const {
    const int n = static_cast<int>(modes_.size());
    Eigen::VectorXd x0r(n);
    for (int r = 0; r < n; ++r) x0r[r] = x0[modes_[r]];
    const Eigen::VectorXd load = stiffness_ * x0r;
    std::vector<Eigen::VectorXd> step(times.size(), Eigen::VectorXd::Zero(n));
    // Midpoint rule: dω = 0.002 rad/s to 8 rad/s (resonances), 0.02 rad/s to 40 rad/s; beyond,
    // |H| < 1/(ω²(M + A∞)) and the neglected tail is below 1e-3 of x0.
    auto band = [&](double w0, double w1, double dw) {
      const int cells = static_cast<int>(std::lround((w1 - w0) / dw));
      for (int i = 0; i < cells; ++i) {
        const double w = w0 + (i + 0.5) * dw;
        const std::complex<double> rot = std::exp(std::complex<double>(0, -w * dt_));
        std::complex<double> e = 1.0;
        Eigen::MatrixXcd sum = Eigen::MatrixXcd::Zero(n, n);
        for (const Eigen::MatrixXd& hm : h_) {
          sum += e * hm;
          e *= rot;
        }
        const Eigen::MatrixXcd z = -w * w * sum;
        const Eigen::MatrixXcd lhs = -w * w * mass_.cast<std::complex<double>>() - z +
                                     std::complex<double>(0, w) * damping_ +
                                     stiffness_.cast<std::complex<double>>();
        const Eigen::VectorXd re =
            lhs.partialPivLu().solve(load.cast<std::complex<double>>()).real();
        for (std::size_t k = 0; k < times.size(); ++k)
          step[k] += (2 / kPi) * dw * std::sin(w * times[k]) / w * re;
      }
    };
    band(0.0, 8.0, 0.002);
    band(8.0, 40.0, 0.02);
    std::vector<Eigen::Vector3d> out(times.size(), Eigen::Vector3d::Zero());
    for (std::size_t k = 0; k < times.size(); ++k)
      for (int r = 0; r < n; ++r) out[k][modes_[r]] = x0r[r] - step[k][r];
    return out;
  }

 private:
  std::vector<int> modes_;
  double dt_;
  Eigen::MatrixXd mass_, damping_, stiffness_;
  std::vector<Eigen::MatrixXd> h_;
};

TEST(HullHydrodynamics, FreeRollDecayMatchesTheCumminsSolutionOfTheSameModel) {
  // Box B/T = 2 heeled 0.02 rad and released, G at the centre of buoyancy (GM = B²/12T), sway
  // kept at its mean by a soft mooring: sway and roll are coupled through a24 and the CoG
  // offset, and a44, b44 vary steeply over the decay's bandwidth (ζ ≈ 0.1), so a
  // single-frequency prediction is off by +2 % in period and +15 % in decrement; the reference
  // is the frequency-domain (Cummins) solution of the same linear model.
  const double k_m = 2.0e3, c_m = 2.0e3, phi0 = 0.02;
  HullHydrodynamics hydro(boxHydro(), nullptr);
  CoupledSimulation sim(boxBody(), {}, kG, CouplingConfig());
  attachSea(&sim, &hydro, false);
  sim.addLoad("mooring", [=](double, const PlanarMotion& mo) {
    return Eigen::Vector3d(-k_m * mo.q[0] - c_m * mo.v[0], 0.0, 0.0);
  });
  sim.setState(Eigen::Vector3d(0, 0, phi0), Eigen::Vector3d::Zero(), 0.0);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> x;
  for (int n = 0; n < 240; ++n) {  // 12 s, ≈ 4.5 roll cycles
    sim.step(kDt);
    t.push_back(sim.time());
    x.push_back(sim.pose());
  }
  const double m = boxBody().mass_kg_m;
  const Eigen::Matrix3d damping = Eigen::Vector3d(c_m, 0, 0).asDiagonal();
  const Eigen::Matrix3d stiffness =
      Eigen::Vector3d(k_m, kRho * kG * kB, m * kG * kB * kB / (12 * kT)).asDiagonal();
  const LinearDecayReference ref(hydro, {0, 2}, RigidBody(boxBody(), kG).massMatrix(0.0), damping,
                                 stiffness);
  const std::vector<Eigen::Vector3d> xr = ref.decay(Eigen::Vector3d(0, 0, phi0), t);
  double worst_roll = 0, worst_sway = 0, max_sway = 0, t_worst = 0;
  std::vector<double> roll, roll_ref;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (std::abs(x[k][2] - xr[k][2]) > worst_roll) t_worst = t[k];
    worst_roll = std::max(worst_roll, std::abs(x[k][2] - xr[k][2]));
    worst_sway = std::max(worst_sway, std::abs(x[k][0] - xr[k][0]));
    max_sway = std::max(max_sway, std::abs(xr[k][0]));
    if (t[k] >= 1.2) roll.push_back(x[k][2]), roll_ref.push_back(xr[k][2]);
  }
  const std::vector<double> tf(t.end() - static_cast<std::ptrdiff_t>(roll.size()), t.end());
  const DecayMeasurement d = fitDecay(tf, roll, 1.8, 3.0);
  const DecayMeasurement dr = fitDecay(tf, roll_ref, 1.8, 3.0);
  std::printf(
      "[ MEASURED ] box B/T=2 free roll decay from %.2f rad (sway moored): period %.4f s "
      "(Cummins solution %.4f, %+.2f%%), log decrement %.4f (%.4f, %+.2f%%); largest roll "
      "difference %.2e rad (%.2f%% of the heel, at t = %.2f s), sway %.2e m (%.1f%% of its peak %.2e m)\n",
      phi0, d.period_s, dr.period_s, 100 * (d.period_s / dr.period_s - 1), d.log_decrement,
      dr.log_decrement, 100 * (d.log_decrement / dr.log_decrement - 1), worst_roll,
      100 * worst_roll / phi0, t_worst, worst_sway, 100 * worst_sway / max_sway, max_sway);
  // The reference is the same discrete model, so what remains is the time integration and the
  // stage interpolation of the memory: ≤ 0.05 % is measured; holding the memory at its step-start
  // value inside the step gives +0.5 % / −0.9 % / 1.3 %.
  EXPECT_NEAR(d.period_s / dr.period_s, 1.0, 0.0025);
  EXPECT_NEAR(d.log_decrement / dr.log_decrement, 1.0, 0.005);
  EXPECT_LT(worst_roll, 0.01 * phi0);
  EXPECT_LT(worst_sway, 0.05 * max_sway);
}

TEST(HullHydrodynamics, FreeHeaveDecayMatchesThePredictionFromAddedMassAndDamping) {
  const HullHydrodynamics hydro(boxHydro(), nullptr);
  const double m = boxBody().mass_kg_m, c33 = kRho * kG * kB;
  EXPECT_NEAR(hydro.displacedMass() / m, 1.0, 1e-12);
  // Natural frequency: ω = √(C/(m + a(ω))), a fixed-point on the computed added mass.
  double omega = std::sqrt(c33 / (m + hydro.outerModel().infiniteFrequencyAddedMass()(1, 1)));
  std::pair<double, double> ab;
  for (int it = 0; it < 4; ++it) {
    ab = radiationCoefficients(hydro, 1, omega);
    omega = std::sqrt(c33 / (m + ab.first));
  }
  const double zeta = ab.second / (2 * (m + ab.first) * omega);
  const double period = 2 * kPi / (omega * std::sqrt(1 - zeta * zeta));
  const double decrement = 2 * kPi * zeta / std::sqrt(1 - zeta * zeta);

  double diff = 0, iters = 0;
  std::vector<double> times;
  const DecayMeasurement md =
      heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr, &times);
  const DecayMeasurement it = heaveDecay(CouplingMethod::kIsitimfb, &diff, &iters);
  std::printf(
      "[ MEASURED ] box B/T=2 free heave decay: a33/(rho B T) = %.4f, b33/(rho B T w) = %.4f at "
      "w = %.4f rad/s (w^2 B/2g = %.3f), zeta = %.4f; period %.4f s (predicted %.4f, %+.2f%%), "
      "log decrement %.4f (predicted %.4f, %+.2f%%); ISITIMFB vs mode decomposition %.1e, "
      "%.1f iterations/stage\n",
      ab.first / m, ab.second / (m * omega), omega, omega * omega * kB / (2 * kG), zeta,
      md.period_s, period, 100 * (md.period_s / period - 1), md.log_decrement, decrement,
      100 * (md.log_decrement / decrement - 1), diff, iters);
  EXPECT_NEAR(md.period_s / period, 1.0, 0.05);
  EXPECT_NEAR(md.log_decrement / decrement, 1.0, 0.05);
  // The sharper reference: the frequency-domain (Cummins) solution of the same linear model,
  // fitted over the same window; the single-frequency estimate above misses the frequency
  // dependence of a33 and b33 over the decay's bandwidth.
  const LinearDecayReference ref(hydro, {1}, RigidBody(boxBody(), kG).massMatrix(0.0),
                                 Eigen::Matrix3d::Zero(),
                                 Eigen::Vector3d(0, c33, 0).asDiagonal());
  std::vector<double> zr;
  for (const Eigen::Vector3d& x : ref.decay(Eigen::Vector3d(0, 0.01, 0), times)) zr.push_back(x[1]);
  const DecayMeasurement cr = fitDecay(times, zr, 1.8, 2.8);
  std::printf("[ MEASURED ] same decay vs the Cummins solution of the same model: period %.4f s "
              "(%+.2f%%), log decrement %.4f (%+.2f%%)\n",
              cr.period_s, 100 * (md.period_s / cr.period_s - 1), cr.log_decrement,
              100 * (md.log_decrement / cr.log_decrement - 1));
  EXPECT_NEAR(md.period_s / cr.period_s, 1.0, 0.0025);
  EXPECT_NEAR(md.log_decrement / cr.log_decrement, 1.0, 0.01);
  // The same motion by ISITIMFB (the outer φ_t problem solved at every trial acceleration).
  EXPECT_NEAR(it.period_s, md.period_s, 1e-6);
  EXPECT_NEAR(it.log_decrement, md.log_decrement, 1e-6);
  EXPECT_LT(diff, 1e-8);
}

TEST(HullHydrodynamics, HeaveResponseInRegularWavesMatchesTheLinearPrediction) {
  const double period = 2.6, omega = 2 * kPi / period, amp = 0.005;
  const IncidentWaveField waves(regularSea(amp, period), 0.0);
  const double m = boxBody().mass_kg_m, c33 = kRho * kG * kB;
  const int steps = static_cast<int>(std::lround(16 * period / kDt));
  const double fit_from = steps * kDt - 3 * period;

  // Free body: heave from the coupled run; sway and roll held by stiff springs (they do not
  // enter the heave equation of a symmetric section at first order).
  HullHydrodynamics hydro(boxHydro(), &waves);
  const std::complex<double> f_exc = waveExcitation(hydro, boxHydro(), waves, omega)[1];
  CoupledSimulation sim(boxBody(), {}, kG, CouplingConfig());
  attachSea(&sim, &hydro, true);
  sim.addLoad("springs", [](double, const PlanarMotion& mo) {
    return Eigen::Vector3d(-2e5 * mo.q[0] - 2e4 * mo.v[0], 0.0, -2e5 * mo.q[2] - 2e4 * mo.v[2]);
  });
  std::vector<double> ts, zs;
  for (int n = 0; n < steps; ++n) {
    sim.step(kDt);
    if (sim.time() >= fit_from) {
      ts.push_back(sim.time());
      zs.push_back(sim.pose()[1]);
    }
  }
  const std::complex<double> z = harmonicAmplitude(ts, zs, omega);
  const std::pair<double, double> ab = radiationCoefficients(hydro, 1, omega);
  const std::complex<double> predicted =
      f_exc / std::complex<double>(c33 - omega * omega * (m + ab.first), omega * ab.second);
  std::printf(
      "[ MEASURED ] box B/T=2 heave in regular waves T = %.2f s (w^2 B/2g = %.3f): "
      "|F3|/(rho g B A) = %.4f, RAO |Z|/A = %.4f (linear prediction %.4f, %+.2f%%), phase "
      "%+.2f deg vs prediction\n",
      period, omega * omega * kB / (2 * kG), std::abs(f_exc) / (kRho * kG * kB * amp),
      std::abs(z) / amp, std::abs(predicted) / amp, 100 * (std::abs(z) / std::abs(predicted) - 1),
      std::arg(z / predicted) * 180 / kPi);
  EXPECT_NEAR(std::abs(z) / std::abs(predicted), 1.0, 0.02);
  EXPECT_LT(std::abs(std::arg(z / predicted)), 0.02);
  // The excitation itself (incident-wave data of the wave module, FK + diffraction) against the
  // Haskind relation of a symmetric section in magnitude form, |F3| = g A √(ρ b33 / ω), from the
  // radiation damping alone (docs/outer_flow.md, Haskind section).
  const double haskind = kG * amp * std::sqrt(kRho * ab.second / omega);
  std::printf("[ MEASURED ] excitation |F3| = %.2f N/m, Haskind g A sqrt(rho b33/w) = %.2f N/m "
              "(%+.2f%%)\n",
              std::abs(f_exc), haskind, 100 * (std::abs(f_exc) / haskind - 1));
  EXPECT_NEAR(std::abs(f_exc) / haskind, 1.0, 0.02);
}

// Sway and roll of the free box in regular beam waves against the coupled two-degree-of-freedom
// linear prediction [−ω²(M + A) + iω(B + B_m) + C] X = F at the body origin o (the calm
// waterline centre): M the rigid-body mass matrix about o, A and B the 2×2 sway–roll added mass
// and damping from forced sway and forced roll of the same model (cross terms included), F the
// fixed-body excitation (FK + diffraction), C = diag(k_m, m g GM) with GM = B²/12T (G at the
// centre of buoyancy), k_m and B_m a soft sway mooring that keeps the mean position.
Eigen::Vector3cd swayRollResponse(double period, Eigen::Vector3cd* predicted) {
  const double omega = 2 * kPi / period, amp = 0.005;
  const double k_m = 2.0e3, c_m = 2.0e3;  // sway mooring [N/m], [N s/m]
  const IncidentWaveField waves(regularSea(amp, period), 0.0);
  const int steps = static_cast<int>(std::lround(std::max(16 * period, 45.0) / kDt));
  const double fit_from = steps * kDt - 3 * period;

  HullHydrodynamics hydro(boxHydro(), &waves);
  CoupledSimulation sim(boxBody(), {}, kG, CouplingConfig());
  attachSea(&sim, &hydro, true);
  sim.addLoad("mooring", [=](double, const PlanarMotion& mo) {
    return Eigen::Vector3d(-k_m * mo.q[0] - c_m * mo.v[0], 0.0, 0.0);
  });
  std::vector<double> ts, ys, rs;
  for (int n = 0; n < steps; ++n) {
    sim.step(kDt);
    if (sim.time() >= fit_from) {
      ts.push_back(sim.time());
      ys.push_back(sim.pose()[0]);
      rs.push_back(sim.pose()[2]);
    }
  }
  const HarmonicAnalysis fit(ts, omega, 2);
  const Eigen::Vector3cd f = waveExcitation(hydro, boxHydro(), waves, omega);
  const Eigen::Vector3cd zy = radiationImpedance(hydro, 0, omega);
  const Eigen::Vector3cd zr = radiationImpedance(hydro, 2, omega);
  const RigidBody body(boxBody(), kG);
  const Eigen::Matrix3d mass = body.massMatrix(0.0);
  const double m = boxBody().mass_kg_m, c44 = m * kG * kB * kB / (12 * kT);
  const std::complex<double> i(0.0, 1.0);
  Eigen::Matrix2cd lhs;  // rows/columns: sway, roll; −ω²A + iωB = −Z
  lhs << -omega * omega * mass(0, 0) - zy[0] + k_m + i * omega * c_m,
      -omega * omega * mass(0, 2) - zr[0],
      -omega * omega * mass(2, 0) - zy[2],
      -omega * omega * mass(2, 2) - zr[2] + c44;
  const Eigen::Vector2cd x = lhs.partialPivLu().solve(Eigen::Vector2cd(f[0], f[2]));
  *predicted = Eigen::Vector3cd(x[0], 0.0, x[1]);
  const double k = omega * omega / kG;
  std::printf(
      "[ MEASURED ] box B/T=2 sway-roll in regular waves T = %.2f s (w^2 B/2g = %.3f): "
      "a22/(rho B T) = %.4f, a24 = %.2f, a42 = %.2f, a44/(rho B^4) = %.5f, b44/(rho B^4 w) = "
      "%.5f; |F2|/(rho g B A) = %.4f, |F4|/(rho g B^2 A) = %.4f; sway |Y|/A = %.4f (predicted "
      "%.4f, %+.2f%%, phase %+.2f deg), roll |R|/kA = %.4f (predicted %.4f, %+.2f%%, phase "
      "%+.2f deg)\n",
      period, omega * omega * kB / (2 * kG), (zy[0].real() / (omega * omega)) / m,
      zr[0].real() / (omega * omega), zy[2].real() / (omega * omega),
      zr[2].real() / (omega * omega) / (kRho * std::pow(kB, 4)),
      -zr[2].imag() / omega / (kRho * std::pow(kB, 4) * omega),
      std::abs(f[0]) / (kRho * kG * kB * amp), std::abs(f[2]) / (kRho * kG * kB * kB * amp),
      std::abs(fit.amplitude(ys)) / amp, std::abs(x[0]) / amp,
      100 * (std::abs(fit.amplitude(ys)) / std::abs(x[0]) - 1),
      std::arg(fit.amplitude(ys) / x[0]) * 180 / kPi, std::abs(fit.amplitude(rs)) / (k * amp),
      std::abs(x[1]) / (k * amp), 100 * (std::abs(fit.amplitude(rs)) / std::abs(x[1]) - 1),
      std::arg(fit.amplitude(rs) / x[1]) * 180 / kPi);
  return Eigen::Vector3cd(fit.amplitude(ys), 0.0, fit.amplitude(rs));
}

TEST(HullHydrodynamics, SwayAndRollInRegularWavesMatchTheCoupledLinearPrediction) {
  // T = 2.6 s is near the roll resonance, T = 2.0 s above it (where holding the memory at its
  // step-start value inside the step shows as −3.5 %).
  for (double period : {2.0, 2.6}) {
    Eigen::Vector3cd predicted;
    const Eigen::Vector3cd x = swayRollResponse(period, &predicted);
    for (int j : {0, 2}) {
      EXPECT_NEAR(std::abs(x[j]) / std::abs(predicted[j]), 1.0, 0.01)
          << "T " << period << " dof " << j;
      EXPECT_LT(std::abs(std::arg(x[j] / predicted[j])), 0.01) << "T " << period << " dof " << j;
    }
  }
}

TEST(HullHydrodynamics, BargeWithALargeTankHeavesLikeARigidBodyOfTheSameMass) {
  // The default scenario's barge (B = 3 m, T = 0.6 m) carrying the reference tank: 1038 kg/m of
  // liquid on 807 kg/m of hull (56 % of the mass is liquid). In beam waves sway and roll slosh
  // the tank, but at first order heave is decoupled for a symmetric section and the liquid
  // moves with the tank in heave: the heave response must be the rigid body's of the total
  // mass, from the outer flow's own a33, b33 and excitation. Run by ISITIMFB with the mode-
  // decomposition cross-check (light body: hull added mass ≈ 1.2 × the hull's dry mass).
  HullHydrodynamicsConfig hc = boxHydro();
  hc.hull.breadth_m = 3.0;
  hc.hull.draught_m = 0.6;
  hc.hull.depth_m = 1.2;
  const double period = 2.0, omega = 2 * kPi / period, amp = 0.005;
  const IncidentWaveField waves(regularSea(amp, period), 0.0);
  const int steps = static_cast<int>(std::lround(14 * period / kDt));
  const double fit_from = steps * kDt - 3 * period;

  TankConfig tank;
  tank.position_B = Eigen::Vector2d(0.0, -0.5);
  tank.breadth_m = 1.73;
  tank.height_m = 1.0;
  tank.fill_depth_m = 0.6;
  tank.liquid_density_kg_m3 = 1000.0;
  tank.dissipation = DissipationMode::kDampingRatio;
  tank.damping_ratio = 0.01;
  tank.numerics.free_surface_nodes = 21;
  RigidBodyConfig body;
  body.mass_kg_m = kRho * 3.0 * 0.6 - 1000.0 * 1.73 * 0.6;  // 807 kg/m
  body.cog_B = Eigen::Vector2d(0.0, -0.1);
  body.roll_inertia_kgm2_m = 890.0;
  CouplingConfig cc;
  cc.method = CouplingMethod::kIsitimfb;
  cc.cross_check = true;
  HullHydrodynamics hydro(hc, &waves);
  CoupledSimulation sim(body, {tank}, kG, cc);
  attachSea(&sim, &hydro, true);
  sim.addLoad("mooring", [](double, const PlanarMotion& mo) {
    return Eigen::Vector3d(-500.0 * mo.q[0] - 200.0 * mo.v[0], 0.0, 0.0);
  });
  std::vector<double> ts, zs;
  double max_roll = 0.0;
  for (int n = 0; n < steps; ++n) {
    sim.step(kDt);
    max_roll = std::max(max_roll, std::abs(sim.pose()[2]));
    if (sim.time() >= fit_from) {
      ts.push_back(sim.time());
      zs.push_back(sim.pose()[1]);
    }
  }
  const std::complex<double> z = harmonicAmplitude(ts, zs, omega);
  const double m = kRho * 3.0 * 0.6, c33 = kRho * kG * 3.0;
  const std::pair<double, double> ab = radiationCoefficients(hydro, 1, omega);
  const std::complex<double> f3 = waveExcitation(hydro, hc, waves, omega)[1];
  const std::complex<double> predicted =
      f3 / std::complex<double>(c33 - omega * omega * (m + ab.first), omega * ab.second);
  const CouplingStatistics& st = sim.statistics();
  std::printf(
      "[ MEASURED ] barge + tank (liquid 56 %% of the mass), T = %.1f s: heave |Z|/A = %.4f, "
      "rigid body of the same mass %.4f (%+.2f%%, phase %+.2f deg); max roll %.3f deg; ISITIMFB "
      "%.2f iterations/stage (max %d), vs mode decomposition %.1e; tank volume error %.1e\n",
      period, std::abs(z) / amp, std::abs(predicted) / amp,
      100 * (std::abs(z) / std::abs(predicted) - 1), std::arg(z / predicted) * 180 / kPi,
      max_roll * 180 / kPi, st.meanIterations(), st.max_iterations,
      st.max_cross_check_difference,
      sim.tank(0).diagnostics(sim.tankState(0), TankFrame(PlanarMotion(), tank.position_B))
          .volume_error);
  EXPECT_NEAR(std::abs(z) / std::abs(predicted), 1.0, 0.02);
  EXPECT_LT(std::abs(std::arg(z / predicted)), 0.03);
  EXPECT_LT(st.max_cross_check_difference, 1e-8);
  EXPECT_GT(max_roll, 1e-4);  // the waves do roll the barge and slosh the tank
}

TEST(HullHydrodynamics, ShallowTankLiquidHeavesAsFrozenMass) {
  // Frozen-liquid limit: a shallow layer of liquid (0.05 m in a 1.2 m tank, 3 % of the
  // mass) in a heaving box moves with the tank; the free heave decay must be that of the rigid
  // body of the same total mass (liquid added to the dry mass, no tank). In pure heave the
  // liquid stays flat and Φ = 0, so the wall pressure ρ(g + z̈)(h − z) is integrated exactly and
  // the two runs agree to rounding: any error in the tank's share of weight or inertia shows.
  // (Roll is no frozen limit: the free-surface moment ρ_l g l³/12 does not vanish with the fill.)
  HullHydrodynamicsConfig hc = boxHydro();
  TankConfig tank;
  tank.position_B = Eigen::Vector2d(0.0, -0.8);
  tank.breadth_m = 1.2;
  tank.height_m = 1.0;
  tank.fill_depth_m = 0.05;
  tank.liquid_density_kg_m3 = 1000.0;
  tank.numerics.free_surface_nodes = 17;
  const double ml = 1000.0 * 1.2 * 0.05;
  std::vector<double> z_tank, z_rigid;
  for (bool with_tank : {true, false}) {
    RigidBodyConfig body = boxBody();
    if (with_tank) body.mass_kg_m -= ml;
    HullHydrodynamics hydro(hc, nullptr);
    CoupledSimulation sim(body, with_tank ? std::vector<TankConfig>{tank} : std::vector<TankConfig>{},
                          kG, CouplingConfig());
    attachSea(&sim, &hydro, false);
    sim.setState(Eigen::Vector3d(0, 0.01, 0), Eigen::Vector3d::Zero(), 0.0);
    for (int n = 0; n < 120; ++n) {
      sim.step(kDt);
      (with_tank ? z_tank : z_rigid).push_back(sim.pose()[1]);
    }
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < z_tank.size(); ++i)
    worst = std::max(worst, std::abs(z_tank[i] - z_rigid[i]));
  std::printf("[ MEASURED ] shallow tank (liquid %.1f %% of the mass) vs frozen mass: heave decay "
              "from 1 cm differs by at most %.2e m over 6 s (%.1e of the offset)\n",
              100 * ml / boxBody().mass_kg_m, worst, worst / 0.01);
  EXPECT_LT(worst, 1e-9 * 0.01);
}

TEST(HullHydrodynamics, CoefficientTableObeysHaskindAndReciprocity) {
  // hydrodynamicCoefficients() (the `vessel_sim hydro` table) at ω²B/2g = 0.6: the excitation
  // of every mode against the Haskind relation of a symmetric section, |F_j| = g √(ρ b_jj/ω)
  // per metre of wave amplitude, and the symmetry of a and b (reciprocity).
  const HullHydrodynamics hydro(boxHydro(), nullptr);
  const double omega = std::sqrt(0.6 * 2 * kG / kB);
  const HydrodynamicCoefficients c =
      hydrodynamicCoefficients(boxHydro(), hydro.sharedOuterModel(), omega);
  double worst = 0;
  for (int j = 0; j < 3; ++j) {
    const double haskind = kG * std::sqrt(kRho * c.damping(j, j) / omega);
    worst = std::max(worst, std::abs(std::abs(c.excitation[j]) / haskind - 1));
  }
  const double sym_a = std::abs(c.added_mass(0, 2) / c.added_mass(2, 0) - 1);
  const double sym_b = std::abs(c.damping(0, 2) / c.damping(2, 0) - 1);
  std::printf("[ MEASURED ] coefficient table at w^2B/2g = 0.6: worst |F_j|/Haskind - 1 = %.2e; "
              "a24/a42 - 1 = %.1e, b24/b42 - 1 = %.1e; heave-sway coupling %.1e\n",
              worst, sym_a, sym_b, std::abs(c.added_mass(0, 1)) / c.added_mass(1, 1));
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(sym_a, 0.01);
  EXPECT_LT(sym_b, 0.01);
  EXPECT_LT(std::abs(c.added_mass(0, 1)), 1e-8 * c.added_mass(1, 1));
  // A shared model built for another time step is refused.
  HullHydrodynamicsConfig other = boxHydro();
  other.outer.time_step_s = 0.1;
  EXPECT_THROW(HullHydrodynamics(other, nullptr, hydro.sharedOuterModel()), std::invalid_argument);
  EXPECT_THROW(radiationImpedance(hydro, 3, omega), std::invalid_argument);
}

TEST(HullHydrodynamics, PanelsAtPoseFollowTheBodyExactWettedSurface) {
  // The building block of the body-exact instantaneous part (docs/outer_flow.md §9): the mean
  // panels carried to the wetted surface at pose q.
  const HullHydrodynamics hydro(boxHydro(), nullptr);
  const OuterPanels& mean = hydro.outerModel().panels();
  const OuterPanels same = panelsAtPose(hydro.hull(), mean, Eigen::Vector3d::Zero());
  ASSERT_EQ(same.size(), mean.size());
  EXPECT_LT((same.start_E - mean.start_E).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((same.end_E - mean.end_E).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((same.modes - mean.modes).cwiseAbs().maxCoeff(), 1e-12);

  // Heave 0.1 m down: the sides grow to 1.1 m, the bottom corners move with the body.
  const Eigen::Vector3d down(0.0, -0.1, 0.0);
  const OuterPanels deep = panelsAtPose(hydro.hull(), mean, down);
  ASSERT_EQ(deep.size(), mean.size());
  EXPECT_NEAR(deep.start_E(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(deep.end_E(1, deep.size() - 1), 0.0, 1e-15);
  int corners = 0;
  for (int j = 0; j < deep.size(); ++j) {
    const Eigen::Vector2d a = deep.start_E.col(j);
    // every node on the posed box: |y| = 1 (sides) or z = −1.1 (bottom)
    EXPECT_LT(std::min(std::abs(std::abs(a.x()) - 1.0), std::abs(a.y() + 1.1)), 1e-12) << j;
    if ((a - Eigen::Vector2d(1.0, -1.1)).norm() < 1e-12 ||
        (a - Eigen::Vector2d(-1.0, -1.1)).norm() < 1e-12)
      ++corners;
  }
  EXPECT_EQ(corners, 2);  // both keel corners are panel nodes
  // Its Rankine added mass against a model of the box built at draught 1.1 m.
  HullHydrodynamicsConfig at11 = boxHydro();
  at11.hull.draught_m = 1.1;
  const HullHydrodynamics deeper(at11, nullptr);
  const Eigen::Matrix3d a_pose = rankineAddedMass(deep, kRho);
  const Eigen::Matrix3d a_ref = rankineAddedMass(deeper.outerModel().panels(), kRho);
  const Eigen::Matrix3d a_mean = rankineAddedMass(mean, kRho);
  std::printf("[ MEASURED ] panels at heave -0.1 m: A_inf33/(rho B T) %.5f vs the T = 1.1 m box "
              "model %.5f (%+.2e), mean %.5f; A_inf22 %.5f vs %.5f (%+.2e), mean %.5f\n",
              a_pose(1, 1) / (kRho * 2.0), a_ref(1, 1) / (kRho * 2.0),
              a_pose(1, 1) / a_ref(1, 1) - 1, a_mean(1, 1) / (kRho * 2.0),
              a_pose(0, 0) / (kRho * 2.0), a_ref(0, 0) / (kRho * 2.0),
              a_pose(0, 0) / a_ref(0, 0) - 1, a_mean(0, 0) / (kRho * 2.0));
  EXPECT_NEAR(a_pose(1, 1) / a_ref(1, 1), 1.0, 5e-3);
  EXPECT_NEAR(a_pose(0, 0) / a_ref(0, 0), 1.0, 5e-3);
  EXPECT_GT(std::abs(a_pose(0, 0) / a_mean(0, 0) - 1), 0.05);  // and the draught does matter

  // Heeled and swayed: ends on z = 0, nodes on the posed outline, one piece.
  const Eigen::Vector3d heeled(0.05, 0.02, 0.2);
  const OuterPanels h = panelsAtPose(hydro.hull(), mean, heeled);
  EXPECT_NEAR(h.start_E(1, 0), 0.0, 1e-15);
  EXPECT_NEAR(h.end_E(1, h.size() - 1), 0.0, 1e-15);
  const double c = std::cos(0.2), sn = std::sin(0.2);
  for (int j = 0; j < h.size(); ++j) {
    const Eigen::Vector2d d = h.centre_E.col(j) - heeled.head<2>();
    const Eigen::Vector2d b(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());  // body frame
    EXPECT_LT(std::min(std::abs(std::abs(b.x()) - 1.0), std::abs(b.y() + 1.0)), 1e-12) << j;
  }
  // A pose that immerses the deck corner (heel 1.2 rad) changes the topology: refused.
  EXPECT_THROW(panelsAtPose(hydro.hull(), mean, Eigen::Vector3d(0, 0, 1.2)),
               std::invalid_argument);
}

TEST(HullHydrodynamics, BodyExactInstantaneousPartFollowsThePose) {
  // outer_flow.instantaneous_surface: body_exact. At the rest pose the posed step system is the
  // mean one; at a heave offset its instantaneous added mass is that of a model built at the
  // new draught (the reference), which the mean surface misses.
  const HullHydrodynamics hydro(boxHydro(), nullptr);
  const OuterFlowModel& model = hydro.outerModel();
  const OuterStepSystem rest =
      model.posedStepSystem(panelsAtPose(hydro.hull(), model.panels(), Eigen::Vector3d::Zero()),
                            Eigen::Vector2d::Zero());
  const OuterStepSystem& mean = model.meanStepSystem();
  EXPECT_LT((rest.added_mass - mean.added_mass).norm(), 1e-10 * mean.added_mass.norm());
  EXPECT_LT((rest.pressure_to_force - mean.pressure_to_force).norm(),
            1e-10 * mean.pressure_to_force.norm());
  const Eigen::Vector3d down(0.0, -0.1, 0.0);
  const OuterStepSystem deep =
      model.posedStepSystem(panelsAtPose(hydro.hull(), model.panels(), down), down.head<2>());
  HullHydrodynamicsConfig at11 = boxHydro();
  at11.hull.draught_m = 1.1;
  const HullHydrodynamics deeper(at11, nullptr);
  const Eigen::Matrix3d& ref = deeper.outerModel().stepAddedMass();
  std::printf("[ MEASURED ] body-exact A_step at heave -0.1 m: A33/(rho B T) %.5f vs the "
              "T = 1.1 m model %.5f (%+.2e), mean surface %.5f; A22 %.5f vs %.5f (%+.2e), mean "
              "%.5f\n",
              deep.added_mass(1, 1) / (kRho * kB), ref(1, 1) / (kRho * kB),
              deep.added_mass(1, 1) / ref(1, 1) - 1, mean.added_mass(1, 1) / (kRho * kB),
              deep.added_mass(0, 0) / (kRho * kB), ref(0, 0) / (kRho * kB),
              deep.added_mass(0, 0) / ref(0, 0) - 1, mean.added_mass(0, 0) / (kRho * kB));
  EXPECT_NEAR(deep.added_mass(1, 1) / ref(1, 1), 1.0, 5e-3);
  EXPECT_NEAR(deep.added_mass(0, 0) / ref(0, 0), 1.0, 5e-3);
  EXPECT_GT(std::abs(mean.added_mass(0, 0) / ref(0, 0) - 1), 0.05);

  // Coupled free heave decay: the same as the mean surface at small amplitude; at 0.2 T the
  // difference is reported.
  HullHydrodynamicsConfig exact = boxHydro();
  exact.instantaneous_surface = InstantaneousSurface::kBodyExact;
  long fallbacks = -1;
  for (double z0 : {0.01, 0.2}) {
    const DecayMeasurement m = heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr,
                                          nullptr, boxHydro(), z0);
    const DecayMeasurement e = heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr,
                                          nullptr, exact, z0, &fallbacks);
    std::printf("[ MEASURED ] free heave decay from %.2f m: body-exact instantaneous part period "
                "%.4f s vs mean surface %.4f s (%+.3f%%), log decrement %.4f vs %.4f (%+.3f%%)\n",
                z0, e.period_s, m.period_s, 100 * (e.period_s / m.period_s - 1), e.log_decrement,
                m.log_decrement, 100 * (e.log_decrement / m.log_decrement - 1));
    EXPECT_EQ(fallbacks, 0);
    if (z0 < 0.05) {
      EXPECT_NEAR(e.period_s / m.period_s, 1.0, 2e-3);
      EXPECT_NEAR(e.log_decrement / m.log_decrement, 1.0, 1e-2);
    }
  }
}

TEST(HullHydrodynamics, ExactMemoryModeInAFreeHeaveDecay) {
  // outer_flow.memory: exact in the coupled stepping: the mean-mode load plus the lagged
  // body-exact correction f_exact − f_mean. Coarse (16 panels, 6 s of memory) so that the exact
  // flow costs ~50 ms per step; the mean mode on the same numerics is the reference at small
  // motion (constant panels without the lid, B-spline elements, the extended lid), the
  // large-motion difference is reported.
  struct Variant {
    const char* name;
    HullElements elements;
    IrregularFrequencyRemoval lid;
    double z0;
  };
  for (const Variant& v :
       {Variant{"", HullElements::kConstant, IrregularFrequencyRemoval::kNone, 0.01},
        Variant{"", HullElements::kConstant, IrregularFrequencyRemoval::kNone, 0.2},
        Variant{", B-spline elements", HullElements::kQuadraticBspline,
                IrregularFrequencyRemoval::kNone, 0.01},
        Variant{", extended lid", HullElements::kConstant, IrregularFrequencyRemoval::kExtendedLid,
                0.01}}) {
    HullHydrodynamicsConfig mean = boxHydro();
    mean.outer.max_panel_length_m = 0.25;
    mean.outer.memory_length_s = 6.0;
    mean.outer.space_gauss_points = 3;
    mean.outer.fine_kernel_time_s = 1.0;  // sampled hull weights beyond 1 s: half the exact cost
    mean.outer.irregular_frequency_removal = v.lid;
    mean.outer.hull_elements = v.elements;
    if (v.elements == HullElements::kQuadraticBspline) mean.outer.panel_clustering = 1.0;
    HullHydrodynamicsConfig exact = mean;
    exact.memory_mode = OuterMemoryMode::kExact;
    const DecayMeasurement m =
        heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr, nullptr, mean, v.z0);
    const DecayMeasurement e =
        heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr, nullptr, exact, v.z0);
    std::printf("[ MEASURED ] free heave decay from %.2f m, exact memory mode%s: period %.4f s vs "
                "mean %.4f s (%+.3f%%), log decrement %.4f vs %.4f (%+.3f%%)\n",
                v.z0, v.name, e.period_s, m.period_s, 100 * (e.period_s / m.period_s - 1),
                e.log_decrement, m.log_decrement, 100 * (e.log_decrement / m.log_decrement - 1));
    if (v.z0 < 0.05) {
      EXPECT_NEAR(e.period_s / m.period_s, 1.0, 0.01) << v.name;
      EXPECT_NEAR(e.log_decrement / m.log_decrement, 1.0, 0.01) << v.name;
    }
  }
}

TEST(HullHydrodynamics, BsplineHullElementsInACoupledHeaveDecay) {
  // outer_flow.hull_elements: quadratic_bspline with the extended lid (the vessel default) in
  // the coupled stepping: free heave decay with 20 B-spline panels against 80 constant panels
  // (both cosine-clustered), and 20 constant panels for scale.
  auto decay = [](int panels, HullElements el) {
    HullHydrodynamicsConfig c = boxHydro();
    c.outer.max_panel_length_m = 4.0 / panels;
    c.outer.panel_clustering = 1.0;
    c.outer.hull_elements = el;
    return heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr, nullptr, c);
  };
  const DecayMeasurement ref = decay(80, HullElements::kConstant);
  const DecayMeasurement b20 = decay(20, HullElements::kQuadraticBspline);
  const DecayMeasurement c20 = decay(20, HullElements::kConstant);
  std::printf("[ MEASURED ] free heave decay: 80 constant panels period %.4f s, log decrement "
              "%.4f; 20 B-spline panels %+.3f%%, %+.3f%%; 20 constant panels %+.3f%%, %+.3f%%\n",
              ref.period_s, ref.log_decrement, 100 * (b20.period_s / ref.period_s - 1),
              100 * (b20.log_decrement / ref.log_decrement - 1),
              100 * (c20.period_s / ref.period_s - 1),
              100 * (c20.log_decrement / ref.log_decrement - 1));
  EXPECT_NEAR(b20.period_s / ref.period_s, 1.0, 2e-3);
  EXPECT_NEAR(b20.log_decrement / ref.log_decrement, 1.0, 1e-2);
  // With the body-exact instantaneous part: the posed B-spline system at rest is the mean
  // one, and at 0.1 T deeper its A_step is that of a B-spline model built at T = 1.1 m.
  HullHydrodynamicsConfig bs = boxHydro();
  bs.outer.hull_elements = HullElements::kQuadraticBspline;
  bs.outer.max_panel_length_m = 0.2;
  bs.outer.panel_clustering = 1.0;
  const HullHydrodynamics hb(bs, nullptr);
  const OuterFlowModel& mb = hb.outerModel();
  const OuterStepSystem rest = mb.posedStepSystem(
      panelsAtPose(hb.hull(), mb.panels(), Eigen::Vector3d::Zero()), Eigen::Vector2d::Zero());
  EXPECT_LT((rest.added_mass - mb.stepAddedMass()).norm(), 1e-10 * mb.stepAddedMass().norm());
  const Eigen::Vector3d down(0.0, -0.1, 0.0);
  const OuterStepSystem deep =
      mb.posedStepSystem(panelsAtPose(hb.hull(), mb.panels(), down), down.head<2>());
  HullHydrodynamicsConfig bs11 = bs;
  bs11.hull.draught_m = 1.1;
  const Eigen::Matrix3d a11 = HullHydrodynamics(bs11, nullptr).outerModel().stepAddedMass();
  std::printf("[ MEASURED ] B-spline body-exact A_step at heave -0.1 m vs the T = 1.1 m model: "
              "A33 %+.2e, A22 %+.2e\n",
              deep.added_mass(1, 1) / a11(1, 1) - 1, deep.added_mass(0, 0) / a11(0, 0) - 1);
  EXPECT_NEAR(deep.added_mass(1, 1) / a11(1, 1), 1.0, 5e-3);
  EXPECT_NEAR(deep.added_mass(0, 0) / a11(0, 0), 1.0, 5e-3);
  // And in a coupled decay: body-exact with B-splines = mean-surface B-splines at small motion.
  HullHydrodynamicsConfig bse = bs;
  bse.instantaneous_surface = InstantaneousSurface::kBodyExact;
  long fallbacks = -1;
  const DecayMeasurement dm =
      heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr, nullptr, bs);
  const DecayMeasurement de = heaveDecay(CouplingMethod::kModeDecomposition, nullptr, nullptr,
                                         nullptr, bse, 0.01, &fallbacks);
  std::printf("[ MEASURED ] B-spline heave decay from 0.01 m, body-exact vs mean surface: period "
              "%+.3f%%, log decrement %+.3f%%\n",
              100 * (de.period_s / dm.period_s - 1), 100 * (de.log_decrement / dm.log_decrement - 1));
  EXPECT_EQ(fallbacks, 0);
  EXPECT_NEAR(de.period_s / dm.period_s, 1.0, 2e-3);
  EXPECT_NEAR(de.log_decrement / dm.log_decrement, 1.0, 1e-2);
  // (With the exact memory: ExactMemoryModeInAFreeHeaveDecay.)
}

// The box in regular beam waves (A 5 mm, T 2.6 s), roll held by a stiff spring, sway by a soft
// mooring about y_moor, started at rest at sway y0 (the wave's phase θ at y = 0). Returns
// (t, sway, heave, roll) rows.
struct MotionRecord {
  std::vector<double> t, y, z, r;
};

// Steps `sim` for duration_s in steps of dt, recording the pose after each.
MotionRecord recordMotion(CoupledSimulation* sim, double dt, double duration_s) {
  MotionRecord rec;
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  for (int n = 0; n < steps; ++n) {
    sim->step(dt);
    rec.t.push_back(sim->time());
    rec.y.push_back(sim->pose()[0]);
    rec.z.push_back(sim->pose()[1]);
    rec.r.push_back(sim->pose()[2]);
  }
  return rec;
}

MotionRecord boxInWaves(double y0, double phase, double push_N_m, double duration_s,
                        double slow_period_s = -1.0) {
  SeaStateConfig sea = regularSea(0.005, 2.6);
  sea.phase_rad = phase;
  const IncidentWaveField waves(sea, 0.0);
  HullHydrodynamicsConfig hc = boxHydro();
  if (slow_period_s >= 0.0) hc.slow_position_period_s = slow_period_s;
  HullHydrodynamics hydro(hc, &waves);
  CoupledSimulation sim(boxBody(), {}, kG, CouplingConfig());
  attachSea(&sim, &hydro, true);
  sim.addLoad("springs", [=](double, const PlanarMotion& mo) {
    const double fy = push_N_m > 0.0 ? push_N_m - 400.0 * mo.v[0]  // a tow: F − c v
                                     : -2e3 * (mo.q[0] - y0) - 2e3 * mo.v[0];
    return Eigen::Vector3d(fy, 0.0, -2e5 * mo.q[2] - 2e4 * mo.v[2]);
  });
  sim.setState(Eigen::Vector3d(y0, 0.0, 0.0), Eigen::Vector3d::Zero(), 0.0);
  return recordMotion(&sim, kDt, duration_s);
}

TEST(HullHydrodynamics, TheOuterFlowIsTranslationInvariant) {
  // Airy waves are invariant under y → y + Y with θ → θ + kY (S = ωt − ky + θ): the same box
  // moored at Y = 2.5 m in that sea must move exactly as the one at 0, its sway shifted by Y.
  // That needs S_0's diffraction data to be taken where the body is (docs/outer_flow.md §11);
  // taken at y = 0, the second box met them kY = 1.49 rad out of phase with its Froude–Krylov
  // pressure: heave differences of 1.05e-2 m on a 9.1e-3 m heave (measured with ξ ≡ 0).
  const double period = 2.6, omega = 2 * kPi / period, k = omega * omega / kG, shift = 2.5;
  const MotionRecord a = boxInWaves(0.0, 0.0, 0.0, 15.0);
  const MotionRecord b = boxInWaves(shift, k * shift, 0.0, 15.0);
  double dz = 0, dy = 0, zmax = 0;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    dz = std::max(dz, std::abs(b.z[i] - a.z[i]));
    dy = std::max(dy, std::abs(b.y[i] - shift - a.y[i]));
    zmax = std::max(zmax, std::abs(a.z[i]));
  }
  std::printf("[ MEASURED ] box moored at y = 0 and at y = %.1f m (wave phase + k Y): max "
              "|heave difference| %.2e m (of %.2e), max |sway - Y difference| %.2e m\n",
              shift, dz, zmax, dy);
  EXPECT_LT(dz, 1e-9);
  EXPECT_LT(dy, 1e-9);
}

// Complex amplitude Z of x ≈ p0 + p1 t + Re(Z e^{iφ}), φ = ωt − k y(t): the response relative to
// the incident wave's phase at the body's position (a moving body meets it at the encounter
// frequency ω − kU).
std::complex<double> amplitudeAtTheBody(const MotionRecord& r, const std::vector<double>& x,
                                        double omega, double t0) {
  const double k = omega * omega / kG;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < r.t.size(); ++i)
    if (r.t[i] >= t0) rows.push_back(i);
  Eigen::MatrixXd a(rows.size(), 4);
  Eigen::VectorXd b(rows.size());
  for (std::size_t n = 0; n < rows.size(); ++n) {
    const std::size_t i = rows[n];
    const double phi = omega * r.t[i] - k * r.y[i];
    a.row(static_cast<Eigen::Index>(n)) << 1.0, r.t[i] - t0, std::cos(phi), std::sin(phi);
    b[static_cast<Eigen::Index>(n)] = x[i];
  }
  const Eigen::Vector4d p = a.colPivHouseholderQr().solve(b);
  return {p[2], -p[3]};  // a cos φ + b sin φ = Re((a − i b) e^{iφ})
}

TEST(HullHydrodynamics, ADriftingBoxHeavesAsTheLinearPredictionAtItsEncounterFrequency) {
  // The issue-14 failure: a free-floating section that drifts loses its heave response while the
  // moored one keeps it, because the diffraction data stayed at the start position. A tow of
  // 20 N/m against 400 N s/m (U ≈ 0.05 m/s, 1.2 % of the wave's phase speed) carries the box
  // about 2.5 m (0.23 wavelengths) in 60 s. Its heave over the last three periods, relative to
  // the incident wave at its position, against the classical low-speed prediction: the fixed-
  // body excitation at ω over C − ω_e²(m + a(ω_e)) + iω_e b(ω_e), the zero-speed added mass and
  // damping at the encounter frequency ω_e = ω − kU (T = 2.6 s is near the heave resonance,
  // where ω_e moves the response by several per cent). Within 2 % and 0.03 rad, as the moored
  // box against its own prediction at ω; what is left out are the moving-frame terms of order
  // U/c (docs/outer_flow.md §11). With the data at the start position (ξ ≡ 0) the towed box
  // heaved 34 % less than its prediction, 1.12 rad out of phase.
  const double period = 2.6, omega = 2 * kPi / period, k = omega * omega / kG;
  const double t0 = 60.0 - 3 * period, amp = 0.005;
  const MotionRecord moored = boxInWaves(0.0, 0.0, 0.0, 60.0);
  const MotionRecord towed = boxInWaves(0.0, 0.0, 20.0, 60.0);
  double u = 0;  // the mean tow speed over the window
  for (std::size_t i = 0; i < towed.t.size(); ++i)
    if (towed.t[i] >= t0) {
      u = (towed.y.back() - towed.y[i]) / (towed.t.back() - towed.t[i]);
      break;
    }
  const IncidentWaveField waves(regularSea(amp, period), 0.0);
  HullHydrodynamics hydro(boxHydro(), &waves);
  const std::complex<double> f = waveExcitation(hydro, boxHydro(), waves, omega)[1];
  const double m = boxBody().mass_kg_m, c33 = kRho * kG * kB;
  const auto predicted = [&](double w) {
    const std::pair<double, double> ab = radiationCoefficients(hydro, 1, w);
    return f / std::complex<double>(c33 - w * w * (m + ab.first), w * ab.second);
  };
  const double omega_e = omega - k * u;
  const std::complex<double> pm = predicted(omega), pt = predicted(omega_e);
  const std::complex<double> hm = amplitudeAtTheBody(moored, moored.z, omega, t0);
  const std::complex<double> ht = amplitudeAtTheBody(towed, towed.z, omega, t0);
  std::printf("[ MEASURED ] box towed %.2f m at %.4f m/s in regular waves T = %.1f s (w_e/w = "
              "%.4f): heave |Z|/A %.4f vs prediction at w_e %.4f (%+.2f%%, phase %+.4f rad); "
              "moored %.4f vs %.4f at w (%+.2f%%, %+.4f rad)\n",
              towed.y.back(), u, period, omega_e / omega, std::abs(ht) / amp,
              std::abs(pt) / amp, 100 * (std::abs(ht / pt) - 1), std::arg(ht / pt),
              std::abs(hm) / amp, std::abs(pm) / amp, 100 * (std::abs(hm / pm) - 1),
              std::arg(hm / pm));
  EXPECT_GT(towed.y.back(), 2.0);
  EXPECT_NEAR(std::abs(ht / pt), 1.0, 0.02);
  EXPECT_LT(std::abs(std::arg(ht / pt)), 0.03);
  EXPECT_NEAR(std::abs(hm / pm), 1.0, 0.02);
  EXPECT_LT(std::abs(std::arg(hm / pm)), 0.03);
}

// The drifting section (config/drifting_box.yaml, coarser: 30 panels, T/32): the
// 0.3 m box, T 0.1 m, KG 0.07 m, radius of gyration 0.10 m, in beam waves T 0.769 s
// (ω√(B/2g) = 1.01), free (no mooring) or moored in sway (30 N/m per m, 20 N s/m per m).
constexpr double kSmallBoxPeriod = 0.769, kSmallBoxAmplitude = 0.0004;

HullHydrodynamicsConfig smallBox() {
  HullHydrodynamicsConfig hc;
  hc.hull.type = HullType::kBox;
  hc.hull.breadth_m = 0.3;
  hc.hull.draught_m = 0.1;
  hc.hull.depth_m = 0.2;
  hc.outer.time_step_s = kSmallBoxPeriod / 32;
  hc.outer.memory_length_s = 10.0;
  hc.outer.max_panel_length_m = 0.5 / 30;
  hc.second_order_loads = true;
  hc.outer.irregular_frequency_removal = IrregularFrequencyRemoval::kNone;
  hc.outer.density_kg_m3 = kRho;
  hc.outer.gravity_m_s2 = kG;
  return hc;
}

MotionRecord smallBoxInWaves(bool moored, double duration_s,
                             const std::shared_ptr<const OuterFlowModel>& model, double amp) {
  SeaStateConfig sea = regularSea(amp, kSmallBoxPeriod);
  sea.ramp_time_s = 3.0;
  const IncidentWaveField waves(sea, 0.0);
  const HullHydrodynamicsConfig hc = smallBox();
  HullHydrodynamics hydro(hc, &waves, model);
  RigidBodyConfig body;
  body.mass_kg_m = hydro.displacedMass();
  body.cog_B = Eigen::Vector2d(0.0, -0.03);
  body.roll_inertia_kgm2_m = body.mass_kg_m * 0.01;
  CoupledSimulation sim(body, {}, kG, CouplingConfig());
  attachSea(&sim, &hydro, true);
  if (moored)
    sim.addLoad("mooring", [](double, const PlanarMotion& mo) {
      return Eigen::Vector3d(-30.0 * mo.q[0] - 20.0 * mo.v[0], 0.0, 0.0);
    });
  return recordMotion(&sim, hc.outer.time_step_s, duration_s);
}

TEST(HullHydrodynamics, AFreeSectionDriftsFurtherThanItsBreadthAndHeavesAsItsMooredCopy) {
  // Issue 14's first test: the free box drifts down-wave by more than its breadth under the
  // wave drift force (docs/outer_flow.md §12) while its heave, relative to the incident wave at
  // its position, stays that of the moored copy. A drifting body meets the waves at the
  // encounter frequency ω_e = ω − kU, and above the heave resonance that moves the response by
  // several per cent: the comparison is of the ratio free/moored against the linear
  // prediction's ratio H(ω_e)/H(ω), H = F(ω)/(C − ω²(m + a) + iωb) (as the towed test above);
  // the raw ratio is printed. What is left out are the moving-frame terms of order U/c
  // (docs/outer_flow.md §11): measured, the residual is 2.1–2.8 U/c (A 2, 1, 0.7, 0.5 mm:
  // U/c 1.42, 0.59, 0.41, 0.29 %, residual +3.0, +1.5, +1.1, +0.8 %), so A = 0.4 mm keeps U/c
  // at ≈ 0.25 % over the 0.3 m of drift. With the calm surface held at the start position the
  // free box's heave fell to 0.14 of the moored one's by 48 periods (scripts/drift_check).
  const double period = kSmallBoxPeriod, omega = 2 * kPi / period, k = omega * omega / kG;
  const double amp = kSmallBoxAmplitude, duration = 240.0, t0 = duration - 6 * period;
  const HullHydrodynamicsConfig hc = smallBox();
  const auto model = std::make_shared<const OuterFlowModel>(hc.outer, meanContour(HullSection(hc.hull), hc.outer));
  const MotionRecord moored = smallBoxInWaves(true, duration, model, amp);
  const MotionRecord free = smallBoxInWaves(false, duration, model, amp);
  double u = 0;
  for (std::size_t i = 0; i < free.t.size(); ++i)
    if (free.t[i] >= t0) {
      u = (free.y.back() - free.y[i]) / (free.t.back() - free.t[i]);
      break;
    }
  const double omega_e = omega - k * u;
  const std::complex<double> f = amp * svs::waveExcitation(hc, model, omega)[1];
  const double m = kRho * 0.3 * 0.1, c33 = kRho * kG * 0.3;
  const auto predicted = [&](double w) {
    const std::complex<double> z = svs::radiationImpedance(model, 1, w)[1];
    return f / std::complex<double>(c33 - w * w * m - z.real(), -z.imag());
  };
  const std::complex<double> hm = amplitudeAtTheBody(moored, moored.z, omega, t0);
  const std::complex<double> hf = amplitudeAtTheBody(free, free.z, omega, t0);
  const std::complex<double> expected = predicted(omega_e) / predicted(omega);
  std::printf("[ MEASURED ] 0.3 m box free vs moored, A %.1f mm T 0.769 s: free drifted %.3f m "
              "(%.2f B) in %.0f s, U %.4f m/s over the last 6 periods (U/c %.2f%%); heave/A free "
              "%.4f moored %.4f (prediction %.4f at w), free/moored %.4f, predicted H(w_e)/H(w) "
              "%.4f: %+.2f%%, phase %+.4f rad\n",
              1e3 * amp, free.y.back(), free.y.back() / 0.3, duration, u, 100 * u * omega / kG,
              std::abs(hf) / amp, std::abs(hm) / amp, std::abs(predicted(omega)) / amp,
              std::abs(hf / hm), std::abs(expected), 100 * (std::abs(hf / hm / expected) - 1),
              std::arg(hf / hm / expected));
  EXPECT_GT(free.y.back(), 0.3);
  EXPECT_NEAR(std::abs(hf / hm / expected), 1.0, 0.01);
  EXPECT_LT(std::abs(std::arg(hf / hm / expected)), 0.03);
}

// The mean drift force of the box B/T = 2 in regular beam waves, near field against far field.
// Near field: the time average of the whole sea load in sway (hydrostatics and Froude–Krylov on
// the body-exact surface, f_S with its second-order part) over the last 4 periods. Far field:
// the momentum balance (Longuet-Higgins; Maruo's relation for a body that absorbs no energy)
//   F̄ = ¼ρgA²(1 + |R|² − |T|²)  (= ½ρgA²|R|² when |R|² + |T|² = 1),
// R, T from the Kochin amplitudes of the same run's φ_S,t on S_0 (radiated + diffracted waves;
// docs/outer_flow.md §5, §12). `free`: the box floats in heave and roll and in sway on a soft
// mooring (natural period ≈ 10 wave periods, damping ratio 0.3) that holds its mean position;
// the mooring's damper absorbs energy, so only the momentum form holds there.
struct DriftMeasurement {
  double near = 0, momentum = 0;
};

DriftMeasurement driftForce(int steps_per_period, bool free, double bilge_radius_m,
                            bool second_order = true) {
  const double period = steps_per_period * kDt, omega = 2 * kPi / period, amp = 0.01;
  const IncidentWaveField waves(regularSea(amp, period), 0.0);
  HullHydrodynamicsConfig hc = boxHydro();
  hc.hull.bilge_radius_m = bilge_radius_m;
  hc.second_order_loads = second_order;
  HullHydrodynamics hydro(hc, &waves);
  const int analysis = 4 * steps_per_period;
  const int steps = free ? 60 * steps_per_period : 16 * steps_per_period;
  std::vector<double> ts, fy;
  std::vector<Eigen::VectorXd> xs, bs;
  auto record = [&](double t, const PlanarMotion& m) {
    const HullPressureLoads& pl = hydro.pressureLoads(t, m.q);
    const Eigen::Vector3d f = pl.hydrostatic + pl.froude_krylov.linear +
                              pl.froude_krylov.quadratic + hydro.loadAt(t, m);
    ts.push_back(t);
    fy.push_back(f[0]);
    xs.push_back(hydro.stepper().phiT());
    bs.push_back(hydro.stepper().normalPhiT());
  };
  if (!free) {
    const PlanarMotion rest;
    for (int n = 0; n < steps; ++n) {
      hydro.beginStep(n * kDt, kDt);
      hydro.endStep((n + 1) * kDt, rest);
      if (n + 1 > steps - analysis) record((n + 1) * kDt, rest);
    }
  } else {
    RigidBodyConfig body = boxBody();
    body.mass_kg_m = hydro.displacedMass();
    const double m_eff = 2.0 * body.mass_kg_m, w_s = omega / 10;  // sway added mass ≈ m
    const double k_m = m_eff * w_s * w_s, c_m = 2 * 0.3 * m_eff * w_s;
    CoupledSimulation sim(body, {}, kG, CouplingConfig());
    attachSea(&sim, &hydro, true);
    sim.addLoad("mooring", [=](double, const PlanarMotion& mo) {
      return Eigen::Vector3d(-k_m * mo.q[0] - c_m * mo.v[0], 0.0, 0.0);
    });
    for (int n = 0; n < steps; ++n) {
      sim.step(kDt);
      if (n + 1 > steps - analysis) {
        PlanarMotion mo;
        mo.q = sim.pose();
        mo.v = sim.velocity();
        mo.a = sim.acceleration();
        record(sim.time(), mo);
      }
    }
  }
  DriftMeasurement d;
  for (double f : fy) d.near += f / static_cast<double>(fy.size());
  // Complex amplitudes at ω over the window (whole periods: plain Fourier sums).
  const int n = hydro.outerModel().panelCount();
  Eigen::VectorXcd xh = Eigen::VectorXcd::Zero(n), bh = Eigen::VectorXcd::Zero(n);
  for (std::size_t s = 0; s < ts.size(); ++s) {
    const std::complex<double> e =
        2.0 / static_cast<double>(ts.size()) * std::exp(std::complex<double>(0, -omega * ts[s]));
    xh += xs[s].head(n).cast<std::complex<double>>() * e;
    bh += bs[s].head(n).cast<std::complex<double>>() * e;
  }
  const double K = omega * omega / kG;
  const OuterPanels& panels = hydro.outerModel().panels();
  const std::complex<double> refl = kochinAmplitude(panels, xh, bh, K, -1) / (kG * amp);
  const std::complex<double> trans =
      1.0 - std::complex<double>(0, 1) * kochinAmplitude(panels, xh, bh, K, +1) / (kG * amp);
  d.momentum = 0.25 * kRho * kG * amp * amp * (1 + std::norm(refl) - std::norm(trans));
  std::printf(
      "[ MEASURED ] drift force, box B/T=2 bilge r %.2f m %s%s, T %.2f s (w^2B/2g %.3f): near "
      "field %.5f, momentum %.5f N/m (%+.2f%%), 1/2 rho g A^2 |R|^2 %.5f; |R| %.4f |T| %.4f "
      "|R|^2+|T|^2-1 %+.1e\n",
      bilge_radius_m, free ? "free" : "fixed", second_order ? "" : " (second-order loads off)",
      period, omega * omega * kB / (2 * kG), d.near, d.momentum, 100 * (d.near / d.momentum - 1),
      0.5 * kRho * kG * amp * amp * std::norm(refl), std::abs(refl), std::abs(trans),
      std::norm(refl) + std::norm(trans) - 1);
  return d;
}

TEST(HullHydrodynamics, TheFixedSectionsMeanDriftForceMatchesTheFarFieldMomentumBalance) {
  // The sharp box (the near field's hardest case is a rolling sharp box, below).
  for (int m : {56, 40, 32}) {
    const DriftMeasurement d = driftForce(m, false, 0.0);
    EXPECT_NEAR(d.near / d.momentum, 1.0, 0.03) << "T " << m * kDt;
  }
}

TEST(HullHydrodynamics, TheFloatingSectionsMeanDriftForceMatchesTheFarFieldMomentumBalance) {
  // With a bilge radius of 0.2 B. On the sharp box the pressure integration converges only
  // like h^{1/3} where the corner flow of roll dominates (docs/outer_flow.md §12).
  for (int m : {56, 40, 32}) {
    const DriftMeasurement d = driftForce(m, true, 0.4);
    EXPECT_NEAR(d.near / d.momentum, 1.0, 0.03) << "T " << m * kDt;
  }
}

TEST(HullHydrodynamics, StepMustMatchTheOuterFlowTimeStep) {
  HullHydrodynamics hydro(boxHydro(), nullptr);
  EXPECT_THROW(hydro.beginStep(0.0, 0.5 * kDt), std::invalid_argument);
  HullHydrodynamicsConfig bad = boxHydro();
  bad.outer.memory_length_s = -1.0;
  bad.hull.draught_m = 5.0;  // deeper than the depth
  try {
    HullHydrodynamics h(bad, nullptr);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("outer_flow.memory_length"), std::string::npos) << what;
    // Scenario keys, not field names with their units.
    EXPECT_EQ(what.find("memory_length_s"), std::string::npos) << what;
    EXPECT_NE(what.find("body.hull.draught"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace svs
