// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Analytic reference solutions for linear sloshing in a rectangular tank
// (docs/linear_sloshing.md). Independent of the BEM code by construction.
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

void requirePositive(double v, const char* what) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string("linear_sloshing: ") + what +
                                " must be finite and positive");
  }
}

void requireFinite(double v, const char* what) {
  if (!std::isfinite(v)) {
    throw std::invalid_argument(std::string("linear_sloshing: ") + what + " must be finite");
  }
}

void requireModeNumber(int n) {
  if (n < 1) throw std::invalid_argument("linear_sloshing: mode number n must be >= 1");
}

void requireDampingRatio(double xi) {
  if (!std::isfinite(xi) || xi < 0.0 || xi >= 1.0) {
    throw std::invalid_argument("linear_sloshing: damping ratio must be in [0, 1)");
  }
}

void validateTank(const RectangularTank& t) {
  requirePositive(t.breadth_m, "breadth");
  requirePositive(t.depth_m, "depth");
  requirePositive(t.density_kg_m3, "density");
  requirePositive(t.gravity_m_s2, "gravity");
  requireFinite(t.bottom_y_B_m, "bottom_y_B");
  requireFinite(t.bottom_z_B_m, "bottom_z_B");
}

using cplx = std::complex<double>;

// ∫₀ᵗ e^{μ(t−τ)} e^{iντ} dτ, stable for iν − μ → 0 (resonance) and for large t.
cplx convolveExponential(cplx mu, double nu, double t) {
  const cplx d = cplx(0.0, nu) - mu;
  const cplx z = d * t;
  if (std::abs(z) <= 1.0) {
    // (e^z − 1)/z = Σ z^k/(k+1)!, 22 terms: truncation < 1/23! for |z| <= 1.
    cplx term = 1.0;
    cplx sum = 1.0;
    for (int k = 1; k <= 22; ++k) {
      term *= z / static_cast<double>(k + 1);
      sum += term;
    }
    return std::exp(mu * t) * t * sum;
  }
  return (std::exp(cplx(0.0, nu * t)) - std::exp(mu * t)) / d;
}

// 8-point Gauss–Legendre on [−1, 1].
constexpr double kGlNodes[4] = {0.1834346424956498049, 0.5255324099163289858, 0.7966664774136267396,
                                0.9602898564975362317};
constexpr double kGlWeights[4] = {0.3626837833783619830, 0.3137066458778872873,
                                  0.2223810344533744706, 0.1012285362903762592};

}  // namespace

// ---------------------------------------------------------------------------------------------

double sloshingWavenumber(int n, double breadth_m) {
  requireModeNumber(n);
  requirePositive(breadth_m, "breadth");
  return n * kPi / breadth_m;
}

double naturalFrequency(int n, double breadth_m, double depth_m, double gravity_m_s2) {
  requirePositive(depth_m, "depth");
  requirePositive(gravity_m_s2, "gravity");
  const double k = sloshingWavenumber(n, breadth_m);
  return std::sqrt(gravity_m_s2 * k * std::tanh(k * depth_m));
}

// ---------------------------------------------------------------------------------------------

double tadjbakhshKellerCoefficient(double kh) {
  requirePositive(kh, "kh");
  const double t2 = std::pow(std::tanh(kh), 2);
  return (9.0 / (t2 * t2) - 12.0 / t2 - 3.0 - 2.0 * t2) / 64.0;
}

double tadjbakhshKellerFrequencyRatio(double k_rad_m, double amplitude_m, double depth_m) {
  requirePositive(k_rad_m, "k");
  requireFinite(amplitude_m, "amplitude");
  requirePositive(depth_m, "depth");
  const double ka = k_rad_m * amplitude_m;
  return 1.0 + ka * ka * tadjbakhshKellerCoefficient(k_rad_m * depth_m);
}

double tadjbakhshKellerCriticalDepthRatio() {
  // 9T⁻⁴ − 12T⁻² − 3 − 2T² = 0  ⇔  2u³ + 3u² + 12u − 9 = 0, u = T² ∈ (0, 1) (one real root:
  // the cubic is increasing for u > 0).
  double u = 0.6;
  for (int it = 0; it < 50; ++it) {
    const double f = ((2.0 * u + 3.0) * u + 12.0) * u - 9.0;
    const double df = (6.0 * u + 6.0) * u + 12.0;
    const double du = f / df;
    u -= du;
    if (std::abs(du) < 1e-16) break;
  }
  return std::atanh(std::sqrt(u)) / kPi;  // kh/π = h/l for k = π/l
}

// ---------------------------------------------------------------------------------------------

double porousWallDampingRatio(int n, double breadth_m, double depth_m, double mu_s_m,
                              double gravity_m_s2, PorousMeanSubtraction mean) {
  const double l = breadth_m;
  const double h = depth_m;
  if (!std::isfinite(mu_s_m) || mu_s_m < 0.0) {
    throw std::invalid_argument("linear_sloshing: porous coefficient mu must be >= 0");
  }
  const double k = sloshingWavenumber(n, l);
  const double w = naturalFrequency(n, l, h, gravity_m_s2);
  const double kh = k * h;
  double bracket = h + std::sinh(2.0 * kh) / (2.0 * k) + 0.5 * l;
  const double s = std::sinh(kh);
  switch (mean) {
    case PorousMeanSubtraction::kWholeBoundary:
      if (n % 2 == 0) bracket -= 4.0 * s * s / (k * k * (2.0 * h + l));
      break;
    case PorousMeanSubtraction::kPerWall:
      bracket -= 2.0 * s * s / (k * k * h);
      break;
    case PorousMeanSubtraction::kNone:
      break;
  }
  const double c = std::cosh(kh);
  return gravity_m_s2 * mu_s_m * bracket / (w * l * c * c);
}

double porousWallCoefficientForDampingRatio(double damping_ratio, double breadth_m, double depth_m,
                                            double gravity_m_s2, int n,
                                            PorousMeanSubtraction mean) {
  if (!std::isfinite(damping_ratio) || damping_ratio < 0.0) {
    throw std::invalid_argument("linear_sloshing: target damping ratio must be >= 0");
  }
  const double per_unit_mu = porousWallDampingRatio(n, breadth_m, depth_m, 1.0, gravity_m_s2, mean);
  return damping_ratio / per_unit_mu;
}

double standingWaveEnergy(double amplitude_m, double breadth_m, double density_kg_m3,
                          double gravity_m_s2) {
  requireFinite(amplitude_m, "amplitude");
  requirePositive(breadth_m, "breadth");
  requirePositive(density_kg_m3, "density");
  requirePositive(gravity_m_s2, "gravity");
  return 0.25 * density_kg_m3 * gravity_m_s2 * amplitude_m * amplitude_m * breadth_m;
}

// ---------------------------------------------------------------------------------------------

double quasiStaticRollMomentCoefficient(const RectangularTank& t) {
  validateTank(t);
  const double l = t.breadth_m;
  const double h = t.depth_m;
  return t.density_kg_m3 * t.gravity_m_s2 * (l * l * l / 12.0 + l * h * (t.bottom_z_B_m + 0.5 * h));
}

double quasiStaticRollMoment(const RectangularTank& t, double heel_rad) {
  validateTank(t);
  requireFinite(heel_rad, "heel");
  const double l = t.breadth_m;
  const double h = t.depth_m;
  const double ta = std::tan(heel_rad);
  if (std::abs(heel_rad) >= 0.5 * kPi || std::abs(ta) * 0.5 * l > h) {
    throw std::invalid_argument(
        "linear_sloshing: heel too large, the free surface reaches the tank bottom");
  }
  const double sa = std::sin(heel_rad);
  const double ca = std::cos(heel_rad);
  const double w = t.density_kg_m3 * t.gravity_m_s2 * l * h;
  return -w * (t.bottom_y_B_m * ca - (t.bottom_z_B_m + 0.5 * h) * sa -
               (l * l / (12.0 * h)) * sa * (1.0 + 0.5 * ta * ta));
}

double freeSurfaceGMReduction(const RectangularTank& t, double sea_density_kg_m3,
                              double displaced_area_m2) {
  validateTank(t);
  requirePositive(sea_density_kg_m3, "sea density");
  requirePositive(displaced_area_m2, "displaced area");
  const double l = t.breadth_m;
  return t.density_kg_m3 * l * l * l / (12.0 * sea_density_kg_m3 * displaced_area_m2);
}

// ---------------------------------------------------------------------------------------------

LinearTankModes::LinearTankModes(const RectangularTank& tank, int odd_modes) : tank_(tank) {
  validateTank(tank);
  if (odd_modes < 1) throw std::invalid_argument("linear_sloshing: need at least one mode");
  const double l = tank.breadth_m;
  const double h = tank.depth_m;
  k_.resize(odd_modes);
  omega_.resize(odd_modes);
  p_.resize(odd_modes);
  xi_ = Eigen::VectorXd::Zero(odd_modes);
  for (int i = 0; i < odd_modes; ++i) {
    const int n = 2 * i + 1;
    k_(i) = sloshingWavenumber(n, l);
    omega_(i) = naturalFrequency(n, l, h, tank.gravity_m_s2);
    p_(i) = 4.0 * std::tanh(k_(i) * h) / (k_(i) * l);
  }
}

double LinearTankModes::rollLever(int i) const {
  const double h = tank_.depth_m;
  return -(tank_.bottom_z_B_m + h) + (2.0 / k_(i)) * std::tanh(0.5 * k_(i) * h);
}

double LinearTankModes::modalForcing(int i, double sway_acc_m_s2, double roll_rad,
                                     double roll_acc_rad_s2) const {
  return p_(i) * (sway_acc_m_s2 + tank_.gravity_m_s2 * roll_rad + rollLever(i) * roll_acc_rad_s2);
}

void LinearTankModes::setUniformDampingRatio(double xi) {
  requireDampingRatio(xi);
  xi_.setConstant(xi);
}

void LinearTankModes::setDampingRatios(const Eigen::VectorXd& xi) {
  if (xi.size() != size()) {
    throw std::invalid_argument("linear_sloshing: damping ratio vector has the wrong size");
  }
  for (Eigen::Index i = 0; i < xi.size(); ++i) requireDampingRatio(xi(i));
  xi_ = xi;
}

double LinearTankModes::elevation(const Eigen::VectorXd& beta, double y_T_m) const {
  const double x = y_T_m + 0.5 * tank_.breadth_m;
  double s = 0.0;
  for (int i = 0; i < size(); ++i) s += beta(i) * std::cos(k_(i) * x);
  return s;
}

double LinearTankModes::elevationRate(const Eigen::VectorXd& beta_dot, double y_T_m) const {
  return elevation(beta_dot, y_T_m);
}

double LinearTankModes::relativePotential(const Eigen::VectorXd& beta_dot, double y_T_m,
                                          double z_T_m) const {
  const double x = y_T_m + 0.5 * tank_.breadth_m;
  const double h = tank_.depth_m;
  double s = 0.0;
  for (int i = 0; i < size(); ++i) {
    const double k = k_(i);
    // cosh(kz)/sinh(kh) written with decaying exponentials (no overflow for large kh).
    const double ratio =
        (std::exp(k * (z_T_m - h)) + std::exp(-k * (z_T_m + h))) / (1.0 - std::exp(-2.0 * k * h));
    s += beta_dot(i) * ratio / k * std::cos(k * x);
  }
  return s;
}

double LinearTankModes::relativePotentialRate(const Eigen::VectorXd& beta_ddot, double y_T_m,
                                              double z_T_m) const {
  return relativePotential(beta_ddot, y_T_m, z_T_m);
}

double LinearTankModes::horizontalForce(const ModalAmplitudes& a, double sway_acc_m_s2,
                                        double roll_acc_rad_s2) const {
  const double m = tank_.liquidMass();
  double s = 0.0;
  for (int i = 0; i < size(); ++i) s += a.beta_ddot(i) / (k_(i) * k_(i));
  return -m * sway_acc_m_s2 + m * (tank_.bottom_z_B_m + 0.5 * tank_.depth_m) * roll_acc_rad_s2 +
         2.0 * tank_.density_kg_m3 * s;
}

std::complex<double> LinearTankModes::swayEffectiveMass(double omega_rad_s) const {
  requireFinite(omega_rad_s, "omega");
  const double w = omega_rad_s;
  cplx m = tank_.liquidMass();
  for (int i = 0; i < size(); ++i) {
    const double wn = omega_(i);
    const cplx den(wn * wn - w * w, 2.0 * xi_(i) * wn * w);
    m += 2.0 * tank_.density_kg_m3 * p_(i) * w * w / (k_(i) * k_(i) * den);
  }
  return m;
}

double LinearTankModes::highFrequencySwayMass() const {
  double s = 0.0;
  for (int i = 0; i < size(); ++i) s += 2.0 * p_(i) / (k_(i) * k_(i));
  return tank_.liquidMass() - tank_.density_kg_m3 * s;
}

double LinearTankModes::sloshingEnergy(const ModalAmplitudes& a) const {
  double s = 0.0;
  for (int i = 0; i < size(); ++i) {
    const double wn = omega_(i);
    s += a.beta(i) * a.beta(i) + a.beta_dot(i) * a.beta_dot(i) / (wn * wn);
  }
  return 0.25 * tank_.density_kg_m3 * tank_.gravity_m_s2 * tank_.breadth_m * s;
}

// ---------------------------------------------------------------------------------------------

ModalState oscillatorResponse(double omega_n, double xi, double f0, double fc, double fs,
                              double omega, double beta0, double v0, double t) {
  requirePositive(omega_n, "omega_n");
  requireDampingRatio(xi);
  if (!std::isfinite(omega) || omega < 0.0 || !std::isfinite(t) || t < 0.0) {
    throw std::invalid_argument("linear_sloshing: need omega >= 0 and t >= 0");
  }
  const double wd = omega_n * std::sqrt(1.0 - xi * xi);
  const cplx lam(-xi * omega_n, wd);
  const cplx el = std::exp(lam * t);
  // Impulse response h(t) = Im(e^{λt})/ω_d and its derivative.
  const double h = el.imag() / wd;
  const double hd = (lam * el).imag() / wd;
  // Free response to β(0) = β0: g = e^{−ξω_n t}(cos ω_d t + ξω_n/ω_d sin ω_d t), ġ = −ω_n² h.
  const double g = el.real() - lam.real() / wd * el.imag();
  ModalState s;
  s.beta = beta0 * g + v0 * h;
  s.beta_dot = -beta0 * omega_n * omega_n * h + v0 * hd;
  // Forced part: ∫₀ᵗ h(t−τ) e^{iντ} dτ = [J(λ) − J(λ̄)]/(2iω_d), J(μ) = ∫ e^{μ(t−τ)} e^{iντ} dτ.
  auto forced = [&](double nu, cplx* disp, cplx* vel) {
    const cplx j1 = convolveExponential(lam, nu, t);
    const cplx j2 = convolveExponential(std::conj(lam), nu, t);
    const cplx den(0.0, 2.0 * wd);
    *disp = (j1 - j2) / den;
    *vel = (lam * j1 - std::conj(lam) * j2) / den;
  };
  if (f0 != 0.0) {
    cplx d, v;
    forced(0.0, &d, &v);
    s.beta += f0 * d.real();
    s.beta_dot += f0 * v.real();
  }
  if (fc != 0.0 || fs != 0.0) {
    cplx d, v;
    forced(omega, &d, &v);  // Re → cos ωτ forcing, Im → sin ωτ forcing (h is real)
    s.beta += fc * d.real() + fs * d.imag();
    s.beta_dot += fc * v.real() + fs * v.imag();
  }
  return s;
}

// ---------------------------------------------------------------------------------------------

double HarmonicTankMotion::sway(double t) const {
  if (t <= 0.0) return 0.0;
  const double w = omega_rad_s;
  return sway_start == SwayStart::kOneMinusCos ? sway_amplitude_m * (1.0 - std::cos(w * t))
                                               : sway_amplitude_m * std::sin(w * t);
}

double HarmonicTankMotion::swayVelocity(double t) const {
  if (t < 0.0) return 0.0;
  const double w = omega_rad_s;
  return sway_start == SwayStart::kOneMinusCos ? sway_amplitude_m * w * std::sin(w * t)
                                               : sway_amplitude_m * w * std::cos(w * t);
}

double HarmonicTankMotion::swayAcceleration(double t) const {
  if (t < 0.0) return 0.0;
  const double w = omega_rad_s;
  return sway_start == SwayStart::kOneMinusCos ? sway_amplitude_m * w * w * std::cos(w * t)
                                               : -sway_amplitude_m * w * w * std::sin(w * t);
}

double HarmonicTankMotion::roll(double t) const {
  if (t <= 0.0) return 0.0;
  return roll_amplitude_rad * (1.0 - std::cos(omega_rad_s * t));
}

double HarmonicTankMotion::rollRate(double t) const {
  if (t <= 0.0) return 0.0;
  return roll_amplitude_rad * omega_rad_s * std::sin(omega_rad_s * t);
}

double HarmonicTankMotion::rollAcceleration(double t) const {
  if (t < 0.0) return 0.0;
  const double w = omega_rad_s;
  return roll_amplitude_rad * w * w * std::cos(w * t);
}

ModalAmplitudes harmonicResponse(const LinearTankModes& modes, const HarmonicTankMotion& m,
                                 double t) {
  requireFinite(m.sway_amplitude_m, "sway amplitude");
  requireFinite(m.roll_amplitude_rad, "roll amplitude");
  if (!std::isfinite(m.omega_rad_s) || m.omega_rad_s < 0.0) {
    throw std::invalid_argument("linear_sloshing: forcing omega must be >= 0");
  }
  const int n = modes.size();
  const double g = modes.tank().gravity_m_s2;
  const double w = m.omega_rad_s;
  const double a = m.sway_amplitude_m;
  const double a0 = m.roll_amplitude_rad;
  const bool sine = m.sway_start == SwayStart::kSine;
  ModalAmplitudes out;
  out.beta.resize(n);
  out.beta_dot.resize(n);
  out.beta_ddot.resize(n);
  for (int i = 0; i < n; ++i) {
    const double p = modes.swayExcitation(i);
    const double lev = modes.rollLever(i);
    const double f0 = p * g * a0;
    const double fc = p * ((sine ? 0.0 : a * w * w) + a0 * (lev * w * w - g));
    const double fs = p * (sine ? -a * w * w : 0.0);
    const double v0 = p * (sine ? a * w : 0.0);
    const double wn = modes.frequency(i);
    const double xi = modes.dampingRatio(i);
    const ModalState s = oscillatorResponse(wn, xi, f0, fc, fs, w, 0.0, v0, t);
    out.beta(i) = s.beta;
    out.beta_dot(i) = s.beta_dot;
    const double force = f0 + fc * std::cos(w * t) + fs * std::sin(w * t);
    out.beta_ddot(i) = force - 2.0 * xi * wn * s.beta_dot - wn * wn * s.beta;
  }
  return out;
}

ModalAmplitudes duhamelResponse(const LinearTankModes& modes, const TankMotion& motion, double t,
                                double forcing_omega_rad_s, int panels_per_period) {
  if (!std::isfinite(t) || t < 0.0 || panels_per_period < 1 ||
      !std::isfinite(forcing_omega_rad_s) || forcing_omega_rad_s < 0.0) {
    throw std::invalid_argument("linear_sloshing: bad Duhamel arguments");
  }
  const int n = modes.size();
  const double g = modes.tank().gravity_m_s2;
  auto eval = [](const std::function<double(double)>& f, double tau) { return f ? f(tau) : 0.0; };
  // One panel grid for all modes: fine enough for the fastest mode and the forcing.
  const double w_max = std::max(modes.frequency(n - 1), forcing_omega_rad_s);
  const int panels =
      std::max(1, static_cast<int>(std::ceil(t * w_max / (2.0 * kPi) * panels_per_period)));
  const double dt = t / panels;
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd beta_dot = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd lever(n), wd(n), lam_re(n);
  for (int i = 0; i < n; ++i) {
    lever(i) = modes.rollLever(i);
    const double wn = modes.frequency(i);
    const double xi = modes.dampingRatio(i);
    wd(i) = wn * std::sqrt(1.0 - xi * xi);
    lam_re(i) = -xi * wn;
  }
  if (t > 0.0) {
    for (int p = 0; p < panels; ++p) {
      const double mid = (p + 0.5) * dt;
      for (int q = 0; q < 8; ++q) {
        const double xq = (q < 4 ? -1.0 : 1.0) * kGlNodes[q % 4];
        const double tau = mid + 0.5 * dt * xq;
        const double wq = 0.5 * dt * kGlWeights[q % 4];
        const double base = eval(motion.sway_acceleration, tau) + g * eval(motion.roll, tau);
        const double racc = eval(motion.roll_acceleration, tau);
        const double s = t - tau;
        for (int i = 0; i < n; ++i) {
          const double f = modes.swayExcitation(i) * (base + lever(i) * racc);
          const double e = std::exp(lam_re(i) * s);
          const double sn = std::sin(wd(i) * s);
          const double cs = std::cos(wd(i) * s);
          beta(i) += wq * f * e * sn / wd(i);
          beta_dot(i) += wq * f * e * (lam_re(i) * sn + wd(i) * cs) / wd(i);
        }
      }
    }
  }
  ModalAmplitudes out;
  out.beta.resize(n);
  out.beta_dot.resize(n);
  out.beta_ddot.resize(n);
  const double base_t = eval(motion.sway_acceleration, t) + g * eval(motion.roll, t);
  const double racc_t = eval(motion.roll_acceleration, t);
  for (int i = 0; i < n; ++i) {
    const double wn = modes.frequency(i);
    const double xi = modes.dampingRatio(i);
    const double v0 = modes.swayExcitation(i) *
                      (motion.initial_sway_velocity + lever(i) * motion.initial_roll_rate);
    const ModalState free = oscillatorResponse(wn, xi, 0.0, 0.0, 0.0, 0.0, 0.0, v0, t);
    out.beta(i) = beta(i) + free.beta;
    out.beta_dot(i) = beta_dot(i) + free.beta_dot;
    const double f = modes.swayExcitation(i) * (base_t + lever(i) * racc_t);
    out.beta_ddot(i) = f - 2.0 * xi * wn * out.beta_dot(i) - wn * wn * out.beta(i);
  }
  return out;
}

}  // namespace svs
