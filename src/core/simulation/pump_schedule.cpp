// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/simulation/pump_schedule.hpp"

#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

// ∫_{−∞}^{x} R(τ) dτ for the half-cosine step R of length r (PumpSchedule).
double rampIntegral(double x, double r) {
  if (x <= 0.0) return 0.0;
  if (x >= r) return x - 0.5 * r;
  return 0.5 * x - r / (2.0 * kPi) * std::sin(kPi * x / r);
}

double rampStep(double x, double r) {
  if (x <= 0.0) return 0.0;
  if (x >= r) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * x / r));
}

}  // namespace

double PumpSchedule::at(double t) const {
  return flow_m2_s * (rampStep(t - start_s, ramp_s) - rampStep(t - stop_s, ramp_s));
}

double PumpSchedule::meanOver(double t0, double t1) const {
  if (!(t1 > t0)) return at(t0);
  const double r = ramp_s;
  const double v = rampIntegral(t1 - start_s, r) - rampIntegral(t0 - start_s, r) -
                   rampIntegral(t1 - stop_s, r) + rampIntegral(t0 - stop_s, r);
  return flow_m2_s * v / (t1 - t0);
}

}  // namespace svs
