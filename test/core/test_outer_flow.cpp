// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Tests of the mean-position time-domain outer flow (docs/outer_flow.md §6): forced harmonic
// sway/heave of a box B/T = 2 from rest with a smooth ramp; added mass and damping by Fourier
// analysis over whole periods; damping vs the radiated energy flux from the far-field
// (Kochin) amplitude of the computed body data; symmetry; the infinite-frequency limit;
// the semicircle's analytic A∞33 = ρπR²/2; memory truncation.
#include "sloshing_vessel_sim/core/flows/outer_flow.hpp"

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
constexpr double kPi = 3.14159265358979323846;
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

/// Smooth ramp r(u) = u − sin(2πu)/(2π) on [0, 1], with r, r′, r″ continuous at both ends.
struct Motion {
  double amplitude, omega, ramp_s;
  void eval(double t, double& x, double& a) const {
    double r = 1.0, r1 = 0.0, r2 = 0.0;
    if (t < ramp_s) {
      const double u = t / ramp_s;
      r = u - std::sin(2 * kPi * u) / (2 * kPi);
      r1 = (1 - std::cos(2 * kPi * u)) / ramp_s;
      r2 = 2 * kPi * std::sin(2 * kPi * u) / (ramp_s * ramp_s);
    }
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
};

/// Far-field (Kochin) amplitude H± = ∫ [x̂ ∂E±/∂n − E± b̂] dS, E± = e^{Kη ± iKξ}
/// (docs/outer_flow.md §5): φ̂_t → i H± e^{Kz ∓ iKy}, so the wave amplitude is |H±|/g.
cd kochin(const OuterPanels& p, const Eigen::VectorXcd& x, const Eigen::VectorXcd& b, double K,
          int side) {
  static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                               0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                               0.3478548451374538};
  cd h = 0.0;
  for (int j = 0; j < p.size(); ++j) {
    const Eigen::Vector2d a = p.start_E.col(j), d = p.end_E.col(j) - a;
    const double ny = p.normal_E(0, j), nz = p.normal_E(1, j);
    for (int g = 0; g < 4; ++g) {
      const Eigen::Vector2d q = a + 0.5 * (1 + gx[g]) * d;
      const cd e = std::exp(cd(K * q.y(), side * K * q.x()));
      const cd dedn = cd(K * nz, side * K * ny) * e;
      h += 0.5 * p.length_m(j) * gw[g] * (x(j) * dedn - e * b(j));
    }
  }
  return h;
}

/// Least-squares analysis weights over the samples t_s of a window: y ≈ c0 + c1 τ + c2 τ² +
/// Re[ŷ e^{iωt}] (τ = t − window centre); ŷ = Σ_s w_s y_s. The polynomial absorbs the slowly
/// decaying non-harmonic transient of the start (in 2-D heave the net displaced volume of the
/// ramp leaves a long low-frequency tail), which would otherwise leak into ŷ.
std::vector<cd> analysisWeights(const std::vector<double>& t, double omega, int poly) {
  const int ns = static_cast<int>(t.size()), nb = poly + 1 + 2;
  const double tc = 0.5 * (t.front() + t.back()), span = t.back() - t.front();
  Eigen::MatrixXd D(ns, nb);
  for (int s = 0; s < ns; ++s) {
    const double tau = (t[s] - tc) / span;
    for (int p = 0; p <= poly; ++p) D(s, p) = std::pow(tau, p);
    D(s, poly + 1) = std::cos(omega * t[s]);
    D(s, poly + 2) = std::sin(omega * t[s]);
  }
  const Eigen::MatrixXd pinv = (D.transpose() * D).ldlt().solve(D.transpose());
  std::vector<cd> w(ns);
  for (int s = 0; s < ns; ++s) w[s] = cd(pinv(poly + 1, s), -pinv(poly + 2, s));
  return w;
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
  const double K = res.omega * res.omega / model->config().gravity_mps2;
  const double hp = std::abs(kochin(model->panels(), xh, bh, K, +1));
  const double hm = std::abs(kochin(model->panels(), xh, bh, K, -1));
  const double X2 = std::norm(res.motion_hat);
  res.damping_energy =
      model->config().density_kgpm3 * (hp * hp + hm * hm) / (2 * std::pow(res.omega, 3) * X2);
  const double g = model->config().gravity_mps2;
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
  c.density_kgpm3 = kRho;
  return c;
}

// ---------------------------------------------------------------------------------------------

TEST(OuterFlow, ConfigValidationListsEveryError) {
  OuterFlowConfig c;
  c.time_step_s = -1.0;
  c.max_panel_length_m = 0.0;
  c.space_gauss_points = 0;
  c.density_kgpm3 = std::nan("");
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

}  // namespace
}  // namespace svs
