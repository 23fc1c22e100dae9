// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"

#include <stdexcept>
#include <string>

#include "sloshing_vessel_sim/core/common/step_recovery.hpp"

namespace svs {

PrescribedTankSimulation::PrescribedTankSimulation(const TankConfig& config, double gravity_m_s2,
                                                   const PrescribedMotion& motion)
    : flow_(config, gravity_m_s2), motion_(motion) {
  setState(flow_.calmState(), 0.0);
}

void PrescribedTankSimulation::setState(const TankState& state, double t) {
  state_ = state;
  t_ = t;
  steps_ = 0;
  fallback_.clear();
  flow_.setReferenceVolume(state_);
}

void PrescribedTankSimulation::restore(const Checkpoint& c) {
  state_ = c.state;
  fallback_ = c.fallback;
  t_ = c.t;
  steps_ = c.steps;
  flow_.restore(c.flow);
}

TankFrame PrescribedTankSimulation::frameAt(double t) const {
  return TankFrame(motion_.at(t), flow_.config().position_B);
}

void PrescribedTankSimulation::step(double dt) {
  // A failed step (violent flow beyond potential theory) is redone from its start after a
  // recovery smoothing, with sub-steps: fast wall jets need a smaller step. If that fails too,
  // the tank continues on its reduced model (TankFallback), unless `fallback: stop`.
  const TankState start = state_;
  const TankFlow::AttemptState attempt0 = flow_.attemptState();
  const double t0 = t_;
  const long steps0 = steps_;
  if (fallback_.active()) {
    stepReduced(dt);
  } else {
    // Within the tank's explicit stability limit: split into equal sub-steps (and those again
    // on a recovery).
    const int base = flow_.stabilitySubsteps(dt, state_);
    try {
      stepWithRecovery(
          dt, base, [&](double h) { tryStep(h); },
          [&] {
            state_ = start;
            flow_.restoreAttemptState(attempt0);
            t_ = t0;
            steps_ = steps0;
          },
          [&](bool dissipate) { flow_.recover(&state_, t_, dissipate); },
          "tank '" + flow_.config().name + "'", t0);
    } catch (const NonRecoverableStepError&) {
      throw;
    } catch (const std::exception& e) {
      if (flow_.config().fallback == TankFallbackMode::kStop) throw;
      fallback_.switchToReduced(&flow_, state_, motion_.at(t_), t_, e.what());
      stepReduced(dt);
    }
  }
  steps_ = steps0 + 1;
  flow_.accountInflow(dt);  // once per accepted step (a failed attempt delivers nothing)
  fallback_.acceptedStep(start, dt);
  fallback_.afterStep(&flow_, motion_.at(t_), dt, t_, &state_);
}

void PrescribedTankSimulation::stepReduced(double dt) {
  // Classical RK4 on the modal state under the prescribed motion (with its acceleration).
  const ReducedTankModel& model = fallback_.model();
  TankFallback::State& x = fallback_.state();
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  TankFallback::State k[4];
  for (int s = 0; s < 4; ++s)
    k[s] = model.rate(s == 0 ? x : TankFallback::State(x + c[s] * dt * k[s - 1]),
                      motion_.at(t_ + c[s] * dt));
  x += dt / 6.0 * (k[0] + 2 * k[1] + 2 * k[2] + k[3]);
  t_ += dt;
}

void PrescribedTankSimulation::tryStep(double dt) {
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  flow_.setBreakingAbsorber(state_, t_, dt);
  for (int k = 0; k < 4; ++k) {
    const TankState* s = &state_;
    if (k > 0) {
      stage_.markers = state_.markers + c[k] * dt * k_[k - 1].markers;
      stage_.phi = state_.phi + c[k] * dt * k_[k - 1].phi;
      s = &stage_;
    }
    const PlanarMotion m = motion_.at(t_ + c[k] * dt);
    const TankFrame frame(m, flow_.config().position_B);
    flow_.evaluate(*s, frame, &k_[k]);
    // The wall pressure: the next stage's porous leakage and the stage's wall power (a few
    // back-substitutions with the stage's factorisation); the load checked as the coupled
    // driver checks it.
    flow_.checkLiquidLoad(frame, m.a, flow_.loads(frame).at(m.a));
    k_[k].wall_power = flow_.wallPower();
  }
  state_.markers +=
      dt / 6.0 * (k_[0].markers + 2 * k_[1].markers + 2 * k_[2].markers + k_[3].markers);
  state_.phi += dt / 6.0 * (k_[0].phi + 2 * k_[1].phi + 2 * k_[2].phi + k_[3].phi);
  flow_.accountStageEnergies(dt, k_[0], k_[1], k_[2], k_[3]);
  t_ += dt;
  ++steps_;
  flow_.enforceConstraints(&state_, t_);
  if (steps_ % flow_.config().numerics.regrid_interval == 0) flow_.regrid(&state_);
}

AffineLoad PrescribedTankSimulation::loads() {
  if (fallback_.active()) return fallback_.model().loads(fallback_.state(), motion_.at(t_));
  const PlanarMotion m = motion_.at(t_);
  const TankFrame frame(m, flow_.config().position_B);
  TankStateRate r;
  flow_.evaluate(state_, frame, &r);
  const AffineLoad loads = flow_.loads(frame);
  flow_.checkLiquidLoad(frame, m.a, loads.at(m.a));  // as every stage: the row shows no garbage
  return loads;
}

TankDiagnostics PrescribedTankSimulation::diagnostics() {
  if (fallback_.active()) return fallback_.diagnostics(flow_);
  const TankFrame frame = frameAt(t_);
  TankStateRate r;
  flow_.evaluate(state_, frame, &r);
  return flow_.diagnostics(state_, frame);
}

}  // namespace svs
