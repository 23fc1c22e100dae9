// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The reduced model a tank continues on when its fully nonlinear BEM cannot ("no
/// dead ends"; docs/tank_flow.md §Reduced model): linear modal sloshing of the same liquid in
/// its equivalent rectangle, written as the equivalent mechanical model (Graham & Rodriguez
/// 1952; Abramson 1966; Ibrahim 2005 §5): the liquid's frozen-surface inertia moves with the
/// tank, and one mass m_n per odd mode n = 1, 3, …, 2N−1 slides along the tank's y axis at the
/// height z_n on a spring of frequency ω_n with the tank's damping ratio ζ_n.
///
/// For the equivalent rectangle (breadth l, depth h_e = liquid area / l), k_n = nπ/l:
///   ω_n² = g k_n tanh(k_n h_e),  m_n = 8 ρ tanh(k_n h_e) / (l k_n³),
///   z_n = h_e − (2/k_n) tanh(k_n h_e / 2)          (tank frame),
/// and the mode's tank-y displacement ξ_n is the modal elevation β_n = −P_n ξ_n,
/// P_n = 4 tanh(k_n h_e)/(k_n l) (docs/linear_sloshing.md): η(y) = Σ β_n cos(k_n (y + l/2)).
///
/// Mode equation (e_T the tank's y axis in the earth frame, P the tank point (0, z_n)):
///   ξ̈_n + 2ζ_n ω_n ξ̇_n + ω_n² ξ_n = −e_T · (a_P − g),
/// Load of the liquid on the tank (earth axes, moment about the body origin o), affine in the
/// body acceleration a = (ÿ_o, z̈_o, α̈):
///   f = D(α) a + weight of the whole liquid at its centroid (shifted by Σ m_n ξ_n / m_l along
///       e_T) + Σ_n S_n e_T at the mass (S_n = m_n (ω_n² ξ_n + 2ζ_n ω_n ξ̇_n + g sin α), the
///       spring, damper and rail-gravity force) + the centripetal force of the liquid,
/// with D(α) the frozen-surface inertia (the BEM's df/da of the calm equivalent liquid at zero
/// pose, turned to the pose). In the linear limit this is linear potential-flow sloshing in
/// the rectangle exactly: the sway mass M(ω) and the quasi-static roll moment are those of
/// docs/linear_sloshing.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/body/planar_motion.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/tank/tank_config.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {

class ReducedTankModel {
 public:
  /// Odd modes kept (n = 1, 3, …, 2·kModes − 1).
  static constexpr int kModes = 8;

  /// Builds the model for `flow`'s tank holding liquid area `volume_m2` [m²] (its frozen-
  /// surface inertia from one BEM stage of the calm equivalent liquid at zero pose; the tank's
  /// damping from its porous-wall μ, mode by mode).
  ReducedTankModel(TankFlow* flow, double volume_m2);

  /// Level of the equivalent rectangle h_e [m]: the tank's calm free-surface height for the
  /// liquid (the lower chamfers' area added back to the liquid area before dividing by l).
  double depth() const { return h_; }
  double liquidMass() const { return m_l_; }   ///< ρ × liquid area [kg/m]
  /// First-mode period 2π/ω_1 [s].
  double firstPeriod() const { return 2.0 * kPi / omega_[0]; }
  double frequency(int i) const { return omega_[i]; }
  double modalMass(int i) const { return m_[i]; }
  double massHeight(int i) const { return z_[i]; }
  double dampingRatio(int i) const { return zeta_[i]; }
  /// D at zero pose (body axes): the frozen-surface inertia df/da [kg/m, kg, kg m²/m].
  const Eigen::Matrix3d& frozenInertia() const { return d_body_; }

  /// State x = (ξ_1 … ξ_N, ξ̇_1 … ξ̇_N) [m, m/s].
  using State = Eigen::Matrix<double, 2 * kModes, 1>;

  /// The state whose surface and relative potential are the projections of `s` (tank frame,
  /// at the body motion m: the tank's translation is taken out of Φ; the rotational part of
  /// the liquid motion is not carried).
  State project(const TankState& s, const PlanarMotion& m) const;
  /// The state whose surface is the projection of `now`, its rates the change of that
  /// projection since `before`, dt [s] earlier. Robust where Φ is not: the rate of a high mode
  /// from Φ is Φ's content times k_n² l/4, so a violent surface's noise in Φ becomes huge
  /// sloshing velocities, while a difference of elevations stays bounded by the tank.
  State project(const TankState& now, const TankState& before, double dt_s) const;
  /// The free surface of x as a TankState for the BEM's markers (evenly spaced, n markers):
  /// z = h_e + η(y), Φ = the tank's translation potential + the modal potential at the surface.
  TankState surface(const State& x, const PlanarMotion& m, int n) const;
  /// Elevation above the equivalent calm level at tank-frame y [m].
  double elevation(const State& x, double y_m) const;

  /// The load f(a) = f0 + df_da · a at pose/velocity m (m.a ignored).
  AffineLoad loads(const State& x, const PlanarMotion& m) const;
  /// dx/dt at the motion m (with its acceleration).
  State rate(const State& x, const PlanarMotion& m) const;
  /// Relative sloshing energy Σ ½ m_n ξ̇_n² + ½ m_n ω_n² ξ_n² [J/m].
  double energy(const State& x) const;
  /// Diagnostics of x for the driver's output: the volume is the model's (its error against
  /// `expected_volume_m2` is round-off), the kinetic energy the sloshing masses' Σ ½ m_n ξ̇_n²,
  /// the wall elevations and slope those of the modal surface.
  TankDiagnostics diagnostics(const State& x, double expected_volume_m2) const;

  /// Impact on the roof (or the bottom drying): if the wall elevation of x would pass the
  /// clearance c (90 % of the way to the side-wall top, or to the bottom), or its energy that
  /// of the standing wave reaching it, ρ g l c²/4 (no linear wave holds more without hitting
  /// the roof or drying), the modal amplitudes and rates are scaled down to it (an inelastic
  /// impact). Returns the energy removed [J/m] (0 if nothing was done).
  double limitAmplitude(State* x) const;
  /// Largest |η| at the walls of x over its clearance (< 0.5: the BEM may take over again).
  double wallRatio(const State& x) const;

 private:
  TankConfig cfg_;
  double g_ = kStandardGravity, rho_ = 1000, l_ = 1, h_ = 1, m_l_ = 0, zbar_ = 0.5;
  Eigen::Matrix<double, kModes, 1> k_, omega_, m_, z_, zeta_, p_;
  Eigen::Matrix3d d_body_ = Eigen::Matrix3d::Zero();
};

}  // namespace svs
