// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Tests of the mean-position time-domain outer flow (docs/outer_flow.md §6): forced harmonic
// sway/heave of a box B/T = 2 from rest with a smooth ramp; added mass and damping by Fourier
// analysis over whole periods; damping vs the radiated energy flux from the far-field
// (Kochin) amplitude of the computed body data; symmetry; the infinite-frequency limit;
// the semicircle's analytic A∞33 = ρπR²/2; memory truncation; wave excitation of the fixed
// box vs the Haskind relation (closed-form Airy incident wave, Froude–Krylov + diffraction);
// box B/T = 3; Kramers–Kronig causality from one impulse run.
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

#include <gtest/gtest.h>

#include "reference_gauss_legendre.hpp"

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <vector>

namespace svs {
namespace {

using cd = std::complex<double>;
constexpr double kG = TransientGreenFunction::kStandardGravity;
constexpr double kRho = 1025.0;

std::vector<Eigen::Vector2d> boxContour(double B, double T) {
  return {{B / 2, 0.0}, {B / 2, -T}, {-B / 2, -T}, {-B / 2, 0.0}};
}

std::vector<Eigen::Vector2d> semicircleContour(double R, int panels) {
  std::vector<Eigen::Vector2d> c;
  for (int m = 0; m <= panels; ++m) {
    const double th = kPi * m / panels;
    c.emplace_back(R * std::cos(th), -R * std::sin(th));
  }
  return c;
}

/// Smooth ramp r(u) = u − sin(2πu)/(2π) on [0, 1], with r, r′, r″ continuous at both ends;
/// r, dr/dt, d²r/dt² at time t for a ramp of duration ramp_s (1, 0, 0 after it).
void smoothRamp(double t, double ramp_s, double& r, double& r1, double& r2) {
  r = 1.0;
  r1 = r2 = 0.0;
  if (t < ramp_s) {
    const double u = t / ramp_s;
    r = u - std::sin(2 * kPi * u) / (2 * kPi);
    r1 = (1 - std::cos(2 * kPi * u)) / ramp_s;
    r2 = 2 * kPi * std::sin(2 * kPi * u) / (ramp_s * ramp_s);
  }
}

struct Motion {
  double amplitude, omega, ramp_s;
  void eval(double t, double& x, double& a) const {
    double r, r1, r2;
    smoothRamp(t, ramp_s, r, r1, r2);
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    x = amplitude * r * s;
    a = amplitude * (r2 * s + 2 * r1 * omega * c - r * omega * omega * s);
  }
};

struct HarmonicResult {
  double omega = 0;
  Eigen::Vector3cd force_hat;  // f = Re[f̂ e^{iωt}]
  cd motion_hat;
  double added_mass = 0, damping = 0;                        // of the forced mode
  double damping_energy = 0;                                 // from the Kochin far-field amplitudes
  double wave_amp_ratio_plus = 0, wave_amp_ratio_minus = 0;  // |A±| / |X|
  cd kochin_plus = 0.0, kochin_minus = 0.0;                  // H± of the radiated φ_t (§5)
};

// Far-field (Kochin) amplitude (core: kochinAmplitude, docs/outer_flow.md §5).
cd kochin(const OuterPanels& p, const Eigen::VectorXcd& x, const Eigen::VectorXcd& b, double K,
          int side) {
  return kochinAmplitude(p, x, b, K, side);
}

/// Least-squares analysis weights over the samples t_s of a window: y ≈ c0 + c1 τ + c2 τ² +
/// Re[ŷ e^{iωt}] (τ = t − window centre); ŷ = Σ_s w_s y_s. The polynomial absorbs the slowly
/// decaying non-harmonic transient of the start (in 2-D heave the net displaced volume of the
/// ramp leaves a long low-frequency tail), which would otherwise leak into ŷ.
std::vector<cd> analysisWeights(const std::vector<double>& t, double omega, int poly) {
  return HarmonicAnalysis(t, omega, poly).weights();
}

/// Forced motion of one mode (0 sway, 1 heave, 2 roll) from rest, smooth ramp over
/// `ramp_periods`, analysis over the last `analysis_periods` whole periods of
/// `total_periods`; ω = 2π/(M Δt) so that a period is a whole number of steps.
HarmonicResult runHarmonic(const std::shared_ptr<const OuterFlowModel>& model, int mode,
                           int steps_per_period, double amplitude, int ramp_periods,
                           int total_periods, int analysis_periods, int poly = 2) {
  const double dt = model->config().time_step_s;
  const double period = steps_per_period * dt;
  HarmonicResult res;
  res.omega = 2 * kPi / period;
  Motion mo{amplitude, res.omega, ramp_periods * period};
  OuterFlowStepper st(model);
  const int nsteps = total_periods * steps_per_period;
  const int first = nsteps - analysis_periods * steps_per_period;  // samples first … nsteps
  std::vector<double> times;
  for (int s = first; s <= nsteps; ++s) times.push_back(s * dt);
  const std::vector<cd> w = analysisWeights(times, res.omega, poly);
  const int n = model->panelCount();
  res.force_hat.setZero();
  res.motion_hat = 0.0;
  Eigen::VectorXcd xh = Eigen::VectorXcd::Zero(n), bh = Eigen::VectorXcd::Zero(n);
  for (int s = 1; s <= nsteps; ++s) {
    const double t = s * dt;
    double x, a;
    mo.eval(t, x, a);
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    acc(mode) = a;
    const Eigen::Vector3d f = st.advance(acc);
    if (s >= first) {
      const cd e = w[s - first];
      res.force_hat += f.cast<cd>() * e;
      res.motion_hat += x * e;
      xh += st.phiT().cast<cd>() * e;
      bh += st.normalPhiT().cast<cd>() * e;
    }
  }
  const cd ratio = res.force_hat(mode) / res.motion_hat;
  res.added_mass = ratio.real() / (res.omega * res.omega);
  res.damping = -ratio.imag() / res.omega;
  const double K = res.omega * res.omega / model->config().gravity_m_s2;
  res.kochin_plus = kochin(model->panels(), xh, bh, K, +1);
  res.kochin_minus = kochin(model->panels(), xh, bh, K, -1);
  const double hp = std::abs(res.kochin_plus), hm = std::abs(res.kochin_minus);
  const double X2 = std::norm(res.motion_hat);
  res.damping_energy =
      model->config().density_kg_m3 * (hp * hp + hm * hm) / (2 * std::pow(res.omega, 3) * X2);
  const double g = model->config().gravity_m_s2;
  res.wave_amp_ratio_plus = hp / g / std::sqrt(X2);
  res.wave_amp_ratio_minus = hm / g / std::sqrt(X2);
  return res;
}

// ---------------------------------------------------------------------------------------------
// Independent reference: Ursell's (1949) multipole solution for a heaving half-immersed
// circle of radius a in deep water, computed here (not digitised). Polar (r, θ), θ from the
// downward vertical: y = r sin θ, z = −r cos θ. Time factor e^{iωt}, K = ω²/g.
//   φ = A S + Σ_{m=1}^{M} p_m [(a/r)^{2m} cos 2mθ + (Ka/(2m−1)) (a/r)^{2m−1} cos(2m−1)θ],
// each multipole satisfying φ_z = Kφ on z = 0; S the outgoing wave source
//   S = PV∫₀^∞ e^{kz} cos ky/(k − K) dk − iπ e^{Kz} cos Ky    (S ~ −iπ e^{Kz − iK|y|}),
// with PV∫ e^{kζ}/(k−K) dk = ∫₀^{2K} (e^{kζ} − e^{Kζ})/(k−K) dk + e^{Kζ} E₁(−Kζ), ζ = z + iy.
// Body condition ∂φ/∂r = −cos θ on r = a (unit heave velocity), least squares at 60 points.
// a33 = ρ Re ∫ψ cos θ a dθ, b33 = −ρω Im ∫ψ cos θ a dθ.

cd expint1(cd w) {  // E₁(w), Re w ≥ 0, w ≠ 0
  if (std::abs(w) < 2.0) {
    cd sum = 0.0, term = 1.0;
    for (int n = 1; n < 60; ++n) {
      term *= -w / static_cast<double>(n);
      sum += term / static_cast<double>(n);
    }
    return -0.57721566490153286061 - std::log(w) - sum;
  }
  // Continued fraction (modified Lentz) E₁(w) = e^{−w} / (w + 1/(1 + 1/(w + 2/(1 + 2/(w + …))))).
  cd b = w + 1.0, c = 1e300, d = 1.0 / b, h = d;
  for (int i = 1; i < 500; ++i) {
    const double an = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (an * d + b);
    c = b + an / c;
    const cd del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) break;
  }
  return h * std::exp(-w);
}

/// PV∫₀^∞ e^{kζ}/(k − K) dk and its ζ-derivative (−1/ζ + K·PV).
cd pvSource(cd zeta, double K) {
  static const test::ReferenceGaussLegendre rule(64);
  const std::vector<double>& gx = rule.x;
  const std::vector<double>& gw = rule.w;
  const cd eK = std::exp(K * zeta);
  cd smooth = 0.0;
  for (std::size_t i = 0; i < gx.size(); ++i) {
    const double k = K * (1 + gx[i]);
    const double dk = k - K;
    smooth += K * gw[i] * (std::abs(dk) > 1e-14 ? (std::exp(k * zeta) - eK) / dk : zeta * eK);
  }
  return smooth + eK * expint1(-K * zeta);
}

struct MultipoleResult {
  double a33, b33;
};

MultipoleResult ursellHeave(double a, double omega, double g, double rho) {
  const double K = omega * omega / g;
  const int M = 14, npts = 60;
  const int nu = M + 1;
  Eigen::MatrixXcd A(npts, nu);
  Eigen::VectorXcd rhs(npts);
  auto sourceAt = [&](double r, double th, cd& S, cd& Sr) {
    const double y = r * std::sin(th), z = -r * std::cos(th);
    const cd zeta(z, y);
    const cd P = pvSource(zeta, K);
    const cd dP = -1.0 / zeta + K * P;
    const double ew = std::exp(K * z);
    S = P.real() - cd(0, kPi) * ew * std::cos(K * y);
    const cd Sz = dP.real() - cd(0, kPi) * K * ew * std::cos(K * y);
    const cd Sy = -dP.imag() + cd(0, kPi) * K * ew * std::sin(K * y);
    Sr = std::sin(th) * Sy - std::cos(th) * Sz;
  };
  for (int i = 0; i < npts; ++i) {
    const double th = 0.5 * kPi * (i + 0.5) / npts;
    cd S, Sr;
    sourceAt(a, th, S, Sr);
    A(i, 0) = Sr;
    for (int m = 1; m <= M; ++m) {
      const double n2 = 2.0 * m, n1 = 2.0 * m - 1;
      A(i, m) = -(n2 / a) * std::cos(n2 * th) - (K * a / n1) * (n1 / a) * std::cos(n1 * th);
    }
    rhs(i) = -std::cos(th);
  }
  const Eigen::VectorXcd c = A.colPivHouseholderQr().solve(rhs);
  // ∫_{−π/2}^{π/2} ψ cos θ a dθ by 200-point midpoint × symmetry (ψ smooth on the circle).
  cd integral = 0.0;
  const int nq = 400;
  for (int i = 0; i < nq; ++i) {
    const double th = 0.5 * kPi * (i + 0.5) / nq;
    cd S, Sr;
    sourceAt(a, th, S, Sr);
    cd psi = c(0) * S;
    for (int m = 1; m <= M; ++m)
      psi +=
          c(m) * (std::cos(2.0 * m * th) + (K * a / (2.0 * m - 1)) * std::cos((2.0 * m - 1) * th));
    integral += 2.0 * psi * std::cos(th) * a * (0.5 * kPi / nq);
  }
  return {rho * integral.real(), -rho * omega * integral.imag()};
}

OuterFlowConfig baseConfig() {
  OuterFlowConfig c;
  c.time_step_s = 0.05;
  c.memory_length_s = 15.0;
  c.max_panel_length_m = 0.1;
  c.density_kg_m3 = kRho;
  return c;
}

// ---------------------------------------------------------------------------------------------

TEST(OuterFlow, ConfigValidationListsEveryError) {
  OuterFlowConfig c;
  c.time_step_s = -1.0;
  c.max_panel_length_m = 0.0;
  c.space_gauss_points = 0;
  c.density_kg_m3 = std::nan("");
  try {
    OuterFlowModel m(c, boxContour(2, 1));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.errors().size(), 4u) << e.what();
  }
  // Reversed orientation and a contour not ending on the waterline.
  std::vector<Eigen::Vector2d> rev = {{-1, 0}, {-1, -1}, {1, -1}, {1, 0}};
  EXPECT_THROW(OuterFlowModel(baseConfig(), rev), ConfigError);
  std::vector<Eigen::Vector2d> open = {{1, 0}, {1, -1}, {-1, -1}, {-1, -0.5}};
  EXPECT_THROW(OuterFlowModel(baseConfig(), open), ConfigError);
}

TEST(OuterFlow, KernelsBuiltOnTwoThreadsAreTheSerialOnesBitForBit) {
  // setup_threads spreads the lags of the kernel build (and the B-spline transform of the
  // source kernels) over threads; each lag is computed alone, so the kernels must be the
  // serial ones to the last bit: B-splines with the lid and the product rule at every lag (the
  // vessel defaults), and constant panels with sampled lags beyond 0.5 s.
  for (const bool bspline : {true, false}) {
    OuterFlowConfig c = bspline ? vesselOuterFlowDefaults() : baseConfig();
    c.time_step_s = 0.05;
    c.memory_length_s = 4.0;
    c.max_panel_length_m = 0.25;
    c.density_kg_m3 = kRho;
    if (!bspline) c.fine_kernel_time_s = 0.5;
    c.setup_threads = 1;
    const OuterFlowModel serial(c, boxContour(2.0, 1.0));
    c.setup_threads = 2;
    const OuterFlowModel two(c, boxContour(2.0, 1.0));
    int differing = 0;
    for (int k = 0; k <= serial.memorySteps(); ++k)
      differing += (serial.systemDipoleKernel(k) != two.systemDipoleKernel(k)) +
                   (serial.sourceKernel(k) != two.sourceKernel(k));
    EXPECT_EQ(differing, 0) << (bspline ? "B-splines" : "constant panels");
    std::printf("[ MEASURED ] %s: %d lags, kernels on 1 and 2 threads differ in %d blocks\n",
                bspline ? "B-splines with the lid" : "constant panels", serial.memorySteps(),
                differing);
  }
}

TEST(OuterFlow, RankinePanelIntegralsMatchQuadrature) {
  // Reference: composite 200 × 10-point Gauss of ln r and ∂ln r/∂n_Q along the panel.
  const Eigen::Vector2d a(0.3, -0.2), b(-0.4, -0.9);
  const Eigen::Vector2d t = (b - a).normalized(), n(t.y(), -t.x());
  const double gx[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                        0.8650633666889845, 0.9739065285171717};
  const double gw[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                        0.1494513471376087, 0.0666713443086881};
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1.0, 0.5), Eigen::Vector2d(-0.1, -0.5),
                                   Eigen::Vector2d(0.0, -0.56), Eigen::Vector2d(-2.0, -3.0)}) {
    double s_ref = 0, d_ref = 0;
    const int nseg = 2000;
    const double L = (b - a).norm(), h = L / nseg;
    for (int m = 0; m < nseg; ++m)
      for (int g = 0; g < 10; ++g) {
        const double xg = (g < 5 ? -gx[4 - g] : gx[g - 5]), wg = (g < 5 ? gw[4 - g] : gw[g - 5]);
        const Eigen::Vector2d q = a + (m + 0.5 + 0.5 * xg) * h * t;
        const Eigen::Vector2d r = q - p;
        s_ref += 0.5 * h * wg * std::log(r.norm());
        d_ref += 0.5 * h * wg * r.dot(n) / r.squaredNorm();
      }
    const RankinePanelIntegrals r = integrateRankinePanel(p, a, b, n, false);
    EXPECT_NEAR(r.source, s_ref, 1e-7) << p.transpose();
    EXPECT_NEAR(r.dipole, d_ref, 1e-6) << p.transpose();
  }
  // Self panel: ∫ ln|s − L/2| ds = L (ln(L/2) − 1), dipole principal value 0.
  const double L = (b - a).norm();
  const RankinePanelIntegrals self = integrateRankinePanel(0.5 * (a + b), a, b, n, true);
  EXPECT_NEAR(self.source, L * (std::log(L / 2) - 1), 1e-14);
  EXPECT_EQ(self.dipole, 0.0);
}

TEST(OuterFlow, ModesAreRigidBodyNormalVelocities) {
  // n_k must be the normal velocity of the rigid motions of notation.md: a body point r moves
  // to (y_o, z_o) + R(α) r, R(α) = [[cos α, −sin α], [sin α, cos α]].
  const OuterPanels p = makeOuterPanels(boxContour(2.0, 1.0), baseConfig());
  const double d = 1e-7;
  Eigen::Matrix2d R;
  R << std::cos(d), -std::sin(d), std::sin(d), std::cos(d);
  for (int j = 0; j < p.size(); ++j) {
    const Eigen::Vector2d r = p.centre_E.col(j), n = p.normal_E.col(j);
    EXPECT_NEAR(p.modes(j, 0), Eigen::Vector2d(1, 0).dot(n), 1e-15);
    EXPECT_NEAR(p.modes(j, 1), Eigen::Vector2d(0, 1).dot(n), 1e-15);
    EXPECT_NEAR(p.modes(j, 2), ((R * r - r) / d).dot(n), 1e-6);
    // Out of the fluid = into the box: points towards the centreline / up on the bottom.
    EXPECT_LT(n.dot(r - Eigen::Vector2d(0, -0.5)), 0.0);
  }
  // A circle rolling about its centre moves no fluid: A∞44 = 0.
  OuterFlowConfig c = baseConfig();
  c.max_panel_length_m = 10.0;
  c.memory_length_s = 0.05;
  OuterFlowModel m(c, semicircleContour(1.0, 32));
  EXPECT_LT(std::abs(m.infiniteFrequencyAddedMass()(2, 2)),
            1e-12 * m.infiniteFrequencyAddedMass()(1, 1));
}

TEST(OuterFlow, SemicircleInfiniteFrequencyHeaveAddedMass) {
  // φ = 0 on z = 0: odd reflection gives the full circle in translation, so
  // A∞33 = ½ ρπR² exactly (e.g. Ursell 1949; Newman, Marine Hydrodynamics §4.13 for the
  // circle's ρπR²). Constant panels on the inscribed polygon: error O(h²) expected.
  OuterFlowConfig c = baseConfig();
  c.max_panel_length_m = 10.0;  // one panel per contour segment
  c.memory_length_s = 0.05;
  const double R = 1.0, ref = 0.5 * kRho * kPi * R * R;
  double prev_err = 0;
  for (int np : {16, 32, 64}) {
    OuterFlowModel m(c, semicircleContour(R, np));
    const double a33 = m.infiniteFrequencyAddedMass()(1, 1);
    const double err = std::abs(a33 / ref - 1);
    std::printf("semicircle A_inf33/(rho pi R^2/2): N=%d  %.6f  err %.2e\n", np, a33 / ref, err);
    if (np == 64) {
      EXPECT_LT(err, 2e-3);
    }
    if (prev_err > 0) {
      EXPECT_GT(prev_err / err, 3.0);  // ≈ 4 for O(h²)
    }
    prev_err = err;
    // Symmetric section: no sway–heave coupling; A∞ symmetric, positive definite.
    const Eigen::Matrix3d& A = m.infiniteFrequencyAddedMass();
    EXPECT_LT(std::abs(A(0, 1)), 1e-9 * A(1, 1));
    EXPECT_LT(std::abs(A(0, 2) - A(2, 0)), 2e-2 * std::abs(A(0, 2)) + 1e-9 * A(1, 1));
  }
}

class BoxRadiation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = std::make_shared<const OuterFlowModel>(baseConfig(), boxContour(2.0, 1.0));
    std::printf("box B=2 T=1: %d panels, K=%d lags, setup %.2f s\n", model_->panelCount(),
                model_->memorySteps(), model_->setupSeconds());
  }
  static void TearDownTestSuite() { model_.reset(); }
  static std::shared_ptr<const OuterFlowModel> model_;
};
std::shared_ptr<const OuterFlowModel> BoxRadiation::model_;

TEST_F(BoxRadiation, HeaveAndSwayDampingMatchesRadiatedEnergyFlux) {
  // Mean radiated power per side ρg²A²/(4ω) (E c_g, deep water) balances ½ b ω² X², so
  // b = ρ g² (A₊² + A₋²) / (2 ω³ X²); A± from the Kochin amplitude of the computed φ_t.
  // Heave stays below the first irregular frequency ω²B/2g = 1.71 (see the ringing test).
  const double B = 2.0, T = 1.0, area = B * T;
  const char* names[2] = {"sway", "heave"};
  const Eigen::Matrix3d& Ainf = model_->infiniteFrequencyAddedMass();
  std::printf("box A_inf/(rho B T): sway %.4f heave %.4f; step A (dt) sway %.4f heave %.4f\n",
              Ainf(0, 0) / (kRho * area), Ainf(1, 1) / (kRho * area),
              model_->stepAddedMass()(0, 0) / (kRho * area),
              model_->stepAddedMass()(1, 1) / (kRho * area));
  for (int mode : {1, 0}) {
    std::printf("%s: w^2 B/2g | a/(rho B T) | b/(rho B T w) | b_energy/b - 1 | A+/X  A-/X\n",
                names[mode]);
    std::vector<int> periods = {80, 56, 40};
    if (mode == 0) periods.push_back(32);
    for (int M : periods) {
      const auto t0 = std::chrono::steady_clock::now();
      const HarmonicResult r = runHarmonic(model_, mode, M, 0.01, 3, 14, 2);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double nd = r.omega * r.omega * B / (2 * kG);
      std::printf("  %.4f | %.4f | %.4f | %+.4f | %.4f %.4f  (%.2f s, %.3f ms/step)\n", nd,
                  r.added_mass / (kRho * area), r.damping / (kRho * area * r.omega),
                  r.damping_energy / r.damping - 1, r.wave_amp_ratio_plus, r.wave_amp_ratio_minus,
                  secs, 1e3 * secs / (14 * M));
      EXPECT_GT(r.damping, 0.0);
      EXPECT_NEAR(r.damping_energy / r.damping, 1.0, 0.03) << names[mode] << " M=" << M;
      // Symmetry: equal wave amplitudes on both sides; heave ↔ sway decoupled.
      EXPECT_NEAR(r.wave_amp_ratio_plus, r.wave_amp_ratio_minus, 1e-8);
      const int other = 1 - mode;
      EXPECT_LT(std::abs(r.force_hat(other)), 1e-9 * std::abs(r.force_hat(mode)));
      if (mode == 1) {
        EXPECT_LT(std::abs(r.force_hat(2)), 1e-9 * std::abs(r.force_hat(1)));
      }
    }
  }
  // The discrete instantaneous added mass → A∞ (lag-0 memory weights are O(Δt²)).
  EXPECT_NEAR(model_->stepAddedMass()(1, 1) / Ainf(1, 1), 1.0, 0.02);
  EXPECT_NEAR(model_->stepAddedMass()(0, 0) / Ainf(0, 0), 1.0, 0.02);
}

TEST_F(BoxRadiation, IrregularFrequencyRinging) {
  // Green's-identity formulations on S_0 alone have irregular frequencies: the interior
  // Dirichlet problem of the section closed by its waterplane, ω² = g k coth(k T), k = mπ/B
  // (m = 1 symmetric → heave, m = 2 antisymmetric → sway). In the time domain they appear as
  // undamped ringing after a pulse. This test documents the limitation by measuring it.
  const double B = 2.0, T = 1.0;
  for (int mode : {1, 0}) {
    OuterFlowStepper st(model_);
    double last = 0, peak = 0, late = 0;
    std::vector<double> zc;
    for (int s = 1; s <= 1200; ++s) {
      const double t = s * model_->config().time_step_s;
      Eigen::Vector3d acc = Eigen::Vector3d::Zero();
      acc(mode) = t < 1.0 ? std::sin(2 * kPi * t) : 0.0;  // pulse, zero net velocity
      const double f = st.advance(acc)(mode);
      if (t < 2) peak = std::max(peak, std::abs(f));
      if (t > 30) {
        late = std::max(late, std::abs(f));
        if (last * f < 0) zc.push_back(t);
      }
      last = f;
    }
    ASSERT_GT(zc.size(), 10u);
    const double w = kPi * (zc.size() - 1) / (zc.back() - zc.front());
    const double k = (mode == 1 ? 1 : 2) * kPi / B;
    const double w_irr = std::sqrt(kG * k / std::tanh(k * T));
    std::printf("%s pulse: late |f|/peak %.2e, ringing %.4f rad/s, irregular %.4f rad/s\n",
                mode == 1 ? "heave" : "sway", late / peak, w, w_irr);
    EXPECT_NEAR(w / w_irr, 1.0, 0.01);
  }
}

TEST(OuterFlow, MemoryTruncation) {
  // Heave at ω²B/2g = 0.51: a, b vs T_mem, with and without the exact
  // uniform −4/t tail. Reference: T_mem = run length (no truncation).
  const double B = 2.0, T = 1.0, area = B * T;
  OuterFlowConfig c = baseConfig();
  c.max_panel_length_m = 0.2;  // 20 panels: truncation is a property of the kernels, not h
  const int M = 56, total = 12;
  c.memory_length_s = total * M * c.time_step_s;
  const auto ref_model = std::make_shared<const OuterFlowModel>(c, boxContour(B, T));
  const HarmonicResult ref = runHarmonic(ref_model, 1, M, 0.01, 3, total, 2);
  std::printf("heave w^2B/2g=0.51, T_mem=%.1f s (full): a %.5f b %.5f\n", c.memory_length_s,
              ref.added_mass / (kRho * area), ref.damping / (kRho * area * ref.omega));
  for (double tm : {2.5, 5.0, 10.0}) {
    for (bool tail : {true, false}) {
      if (tm == 2.5 && !tail) continue;
      c.memory_length_s = tm;
      c.uniform_tail = tail;
      const auto m = std::make_shared<const OuterFlowModel>(c, boxContour(B, T));
      const HarmonicResult r = runHarmonic(m, 1, M, 0.01, 3, total, 2);
      const double ea = r.added_mass / ref.added_mass - 1, eb = r.damping / ref.damping - 1;
      std::printf("  T_mem %4.1f s tail %d: a %+.2e  b %+.2e  (rel. to full)\n", tm, tail, ea, eb);
      const double tol = tm >= 10.0 ? 2e-3 : 0.02;
      if (tail && tm >= 5.0) {
        EXPECT_LT(std::abs(ea), tol) << tm;
        EXPECT_LT(std::abs(eb), tol) << tm;
      }
      if (!tail && tm == 10.0) {
        EXPECT_GT(std::abs(eb), 0.03);  // without the uniform tail, truncation is visible
      }
    }
  }
}

TEST(OuterFlow, TheBohmanWindowsBiasFallsAsTheSquareOfTheMemory) {
  // The window's bias (docs/outer_flow.md §4.1): it smooths a and b over a frequency width
  // ∝ 1/T_mem, an error ∝ T_mem⁻². Heave and sway as in MemoryTruncation (reference: the
  // untruncated run); halving the memory from 20 to 10 s (44 → 22 √(B/g)) must multiply the
  // error of a and b by 4 within 25 %. Measured: 3.5–4.1 (from 10 to 5 s, 2.9–4.2: at 11
  // √(B/g) the kernel's early part is not yet in the asymptotic range).
  const double B = 2.0, T = 1.0;
  OuterFlowConfig c = baseConfig();
  c.max_panel_length_m = 0.2;
  const int M = 56, total = 12;
  c.memory_length_s = total * M * c.time_step_s;
  const auto ref_model = std::make_shared<const OuterFlowModel>(c, boxContour(B, T));
  c.memory_window = MemoryWindow::kBohman;
  for (int mode : {0, 1}) {
    const HarmonicResult ref = runHarmonic(ref_model, mode, M, 0.01, 3, total, 2);
    double ea[3], eb[3];
    const double memories[3] = {5.0, 10.0, 20.0};
    for (int i = 0; i < 3; ++i) {
      c.memory_length_s = memories[i];
      const auto m = std::make_shared<const OuterFlowModel>(c, boxContour(B, T));
      const HarmonicResult r = runHarmonic(m, mode, M, 0.01, 3, total, 2);
      ea[i] = r.added_mass / ref.added_mass - 1;
      eb[i] = r.damping / ref.damping - 1;
      std::printf("[ MEASURED ] %s, Bohman window, T_mem %4.1f s: a %+.3e  b %+.3e (rel. to "
                  "untruncated)\n", mode == 0 ? "sway" : "heave", memories[i], ea[i], eb[i]);
    }
    EXPECT_NEAR(ea[1] / ea[2], 4.0, 1.0) << mode;
    EXPECT_NEAR(eb[1] / eb[2], 4.0, 1.0) << mode;
  }
}

TEST(OuterFlow, SinglePrecisionMemoryMatchesDouble) {
  // memory_precision kSingle stores the lag weights W_k (k ≥ 1) and the histories in single
  // precision: the same box (lid on), a broadband sway + heave + roll motion over 40 s (four
  // times T_mem), forces against the double-precision run.
  OuterFlowConfig c = baseConfig();
  c.irregular_frequency_removal = IrregularFrequencyRemoval::kExtendedLid;
  c.memory_length_s = 10.0;
  const auto dbl = std::make_shared<const OuterFlowModel>(c, boxContour(2.0, 1.0));
  c.memory_precision = MemoryPrecision::kSingle;
  const auto sgl = std::make_shared<const OuterFlowModel>(c, boxContour(2.0, 1.0));
  OuterFlowStepper sd(dbl), ss(sgl);
  Eigen::Array3d worst = Eigen::Array3d::Zero(), peak = Eigen::Array3d::Zero();
  for (int s = 1; s <= 800; ++s) {
    const double t = s * c.time_step_s, r = std::min(1.0, t / 5.0);
    Eigen::Vector3d acc;
    acc << r * (0.3 * std::sin(1.7 * t) + 0.1 * std::sin(4.1 * t)),
        r * (0.2 * std::sin(2.3 * t + 0.4) + 0.1 * std::sin(5.9 * t)),
        r * (0.1 * std::sin(2.9 * t + 1.0) + 0.05 * std::sin(0.9 * t));
    const Eigen::Vector3d fd = sd.advance(acc), fs = ss.advance(acc);
    worst = worst.max((fs - fd).array().abs());
    peak = peak.max(fd.array().abs());
  }
  const Eigen::Array3d rel = worst / peak;
  std::printf("[ MEASURED ] single- vs double-precision memory, 800 steps: largest force "
              "difference / peak force: sway %.1e, heave %.1e, roll %.1e\n",
              rel[0], rel[1], rel[2]);
  EXPECT_LT(rel.maxCoeff(), 1e-5);
  EXPECT_GT(rel.maxCoeff(), 0.0);  // the single-precision path is the one that ran
}

TEST(OuterFlow, SemicircleHeaveMatchesUrsellMultipoles) {
  // Time-domain a33, b33 of a half-immersed circle vs Ursell's multipole solution (above);
  // nondimensional a33/(ρπR²/2), b33/(ρω πR²/2) at ω²R/g. Below the first irregular
  // frequency of the semicircle.
  const double R = 1.0, half_area = 0.5 * kPi * R * R;
  OuterFlowConfig c = baseConfig();
  c.max_panel_length_m = 10.0;
  c.memory_length_s = 10.0;
  const auto m = std::make_shared<const OuterFlowModel>(c, semicircleContour(R, 40));
  std::printf("semicircle heave: w^2R/g | a33 TD  Ursell | b33 TD  Ursell | b_energy/b-1\n");
  for (int M : {80, 56, 40, 32}) {
    const HarmonicResult r = runHarmonic(m, 1, M, 0.01, 3, 14, 2);
    const MultipoleResult u = ursellHeave(R, r.omega, kG, kRho);
    const double sa = kRho * half_area, sb = kRho * r.omega * half_area;
    std::printf("  %.4f | %.4f %.4f | %.4f %.4f | %+.4f\n", r.omega * r.omega * R / kG,
                r.added_mass / sa, u.a33 / sa, r.damping / sb, u.b33 / sb,
                r.damping_energy / r.damping - 1);
    EXPECT_NEAR(r.added_mass / u.a33, 1.0, 0.02) << M;
    EXPECT_NEAR(r.damping / u.b33, 1.0, 0.03) << M;
    EXPECT_NEAR(r.damping_energy / r.damping, 1.0, 0.03) << M;
  }
}

TEST_F(BoxRadiation, RollDampingAndSwayRollReciprocity) {
  // Roll about the origin (waterline, centreline): b44 vs energy flux; reciprocity of the
  // sway–roll coupling a24 = a42, b24 = b42 (Timman–Newman), from two independent runs.
  const double B = 2.0;
  for (int M : {56, 40}) {
    const HarmonicResult roll = runHarmonic(model_, 2, M, 0.01, 3, 14, 2);
    const HarmonicResult sway = runHarmonic(model_, 0, M, 0.01, 3, 14, 2);
    const cd c42 = sway.force_hat(2) / sway.motion_hat;  // roll moment per sway
    const cd c24 = roll.force_hat(0) / roll.motion_hat;  // sway force per roll
    std::printf(
        "roll w^2B/2g=%.3f: a44/(rho B^4) %.5f b44/(rho B^4 w) %.5f be/b-1 %+.4f; "
        "c42 %.3f%+.3fi c24 %.3f%+.3fi\n",
        roll.omega * roll.omega * B / (2 * kG), roll.added_mass / (kRho * std::pow(B, 4)),
        roll.damping / (kRho * std::pow(B, 4) * roll.omega), roll.damping_energy / roll.damping - 1,
        c42.real(), c42.imag(), c24.real(), c24.imag());
    EXPECT_NEAR(roll.damping_energy / roll.damping, 1.0, 0.03) << M;
    EXPECT_LT(std::abs(c42 - c24), 0.02 * std::abs(c42)) << M;
    EXPECT_LT(std::abs(roll.force_hat(1)), 1e-9 * std::abs(roll.force_hat(2)));
  }
}

// ---------------------------------------------------------------------------------------------
// Wave excitation of a fixed section (docs/outer_flow.md §5.5). Regular deep-water incident
// wave travelling towards +y, closed-form Airy theory computed here:
//   η_I = A r cos(ωt − ky),  φ_I = −(gA/ω) r e^{kz} sin(ωt − ky) = Re[r Φ e^{iωt}],
//   Φ = i (gA/ω) e^{kz − iky},  k = ω²/g,  r = r(t/T_r) the smooth ramp of the radiation runs.
// The stepper works with φ_t, so it needs φ_I,t = Re[(ṙ + iωr) Φ e^{iωt}] and its gradient
// Re[(ṙ + iωr)(−ik, k) Φ e^{iωt}]: the ramp's ṙ is included exactly, r̈ never enters.
// (During the ramp r φ_I does not satisfy the free-surface condition; that only shapes the
// start transient of the linear, time-invariant scattering problem, whose steady state after
// the ramp — where the analysis window lies — is the true diffraction solution.)
struct IncidentWave {
  double amplitude, omega, ramp_s, gravity;
  /// φ_I,t and ∇φ_I,t = (∂/∂y, ∂/∂z) at (y, z), time t.
  void phiT(double t, double y, double z, double& p, Eigen::Vector2d& grad) const {
    double r, r1, r2;
    smoothRamp(t, ramp_s, r, r1, r2);
    const double k = omega * omega / gravity;
    const cd c = cd(r1, omega * r) * cd(0, gravity * amplitude / omega) *
                 std::exp(cd(k * z, omega * t - k * y));
    p = c.real();
    grad = Eigen::Vector2d((cd(0, -k) * c).real(), k * c.real());
  }
};

struct ExcitationResult {
  double omega = 0;
  // Complex amplitudes, f = Re[f̂ e^{iωt}] for the incident elevation A cos ωt at y = 0.
  Eigen::Vector3cd total, froude_krylov, diffraction;
  cd kochin_plus = 0.0, kochin_minus = 0.0;  // H± of the scattered φ_S,t (same definition, §5)
};

/// Fixed body in the incident wave: d = −∂φ_I,t/∂n (panel mean by 4 Gauss points) fed to
/// advance(a = 0, &d), which returns the diffraction force −ρ ∫ φ_S,t n_k dS; Froude–Krylov
/// −ρ ∫ φ_I,t n_k dS on S_0 at the same Gauss points with n_k exact at each point. Analysis as
/// in runHarmonic (whole periods, polynomial + harmonic least squares).
ExcitationResult runDiffraction(const std::shared_ptr<const OuterFlowModel>& model,
                                int steps_per_period, double amplitude, int ramp_periods,
                                int total_periods, int analysis_periods) {
  static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                               0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                               0.3478548451374538};
  const OuterFlowConfig& cfg = model->config();
  const double dt = cfg.time_step_s, rho = cfg.density_kg_m3, g = cfg.gravity_m_s2;
  const double period = steps_per_period * dt;
  ExcitationResult res;
  res.omega = 2 * kPi / period;
  const IncidentWave wave{amplitude, res.omega, ramp_periods * period, g};
  const OuterPanels& p = model->panels();
  const int n = p.size();
  OuterFlowStepper st(model);
  const int nsteps = total_periods * steps_per_period;
  const int first = nsteps - analysis_periods * steps_per_period;
  std::vector<double> times;
  for (int s = first; s <= nsteps; ++s) times.push_back(s * dt);
  const std::vector<cd> w = analysisWeights(times, res.omega, 2);
  res.total.setZero();
  res.froude_krylov.setZero();
  res.diffraction.setZero();
  Eigen::VectorXcd xh = Eigen::VectorXcd::Zero(n), bh = Eigen::VectorXcd::Zero(n);
  Eigen::VectorXd d(n);
  for (int s = 1; s <= nsteps; ++s) {
    const double t = s * dt;
    Eigen::Vector3d fk = Eigen::Vector3d::Zero();
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d a = p.start_E.col(j), e = p.end_E.col(j) - a;
      const Eigen::Vector2d nn = p.normal_E.col(j);
      double dn = 0.0;
      for (int q = 0; q < 4; ++q) {
        const Eigen::Vector2d pt = a + 0.5 * (1 + gx[q]) * e;
        double pit;
        Eigen::Vector2d grad;
        wave.phiT(t, pt.x(), pt.y(), pit, grad);
        dn += 0.5 * gw[q] * grad.dot(nn);
        const Eigen::Vector3d nk(nn.x(), nn.y(), pt.x() * nn.y() - pt.y() * nn.x());
        fk -= rho * 0.5 * p.length_m(j) * gw[q] * pit * nk;
      }
      d(j) = -dn;
    }
    const Eigen::Vector3d fd = st.advance(Eigen::Vector3d::Zero(), &d);
    if (s >= first) {
      const cd e = w[s - first];
      res.froude_krylov += fk.cast<cd>() * e;
      res.diffraction += fd.cast<cd>() * e;
      xh += st.phiT().cast<cd>() * e;
      bh += st.normalPhiT().cast<cd>() * e;
    }
  }
  res.total = res.froude_krylov + res.diffraction;
  const double K = res.omega * res.omega / g;
  res.kochin_plus = kochin(p, xh, bh, K, +1);
  res.kochin_minus = kochin(p, xh, bh, K, -1);
  return res;
}

/// Smaller meshes than BoxRadiation for the wave-excitation and causality tests: box B = 2,
/// T = 1 with 28 panels (h ≤ 0.15 m), Δt = 0.05 s, T_mem = 10 s with the uniform tail.
class OuterFlowBoxWaves : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    OuterFlowConfig c = baseConfig();
    c.max_panel_length_m = 0.15;
    c.memory_length_s = 10.0;
    model_ = std::make_shared<const OuterFlowModel>(c, boxContour(2.0, 1.0));
    std::printf("[ MEASURED ] box B=2 T=1: %d panels, K=%d lags, setup %.2f s\n",
                model_->panelCount(), model_->memorySteps(), model_->setupSeconds());
  }
  static void TearDownTestSuite() { model_.reset(); }
  static std::shared_ptr<const OuterFlowModel> model_;
};
std::shared_ptr<const OuterFlowModel> OuterFlowBoxWaves::model_;

TEST_F(OuterFlowBoxWaves, DiffractionExcitationMatchesHaskind) {
  // Excitation = Froude–Krylov (closed-form φ_I, above) + diffraction (stepper, fixed body) vs
  // the Haskind relation from the RADIATION runs (derivation in docs §5.5):
  //   f̂_k = ρ g A H₋^{(k)} / (ω² X̂_k),
  // H₋^{(k)} the Kochin amplitude towards −y (the side the wave comes from) of the forced motion
  // X̂_k of mode k; complex, so magnitude and phase are both checked. Also: the energy form
  // |f̂_k| = g A √(ρ b_kk/ω) (symmetric section, b from the radiation force), the closed-form
  // FK of the box, energy conservation |R|² + |T|² = 1 of the scattered field, and the
  // long-wave limit.
  const double B = 2.0, T = 1.0, A = 0.01;
  const char* names[3] = {"sway ", "heave", "roll "};
  std::printf(
      "[ MEASURED ] mode  w^2B/2g | |f|/(rho g A B^n): total  Haskind  energy-form | "
      "|f|/|f_H|-1  arg(f/f_H) [deg] | |f_FK| |f_D| (same scale) | b_energy/b-1\n");
  for (int M : {200, 80, 56, 40}) {
    const int total = M >= 200 ? 8 : 12;
    const ExcitationResult ex = runDiffraction(model_, M, A, 3, total, 2);
    const double w = ex.omega, k = w * w / kG, nd = w * w * B / (2 * kG);
    // Closed-form FK of the box: −ρ ∫ φ̂_I,t n_k dS with φ̂_I,t = −gA e^{kz − iky}.
    const cd fk2 = cd(0, 2 * kRho * kG * A * std::sin(k * B / 2) * (1 - std::exp(-k * T)) / k);
    const cd fk3 = 2 * kRho * kG * A * std::exp(-k * T) * std::sin(k * B / 2) / k;
    EXPECT_LT(std::abs(ex.froude_krylov(0) - fk2), 1e-8 * std::abs(fk3)) << M;
    EXPECT_LT(std::abs(ex.froude_krylov(1) - fk3), 1e-8 * std::abs(fk3)) << M;
    // Fixed body: reflected + transmitted energy flux = incident flux. Far field of the
    // scattered φ_S,t: i H± e^{Kz ∓ iKy}; incident φ_I,t: −gA e^{Kz − iKy}.
    const cd refl = ex.kochin_minus / (kG * A);
    const cd trans = 1.0 - cd(0, 1) * ex.kochin_plus / (kG * A);
    const double energy = std::norm(refl) + std::norm(trans);
    std::printf(
        "[ MEASURED ] w^2B/2g = %.4f (kB/2 = %.4f): |R| %.4f |T| %.4f, |R|^2+|T|^2-1 %+.2e\n", nd,
        k * B / 2, std::abs(refl), std::abs(trans), energy - 1);
    EXPECT_NEAR(energy, 1.0, 0.01) << M;
    HarmonicResult rad[3];
    for (int mode = 0; mode < 3; ++mode) {
      const HarmonicResult& r = rad[mode] = runHarmonic(model_, mode, M, 0.01, 3, total, 2);
      const cd f = ex.total(mode);
      const cd fh = kRho * kG * A * r.kochin_minus / (w * w * r.motion_hat);
      const double fe = kG * A * std::sqrt(kRho * r.damping / w);
      const double scale = kRho * kG * A * (mode == 2 ? B * B : B);
      const double dphase = std::arg(f / fh);
      std::printf("[ MEASURED ] %s %.4f | %.5f %.5f %.5f | %+.2e %+.2f | %.5f %.5f | %+.2e\n",
                  names[mode], nd, std::abs(f) / scale, std::abs(fh) / scale, fe / scale,
                  std::abs(f) / std::abs(fh) - 1, dphase * 180 / kPi,
                  std::abs(ex.froude_krylov(mode)) / scale, std::abs(ex.diffraction(mode)) / scale,
                  r.damping_energy / r.damping - 1);
      EXPECT_NEAR(std::abs(f) / std::abs(fh), 1.0, 0.05) << names[mode] << " M=" << M;
      EXPECT_LT(std::abs(dphase), 0.05) << names[mode] << " M=" << M;
      // Energy form: b from the radiation FORCE. In long waves sway/roll damping is tiny
      // (b22/(ω a22) ≈ 0.014 at kB/2 = 0.04), so an error out of phase with the motion shows:
      // sampling the long lags at the lag alone left an O(Δt²) error at the seam of the lag
      // quadrature (fine_kernel_time_s = 2 s: +11 % sway, +15 % roll here). With the
      // second-moment correction of the sampled weights (docs §5.5) it is < 1 %.
      EXPECT_NEAR(std::abs(f) / fe, 1.0, 0.05) << names[mode] << " M=" << M;
      EXPECT_NEAR(r.damping_energy / r.damping, 1.0, 0.02) << names[mode] << " M=" << M;
    }
    if (M == 200) {
      // Long waves: relative-motion approximation (leading order in kB, incident-wave
      // kinematics at the keel for heave, at the centroid depth T/2 for sway):
      //   f₃ ≈ A e^{−kT} (ρ g B − ω² a33 + iω b33),  f₂ ≈ iω² A e^{−kT/2} (ρ B T + a22 − i b22/ω),
      // i.e. hydrostatic-like FK plus the added-mass/damping reaction; f₃ → ρ g B A as k → 0.
      const cd lw3 = A * std::exp(-k * T) *
                     (kRho * kG * B - w * w * rad[1].added_mass + cd(0, 1) * w * rad[1].damping);
      const cd lw2 = cd(0, 1) * w * w * A * std::exp(-k * T / 2) *
                     (kRho * B * T + rad[0].added_mass - cd(0, 1) * rad[0].damping / w);
      std::printf(
          "[ MEASURED ] long waves kB/2=%.3f: |f3|/(rho g B A) %.4f, f3/f3_LW-1 %+.2e%+.2ei, "
          "f2/f2_LW-1 %+.2e%+.2ei\n",
          k * B / 2, std::abs(ex.total(1)) / (kRho * kG * B * A), (ex.total(1) / lw3 - 1.0).real(),
          (ex.total(1) / lw3 - 1.0).imag(), (ex.total(0) / lw2 - 1.0).real(),
          (ex.total(0) / lw2 - 1.0).imag());
      EXPECT_LT(std::abs(ex.total(1) / lw3 - 1.0), 0.03);
      EXPECT_LT(std::abs(ex.total(0) / lw2 - 1.0), 0.03);
    }
  }
}

TEST_F(OuterFlowBoxWaves, SwayKramersKronigFromImpulseResponse) {
  // Causality (docs §5.7): with f = (ω²a − iωb) X̂ and A∞ the Rankine-only added mass,
  //   a(ω) − A∞ = (2/π) PV ∫₀^∞ b(ν) / (ν² − ω²) dν.
  // b(ν) on a fine grid from ONE impulse run: unit sway acceleration at step 1, force h_m at
  // step 1 + m; the discrete transfer function H(ν) = Σ h_m e^{−iνmΔt} is what a forced run
  // measures, −ν² H = ν² a − iνb. Checked against the forced-motion a(ω), b(ω) at two ω.
  const int mode = 0, ns = 1600;  // 80 s record
  const double dt = model_->config().time_step_s, area = 2.0;
  const double Ainf = model_->infiniteFrequencyAddedMass()(mode, mode);
  OuterFlowStepper st(model_);
  std::vector<double> h(ns);
  for (int s = 1; s <= ns; ++s) {
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    acc(mode) = s == 1 ? 1.0 : 0.0;
    h[s - 1] = st.advance(acc)(mode);
  }
  auto transfer = [&](double nu) {
    const cd rot = std::exp(cd(0, -nu * dt));
    cd e = 1.0, sum = 0.0;
    for (int m = 0; m < ns; ++m) {
      sum += h[m] * e;
      e *= rot;
    }
    return sum;
  };
  auto dampingAt = [&](double nu) { return nu * transfer(nu).imag(); };
  std::printf("[ MEASURED ] sway A_inf/(rho B T) %.5f, A_step %.5f\n", Ainf / (kRho * area),
              model_->stepAddedMass()(mode, mode) / (kRho * area));
  for (int M : {56, 40}) {
    const HarmonicResult r = runHarmonic(model_, mode, M, 0.01, 3, 12, 2);
    const double w = r.omega;
    const cd Hw = transfer(w);
    const double a_imp = -Hw.real(), b_imp = w * Hw.imag();
    std::printf(
        "[ MEASURED ] sway w^2B/2g=%.4f: forced a/(rho BT) %.5f b/(rho BT w) %.5f; impulse "
        "a %.5f b %.5f\n",
        w * w * 2.0 / (2 * kG), r.added_mass / (kRho * area), r.damping / (kRho * area * w),
        a_imp / (kRho * area), b_imp / (kRho * area * w));
    EXPECT_NEAR(a_imp / r.added_mass, 1.0, 0.01) << M;
    EXPECT_NEAR(b_imp / r.damping, 1.0, 0.01) << M;
    // PV by subtraction: ∫₀^{νm} (b(ν) − b(ω))/(ν² − ω²) dν + b(ω) ln((νm − ω)/(νm + ω))/(2ω),
    // midpoint rule (dν ≈ 0.005 rad/s) with ω on a cell boundary; tail beyond νm neglected
    // (sway b ~ ν⁻³; ν = 20 rad/s is 6 steps per period).
    const double bw = dampingAt(w);
    for (double numax : {10.0, 20.0, 30.0}) {
      double integral = 0.0;
      const int n1 = static_cast<int>(std::ceil(w / 0.005));
      const int n2 = static_cast<int>(std::ceil((numax - w) / 0.005));
      const double d1 = w / n1, d2 = (numax - w) / n2;
      for (int i = 0; i < n1; ++i) {
        const double nu = (i + 0.5) * d1;
        integral += d1 * (dampingAt(nu) - bw) / (nu * nu - w * w);
      }
      for (int i = 0; i < n2; ++i) {
        const double nu = w + (i + 0.5) * d2;
        integral += d2 * (dampingAt(nu) - bw) / (nu * nu - w * w);
      }
      integral += bw * std::log((numax - w) / (numax + w)) / (2 * w);
      const double a_kk = Ainf + 2 / kPi * integral;
      const double rel = (a_kk - Ainf) / (r.added_mass - Ainf) - 1;
      std::printf("[ MEASURED ]   nu_max %4.1f: a_KK/(rho BT) %.5f, (a_KK-Ainf)/(a-Ainf)-1 %+.2e\n",
                  numax, a_kk / (kRho * area), rel);
      if (numax == 20.0) {
        EXPECT_LT(std::abs(rel), 0.05) << M;
      }
    }
  }
}

TEST(OuterFlow, BoxBT3AddedMassDampingAndEnergyFlux) {
  // Box B/T = 3 (docs §5.6; B = 3 m, T = 1 m, 34 panels, Δt = 0.05 s, T_mem = 10 s + tail):
  // heave and sway a, b at three frequencies below the first irregular frequency (heave
  // ω²B/2g = 2.01, sway 3.24 for this box, docs §5.3); damping vs radiated energy flux; no
  // sway–heave coupling.
  const double B = 3.0, T = 1.0, area = B * T;
  OuterFlowConfig c = baseConfig();
  c.max_panel_length_m = 0.15;
  c.memory_length_s = 10.0;
  const auto m = std::make_shared<const OuterFlowModel>(c, boxContour(B, T));
  const Eigen::Matrix3d& Ainf = m->infiniteFrequencyAddedMass();
  std::printf("[ MEASURED ] box B=3 T=1: %d panels; A_inf/(rho B T) sway %.4f heave %.4f\n",
              m->panelCount(), Ainf(0, 0) / (kRho * area), Ainf(1, 1) / (kRho * area));
  const char* names[2] = {"sway ", "heave"};
  std::printf(
      "[ MEASURED ] mode  w^2B/2g | a/(rho B T) | b/(rho B T w) | b_energy/b-1 | "
      "A/X | coupling\n");
  for (int mode : {1, 0}) {
    for (int M : {100, 70, 50}) {
      const HarmonicResult r = runHarmonic(m, mode, M, 0.01, 3, 12, 2);
      const double coupling = std::abs(r.force_hat(1 - mode)) / std::abs(r.force_hat(mode));
      std::printf("[ MEASURED ] %s %.4f | %.4f | %.4f | %+.2e | %.4f | %.1e\n", names[mode],
                  r.omega * r.omega * B / (2 * kG), r.added_mass / (kRho * area),
                  r.damping / (kRho * area * r.omega), r.damping_energy / r.damping - 1,
                  r.wave_amp_ratio_plus, coupling);
      EXPECT_GT(r.damping, 0.0);
      EXPECT_NEAR(r.damping_energy / r.damping, 1.0, 0.03) << names[mode] << " M=" << M;
      EXPECT_LT(coupling, 1e-6) << names[mode] << " M=" << M;
      EXPECT_NEAR(r.wave_amp_ratio_plus, r.wave_amp_ratio_minus, 1e-8);
    }
  }
}

// =============================================================================================
// BEGIN irregular-frequency removal tests (extended lid, docs/outer_flow.md §5.3, §5.4).
// Suites OuterFlowIrregularRemoval.* and BoxRadiationIrregularRemoval.*. Self-contained: uses
// only boxContour, semicircleContour, baseConfig, Motion, analysisWeights and kochin above.
// =============================================================================================

OuterFlowConfig lidConfig() {
  OuterFlowConfig c = baseConfig();
  c.irregular_frequency_removal = IrregularFrequencyRemoval::kExtendedLid;
  return c;
}

struct LidHarmonic {
  double omega = 0, added_mass = 0, damping = 0, damping_energy = 0;
  double lid_ratio = 0;  // |x̂'| / |x̂|: the lid unknowns of the extended system (0 if exact)
};

/// Forced harmonic motion of one mode at any ω from rest (smooth ramp over `ramp_periods`),
/// analysed over the last `analysis_periods` (rounded to whole steps: the least-squares
/// analysis needs no whole number of steps per period). a, b and the Kochin energy check as in
/// runHarmonic (docs §5).
LidHarmonic harmonicAt(const std::shared_ptr<const OuterFlowModel>& model, int mode, double omega,
                       double ramp_periods = 3, double total_periods = 14,
                       double analysis_periods = 2) {
  const double dt = model->config().time_step_s, period = 2 * kPi / omega;
  const int nsteps = static_cast<int>(std::lround(total_periods * period / dt));
  const int first = nsteps - static_cast<int>(std::lround(analysis_periods * period / dt));
  std::vector<double> times;
  for (int s = first; s <= nsteps; ++s) times.push_back(s * dt);
  const std::vector<cd> w = analysisWeights(times, omega, 2);
  const Motion mo{0.01, omega, ramp_periods * period};
  OuterFlowStepper st(model);
  const int n = model->panelCount(), m = model->lidPanels().size();
  cd fh = 0.0, xh0 = 0.0;
  Eigen::VectorXcd xh = Eigen::VectorXcd::Zero(n), bh = Eigen::VectorXcd::Zero(n),
                   lh = Eigen::VectorXcd::Zero(m);
  for (int s = 1; s <= nsteps; ++s) {
    double x, a;
    mo.eval(s * dt, x, a);
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    acc(mode) = a;
    const double f = st.advance(acc)(mode);
    if (s >= first) {
      const cd e = w[s - first];
      fh += f * e;
      xh0 += x * e;
      xh += st.phiT().cast<cd>() * e;
      bh += st.normalPhiT().cast<cd>() * e;
      if (m > 0) lh += st.lidDipoleT().cast<cd>() * e;
    }
  }
  LidHarmonic r;
  r.omega = omega;
  const cd ratio = fh / xh0;
  r.added_mass = ratio.real() / (omega * omega);
  r.damping = -ratio.imag() / omega;
  const double K = omega * omega / model->config().gravity_m_s2;
  const double hp = std::abs(kochin(model->panels(), xh, bh, K, +1));
  const double hm = std::abs(kochin(model->panels(), xh, bh, K, -1));
  r.damping_energy = model->config().density_kg_m3 * (hp * hp + hm * hm) /
                     (2 * std::pow(omega, 3) * std::norm(xh0));
  r.lid_ratio = m > 0 ? lh.norm() / xh.norm() : 0.0;
  return r;
}

/// The pulse of BoxRadiation.IrregularFrequencyRinging (ÿ or z̈ = sin 2πt for t < 1 s: zero
/// net velocity, net displacement 1/(2π) m); force samples for t > 30 s.
struct PulseResponse {
  double peak = 0, late_max = 0, zero_crossing_omega = 0;
  std::vector<double> t, f;
};

PulseResponse pulse(const std::shared_ptr<const OuterFlowModel>& model, int mode, int steps) {
  PulseResponse p;
  OuterFlowStepper st(model);
  double last = 0;
  std::vector<double> zc;
  for (int s = 1; s <= steps; ++s) {
    const double t = s * model->config().time_step_s;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    acc(mode) = t < 1.0 ? std::sin(2 * kPi * t) : 0.0;
    const double f = st.advance(acc)(mode);
    if (t < 2) p.peak = std::max(p.peak, std::abs(f));
    if (t > 30) {
      p.late_max = std::max(p.late_max, std::abs(f));
      p.t.push_back(t);
      p.f.push_back(f);
      if (last * f < 0) zc.push_back(t);
    }
    last = f;
  }
  if (zc.size() > 1) p.zero_crossing_omega = kPi * (zc.size() - 1) / (zc.back() - zc.front());
  return p;
}

/// Amplitude of the harmonic at ω in the samples (least squares on {1, τ, τ², cos, sin}).
double harmonicAmplitude(const std::vector<double>& t, const std::vector<double>& f, double omega) {
  const std::vector<cd> w = analysisWeights(t, omega, 2);
  cd a = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) a += w[i] * f[i];
  return std::abs(a);
}

// Spectral radius of the free recurrence z_{n+1} = A0⁻¹ Σ_{k=1}^{K} W^D_k z_{n+1−k} (b = 0, no
// uniform tail): the eigenvalues of its companion matrix.
double recurrenceSpectralRadius(const OuterFlowModel& m) {
  const int nz = m.systemSize(), K = m.memorySteps();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(nz * K, nz * K);
  for (int k = 1; k <= K; ++k)
    c.block(0, (k - 1) * nz, nz, nz) =
        m.meanStepSystem().lu.solve(Eigen::MatrixXd(m.systemDipoleKernel(k)));
  if (K > 1) c.bottomLeftCorner(nz * (K - 1), nz * (K - 1)).setIdentity();
  return Eigen::EigenSolver<Eigen::MatrixXd>(c, false).eigenvalues().cwiseAbs().maxCoeff();
}

TEST(OuterFlowIrregularRemoval, MemoryStabilityTestMatchesTheRecurrenceSpectrum) {
  // outerMemoryStability() (the guard VesselSimulation runs on outer_flow.memory_length) against
  // a second method: the spectral radius ρ of the free recurrence's companion matrix. Box
  // B/T = 2, Δt = 0.1 s, coarse panels, no uniform tail (so that the recurrence has finite
  // order); short memories, with and without the lid, straddle ρ = 1 (measured: the lid at
  // 1–3 s and the plain system at 3 s grow). The guard's verdict must be ρ > 1 in every case,
  // and where the growth or decay is clear (|predicted log-ratio| > 1.5) its log-ratio must be
  // within 30 % of 0.6 n ln ρ (the two windows are 0.6 of the record's n steps apart; the
  // other modes and the window maxima make up the rest).
  struct Case {
    bool lid;
    double memory_s;
  };
  int growing = 0, decaying = 0;
  for (const Case k : {Case{false, 2.0}, Case{false, 3.0}, Case{false, 4.0}, Case{true, 1.0},
                       Case{true, 2.0}, Case{true, 3.0}, Case{true, 4.0}, Case{true, 5.0}}) {
    OuterFlowConfig c = k.lid ? lidConfig() : baseConfig();
    c.time_step_s = 0.1;
    c.max_panel_length_m = k.lid ? 0.3 : 0.4;
    c.uniform_tail = false;
    c.memory_length_s = k.memory_s;
    const auto model = std::make_shared<const OuterFlowModel>(c, boxContour(2.0, 1.0));
    const double rho = recurrenceSpectralRadius(*model);
    const double duration = 20 * k.memory_s;
    const OuterMemoryStability s = outerMemoryStability(model, duration);
    const double predicted = 0.6 * std::log(rho) * duration / c.time_step_s;
    std::printf("[ MEASURED ] %s, T_mem %.1f s (K %d): spectral radius %.6f, predicted ratio %.3e; "
                "guard ratio %.3e over %.0f s (%.2f s)\n",
                k.lid ? "lid" : "no lid", k.memory_s, model->memorySteps(), rho,
                std::exp(predicted), s.ratio, s.duration_s, s.seconds);
    EXPECT_EQ(s.grows(), rho > 1.0) << k.memory_s << (k.lid ? " s, lid" : " s");
    if (std::abs(predicted) > 1.5) {
      EXPECT_NEAR(std::log(s.ratio), predicted, 0.3 * std::abs(predicted)) << k.memory_s;
    }
    (rho > 1.0 ? growing : decaying) += 1;
  }
  EXPECT_GE(growing, 3);  // the set really straddles ρ = 1
  EXPECT_GE(decaying, 3);
}

TEST(OuterFlowIrregularRemoval, TheBohmanWindowMakesTheShortMemoriesStable) {
  // memory_window: bohman (docs/outer_flow.md §4.1) on the cases of the test above, where the
  // cut-off memory grows (the lid at 1–3 s, the plain system at 3 s), and more: the spectral
  // radius of the free recurrence (second method: the companion matrix's eigenvalues) must be
  // below 1 for every memory length with the window, while at least four of the cut-off ones
  // are above 1. Measured: cut off, 6 of 11 above 1, up to 1.0175 (the lid at 1 s, Δt 0.1 s);
  // windowed, at most 0.9798.
  struct Case {
    bool lid;
    double memory_s, dt;
  };
  int cut_growing = 0;
  double worst = 0.0;
  for (const Case k : {Case{false, 2.0, 0.1}, Case{false, 3.0, 0.1}, Case{false, 4.0, 0.1},
                       Case{true, 1.0, 0.1}, Case{true, 2.0, 0.1}, Case{true, 3.0, 0.1},
                       Case{true, 4.0, 0.1}, Case{true, 5.0, 0.1}, Case{true, 1.0, 0.05},
                       Case{true, 2.0, 0.05}, Case{true, 3.0, 0.2}}) {
    OuterFlowConfig c = k.lid ? lidConfig() : baseConfig();
    c.time_step_s = k.dt;
    c.max_panel_length_m = k.lid ? 0.3 : 0.4;
    c.uniform_tail = false;
    c.memory_length_s = k.memory_s;
    const double cut = recurrenceSpectralRadius(OuterFlowModel(c, boxContour(2.0, 1.0)));
    c.memory_window = MemoryWindow::kBohman;
    const double windowed = recurrenceSpectralRadius(OuterFlowModel(c, boxContour(2.0, 1.0)));
    std::printf("[ MEASURED ] %s, dt %.2f s, T_mem %.1f s: spectral radius cut off %.6f, "
                "Bohman window %.6f\n",
                k.lid ? "lid" : "no lid", k.dt, k.memory_s, cut, windowed);
    EXPECT_LT(windowed, 1.0) << k.memory_s << (k.lid ? " s, lid" : " s");
    worst = std::max(worst, windowed);
    if (cut > 1.0) ++cut_growing;
  }
  std::printf("[ MEASURED ] largest windowed spectral radius %.6f; %d cut-off cases grow\n", worst,
              cut_growing);
  EXPECT_GE(cut_growing, 4);
}

TEST(OuterFlowIrregularRemoval, ConfigValidationAndLidGeometry) {
  EXPECT_EQ(OuterFlowConfig().irregular_frequency_removal, IrregularFrequencyRemoval::kNone);
  OuterFlowConfig c = lidConfig();
  c.lid_fraction = 0.0;
  c.lid_panels = 1;
  c.lid_point_depth_factor = 0.1;
  c.lid_frequency_factor = -1.0;
  try {
    OuterFlowModel m(c, boxContour(2, 1));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.errors().size(), 4u) << e.what();
  }
  c = baseConfig();
  c.irregular_frequency_removal = static_cast<IrregularFrequencyRemoval>(7);
  try {
    OuterFlowModel m(c, boxContour(2, 1));
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.errors().size(), 1u) << e.what();
    EXPECT_NE(e.errors()[0].find("none | extended_lid"), std::string::npos) << e.what();
  }
  // Lid panels shorter than the longest hull panel (the extended step is then unstable, §5.4).
  c = lidConfig();
  c.lid_panels = 30;
  EXPECT_THROW(OuterFlowModel(c, boxContour(2, 1)), ConfigError);
  // The automatic lid on the B = 2 box: middle half of the waterplane, panels ≥ 1.5 h_max,
  // one interior point under each midpoint, strictly inside, symmetric.
  c.lid_panels = 0;
  c.memory_length_s = 0.05;
  const OuterFlowModel m(c, boxContour(2, 1));
  const OuterPanels& lid = m.lidPanels();
  const int nl = lid.size();
  const double hmax = m.panels().length_m.maxCoeff();
  ASSERT_GE(nl, 2);
  EXPECT_EQ(m.systemSize(), m.panelCount() + nl);
  EXPECT_EQ(m.interiorPoints().cols(), nl);
  for (int j = 0; j < nl; ++j) {
    EXPECT_EQ(lid.start_E(1, j), 0.0);
    EXPECT_EQ(lid.end_E(1, j), 0.0);
    EXPECT_LE(std::abs(lid.centre_E(0, j)), 0.5 + 1e-12);  // middle half of B_w = 2
    EXPECT_GE(lid.length_m(j), 1.5 * hmax - 1e-12);
    EXPECT_NEAR(m.interiorPoints()(0, j), lid.centre_E(0, j), 1e-15);
    EXPECT_NEAR(m.interiorPoints()(1, j), -0.5 * lid.length_m(j), 1e-15);
    EXPECT_NEAR(lid.centre_E(0, j), -lid.centre_E(0, nl - 1 - j), 1e-12);
  }
  std::printf(
      "[ MEASURED ] box B=2 T=1 lid: %d panels of %.3f m (h_max %.3f m) on |y| <= %.3f m, "
      "interior points at z = %.3f m\n",
      nl, lid.length_m(0), hmax, lid.start_E(0, 0), m.interiorPoints()(1, 0));
  // A plain model has no lid and an empty lid state.
  OuterFlowConfig cp = baseConfig();
  cp.memory_length_s = 0.05;
  const auto plain = std::make_shared<const OuterFlowModel>(cp, boxContour(2, 1));
  EXPECT_EQ(plain->systemSize(), plain->panelCount());
  EXPECT_EQ(OuterFlowStepper(plain).lidDipoleT().size(), 0);
}

TEST(OuterFlowIrregularRemoval, LidLeavesTheInfiniteFrequencyAddedMass) {
  // The exact solution has x' = 0, so the extended Rankine system must reproduce the plain A∞
  // up to discretisation error. A sign error in the interior rows (or c(P) ≠ 0 there) makes
  // them inconsistent with the hull rows and shifts A∞ by O(1).
  for (int shape = 0; shape < 2; ++shape) {
    OuterFlowConfig c = baseConfig();
    c.memory_length_s = 0.05;
    std::vector<Eigen::Vector2d> contour = boxContour(2, 1);
    if (shape == 1) {
      c.max_panel_length_m = 10.0;
      contour = semicircleContour(1.0, 40);
    }
    const OuterFlowModel plain(c, contour);
    c.irregular_frequency_removal = IrregularFrequencyRemoval::kExtendedLid;
    const OuterFlowModel lid(c, contour);
    const Eigen::Matrix3d& a0 = plain.infiniteFrequencyAddedMass();
    const Eigen::Matrix3d& a1 = lid.infiniteFrequencyAddedMass();
    std::printf("[ MEASURED ] %s A_inf lid/plain - 1: sway %+.2e heave %+.2e; A_step %+.2e %+.2e\n",
                shape == 0 ? "box B=2 T=1" : "semicircle ", a1(0, 0) / a0(0, 0) - 1,
                a1(1, 1) / a0(1, 1) - 1,
                lid.stepAddedMass()(0, 0) / plain.stepAddedMass()(0, 0) - 1,
                lid.stepAddedMass()(1, 1) / plain.stepAddedMass()(1, 1) - 1);
    EXPECT_NEAR(a1(0, 0) / a0(0, 0), 1.0, 3e-4);
    EXPECT_NEAR(a1(1, 1) / a0(1, 1), 1.0, 3e-4);
    EXPECT_LT(std::abs(a1(0, 1)), 1e-9 * a1(1, 1));  // symmetry kept
  }
}

class BoxRadiationIrregularRemoval : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plain_ = std::make_shared<const OuterFlowModel>(baseConfig(), boxContour(2.0, 1.0));
    lid_ = std::make_shared<const OuterFlowModel>(lidConfig(), boxContour(2.0, 1.0));
  }
  static void TearDownTestSuite() {
    plain_.reset();
    lid_.reset();
  }
  static std::shared_ptr<const OuterFlowModel> plain_, lid_;
};
std::shared_ptr<const OuterFlowModel> BoxRadiationIrregularRemoval::plain_;
std::shared_ptr<const OuterFlowModel> BoxRadiationIrregularRemoval::lid_;

TEST_F(BoxRadiationIrregularRemoval, PulseRingingAtTheIrregularFrequenciesDropsTenfold) {
  // Protocol of BoxRadiation.IrregularFrequencyRinging; the ringing frequency is taken from the
  // plain run's zero crossings and the amplitude of that harmonic in t ∈ (30, 60] s is compared.
  for (int mode : {1, 0}) {
    const PulseResponse off = pulse(plain_, mode, 1200), on = pulse(lid_, mode, 1200);
    const double w = off.zero_crossing_omega;
    const double a_off = harmonicAmplitude(off.t, off.f, w) / off.peak;
    const double a_on = harmonicAmplitude(on.t, on.f, w) / on.peak;
    std::printf(
        "[ MEASURED ] %s pulse: ringing at %.4f rad/s, amplitude/peak off %.2e on %.2e "
        "(factor %.0f); late max|f|/peak off %.2e on %.2e (on: %.2f rad/s)\n",
        mode == 1 ? "heave" : "sway ", w, a_off, a_on, a_off / a_on, off.late_max / off.peak,
        on.late_max / on.peak, on.zero_crossing_omega);
    EXPECT_NEAR(w, mode == 1 ? 4.1115 : 5.5660, 0.01);  // the plain test's numbers
    EXPECT_GT(a_off / a_on, 10.0) << mode;
    EXPECT_LT(on.late_max, off.late_max) << mode;
  }
}

TEST_F(BoxRadiationIrregularRemoval, AddedMassAndDampingBelowTheFirstIrregularFrequency) {
  // Heave and sway at ω²B/2g = 0.5135 and 1.0064 (the plain table's frequencies): a with the
  // lid within 5e-3 ρBT of the plain one and b within 0.5 %, the energy balance kept. (The
  // added mass is measured on ρBT because sway a passes through small values: at 1.0064 it is
  // 0.14 ρBT and the lid moves it by 0.75 % of itself, 1.1e-3 ρBT; the hull's own panel error
  // at N = 40 is 6.7e-3, docs §7.)
  const double B = 2.0, area = 2.0;
  for (int mode : {1, 0}) {
    for (int M : {56, 40}) {
      const double omega = 2 * kPi / (M * 0.05);
      const LidHarmonic off = harmonicAt(plain_, mode, omega), on = harmonicAt(lid_, mode, omega);
      const double da = on.added_mass / off.added_mass - 1, db = on.damping / off.damping - 1;
      std::printf(
          "[ MEASURED ] %s w^2B/2g %.4f: a/(rho B T) off %.5f on %.5f (%+.2e), "
          "b/(rho B T w) off %.5f on %.5f (%+.2e); b_energy/b-1 off %+.4f on %+.4f; "
          "|x'|/|x| %.1e\n",
          mode == 1 ? "heave" : "sway ", omega * omega * B / (2 * kG),
          off.added_mass / (kRho * area), on.added_mass / (kRho * area), da,
          off.damping / (kRho * area * omega), on.damping / (kRho * area * omega), db,
          off.damping_energy / off.damping - 1, on.damping_energy / on.damping - 1, on.lid_ratio);
      EXPECT_LT(std::abs(on.added_mass - off.added_mass) / (kRho * area), 5e-3)
          << mode << " M=" << M << " relative " << da;
      EXPECT_LT(std::abs(db), 5e-3) << mode << " M=" << M;
      EXPECT_NEAR(on.damping_energy / on.damping, 1.0, 0.03) << mode << " M=" << M;
    }
  }
}

TEST_F(BoxRadiationIrregularRemoval, HeaveEnergyFluxNearTheFirstIrregularFrequency) {
  // Heave at ω²B/2g = 1.5725 and at the first irregular frequency 1.714 (§5.3): with the lid
  // the damping matches the radiated energy flux within 3 %; without it, it does not.
  const double B = 2.0, area = 2.0;
  for (double nd : {1.5725, 1.714}) {
    const double omega = std::sqrt(nd * 2 * kG / B);
    const LidHarmonic off = harmonicAt(plain_, 1, omega), on = harmonicAt(lid_, 1, omega);
    std::printf(
        "[ MEASURED ] heave w^2B/2g %.4f: b_energy/b-1 off %+.4f on %+.4f; "
        "a/(rho B T) off %.4f on %.4f; b/(rho B T w) off %.5f on %.5f\n",
        nd, off.damping_energy / off.damping - 1, on.damping_energy / on.damping - 1,
        off.added_mass / (kRho * area), on.added_mass / (kRho * area),
        off.damping / (kRho * area * omega), on.damping / (kRho * area * omega));
    EXPECT_GT(on.damping, 0.0);
    EXPECT_NEAR(on.damping_energy / on.damping, 1.0, 0.03) << nd;
    EXPECT_GT(std::abs(off.damping_energy / off.damping - 1.0), 0.03) << nd;  // documents §5.3
  }
}

TEST_F(BoxRadiationIrregularRemoval, StageForceAndSplitStayConsistent) {
  // stageForce(θ, a, d) = stageSplit(θ, d).memory_force − A_step a, predict() = stageSplit(1),
  // advance(a, d) = stageForce(1, a, d), with the extended solve (and diffraction data d).
  OuterFlowStepper st(lid_);
  const int n = lid_->panelCount();
  Eigen::VectorXd d(n);
  double worst = 0.0;
  for (int s = 1; s <= 80; ++s) {
    const double t = s * 0.05;
    for (int j = 0; j < n; ++j) d(j) = 0.3 * std::sin(1.7 * t + 0.37 * j);
    const Eigen::Vector3d a(std::sin(2.1 * t), 0.7 * std::cos(1.3 * t), 0.2 * std::sin(3.1 * t));
    const double scale = 1.0 + lid_->stepAddedMass().norm() * a.norm();
    for (double theta : {0.0, 0.3, 1.0}) {
      const OuterForceSplit sp = st.stageSplit(theta, &d);
      const Eigen::Vector3d f = st.stageForce(theta, a, &d);
      worst = std::max(worst, (f - (sp.memory_force - sp.added_mass * a)).norm() / scale);
      EXPECT_EQ((sp.added_mass - lid_->stepAddedMass()).norm(), 0.0);
    }
    const OuterForceSplit pr = st.predict(&d);
    EXPECT_LT((pr.memory_force - st.stageSplit(1.0, &d).memory_force).norm(), 1e-12 * scale);
    const Eigen::Vector3d f1 = st.stageForce(1.0, a, &d);
    const Eigen::Vector3d fa = st.advance(a, &d);
    worst = std::max(worst, (fa - f1).norm() / scale);
  }
  std::printf("[ MEASURED ] lid: max |stageForce - (f_mem - A a)| / scale %.1e\n", worst);
  EXPECT_LT(worst, 1e-10);
  // A_step → A∞ of the extended system (lag-0 memory weights O(Δt²)).
  EXPECT_NEAR(lid_->stepAddedMass()(1, 1) / lid_->infiniteFrequencyAddedMass()(1, 1), 1.0, 0.02);
  EXPECT_NEAR(lid_->stepAddedMass()(0, 0) / lid_->infiniteFrequencyAddedMass()(0, 0), 1.0, 0.02);
}

TEST_F(BoxRadiationIrregularRemoval, LongPulseResponseDecays) {
  // 150 s after the pulse: the extended system's response keeps decaying (the former irregular
  // modes are damped, no lid mode grows) and stays well below the plain model's ringing.
  for (int mode : {1, 0}) {
    double peak[2] = {0, 0}, mid[2] = {0, 0}, late[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      OuterFlowStepper st(k == 0 ? plain_ : lid_);
      for (int s = 1; s <= 3000; ++s) {
        const double t = s * 0.05;
        Eigen::Vector3d acc = Eigen::Vector3d::Zero();
        acc(mode) = t < 1.0 ? std::sin(2 * kPi * t) : 0.0;
        const double f = std::abs(st.advance(acc)(mode));
        if (t < 2) peak[k] = std::max(peak[k], f);
        if (t > 75 && t <= 112.5) mid[k] = std::max(mid[k], f);
        if (t > 112.5) late[k] = std::max(late[k], f);
      }
    }
    std::printf(
        "[ MEASURED ] %s pulse, max|f|/peak in (75, 112.5] / (112.5, 150] s: "
        "off %.2e / %.2e, lid %.2e / %.2e\n",
        mode == 1 ? "heave" : "sway ", mid[0] / peak[0], late[0] / peak[0], mid[1] / peak[1],
        late[1] / peak[1]);
    EXPECT_LT(late[1], 0.8 * mid[1]) << mode;
    EXPECT_LT(mid[1] / peak[1], 0.3 * mid[0] / peak[0]) << mode;
    EXPECT_LT(late[1] / peak[1], 0.3 * late[0] / peak[0]) << mode;
  }
}

TEST_F(BoxRadiationIrregularRemoval, CostWithAndWithoutRemoval) {
  // Information (shared build machine): setup and per-step time, N hull panels + M lid panels.
  for (const auto& m : {plain_, lid_}) {
    OuterFlowStepper st(m);
    Eigen::Vector3d acc(0.1, 0.2, 0.0);
    for (int s = 0; s < 100; ++s) st.advance(acc);
    const auto t0 = std::chrono::steady_clock::now();
    const int steps = 1000;
    for (int s = 0; s < steps; ++s) st.advance(acc);
    const double us =
        1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps;
    std::printf("[ MEASURED ] %s: N=%d M=%d K=%d setup %.3f s, step %.0f us\n",
                m == plain_ ? "none        " : "extended_lid", m->panelCount(),
                m->systemSize() - m->panelCount(), m->memorySteps(), m->setupSeconds(), us);
  }
}

// END irregular-frequency removal tests
// =============================================================================================

TEST(UniformTailSum, EqualsTheDirectSumOverEveryLagInConstantWorkPerStep) {
  // The recursion of exponentials against c_n = Σ_{m ≤ n−K} w(n+1−m) Q_m summed directly, for
  // a zero-mean, a biased and a slowly varying flux, memories of 1, 50 and 200 steps, 6000 steps.
  for (const int K : {1, 50, 200}) {
    UniformTailSum tail(K);
    std::vector<double> q;
    double worst = 0, scale = 0;
    for (int n = 1; n <= 6000; ++n) {
      q.push_back(std::sin(0.37 * n) + 0.3 + 0.5 * std::cos(0.003 * n) +
                  ((n * 7919) % 13) / 13.0);
      tail.push(q.back());
      double direct = 0, size = 0;
      for (int m = 1; m <= n - K; ++m) {
        direct += uniformTailWeight(n + 1 - m) * q[static_cast<std::size_t>(m - 1)];
        size += std::abs(uniformTailWeight(n + 1 - m) * q[static_cast<std::size_t>(m - 1)]);
      }
      worst = std::max(worst, std::abs(tail.value() - direct));
      scale = std::max(scale, size);
    }
    std::printf("[ MEASURED ] uniform tail, K = %d: %d exponentials, max |recursion - direct| = "
                "%.2e of a sum of |terms| up to %.3f\n",
                K, tail.terms(), worst, scale);
    EXPECT_LT(worst, 1e-10 * scale);
  }
  // The weights themselves, out to 10⁸ steps (58 days at 0.05 s), against
  // w(k) = (1/k)(1 + 1/(6k²) + 1/(15k⁴) + …) from k = 10³ (the closed form loses digits to
  // cancellation there: 6e-9 at 10⁸).
  const UniformTailSum tail(200);
  double worst = 0;
  for (const double k : {201.0, 202.0, 250.0, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8}) {
    const double ref = k < 1e3 ? uniformTailWeight(static_cast<int>(k))
                               : (1.0 + 1.0 / (6 * k * k) + 1.0 / (15 * k * k * k * k)) / k;
    worst = std::max(worst, std::abs(tail.weight(k) / ref - 1));
  }
  std::printf("[ MEASURED ] uniform tail weights, lags 201 to 1e8: max relative error %.2e\n",
              worst);
  EXPECT_LT(worst, 1e-10);
}

}  // namespace
}  // namespace svs
