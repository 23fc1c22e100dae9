// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/tank/tank_fallback.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace svs {

void TankFallback::acceptedStep(const TankState& start, double dt) {
  std::swap(previous2_, previous_);
  previous_.markers = start.markers;
  previous_.phi = start.phi;
  history_ = std::min(history_ + 1, 2);
  previous_dt_ = dt;
}

void TankFallback::clear() { *this = TankFallback(); }

void TankFallback::switchToReduced(TankFlow* flow, const TankState& current, const PlanarMotion& m,
                                   double t, const std::string& reason) {
  // The BEM's lagged leakage pressure is the failed flow's: not carried into the calm stage
  // the model takes its frozen-surface inertia from (nor back, at the return).
  flow->resetWallDynamicPressure();
  auto model = std::make_shared<const ReducedTankModel>(flow, flow->liquidVolume());
  // Rates from a difference of elevations, bounded by the tank, not from Φ: a violent surface's
  // noise in Φ becomes huge short-mode velocities (ReducedTankModel::project).
  if (history_ == 2)
    x_ = model->project(previous_, previous2_, previous_dt_);
  else if (history_ == 1)
    x_ = model->project(current, previous_, previous_dt_);
  else
    x_ = model->project(current, m);
  const double removed = model->limitAmplitude(&x_);
  model_ = std::move(model);
  mild_s_ = 0.0;
  flow->recordModelSwitch({t, true, reason});
  flow->accountReducedModel(0.0, removed);
}

void TankFallback::afterStep(TankFlow* flow, const PlanarMotion& m, double dt, double t,
                             TankState* state) {
  if (!model_) return;
  const TankConfig& c = flow->config();
  // A pump changed the liquid by more than 0.1 % of the tank: the model of the new depth.
  const double volume = flow->liquidVolume();
  if (std::abs(volume - model_->liquidMass() / c.liquid_density_kg_m3) >
      1e-3 * c.breadth_m * c.height_m)
    model_ = std::make_shared<const ReducedTankModel>(flow, volume);
  flow->accountReducedModel(dt, model_->limitAmplitude(&x_));
  *state = model_->surface(x_, m, flow->numMarkers());
  // Back to the BEM only after the flow has stayed mild for a while: a severe sea keeps the
  // tank on its reduced model rather than switch it back and forth.
  const bool mild =
      model_->wallRatio(x_) < 0.35 && model_->diagnostics(x_, volume).max_slope < 0.35;
  mild_s_ = mild ? mild_s_ + dt : 0.0;
  const double wait = 4.0 * model_->firstPeriod() * std::pow(2.0, std::min(returns_, 5));
  if (mild_s_ >= wait) {
    std::ostringstream why;
    why << std::setprecision(3) << "the wall elevation stayed below 35 % of the clearance for "
        << mild_s_ << " s";
    flow->recordModelSwitch({t, false, why.str()});
    model_.reset();
    flow->resetWallDynamicPressure();  // the handed-back surface has no history
    ++returns_;
  }
}

TankDiagnostics TankFallback::diagnostics(const TankFlow& flow) const {
  if (!model_) throw std::logic_error("TankFallback::diagnostics: the tank is on its BEM");
  return model_->diagnostics(x_, flow.liquidVolume());
}

}  // namespace svs
