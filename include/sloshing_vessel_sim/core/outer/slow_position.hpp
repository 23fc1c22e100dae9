// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The slowly varying horizontal position ξ(t) about which the `mean_position` outer flow is
/// linearised (docs/outer_flow.md §11): the mean wetted contour S_0, its memory and the
/// diffraction data sit at y = ξ(t) instead of the start position, so a vessel that drifts, is
/// kept on station by a controller or swings on a slack mooring keeps the right phase of the
/// incident wave along its hull. The Green function depends on y − y′ only, so the memory of S_0
/// is unchanged by the shift; what moves is where the incident wave is sampled.
///
/// ξ is the sway y passed through a fourth-order low-pass filter with zero velocity lag,
///
///   ξ = (1 + 4τs) / (1 + τs)⁴ · y,   τ = T_c / 2π,
///
/// i.e. four cascaded first-order lags fed with u = y + 4τẏ. Its expansion 1 − 6τ²s² + … at
/// s = 0 has no s term, so ξ − y → 0 for a constant drift velocity (no lag that would become a
/// phase error k·lag; a constant drift acceleration ÿ leaves 6τ²ÿ), while wave-frequency sway
/// leaks into ξ only with |H| ≈ 4/(ωτ)³ (1.4 % at ωτ = 6.5). The wave-frequency part must stay
/// out of ξ: S_0 oscillating with ξ at the wave frequency would change the second-order (drift)
/// loads, which the moving-frame terms left out (docs/outer_flow.md §11) do not correct.
/// Each lag is integrated by the trapezoidal rule (A-stable, second order) once per completed
/// step; within a step ξ is extrapolated from the step's start with its rate.
#pragma once

namespace svs {

class SlowPosition {
 public:
  /// T_c > 0 [s]; T_c = 0 keeps ξ at the start position (ξ ≡ y(start)).
  explicit SlowPosition(double period_s = 0.0);

  double period() const { return period_s_; }
  bool started() const { return started_; }
  /// Starts at time t [s] with ξ = y [m], ξ̇ = 0 (a body's slow drift starts from rest: every
  /// lag at y), the filter input (y, ẏ = v).
  void start(double t_s, double y_m, double v_m_s);
  /// Back to not started (the next start() sets it).
  void clear() { started_ = false; }
  /// ξ at t within the current step: ξ(t0) + ξ̇(t0) (t − t0).
  double at(double t_s) const;
  /// Advances to t1 [s] with the filter input (y1, v1) there (the one at the previous time was
  /// kept by start() or the last advance()).
  void advance(double t1_s, double y1_m, double v1_m_s);

  double position() const { return z_[3]; }
  /// ξ̇ = (z₃ − z₄)/τ, the last lag's rate [m/s].
  double velocity() const { return tau_ > 0.0 ? (z_[2] - z_[3]) / tau_ : 0.0; }

 private:
  double period_s_, tau_;
  bool started_ = false;
  double t_ = 0.0;
  double z_[4] = {0.0, 0.0, 0.0, 0.0};  // the four lags' outputs; ξ = z_[3]
  double u_ = 0.0;                      // the input y + 4τẏ at t_
};

}  // namespace svs
