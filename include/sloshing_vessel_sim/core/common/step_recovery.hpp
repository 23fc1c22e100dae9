// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The recovery policy shared by the tank drivers (PrescribedTankSimulation, CoupledSimulation):
/// how a failed step is redone. Generic (it sees only callbacks), so it sits below both.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace svs {

/// A step failure that smoothing and sub-stepping cannot cure (e.g. a non-converged ISITIMFB
/// iteration): stepWithRecovery() restores the state and rethrows it at once.
class NonRecoverableStepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The recovery policy of every tank driver. `sub_step(h)` advances by h [s]; the step of
/// dt [s] is first taken as `base` equal sub-steps (the stability limit's split); on a failure
/// (BEM geometry or solve, divergence) `restore()` puts the state back to the step's start and
/// `recover(dissipate)` smooths the free surfaces, and the step is redone with 2, 4, 8, 8 times
/// as many sub-steps, the last after a dissipating recovery. After 4 recoveries it throws
/// std::runtime_error naming `what` (e.g. "tank 'a'") and the time t [s]. With no `recover`
/// (nothing to smooth) a failure is rethrown after restore().
void stepWithRecovery(double dt_s, int base, const std::function<void(double)>& sub_step,
                      const std::function<void()>& restore,
                      const std::function<void(bool)>& recover, const std::string& what,
                      double t_s);

}  // namespace svs
