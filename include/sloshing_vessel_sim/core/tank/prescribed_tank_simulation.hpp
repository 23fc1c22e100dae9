// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The tank under prescribed body motion (docs/method.md §7): the driver of tank-only scenarios,
/// forced-sloshing checks and the OpenFOAM comparison.
#pragma once

#include "sloshing_vessel_sim/core/body/planar_motion.hpp"
#include "sloshing_vessel_sim/core/tank/tank_fallback.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {

/// Steps a tank under prescribed body motion with classical RK4 (docs/method.md §7), with
/// regridding every `numerics.regrid_interval` steps and constraint repair after every step.
class PrescribedTankSimulation {
 public:
  PrescribedTankSimulation(const TankConfig& config, double gravity_m_s2,
                           const PrescribedMotion& motion);
  void setState(const TankState& state, double t_s);
  /// Advances by dt [s]. A step whose BEM fails (violent flow beyond potential theory) is
  /// redone from its start after TankFlow::recover(), up to 4 times; then the tank continues
  /// on its reduced model (TankFallback) and returns to the BEM when the flow allows, or, with
  /// `fallback: stop`, it throws std::runtime_error naming the tank and the time.
  void step(double dt_s);
  double time() const { return t_; }
  const TankState& state() const { return state_; }
  TankFlow& flow() { return flow_; }
  const TankFlow& flow() const { return flow_; }
  /// Loads and diagnostics at the current state and time (one extra BEM stage). loads() throws
  /// like a stage when the load at the prescribed accelerations fails the liquid-load check.
  AffineLoad loads();
  TankDiagnostics diagnostics();

  /// True while the tank runs on its reduced model (docs/tank_flow.md §Reduced model).
  bool onReducedModel() const { return fallback_.active(); }
  const TankFallback& fallback() const { return fallback_; }

  struct Checkpoint {
    TankState state;
    double t = 0;
    long steps = 0;
    TankFlow::Checkpoint flow;
    TankFallback fallback;
  };
  Checkpoint checkpoint() const { return {state_, t_, steps_, flow_.checkpoint(), fallback_}; }
  void restore(const Checkpoint& c);

 private:
  TankFrame frameAt(double t) const;
  void tryStep(double dt_s);
  void stepReduced(double dt_s);  // RK4 on the reduced model's state
  TankFlow flow_;
  TankFallback fallback_;
  PrescribedMotion motion_;
  TankState state_;
  double t_ = 0;
  long steps_ = 0;
  TankStateRate k_[4];
  TankState stage_;
};

}  // namespace svs
