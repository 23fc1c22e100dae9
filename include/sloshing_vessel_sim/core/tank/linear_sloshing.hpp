// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Analytic / classical reference solutions for 2-D sloshing in a rectangular tank: the
/// references the fully nonlinear BEM tank solver is checked against (docs/method.md §8). Nothing
/// here uses the BEM code. Derivations and conventions: docs/linear_sloshing.md.
///
/// Conventions (docs/linear_sloshing.md §1):
///  - tank frame T: origin at the tank BOTTOM centre, y across the tank in [−l/2, l/2], z up,
///    calm liquid depth h (calm free surface z = h); x := y + l/2 ∈ [0, l] is the distance from
///    the −y wall;
///  - the tank bottom centre sits at r_c = (y_c, z_c) in the body frame B; the body moves in
///    sway y_o(t) and roll α(t) (positive turning +y towards +z) about the body origin o;
///  - modes: ζ_n(y) = cos(k_n x) (walls are antinodes), k_n = nπ/l; sway and roll excite only
///    the odd modes n = 1, 3, 5, ...; the relative free-surface elevation (in T) is
///    ζ(y, t) = Σ β_n(t) cos(k_n x) and the relative potential is
///    φ = Σ β̇_n cosh(k_n z) / (k_n sinh(k_n h)) cos(k_n x);
///  - modal equations:  β̈_n + 2 ξ_n ω_n β̇_n + ω_n² β_n = P_n [ÿ_o + g α + L_n α̈],
///    P_n = 4 tanh(k_n h)/(k_n l) [1/m] (odd n), L_n = −(z_c + h) + (2/k_n) tanh(k_n h/2) [m].
///  - SI units, per unit length of the section.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <functional>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {

/// Standard gravity [m/s²] (the project's default g).
constexpr double kLinearSloshingGravity = kStandardGravity;

// ---------------------------------------------------------------------------------------------
// 1. Natural frequencies
// ---------------------------------------------------------------------------------------------

/// Wavenumber of sloshing mode n in a tank of breadth l: k_n = nπ/l [rad/m]. n >= 1.
/// @throws std::invalid_argument if n < 1 or l <= 0.
double sloshingWavenumber(int n, double breadth_m);

/// Linear natural frequency of mode n: ω_n = sqrt(g k_n tanh(k_n h)) [rad/s].
/// @throws std::invalid_argument if n < 1 or l, h, g <= 0.
double naturalFrequency(int n, double breadth_m, double depth_m,
                        double gravity_m_s2 = kLinearSloshingGravity);

// ---------------------------------------------------------------------------------------------
// 4. Tadjbakhsh–Keller third-order standing wave
// ---------------------------------------------------------------------------------------------

/// The Tadjbakhsh–Keller (1960) coefficient c(kh) = (9T⁻⁴ − 12T⁻² − 3 − 2T²)/64, T = tanh(kh)
/// [-], so that ω/ω₀ = 1 + c (k a)² + O((ka)⁴). c → −1/8 in deep water; c = 0 at kh ≈ 1.0581
/// (softening for deeper, hardening for shallower liquid). @throws std::invalid_argument if
/// kh <= 0.
double tadjbakhshKellerCoefficient(double kh);

/// ω/ω₀ = 1 + (k a)² c(kh) [-] for the standing wave whose FIRST-ORDER surface is
/// η = a cos(k x) cos(ω t) (x measured from a wall, walls are antinodes; in a tank of breadth
/// l the first mode has k = π/l), a [m] the amplitude of that first harmonic, h the depth.
double tadjbakhshKellerFrequencyRatio(double k_rad_m, double amplitude_m, double depth_m);

/// The depth ratio h/l at which the third-order correction of the FIRST mode (k = π/l)
/// vanishes (≈ 0.3368), found by Newton iteration on 2u³ + 3u² + 12u − 9 = 0, u = T² [-].
double tadjbakhshKellerCriticalDepthRatio();

// ---------------------------------------------------------------------------------------------
// 5. Porous-wall dissipation (docs/method.md §5)
// ---------------------------------------------------------------------------------------------

/// How the wall average p̄_d in ∂Φ/∂n = V_e·n + (μ/ρ_l)(p_d − p̄_d) is taken.
enum class PorousMeanSubtraction {
  kWholeBoundary,  ///< one average over both side walls and the bottom (docs/method.md §5 reading)
  kPerWall,        ///< a separate average over each of the three wall segments
  kNone,           ///< no subtraction (does NOT conserve volume for even modes)
};

/// Linear damping ratio ξ_n [-] of mode n (n >= 1, odd or even) for the porous condition on
/// both side walls and the bottom, first order in μ (valid for ξ_n ≪ 1):
///   ξ_n = g μ B_n / (ω_n l cosh²(k_n h)),
///   B_n = h + sinh(2 k_n h)/(2 k_n) + l/2 − S_n,
/// with the mean-subtraction term S_n = 0 for odd n (kWholeBoundary),
/// S_n = 4 sinh²(k_n h) / (k_n² (2h + l)) for even n (kWholeBoundary),
/// S_n = 2 sinh²(k_n h) / (k_n² h) for all n (kPerWall), S_n = 0 (kNone).
/// μ [s/m] >= 0. @throws std::invalid_argument on bad input.
double porousWallDampingRatio(int n, double breadth_m, double depth_m, double mu_s_m,
                              double gravity_m_s2 = kLinearSloshingGravity,
                              PorousMeanSubtraction mean = PorousMeanSubtraction::kWholeBoundary);

/// Inverse of porousWallDampingRatio for mode n (default the first): the porous coefficient μ
/// [s/m] that gives damping ratio ξ_n = damping_ratio [-] (linear in μ).
double porousWallCoefficientForDampingRatio(
    double damping_ratio, double breadth_m, double depth_m,
    double gravity_m_s2 = kLinearSloshingGravity, int n = 1,
    PorousMeanSubtraction mean = PorousMeanSubtraction::kWholeBoundary);

/// Energy [J/m] of a linear standing wave ζ = a cos(k_n x) cos(ω_n t), n >= 1, per unit length:
/// E = ρ_l g a² l / 4 (kinetic + potential, constant in time).
double standingWaveEnergy(double amplitude_m, double breadth_m, double density_kg_m3,
                          double gravity_m_s2 = kLinearSloshingGravity);

// ---------------------------------------------------------------------------------------------
// Tank description, quasi-static roll (3)
// ---------------------------------------------------------------------------------------------

/// A rectangular tank, its liquid, and where it sits in the body frame.
struct RectangularTank {
  double breadth_m = 1.0;                        ///< l, wall to wall [m]
  double depth_m = 0.5;                          ///< h, calm liquid depth [m]
  double bottom_y_B_m = 0.0;                     ///< y_c, bottom centre in B [m]
  double bottom_z_B_m = 0.0;                     ///< z_c, bottom centre in B [m]
  double density_kg_m3 = 1000.0;                 ///< ρ_l [kg/m³]
  double gravity_m_s2 = kLinearSloshingGravity;  ///< g [m/s²]
  /// Liquid mass per unit length m_l = ρ_l l h [kg/m].
  double liquidMass() const { return density_kg_m3 * breadth_m * depth_m; }
};

/// Linear coefficient K [N·m/m per rad] of the moment, about the body origin o, of the weight of
/// the liquid whose free surface stays horizontal in the earth frame, for a static heel α:
///   M(α) = −ρ_l g l h y_c + K α + O(α²),   K = ρ_l g [ l³/12 + l h (z_c + h/2) ].
/// M is positive in the +α sense, so K > 0 is HEELING (it adds to an imposed heel); the
/// free-surface part ρ_l g l³/12 is always heeling and equals ρ g ∇ ΔGM with
/// ΔGM = ρ_l l³ / (12 ρ ∇).
double quasiStaticRollMomentCoefficient(const RectangularTank& tank);

/// Exact (finite-α) moment [N·m/m] about o of the weight of the liquid, free surface horizontal
/// in E, valid while the free surface cuts both side walls (|tan α| l/2 <= h, no roof contact):
///   M = −ρ_l g l h [ y_c cos α − (z_c + h/2) sin α − (l²/(12h)) sin α (1 + tan²α/2) ].
/// @throws std::invalid_argument if the free surface would reach the bottom.
double quasiStaticRollMoment(const RectangularTank& tank, double heel_rad);

/// Free-surface reduction of the metacentric height by one tank [m]:
/// ΔGM = ρ_l l³ / (12 ρ ∇), ∇ the displaced volume per unit length [m²] and ρ the sea water
/// density [kg/m³].
double freeSurfaceGMReduction(const RectangularTank& tank, double sea_density_kg_m3,
                              double displaced_area_m2);

// ---------------------------------------------------------------------------------------------
// Modal model (2, 3, 6)
// ---------------------------------------------------------------------------------------------

/// Modal amplitudes of the odd modes, entry i for mode n = 2i + 1.
struct ModalAmplitudes {
  Eigen::VectorXd beta;       ///< β_n [m]
  Eigen::VectorXd beta_dot;   ///< β̇_n [m/s]
  Eigen::VectorXd beta_ddot;  ///< β̈_n [m/s²] (from the modal equation)
};

/// The odd (antisymmetric) linear modes of a rectangular tank, n = 1, 3, ..., 2N − 1.
class LinearTankModes {
 public:
  /// @param odd_modes N, number of odd modes kept (default 50, i.e. up to n = 99).
  /// @throws std::invalid_argument on non-positive dimensions or N < 1.
  explicit LinearTankModes(const RectangularTank& tank, int odd_modes = 50);

  const RectangularTank& tank() const { return tank_; }
  int size() const { return static_cast<int>(k_.size()); }
  /// Mode number n = 2i + 1 of entry i.
  int modeNumber(int i) const { return 2 * i + 1; }
  double wavenumber(int i) const { return k_(i); }     ///< k_n [rad/m]
  double frequency(int i) const { return omega_(i); }  ///< ω_n [rad/s]
  double dampingRatio(int i) const { return xi_(i); }  ///< ξ_n [-]
  /// P_n = 4 tanh(k_n h)/(k_n l) [1/m]: modal response per unit tank acceleration.
  double swayExcitation(int i) const { return p_(i); }
  /// L_n = −(z_c + h) + (2/k_n) tanh(k_n h/2) [m]: lever of α̈ in the modal forcing.
  double rollLever(int i) const;
  /// Modal forcing P_n [a_y + g α + L_n α̈] [m/s²] for body sway acceleration a_y = ÿ_o
  /// [m/s²], roll α [rad] and roll acceleration α̈ [rad/s²].
  double modalForcing(int i, double sway_acc_m_s2, double roll_rad, double roll_acc_rad_s2) const;

  /// Same linear modal damping ratio ξ [-] (0 <= ξ < 1) for every mode.
  void setUniformDampingRatio(double xi);
  /// Per-mode damping ratios, size() entries, each in [0, 1).
  void setDampingRatios(const Eigen::VectorXd& xi);

  /// Relative free-surface elevation ζ(y) = Σ β_n cos(k_n (y + l/2)) [m] at tank y [m].
  double elevation(const Eigen::VectorXd& beta, double y_T_m) const;
  /// Relative elevation rate ζ_t(y) [m/s] (= Σ β̇_n cos(k_n x)).
  double elevationRate(const Eigen::VectorXd& beta_dot, double y_T_m) const;
  /// Relative (sloshing) potential φ(y, z) = Σ β̇_n cosh(k_n z)/(k_n sinh(k_n h)) cos(k_n x)
  /// [m²/s]. For pure sway the absolute potential is Φ = ẏ_T y + φ.
  double relativePotential(const Eigen::VectorXd& beta_dot, double y_T_m, double z_T_m) const;
  /// ∂φ/∂t [m²/s²] (same series with β̈_n).
  double relativePotentialRate(const Eigen::VectorXd& beta_ddot, double y_T_m, double z_T_m) const;

  /// Horizontal (earth-frame y) force of the liquid on the tank [N/m], linear:
  ///   F_y = −m_l ÿ_o + m_l (z_c + h/2) α̈ + 2 ρ_l Σ β̈_n / k_n²
  /// (momentum theorem for the liquid; −m_l ÿ_o is the rigid-liquid part).
  double horizontalForce(const ModalAmplitudes& a, double sway_acc_m_s2,
                         double roll_acc_rad_s2 = 0.0) const;
  /// Complex effective sway mass M(ω) [kg/m] of the steady state, F_y = −M(ω) ÿ_T:
  ///   M(ω) = m_l + 2 ρ_l Σ P_n ω² / (k_n² (ω_n² − ω² + 2iξ_n ω_n ω)).
  /// M(0) = m_l; M(∞) = highFrequencySwayMass().
  std::complex<double> swayEffectiveMass(double omega_rad_s) const;
  /// M(∞) = m_l − (8 ρ_l / l) Σ tanh(k_n h)/k_n³ [kg/m] (free surface acts as φ = 0).
  double highFrequencySwayMass() const;
  /// Energy of the relative (sloshing) motion [J/m]:
  ///   E = (ρ_l g l/4) Σ (β_n² + β̇_n²/ω_n²)  (potential + kinetic).
  double sloshingEnergy(const ModalAmplitudes& a) const;

 private:
  RectangularTank tank_;
  Eigen::VectorXd k_, omega_, p_, xi_;
};

/// State of one modal oscillator.
struct ModalState {
  double beta = 0.0;      ///< displacement
  double beta_dot = 0.0;  ///< velocity
};

/// Closed-form solution of β̈ + 2ξω_n β̇ + ω_n² β = F0 + Fc cos ωt + Fs sin ωt for t >= 0,
/// β(0) = beta0, β̇(0) = v0; 0 <= ξ < 1. Uniformly valid through resonance (ω = ω_n, ξ = 0
/// gives the secular t sin ωt growth) by the complex Duhamel form with (e^z − 1)/z evaluated
/// stably. ω >= 0.
ModalState oscillatorResponse(double omega_n, double xi, double f0, double fc, double fs,
                              double omega, double beta0, double v0, double t);

/// How the prescribed sway starts.
enum class SwayStart {
  kOneMinusCos,  ///< y_o = A (1 − cos ωt): position AND velocity zero at t = 0, ÿ_o(0+) = Aω²
  kSine,         ///< y_o = A sin ωt: velocity jumps 0 → Aω at t = 0 (impulsive start)
};

/// Harmonic body motion from rest, liquid at rest with a flat surface at t = 0 (t < 0: y_o = 0,
/// α = 0). Sway per `sway_start`; roll α = α₀ (1 − cos ωt) (α, α̇ zero at t = 0).
struct HarmonicTankMotion {
  double omega_rad_s = 1.0;         ///< ω [rad/s]
  double sway_amplitude_m = 0.0;    ///< A [m]
  double roll_amplitude_rad = 0.0;  ///< α₀ [rad]
  SwayStart sway_start = SwayStart::kOneMinusCos;

  double sway(double t) const;              ///< y_o [m]
  double swayVelocity(double t) const;      ///< ẏ_o [m/s] (t > 0)
  double swayAcceleration(double t) const;  ///< ÿ_o [m/s²] (t > 0, regular part)
  double roll(double t) const;              ///< α [rad]
  double rollRate(double t) const;          ///< α̇ [rad/s]
  double rollAcceleration(double t) const;  ///< α̈ [rad/s²]
};

/// Closed-form modal response at time t >= 0 to a HarmonicTankMotion from rest (the kSine start
/// gives β̇_n(0+) = P_n A ω from the impulsive start). Uses the modes' damping ratios.
ModalAmplitudes harmonicResponse(const LinearTankModes& modes, const HarmonicTankMotion& motion,
                                 double t);

/// General prescribed motion for the Duhamel integral (t >= 0; liquid at rest at t = 0).
struct TankMotion {
  std::function<double(double)> sway_acceleration;  ///< ÿ_o(t) [m/s²] (regular part), or empty
  std::function<double(double)> roll;               ///< α(t) [rad], or empty
  std::function<double(double)> roll_acceleration;  ///< α̈(t) [rad/s²] (regular part), or empty
  double initial_sway_velocity = 0.0;  ///< jump of ẏ_o at t = 0 [m/s] (impulsive start)
  double initial_roll_rate = 0.0;      ///< jump of α̇ at t = 0 [rad/s]
};

/// Modal response by the Duhamel integral β_n(t) = ∫₀ᵗ h_n(t − τ) F_n(τ) dτ + (impulse part),
/// h_n(s) = e^{−ξω_n s} sin(ω_d s)/ω_d, by composite 8-point Gauss–Legendre quadrature with
/// `panels_per_period` panels per period of the faster of the mode and `forcing_omega_rad_s`
/// (pass the highest frequency present in the forcing). The forcing must be smooth on (0, t].
ModalAmplitudes duhamelResponse(const LinearTankModes& modes, const TankMotion& motion, double t,
                                double forcing_omega_rad_s = 0.0, int panels_per_period = 16);

}  // namespace svs
