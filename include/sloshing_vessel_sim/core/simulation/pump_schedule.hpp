// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// A ballast pump's schedule (`control.ballast[]`, `control.transfer[]`): the flow as a function
/// of time. Run by BallastControl (ballast_control.hpp) inside every step, offline and in the node.
#pragma once

namespace svs {

/// A pump's on/off schedule: `flow` switched on at `start` and off at `stop`, each switch a
/// half-cosine ramp of length `ramp` beginning at that instant, so the flow's time derivative
/// stays bounded (≤ π·|flow|/(2·ramp)) for the BEM:
///   Q(t) = flow·(R(t − start) − R(t − stop)),  R(τ) = 0 (τ < 0), (1 − cos(πτ/ramp))/2
///   (0 ≤ τ ≤ ramp), 1 (τ > ramp).
/// Full flow runs from start + ramp to stop, the ramp-down ends at stop + ramp, and the volume
/// delivered is exactly flow·(stop − start).
struct PumpSchedule {
  double flow_m2_s = 0.0;  ///< [m²/s per unit length]; > 0 fills (ballast), ≥ 0 (transfer)
  double start_s = 0.0;    ///< [s], [0, 1e6]
  double stop_s = 0.0;     ///< [s], (start, 1e6]
  double ramp_s = 1.0;     ///< [s], (0, 1e4]
  /// Q(t) [m²/s].
  double at(double t_s) const;
  /// (1/(t1 − t0)) ∫ Q dt over [t0, t1] (exact): the constant flow to apply in a step, so that
  /// the steps' volumes add up to volume() exactly. Q(t0) if t1 ≤ t0.
  double meanOver(double t0_s, double t1_s) const;
  /// ∫ Q dt over all time: flow·(stop − start) [m²].
  double volume() const { return flow_m2_s * (stop_s - start_s); }
  /// Time after which Q is 0: stop + ramp [s].
  double end() const { return stop_s + ramp_s; }
};

}  // namespace svs
