// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Each analytic reference of linear_sloshing.hpp checked against an independent computation:
// direct quadrature, RK4 integration of the modal ODEs, finite differences of the series in
// the equations they must satisfy, an exact complex eigenvalue of the porous tank, a polygon
// clipping of the heeled tank, and an independently built Stokes–Joukowski potential.
#include <gtest/gtest.h>

#include "reference_gauss_legendre.hpp"

#include <cmath>
#include <complex>
#include <functional>
#include <vector>

#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;
using cplx = std::complex<double>;

// ---- independent numerical tools -----------------------------------------------------------

double integrate(const std::function<double(double)>& f, double a, double b, int panels) {
  static const test::ReferenceGaussLegendre g(12);
  const double h = (b - a) / panels;
  double s = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * h;
    for (std::size_t q = 0; q < g.x.size(); ++q) s += 0.5 * h * g.w[q] * f(mid + 0.5 * h * g.x[q]);
  }
  return s;
}

// Classical RK4 for β̈ + 2ξω β̇ + ω² β = F(t).
ModalState rk4(double wn, double xi, const std::function<double(double)>& force, double beta0,
               double v0, double t_end, double dt) {
  const int steps = static_cast<int>(std::ceil(t_end / dt));
  const double h = t_end / steps;
  double b = beta0, v = v0, t = 0.0;
  auto acc = [&](double tt, double bb, double vv) {
    return force(tt) - 2.0 * xi * wn * vv - wn * wn * bb;
  };
  for (int s = 0; s < steps; ++s) {
    const double k1b = v, k1v = acc(t, b, v);
    const double k2b = v + 0.5 * h * k1v, k2v = acc(t + 0.5 * h, b + 0.5 * h * k1b, k2b);
    const double k3b = v + 0.5 * h * k2v, k3v = acc(t + 0.5 * h, b + 0.5 * h * k2b, k3b);
    const double k4b = v + h * k3v, k4v = acc(t + h, b + h * k3b, k4b);
    b += h / 6.0 * (k1b + 2 * k2b + 2 * k3b + k4b);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
  }
  return {b, v};
}

RectangularTank testTank() {
  RectangularTank t;
  t.breadth_m = 1.73;
  t.depth_m = 0.6;
  t.bottom_y_B_m = 0.4;
  t.bottom_z_B_m = -1.2;
  t.density_kg_m3 = 1000.0;
  t.gravity_m_s2 = kG;
  return t;
}

// ---- 1. natural frequencies ----------------------------------------------------------------

TEST(LinearSloshing, NaturalFrequencyKnownValueAndLimits) {
  // l = 1.73 m, h = 0.6 m, g = 9.80665: ω₁ = 3.766737585483 rad/s (T₁ = 1.66807 s), value
  // computed separately (Python, math.tanh).
  EXPECT_NEAR(naturalFrequency(1, 1.73, 0.6, kG), 3.7667375854830523, 1e-12);
  EXPECT_NEAR(sloshingWavenumber(3, 2.0), 1.5 * kPi, 1e-15);
  // Deep water: ω² = g k.
  const double k5 = 5 * kPi / 2.0;
  EXPECT_NEAR(std::pow(naturalFrequency(5, 2.0, 50.0, kG), 2) / (kG * k5), 1.0, 1e-14);
  // Shallow water: ω = k sqrt(g h) (1 − (kh)²/6 + ...).
  const double h = 1e-3, k1 = kPi / 2.0;
  EXPECT_NEAR(naturalFrequency(1, 2.0, h, kG) / (k1 * std::sqrt(kG * h)), 1.0, 1e-6);
  EXPECT_THROW(naturalFrequency(0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(naturalFrequency(1, 1.0, -1.0), std::invalid_argument);
}

// ---- 2. modal excitation -------------------------------------------------------------------

TEST(LinearSloshing, SwayExcitationIsTheProjectionOfY) {
  const RectangularTank tank = testTank();
  const LinearTankModes modes(tank, 2000);
  const double l = tank.breadth_m, h = tank.depth_m;
  for (int i = 0; i < 6; ++i) {
    const double k = modes.wavenumber(i);
    // c_n = (2/l) ∫ y cos(k (y + l/2)) dy by quadrature; P_n = −k tanh(kh) c_n.
    const double c =
        2.0 / l *
        integrate([&](double y) { return y * std::cos(k * (y + 0.5 * l)); }, -0.5 * l, 0.5 * l, 40);
    EXPECT_NEAR(modes.swayExcitation(i), -k * std::tanh(k * h) * c, 1e-13);
  }
  // Quasi-static tilt: Σ P_n g/ω_n² cos(k_n x) = −y (tail of the series < 4l/(π² · 2 · 4000)).
  for (double y : {-0.865, -0.5, -0.1, 0.3, 0.8}) {
    Eigen::VectorXd b(modes.size());
    for (int i = 0; i < modes.size(); ++i)
      b(i) = modes.swayExcitation(i) * kG / std::pow(modes.frequency(i), 2);
    EXPECT_NEAR(modes.elevation(b, y), -y, 1e-4) << y;
  }
}

// ---- oscillator closed form vs RK4 ---------------------------------------------------------

TEST(LinearSloshing, OscillatorClosedFormMatchesRK4) {
  struct Case {
    double wn, xi, f0, fc, fs, w, b0, v0;
  };
  const Case cases[] = {
      {3.0, 0.0, 0.0, 2.0, 0.0, 2.1, 0.0, 0.0},               // off resonance, undamped
      {3.0, 0.0, 0.0, 2.0, -1.0, 3.0, 0.0, 0.0},              // exact resonance: t sin ωt growth
      {3.0, 0.0, 0.0, 1.0, 1.0, 3.0 * (1 + 1e-9), 0.0, 0.0},  // near-resonant cancellation
      {3.0, 0.05, 0.7, 1.5, 0.4, 2.7, 0.2, -0.3},             // everything, damped
      {5.0, 0.3, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0},               // step
  };
  for (const Case& c : cases) {
    const double t_end = 17.3;
    const ModalState cf = oscillatorResponse(c.wn, c.xi, c.f0, c.fc, c.fs, c.w, c.b0, c.v0, t_end);
    const ModalState num = rk4(
        c.wn, c.xi,
        [&](double t) { return c.f0 + c.fc * std::cos(c.w * t) + c.fs * std::sin(c.w * t); }, c.b0,
        c.v0, t_end, 2e-4);
    EXPECT_NEAR(cf.beta, num.beta, 1e-9) << c.wn << " " << c.w;
    EXPECT_NEAR(cf.beta_dot, num.beta_dot, 1e-8) << c.wn << " " << c.w;
  }
  // Resonance closed form F t sin(ωt)/(2ω) for cos forcing.
  const ModalState r = oscillatorResponse(2.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 0.0, 10.0);
  EXPECT_NEAR(r.beta, 10.0 * std::sin(20.0) / 4.0, 1e-12);
}

// ---- forced sway / roll modal solutions vs direct numerical integration --------------------

TEST(LinearSloshing, HarmonicResponseMatchesRK4OfModalEquations) {
  RectangularTank tank = testTank();
  LinearTankModes modes(tank, 8);
  const double w1 = modes.frequency(0);
  for (int variant = 0; variant < 3; ++variant) {
    HarmonicTankMotion m;
    m.omega_rad_s = 0.93 * w1;
    if (variant == 0) m.sway_amplitude_m = 0.01;
    if (variant == 1) {
      m.sway_amplitude_m = 0.01;
      m.sway_start = SwayStart::kSine;
      modes.setUniformDampingRatio(0.02);
    }
    if (variant == 2) {
      m.sway_amplitude_m = 0.005;
      m.roll_amplitude_rad = 0.02;
    }
    const double t_end = 9.0;
    const ModalAmplitudes a = harmonicResponse(modes, m, t_end);
    for (int i = 0; i < modes.size(); ++i) {
      auto force = [&](double t) {
        return modes.swayExcitation(i) * (m.swayAcceleration(t) + kG * m.roll(t) +
                                          modes.rollLever(i) * m.rollAcceleration(t));
      };
      // The kSine start: ẏ jumps by Aω, so β̇(0+) = P_n A ω (impulse of ÿ).
      const double v0 = m.sway_start == SwayStart::kSine
                            ? modes.swayExcitation(i) * m.sway_amplitude_m * m.omega_rad_s
                            : 0.0;
      const ModalState num =
          rk4(modes.frequency(i), modes.dampingRatio(i), force, 0.0, v0, t_end, 2e-4);
      EXPECT_NEAR(a.beta(i), num.beta, 1e-9) << variant << " mode " << i;
      EXPECT_NEAR(a.beta_dot(i), num.beta_dot, 1e-8) << variant << " mode " << i;
    }
  }
}

TEST(LinearSloshing, DuhamelMatchesClosedForm) {
  RectangularTank tank = testTank();
  LinearTankModes modes(tank, 50);
  modes.setUniformDampingRatio(0.01);
  HarmonicTankMotion m;
  m.omega_rad_s = 1.07 * modes.frequency(0);
  m.sway_amplitude_m = 0.02;
  m.roll_amplitude_rad = 0.03;
  for (SwayStart start : {SwayStart::kOneMinusCos, SwayStart::kSine}) {
    m.sway_start = start;
    TankMotion g;
    g.sway_acceleration = [&](double t) { return m.swayAcceleration(t); };
    g.roll = [&](double t) { return m.roll(t); };
    g.roll_acceleration = [&](double t) { return m.rollAcceleration(t); };
    g.initial_sway_velocity = m.swayVelocity(0.0);
    const double t = 6.1;
    const ModalAmplitudes cf = harmonicResponse(modes, m, t);
    const ModalAmplitudes du = duhamelResponse(modes, g, t, m.omega_rad_s);
    EXPECT_LT((cf.beta - du.beta).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((cf.beta_dot - du.beta_dot).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((cf.beta_ddot - du.beta_ddot).cwiseAbs().maxCoeff(), 1e-9);
  }
}

// ---- linear free-surface conditions of the modal series ------------------------------------

TEST(LinearSloshing, SwaySeriesSatisfiesLinearFreeSurfaceConditions) {
  const RectangularTank tank = testTank();
  const LinearTankModes modes(tank, 60);
  const double l = tank.breadth_m, h = tank.depth_m;
  HarmonicTankMotion m;
  m.omega_rad_s = 0.8 * modes.frequency(0);
  m.sway_amplitude_m = 0.02;
  const double t = 3.3, dt = 1e-5, dz = 1e-6;
  const ModalAmplitudes a = harmonicResponse(modes, m, t);
  const ModalAmplitudes ap = harmonicResponse(modes, m, t + dt);
  const ModalAmplitudes am = harmonicResponse(modes, m, t - dt);
  const double ydd = m.swayAcceleration(t);
  for (double y : {-0.8, -0.4, 0.05, 0.5, 0.83}) {
    // Kinematic: ζ_t = ∂Φ/∂z at z = h (Φ = ẏ y + φ, so ∂Φ/∂z = ∂φ/∂z).
    const double zeta_t = (modes.elevation(ap.beta, y) - modes.elevation(am.beta, y)) / (2 * dt);
    const double phi_z = (modes.relativePotential(a.beta_dot, y, h + dz) -
                          modes.relativePotential(a.beta_dot, y, h - dz)) /
                         (2 * dz);
    EXPECT_NEAR(zeta_t, phi_z, 1e-7 * (std::abs(zeta_t) + 1e-3)) << y;
    // Dynamic: Φ_t + g ζ = 0 at z = h, Φ_t = ÿ y + φ_t (φ_t by time differences of φ). The
    // truncated series satisfies it with y replaced by its own N-term cosine projection y_N,
    // built here by quadrature.
    const double phi_t =
        (modes.relativePotential(ap.beta_dot, y, h) - modes.relativePotential(am.beta_dot, y, h)) /
        (2 * dt);
    double y_n = 0.0;
    for (int i = 0; i < modes.size(); ++i) {
      const double k = modes.wavenumber(i);
      const double c = 2.0 / l *
                       integrate([&](double s) { return s * std::cos(k * (s + 0.5 * l)); },
                                 -0.5 * l, 0.5 * l, 80);
      y_n += c * std::cos(k * (y + 0.5 * l));
    }
    const double zeta = modes.elevation(a.beta, y);
    EXPECT_NEAR(ydd * y_n + phi_t + kG * zeta, 0.0, 1e-6 * std::abs(ydd) * l) << y;
    // And with the true y the residual is only the series truncation, ≤ |ÿ| 2l/(π² 2N).
    EXPECT_NEAR(ydd * y + phi_t + kG * zeta, 0.0, std::abs(ydd) * 2 * l / (kPi * kPi * 120)) << y;
    // Laplace (five-point stencil inside).
    const double e = 1e-3, z = 0.3;
    const double lap = (modes.relativePotential(a.beta_dot, y + e, z) +
                        modes.relativePotential(a.beta_dot, y - e, z) +
                        modes.relativePotential(a.beta_dot, y, z + e) +
                        modes.relativePotential(a.beta_dot, y, z - e) -
                        4 * modes.relativePotential(a.beta_dot, y, z)) /
                       (e * e);
    EXPECT_NEAR(lap, 0.0, 1e-6);
  }
  // Volume: ∫ ζ dy = 0.
  EXPECT_NEAR(
      integrate([&](double y) { return modes.elevation(a.beta, y); }, -0.5 * l, 0.5 * l, 400), 0.0,
      1e-12);
}

// ---- force ---------------------------------------------------------------------------------

TEST(LinearSloshing, SwayForceEqualsWallPressureIntegral) {
  const RectangularTank tank = testTank();
  const LinearTankModes modes(tank, 50);
  const double l = tank.breadth_m, h = tank.depth_m, rho = tank.density_kg_m3;
  HarmonicTankMotion m;
  m.omega_rad_s = 1.1 * modes.frequency(0);
  m.sway_amplitude_m = 0.01;
  for (double t : {0.4, 2.2, 5.7}) {
    const double dt = 1e-5;
    const ModalAmplitudes a = harmonicResponse(modes, m, t);
    const ModalAmplitudes ap = harmonicResponse(modes, m, t + dt);
    const ModalAmplitudes am = harmonicResponse(modes, m, t - dt);
    const double ydd = m.swayAcceleration(t);
    // p_d = −ρ (ÿ y + φ_t) on the walls; force on the tank F = ∫₀ʰ [p(l/2) − p(−l/2)] dz.
    auto p = [&](double y, double z) {
      const double phi_t = (modes.relativePotential(ap.beta_dot, y, z) -
                            modes.relativePotential(am.beta_dot, y, z)) /
                           (2 * dt);
      return -rho * (ydd * y + phi_t);
    };
    const double f_num =
        integrate([&](double z) { return p(0.5 * l, z) - p(-0.5 * l, z); }, 0.0, h, 300);
    const double f = modes.horizontalForce(a, ydd);
    EXPECT_NEAR(f, f_num,
                5e-9 * tank.liquidMass() * m.sway_amplitude_m * std::pow(m.omega_rad_s, 2))
        << t;
  }
}

TEST(LinearSloshing, SwayForceLimitsAndSteadyState) {
  RectangularTank tank = testTank();
  LinearTankModes modes(tank, 50);
  const double ml = tank.liquidMass();
  const double w1 = modes.frequency(0);
  // ω → 0: the liquid moves as a rigid body.
  EXPECT_NEAR(std::abs(modes.swayEffectiveMass(1e-3 * w1) / ml - 1.0), 0.0, 1e-5);
  // ω → ∞: M → M∞ (surface acts as φ = 0).
  EXPECT_NEAR(modes.swayEffectiveMass(1e4 * modes.frequency(49)).real(),
              modes.highFrequencySwayMass(), 1e-6 * ml);
  // Deep tank: M∞ = ρ l h − 7ζ(3) ρ l²/π³ (Σ_odd 1/n³ = 7ζ(3)/8).
  RectangularTank deep = tank;
  deep.depth_m = 4.0 * tank.breadth_m;
  const LinearTankModes dmodes(deep, 4000);
  const double zeta3 = 1.2020569031595942;
  const double l = deep.breadth_m;
  EXPECT_NEAR(dmodes.highFrequencySwayMass(),
              deep.liquidMass() - 7 * zeta3 * deep.density_kg_m3 * l * l / std::pow(kPi, 3),
              1e-8 * deep.liquidMass());
  // Time domain, slow forcing, transients damped out: F → −m_l ÿ; and at 0.9 ω₁ the steady
  // state is F = −Re(M(ω) ÿ) with complex ÿ = Aω² e^{iωt}.
  modes.setUniformDampingRatio(0.1);
  for (double ratio : {0.05, 0.9}) {
    HarmonicTankMotion m;
    m.omega_rad_s = ratio * w1;
    m.sway_amplitude_m = 0.01;
    const double t = 30.0 / (0.1 * w1);  // e^{−ξω₁t} = e^{−30}
    const ModalAmplitudes a = harmonicResponse(modes, m, t);
    const double f = modes.horizontalForce(a, m.swayAcceleration(t));
    const cplx acc =
        m.sway_amplitude_m * m.omega_rad_s * m.omega_rad_s * std::exp(cplx(0.0, m.omega_rad_s * t));
    const double f_ss = -(modes.swayEffectiveMass(m.omega_rad_s) * acc).real();
    EXPECT_NEAR(f, f_ss, 1e-9 * ml * std::abs(acc)) << ratio;
    if (ratio < 0.1) {
      const cplx m_eff = modes.swayEffectiveMass(m.omega_rad_s);
      EXPECT_NEAR(std::abs(m_eff) / ml, 1.0, 0.01);
    }
  }
}

// ---- 4. Tadjbakhsh–Keller ------------------------------------------------------------------

TEST(LinearSloshing, TadjbakhshKellerRootAndDeepLimit) {
  const double hl = tadjbakhshKellerCriticalDepthRatio();
  EXPECT_NEAR(hl, 0.3368, 1e-4);
  // Independent root: bisection on the coefficient written out here.
  auto c = [](double kh) {
    const double t = std::tanh(kh);
    return 9 / std::pow(t, 4) - 12 / (t * t) - 3 - 2 * t * t;
  };
  double a = 0.5, b = 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (a + b);
    (c(mid) > 0 ? a : b) = mid;
  }
  EXPECT_NEAR(hl, a / kPi, 1e-12);
  EXPECT_NEAR(tadjbakhshKellerCoefficient(kPi * hl), 0.0, 1e-13);
  EXPECT_NEAR(tadjbakhshKellerCoefficient(30.0), -1.0 / 8.0, 1e-14);  // ω = ω₀(1 − (ka)²/8)
  EXPECT_GT(tadjbakhshKellerCoefficient(kPi * 0.2), 0.0);             // shallow: hardening
  EXPECT_LT(tadjbakhshKellerCoefficient(kPi * 0.5), 0.0);             // deep: softening
  const double k = kPi / 1.0;
  EXPECT_NEAR(tadjbakhshKellerFrequencyRatio(k, 0.02, 10.0), 1.0 - std::pow(k * 0.02, 2) / 8,
              1e-14);
}

// ---- 5. porous-wall dissipation ------------------------------------------------------------

// ξ from the dissipated energy per cycle over 4π × mode energy, everything by quadrature.
double dampingByQuadrature(int n, double l, double h, double mu, PorousMeanSubtraction mean,
                           double* energy_out) {
  const double rho = 1000.0, a = 0.01;
  const double k = n * kPi / l;
  const double w = std::sqrt(kG * k * std::tanh(k * h));
  const double bcoef = kG * a / (w * std::cosh(k * h));  // φ = B cos(kx) cosh(kz) sin ωt
  // Spatial part of φ_t on the three segments (x from the −y wall).
  auto left = [&](double z) { return bcoef * w * std::cosh(k * z); };
  auto right = [&](double z) { return bcoef * w * std::cos(k * l) * std::cosh(k * z); };
  auto bottom = [&](double x) { return bcoef * w * std::cos(k * x); };
  const int P = 60;
  const double il = integrate(left, 0, h, P), ir = integrate(right, 0, h, P),
               ib = integrate(bottom, 0, l, P);
  double ml = 0, mr = 0, mb = 0;
  if (mean == PorousMeanSubtraction::kWholeBoundary) ml = mr = mb = (il + ir + ib) / (2 * h + l);
  if (mean == PorousMeanSubtraction::kPerWall) {
    ml = il / h;
    mr = ir / h;
    mb = ib / l;
  }
  const double s2 = integrate([&](double z) { return std::pow(left(z) - ml, 2); }, 0, h, P) +
                    integrate([&](double z) { return std::pow(right(z) - mr, 2); }, 0, h, P) +
                    integrate([&](double x) { return std::pow(bottom(x) - mb, 2); }, 0, l, P);
  // Loss per cycle: ∫₀ᵀ ρ μ s2 cos²(ωt) dt, time quadrature too.
  const double period = 2 * kPi / w;
  const double loss = integrate(
      [&](double t) { return rho * mu * s2 * std::pow(std::cos(w * t), 2); }, 0, period, 8);
  // Energy at t = T/8 (both kinetic and potential present), 2-D quadrature of |∇φ|².
  const double t0 = period / 8;
  const double st = std::sin(w * t0), ct = std::cos(w * t0);
  const double pe = integrate(
      [&](double x) { return 0.5 * rho * kG * std::pow(a * std::cos(k * x) * ct, 2); }, 0, l, P);
  const double ke = integrate(
      [&](double x) {
        return integrate(
            [&](double z) {
              const double px = -bcoef * k * std::sin(k * x) * std::cosh(k * z) * st;
              const double pz = bcoef * k * std::cos(k * x) * std::sinh(k * z) * st;
              return 0.5 * rho * (px * px + pz * pz);
            },
            0, h, 20);
      },
      0, l, 20);
  *energy_out = pe + ke;
  return loss / (4 * kPi * (pe + ke));
}

TEST(LinearSloshing, PorousDampingMatchesDissipationQuadrature) {
  const double l = 1.73, h = 0.6, mu = 2e-4;
  for (int n = 1; n <= 4; ++n) {
    for (PorousMeanSubtraction mean :
         {PorousMeanSubtraction::kWholeBoundary, PorousMeanSubtraction::kPerWall,
          PorousMeanSubtraction::kNone}) {
      double e = 0;
      const double xi_q = dampingByQuadrature(n, l, h, mu, mean, &e);
      const double xi = porousWallDampingRatio(n, l, h, mu, kG, mean);
      EXPECT_NEAR(xi / xi_q, 1.0, 1e-10) << n << " " << static_cast<int>(mean);
      EXPECT_NEAR(e / standingWaveEnergy(0.01, l, 1000.0, kG), 1.0, 1e-10);
    }
  }
  // The formula (5.3) of docs/method.md §5 (no subtraction term) is exact for odd modes under
  // kWholeBoundary.
  const double k1 = kPi / l, w1 = naturalFrequency(1, l, h, kG);
  EXPECT_NEAR(porousWallDampingRatio(1, l, h, mu),
              kG * mu * (h + std::sinh(2 * k1 * h) / (2 * k1) + l / 2) /
                  (w1 * l * std::pow(std::cosh(k1 * h), 2)),
              1e-15);
  // Inverse.
  const double mu1 = porousWallCoefficientForDampingRatio(0.03, l, h);
  EXPECT_NEAR(porousWallDampingRatio(1, l, h, mu1), 0.03, 1e-15);
}

// Exact complex eigenfrequency (e^{iωt}) of mode n with ONLY the bottom porous, and with ONLY
// the side walls porous (both problems separate exactly); ξ = Im ω / |ω|. The closed form is
// first order in μ; the measured relative departure is O(μ²) (≈ 2e-8 at μ = 1e-4). For odd n the
// wall average of p_d is zero in both, so the porous condition is ∂φ/∂n = −iμωφ.
TEST(LinearSloshing, PorousDampingMatchesExactEigenvaluePerSurface) {
  const double l = 1.73, h = 0.6;
  const int n = 1;
  const double k0 = n * kPi / l;
  const double w0 = naturalFrequency(n, l, h, kG);
  const double c0 = std::cosh(k0 * h);
  for (double mu : {1e-4, 1e-5}) {
    // Bottom only: φ = cos(kx)[cosh kz + c sinh kz], c = iμω/k; ω² = gk (s + c C)/(C + c s).
    cplx w = w0;
    for (int it = 0; it < 100; ++it) {
      const cplx c = cplx(0, mu) * w / k0;
      const double s = std::sinh(k0 * h), C = std::cosh(k0 * h);
      w = std::sqrt(kG * k0 * (s + c * C) / (C + c * s));
    }
    const double xi_bottom_exact = w.imag() / std::abs(w);
    const double xi_bottom = kG * mu * (l / 2) / (w0 * l * c0 * c0);
    EXPECT_NEAR(xi_bottom_exact / xi_bottom, 1.0, 2e3 * mu * mu) << mu;
    // Walls only: φ = [cos kx + d sin kx] cosh kz, d = iμω/k, k complex, ω² = g k tanh kh;
    // right wall: f'(l) = −iμω f(l).
    auto resid = [&](cplx k) {
      const cplx om = std::sqrt(kG * k * std::tanh(k * h));
      const cplx d = cplx(0, mu) * om / k;
      return -k * std::sin(k * l) + k * d * std::cos(k * l) +
             cplx(0, mu) * om * (std::cos(k * l) + d * std::sin(k * l));
    };
    cplx k = k0;
    for (int it = 0; it < 50; ++it) {
      const double e = 1e-7;
      const cplx dfdk = (resid(k + e) - resid(k - e)) / (2 * e);
      k -= resid(k) / dfdk;
    }
    const cplx wk = std::sqrt(kG * k * std::tanh(k * h));
    const double xi_walls_exact = wk.imag() / std::abs(wk);
    const double xi_walls = kG * mu * (h + std::sinh(2 * k0 * h) / (2 * k0)) / (w0 * l * c0 * c0);
    EXPECT_NEAR(xi_walls_exact / xi_walls, 1.0, 2e3 * mu * mu) << mu;
    // Sum = the full formula (first order in μ the contributions add).
    EXPECT_NEAR((xi_walls_exact + xi_bottom_exact) / porousWallDampingRatio(n, l, h, mu), 1.0,
                2e3 * mu * mu);
  }
}

// ---- 6. energy of the modal state ----------------------------------------------------------

TEST(LinearSloshing, SloshingEnergyMatchesFieldQuadrature) {
  RectangularTank tank = testTank();
  const LinearTankModes modes(tank, 4);
  const double l = tank.breadth_m, h = tank.depth_m, rho = tank.density_kg_m3;
  ModalAmplitudes a;
  a.beta = Eigen::Vector4d(0.01, -0.004, 0.002, 0.001);
  a.beta_dot = Eigen::Vector4d(-0.02, 0.03, 0.01, -0.02);
  const double pe =
      integrate([&](double y) { return 0.5 * rho * kG * std::pow(modes.elevation(a.beta, y), 2); },
                -l / 2, l / 2, 40);
  const double e = 1e-6;
  const double ke = integrate(
      [&](double y) {
        return integrate(
            [&](double z) {
              const double py = (modes.relativePotential(a.beta_dot, y + e, z) -
                                 modes.relativePotential(a.beta_dot, y - e, z)) /
                                (2 * e);
              const double pz = (modes.relativePotential(a.beta_dot, y, z + e) -
                                 modes.relativePotential(a.beta_dot, y, z - e)) /
                                (2 * e);
              return 0.5 * rho * (py * py + pz * pz);
            },
            0, h, 8);
      },
      -l / 2, l / 2, 16);
  EXPECT_NEAR(modes.sloshingEnergy(a) / (pe + ke), 1.0, 1e-7);
}

// ---- 3. roll -------------------------------------------------------------------------------

// Sutherland–Hodgman clip of a polygon by Z <= zw; returns area and ∫Y dA.
void clippedMoments(const std::vector<Eigen::Vector2d>& poly, double zw, double* area,
                    double* first_y) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const bool pin = p.y() <= zw, qin = q.y() <= zw;
    if (pin) out.push_back(p);
    if (pin != qin) out.push_back(p + (q - p) * ((zw - p.y()) / (q.y() - p.y())));
  }
  double a = 0, sy = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Vector2d& p = out[i];
    const Eigen::Vector2d& q = out[(i + 1) % out.size()];
    const double cr = p.x() * q.y() - q.x() * p.y();
    a += 0.5 * cr;
    sy += cr * (p.x() + q.x()) / 6.0;
  }
  *area = a;
  *first_y = sy;
}

// Moment about o of the weight of the liquid in the heeled tank, free surface level in E.
double numericalRollMoment(const RectangularTank& t, double alpha) {
  const double l = t.breadth_m, h = t.depth_m, roof = 3 * h;
  const Eigen::Matrix2d r =
      (Eigen::Matrix2d() << std::cos(alpha), -std::sin(alpha), std::sin(alpha), std::cos(alpha))
          .finished();
  const Eigen::Vector2d c(t.bottom_y_B_m, t.bottom_z_B_m);
  std::vector<Eigen::Vector2d> poly = {
      r * (c + Eigen::Vector2d(-l / 2, 0)), r * (c + Eigen::Vector2d(l / 2, 0)),
      r * (c + Eigen::Vector2d(l / 2, roof)), r * (c + Eigen::Vector2d(-l / 2, roof))};
  double lo = -100, hi = 100, area = 0, sy = 0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    clippedMoments(poly, mid, &area, &sy);
    (area < l * h ? lo : hi) = mid;
  }
  clippedMoments(poly, 0.5 * (lo + hi), &area, &sy);
  return -t.density_kg_m3 * t.gravity_m_s2 * sy;  // M = Σ (Y F_Z − Z F_Y), F = (0, −ρ g dA)
}

TEST(LinearSloshing, QuasiStaticRollMomentMatchesTiltedLiquidIntegration) {
  for (double yc : {0.0, 0.7}) {
    for (double zc : {-2.0, 0.5}) {
      RectangularTank t = testTank();
      t.bottom_y_B_m = yc;
      t.bottom_z_B_m = zc;
      for (double a : {-0.3, -0.01, 0.0, 0.02, 0.25}) {
        const double mn = numericalRollMoment(t, a);
        EXPECT_NEAR(quasiStaticRollMoment(t, a), mn, 1e-9 * std::abs(mn) + 1e-8)
            << yc << " " << zc << " " << a;
      }
      const double da = 1e-4;
      const double k_num = (numericalRollMoment(t, da) - numericalRollMoment(t, -da)) / (2 * da);
      EXPECT_NEAR(quasiStaticRollMomentCoefficient(t) / k_num, 1.0, 1e-6);
    }
  }
  // Free-surface part ρ_l g l³/12 = ρ g ∇ ΔGM.
  RectangularTank t = testTank();
  const double nabla = 40.0, rho = 1025.0;
  const double k_fs = t.density_kg_m3 * kG * std::pow(t.breadth_m, 3) / 12;
  EXPECT_NEAR(rho * kG * nabla * freeSurfaceGMReduction(t, rho, nabla), k_fs, 1e-9);
  EXPECT_THROW(quasiStaticRollMoment(t, 0.7), std::invalid_argument);  // surface hits bottom
}

// Stokes–Joukowski potential of the rectangle [−l/2, l/2] × [0, h] (rotation about the bottom
// centre, ∂Ψ/∂n = (−z, y)·n on all four sides) on the lid z = h, from the z-cosine series
// Ψ = yz + G, G_y = −2z on the walls, G_z = 0 on bottom and lid (up to a constant):
// Ψ(y, h) = −Σ_{m odd} (8h/(m²π²)) sinh(q_m y)/(q_m cosh(q_m l/2)), q_m = mπ/h.
double stokesJoukowskiLid(double y, double l, double h) {
  double s = 0;
  for (int m = 1; m < 1500; m += 2) {
    const double q = m * kPi / h;
    // sinh(q y)/cosh(q l/2) with exponentials that cannot overflow.
    const double r = (std::exp(q * (std::abs(y) - l / 2)) - std::exp(-q * (std::abs(y) + l / 2))) /
                     (1 + std::exp(-q * l));
    s -= (8 * h / (m * m * kPi * kPi)) * (y < 0 ? -r : r) / q;
  }
  return s;
}

// L_n from the Stokes–Joukowski potential Ψ of the rectangle (rotation about the bottom centre,
// ∂Ψ/∂n = (−z, y)·n on all four sides), built here from a DIFFERENT series (cosines in z):
// Ψ(y, h) = −Σ_{m odd} (8h/(m²π²)) sinh(q_m y)/(q_m cosh(q_m l/2)), q_m = mπ/h. The modal
// forcing of α̈ is −k_n tanh(k_n h) [c_n (−z_c) + ψ_n], ψ_n its cos(k_n x) projection, i.e.
// P_n L_n with L_n = −z_c + ψ_n/c_n.
TEST(LinearSloshing, RollLeverMatchesStokesJoukowskiProjection) {
  for (double depth : {0.3, 0.6, 1.5}) {
    RectangularTank t = testTank();
    t.depth_m = depth;
    const double l = t.breadth_m, h = t.depth_m;
    const LinearTankModes modes(t, 5);
    auto psi_top = [&](double y) { return stokesJoukowskiLid(y, l, h); };
    for (int i = 0; i < modes.size(); ++i) {
      const double k = modes.wavenumber(i);
      const double cn = -4.0 / (l * k * k);
      const double psi_n =
          2.0 / l *
          integrate([&](double y) { return psi_top(y) * std::cos(k * (y + l / 2)); }, -l / 2, l / 2,
                    100);
      EXPECT_NEAR(modes.rollLever(i), -t.bottom_z_B_m + psi_n / cn, 1e-7) << depth << " " << i;
    }
  }
}

// The roll + sway modal solution in the linear dynamic condition on z = h, written with the
// independent Ψ: Φ_t + gζ + gαy = f(t), Φ_t = U̇_y y + α̈ Ψ(y, h) + φ_t, U̇_y = ÿ_o − z_c α̈.
// The residual must have no cos(k_n x) content (n odd, projected by quadrature).
TEST(LinearSloshing, RollSeriesSatisfiesDynamicFreeSurfaceCondition) {
  const RectangularTank t = testTank();  // z_c = −1.2 m
  const double l = t.breadth_m, h = t.depth_m;
  const LinearTankModes modes(t, 40);
  HarmonicTankMotion m;
  m.omega_rad_s = 1.3 * modes.frequency(0);
  m.sway_amplitude_m = 0.01;
  m.roll_amplitude_rad = 0.03;
  const double time = 2.7, dt = 1e-5;
  const ModalAmplitudes a = harmonicResponse(modes, m, time);
  const ModalAmplitudes ap = harmonicResponse(modes, m, time + dt);
  const ModalAmplitudes am = harmonicResponse(modes, m, time - dt);
  const double alpha = m.roll(time), acc = m.rollAcceleration(time);
  const double u_dot = m.swayAcceleration(time) - t.bottom_z_B_m * acc;
  auto residual = [&](double y) {
    const double phi_t =
        (modes.relativePotential(ap.beta_dot, y, h) - modes.relativePotential(am.beta_dot, y, h)) /
        (2 * dt);
    return u_dot * y + acc * stokesJoukowskiLid(y, l, h) + phi_t + kG * modes.elevation(a.beta, y) +
           kG * alpha * y;
  };
  const double scale = (std::abs(u_dot) + kG * std::abs(alpha) + std::abs(acc) * h) * l;
  for (int i = 0; i < 6; ++i) {
    const double k = modes.wavenumber(i);
    const double r = 2.0 / l *
                     integrate([&](double y) { return residual(y) * std::cos(k * (y + l / 2)); },
                               -l / 2, l / 2, 60);
    EXPECT_NEAR(r, 0.0, 1e-8 * scale) << "mode index " << i;
  }
}

TEST(LinearSloshing, SlowRollGivesHorizontalFreeSurfaceAndRollForce) {
  RectangularTank t = testTank();
  LinearTankModes modes(t, 400);
  // ξ = 0.1 kills the start-up transients; the quasi-static lag it causes is
  // ~2ξ (ω/ω₁) α̇/(ωα) ≈ 3e-4 relative at ω = 1e-3 ω₁.
  modes.setUniformDampingRatio(0.1);
  const double w1 = modes.frequency(0);
  HarmonicTankMotion m;
  m.omega_rad_s = 1e-3 * w1;
  m.roll_amplitude_rad = 0.02;
  const double time = 0.4 * kPi / m.omega_rad_s;  // transients (e^{−ξω₁t}) long gone
  const ModalAmplitudes a = harmonicResponse(modes, m, time);
  const double alpha = m.roll(time);
  for (double y : {-t.breadth_m / 2, -0.3, 0.6}) {
    EXPECT_NEAR(modes.elevation(a.beta, y), -alpha * y, 2e-3 * alpha * t.breadth_m) << y;
  }
  // Slow roll: horizontal force → that of the rigid liquid, m_l (z_c + h/2) α̈, plus the
  // weight-shift term (tiny: O(g α ω²/ω₁²)). Checked against the momentum of the liquid by
  // quadrature of the elevation (δy_G m_l = ρ ∫ y ζ dy), second time difference.
  const double dt = 1.0;  // ω dt = 4e-3
  auto yg = [&](double tt) {
    const ModalAmplitudes b = harmonicResponse(modes, m, tt);
    const double shift =
        t.density_kg_m3 * integrate([&](double y) { return y * modes.elevation(b.beta, y); },
                                    -t.breadth_m / 2, t.breadth_m / 2, 200);
    return shift - t.liquidMass() * m.roll(tt) * (t.bottom_z_B_m + t.depth_m / 2);
  };
  const double f_mom = -(yg(time + dt) - 2 * yg(time) + yg(time - dt)) / (dt * dt);
  const double f = modes.horizontalForce(a, 0.0, m.rollAcceleration(time));
  EXPECT_NEAR(f, f_mom, 1e-5 * std::abs(f));
}

}  // namespace
}  // namespace svs
