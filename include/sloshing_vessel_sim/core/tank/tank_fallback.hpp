// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// "No dead ends" (docs/tank_flow.md §Reduced model): the policy both tank drivers share for a
/// tank whose BEM cannot continue. The tank goes on on its ReducedTankModel, started from the
/// last state known to be good, and returns to the BEM once the flow has stayed mild. Every
/// switch is recorded in the tank's log (TankFlow::modelSwitches) with its time and reason.
#pragma once

#include <memory>
#include <string>

#include "sloshing_vessel_sim/core/body/planar_motion.hpp"
#include "sloshing_vessel_sim/core/tank/reduced_tank_model.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {

class TankFallback {
 public:
  using State = ReducedTankModel::State;

  /// True while the tank runs on its reduced model.
  bool active() const { return model_ != nullptr; }
  const ReducedTankModel& model() const { return *model_; }
  const State& state() const { return x_; }
  State& state() { return x_; }

  /// A step from `start` of dt [s] was accepted (the states it started from are the ones a
  /// later switch may start from).
  void acceptedStep(const TankState& start, double dt_s);
  /// Forgets the history (a new run or a reset).
  void clear();

  /// Puts `flow` on its reduced model at time t [s]: from the start of the last accepted step
  /// (the state the failed step started from was produced by that step, and a step can end in
  /// a state only the next one finds unsolvable), its rates from the elevation's change over the
  /// step before; without history from `current` (rates from its Φ, body motion m). Counts the
  /// switch and the energy the impact limit removes.
  void switchToReduced(TankFlow* flow, const TankState& current, const PlanarMotion& m, double t_s,
                       const std::string& reason);

  /// After an accepted step of dt [s] ending at t with body motion m: the impact limit, a new
  /// model if a pump changed the liquid, the modal surface handed back into *state, and the
  /// return to the BEM once the wall elevation has stayed below 35 % of the clearance (slopes
  /// below 0.35) for four first-mode periods, twice as long after each return.
  void afterStep(TankFlow* flow, const PlanarMotion& m, double dt_s, double t_s, TankState* state);

  /// Diagnostics of the reduced state (volume, energy, wall elevations).
  TankDiagnostics diagnostics(const TankFlow& flow) const;

 private:
  std::shared_ptr<const ReducedTankModel> model_;  // null: the tank is on its BEM
  State x_ = State::Zero();
  double mild_s_ = 0;  // time the flow has stayed mild on the reduced model [s]
  int returns_ = 0;    // switches back to the BEM so far
  // The start states of the last two accepted steps (`history_` of them known, at most 2; the
  // buffers are reused, no allocation per step) and the last step.
  TankState previous_, previous2_;
  int history_ = 0;
  double previous_dt_ = 0;
};

}  // namespace svs
