// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Equation numbers (4.x) and sections (§x) refer to docs/transient_green_function.md.
#include "sloshing_vessel_sim/core/bem/transient_green_function.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include "sloshing_vessel_sim/core/bem/cerf_bridge.h"

namespace svs {
namespace {

using Complex = std::complex<double>;

constexpr double kSqrtPi = 1.772453850905516027298167483341145;
constexpr double kMax = std::numeric_limits<double>::max();
// ln(DBL_MAX): exponents above this are saturated rather than overflowed.
constexpr double kLogMax = 709.782712893384;
// exp(-745) underflows to zero, so Stokes terms below it are skipped.
constexpr double kLogMin = -745.0;
// Hard cap on the asymptotic series; optimal truncation at β = 12 needs ~36 terms (§5.3).
constexpr int kMaxAsymptoticTerms = 60;

Complex dawson(Complex z) noexcept {
  double re = 0.0;
  double im = 0.0;
  svs_cdawson(z.real(), z.imag(), &re, &im);
  return {re, im};
}

// Saturate a result whose true value exceeds the double range (documented contract: finite
// inputs never give Inf). NaN is not expected here; it is passed through so it stays visible.
double saturate(double x) noexcept {
  if (x > kMax) return kMax;
  if (x < -kMax) return -kMax;
  return x;
}

TransientGreenValue saturate(TransientGreenValue v) noexcept {
  v.F = saturate(v.F);
  v.dF_dy = saturate(v.dF_dy);
  v.dF_dz = saturate(v.dF_dz);
  v.dF_dt = saturate(v.dF_dt);
  v.d2F_dt2 = saturate(v.d2F_dt2);
  return v;
}

// exp(L) for complex L with the modulus clamped to DBL_MAX, so that multiplying by a finite
// phase never produces inf·0 = NaN.
Complex expSaturated(Complex L) noexcept {
  const double mod = L.real() > kLogMax ? kMax : std::exp(L.real());
  return {mod * std::cos(L.imag()), mod * std::sin(L.imag())};
}

}  // namespace

TransientGreenFunction::TransientGreenFunction(double gravity_m_s2) : g_(gravity_m_s2) {
  if (!(std::isfinite(gravity_m_s2) && gravity_m_s2 > 0.0)) {
    throw std::invalid_argument("TransientGreenFunction: gravity must be finite and > 0 m/s^2");
  }
  sqrt_g_ = std::sqrt(g_);
}

TransientGreenValue TransientGreenFunction::evaluate(const Eigen::Vector2d& p,
                                                     const Eigen::Vector2d& q,
                                                     double t) const noexcept {
  return evaluateSeparation(p.x() - q.x(), p.y() + q.y(), t);
}

void TransientGreenFunction::evaluateBatch(const double* dy, const double* depth_sum, double t,
                                           std::size_t n, TransientGreenValue* out) const noexcept {
  for (std::size_t i = 0; i < n; ++i) out[i] = evaluateSeparation(dy[i], depth_sum[i], t);
}

TransientGreenValue TransientGreenFunction::evaluateSeparation(double dy, double depth_sum,
                                                               double t) const noexcept {
  TransientGreenValue v;
  if (!(std::isfinite(dy) && std::isfinite(depth_sum) && std::isfinite(t))) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    v.F = v.dF_dy = v.dF_dz = v.dF_dt = v.d2F_dt2 = nan;
    return v;
  }
  if (t < 0.0) return v;  // causal: H(t − τ) = 0 before the impulse

  // A = −(z+η) ≥ 0 is the image depth, B = y − ξ; w = A − iB (4.3). A point above z = 0 is
  // outside the fluid; clamp so that Re w ≥ 0 and the k-integral (4.2) converges.
  const double A = std::max(0.0, -depth_sum);
  const double B = dy;
  // r₁ = |w|; plain sqrt where A² + B² cannot over/underflow (hypot is ~5x slower).
  const double m = std::max(A, std::abs(B));
  const double rho = (m > 1e-150 && m < 1e150) ? std::sqrt(A * A + B * B) : std::hypot(A, B);

  if (t == 0.0) {
    // F(0) = 0, and at t = 0+ F_t = −2g ∫ e^{−kA} cos(kB) dk = −2g A/r₁² (§4.2), the impulsive
    // start that balances the Rankine part in G_tt + g G_z = 0. At w = 0 the value is
    // undefined (and the Rankine part is singular too); return 0.
    if (rho > 0.0) v.dF_dt = saturate(-2.0 * g_ * (A / rho) / rho);
    return v;
  }
  if (rho == 0.0) {
    // Waterline, both points at the same surface point: the Abel limit of (4.2), equal to the
    // limit along the vertical (B = 0, A → 0+) of the asymptotic series (4.10) (§4.3).
    const double inv_t = 1.0 / t;
    const double inv_t3 = inv_t * inv_t * inv_t;
    v.F = -4.0 * inv_t;
    v.dF_dt = 4.0 * inv_t * inv_t;
    v.d2F_dt2 = -8.0 * inv_t3;
    v.dF_dz = 8.0 * inv_t3 / g_;
    v.dF_dy = 0.0;
    return saturate(v);
  }

  // |ζ| = β/2 with β = t √(g/r₁); computed without forming g/r₁ (overflow for tiny r₁).
  const double zeta_mod = 0.5 * t * sqrt_g_ / std::sqrt(rho);
  if (zeta_mod < kAsymptoticSwitch) return saturate(evaluateDawson(A, B, rho, t));
  return saturate(evaluateAsymptotic(A, B, rho, t));
}

// Dawson regime (§5.2). Everything is scaled by r₁ so that ŵ = w/r₁ and s = √ŵ have unit
// modulus: F = −4 c Re[D(ζ) s̄], ζ = β s̄/2, c = √(g/r₁), and the derivatives (4.5)–(4.8).
TransientGreenValue TransientGreenFunction::evaluateDawson(double A, double B, double rho,
                                                           double t) const noexcept {
  const Complex w_hat(A / rho, -B / rho);
  const Complex s = std::sqrt(w_hat);  // principal root, |arg s| ≤ π/4 since Re ŵ ≥ 0
  const Complex s_bar = std::conj(s);  // = 1/s
  const double c = sqrt_g_ / std::sqrt(rho);
  const double beta = t * c;
  const Complex zeta = 0.5 * beta * s_bar;

  const Complex D = dawson(zeta);
  const Complex zeta2 = zeta * zeta;
  const Complex D1 = 1.0 - 2.0 * zeta * D;                   // D′ (4.4)
  const Complex X = zeta + D * (1.0 - 2.0 * zeta2);          // ζD′ + D, from ∂_w (4.5)
  const Complex D2 = -2.0 * zeta + (4.0 * zeta2 - 2.0) * D;  // D″ = −2D − 2ζD′
  const Complex s_bar3 = std::conj(w_hat * s);               // r₁^{3/2} w^{−3/2}

  // The prefactors c, c², c³/g are applied one factor of c at a time: for r₁ and t both below
  // ~1e-100 (SI) c³ alone overflows while the product is representable, and inf·0 would be NaN.
  TransientGreenValue v;
  v.F = -4.0 * c * (D * s_bar).real();                        // (4.3)
  v.dF_dt = -2.0 * c * (c * (D1 * std::conj(w_hat)).real());  // (4.6)
  const Complex s3X = s_bar3 * X;
  v.dF_dz = -2.0 * c * (c * (c * s3X.real() / g_));   // (4.5), ∂w/∂z = −1
  v.dF_dy = 2.0 * c * (c * (c * s3X.imag() / g_));    // (4.5), ∂w/∂y = −i
  v.d2F_dt2 = -c * (c * (c * (s_bar3 * D2).real()));  // (4.7)
  // F is even in B, so F_y(B = 0) = 0 exactly; set it so that roundoff cannot make it −0·∞.
  if (B == 0.0) v.dF_dy = 0.0;
  return v;
}

// Asymptotic regime (§5.3): D(ζ) = Σ c_n ζ^{−2n−1} + i σ (√π/2) e^{−ζ²}, σ = sgn(Im ζ) =
// sgn(B), c_0 = 1/2, c_{n+1} = c_n (2n+1)/2. The smooth part is written in ε = 1/ζ² =
// 4w/(g t²), which never divides by r₁ (4.10)–(4.12); the Stokes part is evaluated through
// exp(−ζ² − (k/2) Log w) so that huge and tiny factors never meet as inf·0 (4.13).
TransientGreenValue TransientGreenFunction::evaluateAsymptotic(double A, double B, double rho,
                                                               double t) const noexcept {
  const Complex w(A, -B);
  const double inv_t = 1.0 / t;
  const Complex eps = w * (4.0 * inv_t * inv_t / g_);
  const double eps_mod = rho * (4.0 * inv_t * inv_t / g_);

  // S1 = Σ_{n≥1} c_n ε^{n−1}, S2 = Σ_{n≥1} n c_n ε^{n−1}; S0 = c_0 + ε S1.
  Complex p(0.25, 0.0);  // c_1 ε^0
  Complex S1(0.0, 0.0);
  Complex S2(0.0, 0.0);
  for (int n = 1; n <= kMaxAsymptoticTerms; ++n) {
    S1 += p;
    S2 += static_cast<double>(n) * p;
    const double ratio = 0.5 * (2.0 * n + 1.0) * eps_mod;  // |p_{n+1}/p_n|
    // Stop at convergence, or before the asymptotic series starts to diverge.
    if (ratio >= 1.0 || n * n * std::norm(p) <= 1e-34 * std::norm(S2)) break;
    p *= eps * (0.5 * (2.0 * n + 1.0));
  }
  const Complex S0 = 0.5 + eps * S1;

  const double inv_t3 = inv_t * inv_t * inv_t;
  TransientGreenValue v;
  v.F = -8.0 * inv_t * S0.real();              // (4.10)
  v.dF_dt = 16.0 * inv_t * inv_t * S1.real();  // (4.11)
  v.d2F_dt2 = -32.0 * inv_t3 * S2.real();      // (4.12)
  v.dF_dz = 32.0 * inv_t3 / g_ * S2.real();    // (4.12), = −F_tt/g
  v.dF_dy = -32.0 * inv_t3 / g_ * S2.imag();   // (4.12)

  if (B == 0.0) return v;  // on the Stokes line the exponential term is absent (§5.3)
  const double sigma = B > 0.0 ? 1.0 : -1.0;
  // ζ² = g t²/(4w); |ζ²| = g t²/(4r₁) = β²/4.
  const double q = 0.25 * g_ * t * t;
  const Complex zeta2 = rho > 1e-150 ? q * std::conj(w) / (rho * rho) : q / w;
  const double zeta2_mod = q / rho;
  // Beyond t ~ 1e150 s the phase Im ζ² is not representable; the term is dropped there.
  if (!(std::isfinite(zeta2.real()) && std::isfinite(zeta2.imag()))) return v;
  // Relative to the natural scales of the smooth part (4/t, 4/t², 8/t³, 8/(g t³)) the Stokes
  // contributions are at most ~β⁵ e^{−Re ζ²} (§5.3), β² = 4|ζ²|: skip them below 1e-18.
  if (zeta2.real() > 41.5 + 2.5 * std::log(4.0 * zeta2_mod)) return v;
  Complex e1;   // e^{−ζ²} w^{−1/2}
  Complex e3;   // e^{−ζ²} w^{−3/2}
  Complex e3p;  // (1 − 2ζ²) e^{−ζ²} w^{−3/2}
  if (zeta2.real() <= 700.0 && rho > 1e-100 && zeta2_mod < 1e100) {
    // Usual case: |e^{−ζ²}| ∈ [1e-304, 1], and the w and ζ² factors stay below 1e250.
    const Complex inv_w = std::conj(w) / (rho * rho);
    e1 = std::exp(-zeta2) * std::sqrt(inv_w);  // √(1/w) = 1/√w off the branch cut Re w < 0
    e3 = e1 * inv_w;
    e3p = (1.0 - 2.0 * zeta2) * e3;
  } else {
    // Extreme scales: combine the factors as logarithms so that a huge and a tiny factor
    // never meet as inf·0, and saturate what truly exceeds the double range.
    const Complex log_w = std::log(w);
    const Complex L1 = -zeta2 - 0.5 * log_w;
    const Complex L3 = -zeta2 - 1.5 * log_w;
    const Complex L3p = L3 + std::log(1.0 - 2.0 * zeta2);
    if (L1.real() < kLogMin && L3p.real() < kLogMin && L3.real() + std::log(t) < kLogMin) {
      return v;  // Stokes term below the smallest double: nothing to add
    }
    e1 = expSaturated(L1);
    e3 = expSaturated(L3);
    e3p = expSaturated(L3p);
  }
  const Complex i_sigma(0.0, sigma);
  const double sqrt_pi_g = kSqrtPi * sqrt_g_;
  const double re_e1 = (i_sigma * e1).real();
  const double re_e3p = (i_sigma * e3p).real();
  v.F += -2.0 * sqrt_pi_g * re_e1;                        // (4.13)
  v.dF_dt += g_ * sqrt_pi_g * t * (i_sigma * e3).real();  // (4.13)
  v.dF_dz += -sqrt_pi_g * re_e3p;                         // (4.13)
  v.dF_dy += sqrt_pi_g * sigma * e3p.real();              // (4.13)
  v.d2F_dt2 += g_ * sqrt_pi_g * re_e3p;                   // (4.13)
  return v;
}

double TransientGreenFunction::envelope(double r1, double mu, double t) const noexcept {
  if (!(t > 0.0)) return 0.0;
  if (!(r1 > 0.0)) return saturate(4.0 / t);
  mu = std::clamp(mu, 0.0, 1.0);
  const double c = sqrt_g_ / std::sqrt(r1);
  const double beta = t * c;
  // Large-β: |−4/t − ...| from the first three series terms with |ε| = 4/β², plus the Stokes
  // amplitude 2√π e^{−Re ζ²}, Re ζ² = β²μ/4 (4.14).
  const double b2 = beta * beta;
  // The series terms are 8 c_n 4^n / β^{2n+1}; four are kept, with a 1 % margin for the rest
  // (the series is all-positive at μ = 1, where |F| sits on this curve).
  const double series =
      4.0 / beta + 8.0 / (b2 * beta) + 48.0 / (b2 * b2 * beta) + 480.0 / (b2 * b2 * b2 * beta);
  const double large = 1.01 * series + 2.0 * kSqrtPi * std::exp(-0.25 * b2 * mu);
  double bound = large;
  if (beta < 6.0) {
    // Small-β: |F|/c ≤ 4 Σ 2^n (β/2)^{2n+1}/(2n+1)!! = 2√π e^{β²/4} erf(β/2) (4.9).
    bound = std::min(bound, 2.0 * kSqrtPi * std::exp(0.25 * b2) * std::erf(0.5 * beta));
  }
  return saturate(c * bound);
}

}  // namespace svs
