// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The 2-D deep-water transient (impulsive-source) free-surface Green function, docs/method.md §4.
///
/// For an impulsive source at Q = (ξ, η), η ≤ 0, fired at time τ, and a field point
/// P = (y, z), z ≤ 0 (z up, still water level z = 0):
///
///   G(P, Q, t−τ) = δ(t−τ) [ln r − ln r₁] + H(t−τ) F(P, Q, t−τ),                       (4.1)
///   F = −2 ∫₀^∞ √(g/k) sin(√(gk) t) e^{k(z+η)} cos(k(y−ξ)) dk                         (4.2)
///     = −4 √g Re[ D(√g t / (2√w)) / √w ],   w = −(z+η) − i(y−ξ),  Re w ≥ 0,            (4.3)
///
/// D the complex Dawson function. This class evaluates the memory part F only; the impulsive
/// Rankine part ln r − ln r₁ belongs to the Rankine kernels. With that sign convention G
/// satisfies G_tt + g G_z = 0 on z = 0 including the impulse at t = τ; the check and the
/// derivation are in docs/transient_green_function.md.
///
/// F depends on P and Q only through (y−ξ) and (z+η), so source-point derivatives follow from
/// the field-point ones: ∂F/∂ξ = −∂F/∂y, ∂F/∂η = +∂F/∂z (see TransientGreenValue).
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {

/// F and its derivatives at one (P, Q, t); SI units, g the gravity of the evaluator.
struct TransientGreenValue {
  double F = 0.0;      ///< F [1/s] (G·δ has units [1], so F has units of 1/t)
  double dF_dy = 0.0;  ///< ∂F/∂y at the field point [1/(m s)]
  double dF_dz = 0.0;  ///< ∂F/∂z at the field point [1/(m s)]
  double dF_dt = 0.0;  ///< ∂F/∂t [1/s^2]
  double d2F_dt2 = 0.0;  ///< ∂²F/∂t² [1/s^3]; equals −g ∂F/∂z identically (each mode does)

  /// ∂F/∂ξ at the source point: F depends on y−ξ only.
  double dF_dxi() const noexcept { return -dF_dy; }
  /// ∂F/∂η at the source point: F depends on z+η only.
  double dF_deta() const noexcept { return dF_dz; }
};

/// Evaluator of the memory part F of the 2-D transient Green function (4.1)–(4.3).
///
/// Evaluation regimes (docs/transient_green_function.md §5), with r₁ = |w|, β = t√(g/r₁) and
/// the Dawson argument ζ = √g t/(2√w), |ζ| = β/2:
///  - |ζ| < kAsymptoticSwitch: libcerf cdawson and the exact derivative identities from
///    D′ = 1 − 2ζD;
///  - |ζ| ≥ kAsymptoticSwitch: the large-β asymptotic series of D written in powers of
///    ε = 4w/(g t²) (no division by r₁, so it stays finite at the waterline) plus the exact
///    Stokes term i·sgn(y−ξ)·(√π/2)e^{−ζ²}, the non-decaying Cauchy–Poisson wave at μ = 0.
///
/// Conditions at the edges (all documented in the .md):
///  - t < 0: all zero (causal, H(t−τ));  t = 0: F = F_y = F_z = F_tt = 0 and
///    F_t = 2g(z+η)/r₁² (the impulsive start); at t = 0 and w = 0 everything is returned as 0.
///  - w = 0 exactly (both points at the same waterline point), t > 0: the limit along the
///    vertical, F = −4/t, F_t = 4/t², F_tt = −8/t³, F_z = 8/(g t³), F_y = 0. Along the free
///    surface itself F has no limit (it grows like |y−ξ|^{−1/2} with ever faster oscillation).
///  - z+η > 0 (a point above the still-water level, outside the domain) is clamped to 0.
///  - Finite inputs never give NaN or Inf: results whose true magnitude exceeds DBL_MAX (only
///    for |w| or t below ~1e-100 in SI) are saturated to ±DBL_MAX. Non-finite inputs give NaN.
///
/// The object is immutable and holds no scratch, so one instance can be shared by threads.
class TransientGreenFunction {
 public:
  /// Standard gravity [m/s^2].
  static constexpr double kStandardGravity = svs::kStandardGravity;
  /// |ζ| = β/2 at and above which the asymptotic series + Stokes term is used (β ≥ 12). There
  /// the optimally truncated series is accurate to ~3e-16 relative (docs §5.3).
  static constexpr double kAsymptoticSwitch = 6.0;

  /// @param gravity_m_s2 gravitational acceleration g [m/s^2]
  /// @throws std::invalid_argument if g is not finite and > 0
  explicit TransientGreenFunction(double gravity_m_s2 = kStandardGravity);

  /// Gravity g [m/s^2].
  double gravity() const noexcept { return g_; }

  /// F and derivatives for field point p = (y, z), source point q = (ξ, η) [m], elapsed time
  /// t = t_now − τ [s]. Preconditions (not checked beyond clamping): z ≤ 0, η ≤ 0.
  TransientGreenValue evaluate(const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                               double t) const noexcept;

  /// Same as evaluate(), in the variables F actually depends on.
  /// @param dy       y − ξ [m]
  /// @param depth_sum z + η [m], ≤ 0 (clamped to 0 if positive)
  /// @param t        elapsed time since the impulse [s]
  TransientGreenValue evaluateSeparation(double dy, double depth_sum, double t) const noexcept;

  /// Batch form over n pairs at one elapsed time (the shape of a memory-matrix row): writes
  /// out[i] = evaluateSeparation(dy[i], depth_sum[i], t). No allocation; arrays must not alias.
  void evaluateBatch(const double* dy, const double* depth_sum, double t, std::size_t n,
                     TransientGreenValue* out) const noexcept;

  /// Estimated envelope of |F| versus t for memory truncation (docs §6):
  ///   E = √(g/r₁) · min( 2√π e^{β²/4} erf(β/2),
  ///                      1.01 (4/β + 8/β³ + 48/β⁵ + 480/β⁷) + 2√π e^{−β²μ/4} ),
  /// the first a rigorous bound from the power series, the second the large-β asymptotics
  /// (leading −4/t, spatially uniform, plus the Stokes / Cauchy–Poisson wave). Not a rigorous
  /// bound in the seam β ≈ 2; checked against |F| on a grid in the tests.
  /// @param r1 |P − Q̄| [m] (> 0; r1 ≤ 0 returns the w = 0 value 4/t)
  /// @param mu −(z+η)/r₁ ∈ [0, 1]
  /// @param t  elapsed time [s]; t ≤ 0 returns 0
  double envelope(double r1, double mu, double t) const noexcept;

 private:
  TransientGreenValue evaluateDawson(double A, double B, double rho, double t) const noexcept;
  TransientGreenValue evaluateAsymptotic(double A, double B, double rho, double t) const noexcept;

  double g_;
  double sqrt_g_;
};

}  // namespace svs
