// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The slowly varying horizontal position ξ(t) about which the `mean_position` outer flow is
/// linearised (docs/outer_flow.md §11): the mean wetted contour S_0, its memory and the
/// diffraction data sit at y = ξ(t) instead of the start position, so a vessel that drifts, is
/// kept on station by a controller or swings on a slack mooring keeps the right phase of the
/// incident wave along its hull. The Green function depends on y − y′ only, so the memory of S_0
/// is unchanged by the shift; what moves is where the incident wave is sampled.
///
/// ξ is the sway y passed through a second-order tracking filter,
///
///   ξ̈ + 2ζω_c ξ̇ + ω_c² ξ = 2ζω_c ẏ + ω_c² y,   ζ = 1/√2,  ω_c = 2π / T_c,
///
/// whose error ξ − y vanishes in steady state for a constant drift velocity (a type-2 loop: no
/// lag that would become a phase error k·lag), while wave-frequency sway (ω ≫ ω_c) leaks into ξ
/// only with |H| ≈ 2ζω_c/ω. It is integrated by the trapezoidal rule (A-stable, second order) once
/// per completed step; within a step ξ is extrapolated from the step's start with its rate.
#pragma once

namespace svs {

class SlowPosition {
 public:
  /// T_c > 0 [s]; T_c = 0 keeps ξ at the start position (ξ ≡ y(start)).
  explicit SlowPosition(double period_s = 0.0);

  double period() const { return period_s_; }
  bool started() const { return started_; }
  /// Starts at time t [s] with ξ = y [m], ξ̇ = 0 (a body's slow drift starts from rest), the
  /// filter input (y, ẏ = v).
  void start(double t_s, double y_m, double v_m_s);
  /// Back to not started (the next start() sets it).
  void clear() { started_ = false; }
  /// ξ at t within the current step: ξ(t0) + ξ̇(t0) (t − t0).
  double at(double t_s) const;
  /// Advances to t1 [s] with the filter input (y1, v1) there (the one at the previous time was
  /// kept by start() or the last advance()).
  void advance(double t1_s, double y1_m, double v1_m_s);

  double position() const { return xi_; }
  double velocity() const { return xi_dot_; }

 private:
  double period_s_;
  bool started_ = false;
  double t_ = 0.0, xi_ = 0.0, xi_dot_ = 0.0;
  double y_ = 0.0, v_ = 0.0;  // the input at t_
};

}  // namespace svs
