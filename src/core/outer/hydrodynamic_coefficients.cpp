// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

namespace svs {
namespace {

void checkRun(double omega, const ForcedRunOptions& o) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw std::invalid_argument("hydrodynamic coefficients: omega = " + formatValue(omega) +
                                " rad/s must be positive");
  if (o.ramp_periods < 1 || o.ramp_periods > 100 || o.fit_periods < 1 || o.fit_periods > 100 ||
      o.total_periods <= o.ramp_periods + o.fit_periods || o.total_periods > 10000)
    throw std::invalid_argument(
        "hydrodynamic coefficients: forced-run periods ramp " + std::to_string(o.ramp_periods) +
        ", fit " + std::to_string(o.fit_periods) + ", total " + std::to_string(o.total_periods) +
        " (need ramp, fit in [1, 100] and total in (ramp + fit, 10000])");
}

// Complex amplitudes at ω of each of the three series over the fit window.
Eigen::Vector3cd fitColumns(const std::vector<double>& t, const std::vector<double> (&f)[3],
                            double omega) {
  const HarmonicAnalysis fit(t, omega, 2);
  Eigen::Vector3cd z;
  for (int j = 0; j < 3; ++j) z[j] = fit.amplitude(f[j]);
  return z;
}

}  // namespace

// The forced motion x = X r(t/T_r) sin ωt of radiationImpedance() with its velocity and
// acceleration (unit amplitude).
struct ForcedMotion {
  double omega, ramp_time;
  void at(double t, double* x, double* v, double* a) const {
    const double u = std::min(1.0, t / ramp_time);
    const bool ramp = t < ramp_time;
    const double r = ramp ? u - std::sin(2 * kPi * u) / (2 * kPi) : 1.0;
    const double r1 = ramp ? (1 - std::cos(2 * kPi * u)) / ramp_time : 0.0;
    const double r2 = ramp ? 2 * kPi * std::sin(2 * kPi * u) / (ramp_time * ramp_time) : 0.0;
    const double s = std::sin(omega * t), c = std::cos(omega * t);
    *x = r * s;
    *v = r1 * s + r * omega * c;
    *a = r2 * s + 2 * r1 * omega * c - r * omega * omega * s;
  }
};

Eigen::Vector3cd radiationImpedance(const std::shared_ptr<const OuterFlowModel>& model, int mode,
                                    double omega, const ForcedRunOptions& options) {
  if (mode < 0 || mode > 2)
    throw std::invalid_argument("radiationImpedance: mode " + std::to_string(mode) +
                                " is not 0 (sway), 1 (heave) or 2 (roll)");
  checkRun(omega, options);
  OuterFlowStepper stepper(model);
  const double dt = model->config().time_step_s;
  const double period = 2 * kPi / omega, tr = options.ramp_periods * period;
  const int steps = static_cast<int>(std::ceil(options.total_periods * period / dt));
  const double fit_from = steps * dt - options.fit_periods * period;
  const ForcedMotion motion{omega, tr};
  std::vector<double> ts, xs;
  std::vector<double> fs[3];
  for (int n = 1; n <= steps; ++n) {
    const double t = n * dt;
    double x, v;
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    motion.at(t, &x, &v, &acc[mode]);  // unit amplitude
    const Eigen::Vector3d f = stepper.advance(acc);
    if (t >= fit_from) {
      ts.push_back(t);
      xs.push_back(x);
      for (int j = 0; j < 3; ++j) fs[j].push_back(f[j]);
    }
  }
  const std::complex<double> x = HarmonicAnalysis(ts, omega, 2).amplitude(xs);
  return fitColumns(ts, fs, omega) / x;
}

ExactForcedRun exactRadiationImpedance(const HullSection& hull, const OuterFlowModel& model,
                                       int mode, double omega, double amplitude,
                                       const ForcedRunOptions& options,
                                       const ExactOuterFlowOptions& exact) {
  if (mode < 0 || mode > 2)
    throw std::invalid_argument("exactRadiationImpedance: mode " + std::to_string(mode) +
                                " is not 0 (sway), 1 (heave) or 2 (roll)");
  if (!(amplitude > 0.0) || !std::isfinite(amplitude))
    throw std::invalid_argument("exactRadiationImpedance: amplitude " + formatValue(amplitude) +
                                " must be positive");
  checkRun(omega, options);
  const OuterPanels& mean = model.panels();
  ExactOuterFlow flow(model, exact);
  const double dt = model.config().time_step_s;
  const double period = 2 * kPi / omega;
  const ForcedMotion motion{omega, options.ramp_periods * period};
  const int steps = static_cast<int>(std::ceil(options.total_periods * period / dt));
  const double fit_from = steps * dt - options.fit_periods * period;
  std::vector<double> ts, xs;
  std::vector<double> fs[3];
  ExactForcedRun run;
  double seconds = 0.0;
  for (int n = 1; n <= steps; ++n) {
    const double t = n * dt;
    double x, v, a;
    motion.at(t, &x, &v, &a);
    Eigen::Vector3d q = Eigen::Vector3d::Zero(), qd = Eigen::Vector3d::Zero();
    q[mode] = amplitude * x;
    qd[mode] = amplitude * v;
    const auto t0 = std::chrono::steady_clock::now();
    const ExactSurface surface = flow.surfaceAt(panelsAtPose(hull, mean, q), q);
    const Eigen::Vector3d f = flow.advance(surface, surface.elements.modes * qd).total;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (t >= fit_from) {
      ts.push_back(t);
      xs.push_back(amplitude * x);
      for (int j = 0; j < 3; ++j) fs[j].push_back(f[j]);
    }
  }
  const std::complex<double> xh = HarmonicAnalysis(ts, omega, 2).amplitude(xs);
  const Eigen::Vector3cd f1 = fitColumns(ts, fs, omega);
  run.impedance = f1 / xh;
  // The mean: the average after removing the first and second harmonics (the fit window is
  // whole periods only to within a step).
  const Eigen::Vector3cd f2 = fitColumns(ts, fs, 2 * omega);
  for (std::size_t m = 0; m < ts.size(); ++m) {
    const std::complex<double> e1 = std::polar(1.0, omega * ts[m]), e2 = e1 * e1;
    for (int j = 0; j < 3; ++j)
      run.mean_load[j] += fs[j][m] - (f1[j] * e1).real() - (f2[j] * e2).real();
  }
  run.mean_load /= static_cast<double>(ts.size());
  run.seconds_per_step = seconds / steps;
  run.steps = steps;
  return run;
}

Eigen::Vector3cd waveExcitation(const HullHydrodynamicsConfig& config,
                                const std::shared_ptr<const OuterFlowModel>& model, double omega,
                                int direction, const ForcedRunOptions& options) {
  checkRun(omega, options);
  if (direction != 1 && direction != -1)
    throw std::invalid_argument("waveExcitation: direction " + std::to_string(direction) +
                                " is not +1 or -1");
  const double period = 2 * kPi / omega;
  // The loads are linear in the amplitude; a steepness H/λ = 0.01 keeps the sea-state check
  // (H/λ ≤ 1/7) satisfied at any period, and the result is divided by the amplitude.
  const double amplitude = 0.005 * 2 * kPi * config.outer.gravity_m_s2 / (omega * omega);
  SeaStateConfig sea;
  sea.type = SeaStateType::kRegular;
  sea.height_m = 2.0 * amplitude;
  sea.period_s = period;
  sea.direction = direction;
  sea.ramp_time_s = 2 * period;
  sea.gravity_m_s2 = config.outer.gravity_m_s2;
  const IncidentWaveField waves(sea, 0.0);
  // The linear excitation: the fixed body's wetted surface is S_0, where the exact memory mode
  // adds only the quadratic pressure (second order in the wave amplitude).
  HullHydrodynamicsConfig linear = config;
  linear.memory_mode = OuterMemoryMode::kMeanPosition;
  linear.second_order_loads = false;
  HullHydrodynamics hydro(linear, &waves, model);
  const PlanarMotion rest;
  const double dt = model->config().time_step_s;
  const int steps = static_cast<int>(std::ceil(options.total_periods * period / dt));
  const double fit_from = steps * dt - options.fit_periods * period;
  std::vector<double> ts;
  std::vector<double> fs[3];
  for (int n = 0; n < steps; ++n) {
    hydro.beginStep(n * dt, dt);
    const double t1 = (n + 1) * dt;
    hydro.endStep(t1, rest);
    if (t1 >= fit_from) {
      ts.push_back(t1);
      const Eigen::Vector3d f =
          hydro.loadAt(t1, rest) + hydro.pressureLoads(t1, rest.q).froude_krylov.linear;
      for (int j = 0; j < 3; ++j) fs[j].push_back(f[j]);
    }
  }
  return fitColumns(ts, fs, omega) / amplitude;
}

HydrodynamicCoefficients hydrodynamicCoefficients(
    const HullHydrodynamicsConfig& config, const std::shared_ptr<const OuterFlowModel>& model,
    double omega, int direction, const ForcedRunOptions& options) {
  HydrodynamicCoefficients c;
  c.omega_rad_s = omega;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3cd z = radiationImpedance(model, k, omega, options);
    c.added_mass.col(k) = z.real() / (omega * omega);
    c.damping.col(k) = -z.imag() / omega;
  }
  c.excitation = waveExcitation(config, model, omega, direction, options);
  return c;
}

}  // namespace svs
