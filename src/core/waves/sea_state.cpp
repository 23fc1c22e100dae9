// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/waves/sea_state.hpp"

#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/waves/portable_random.hpp"

namespace svs {
namespace {

constexpr double kBreakingSteepness = 1.0 / 7.0;  // Stokes/Michell limit H/λ
constexpr double kLinearSteepness = 1.0 / 20.0;   // beyond: linear outer flow questionable

// Deep-water wavelength λ = 2π g / ω² [m].
double wavelength(double omega, double g) { return 2.0 * kPi * g / (omega * omega); }

}  // namespace

bool parseSeaStateType(const std::string& name, SeaStateType* out) {
  if (name == "calm")
    *out = SeaStateType::kCalm;
  else if (name == "regular")
    *out = SeaStateType::kRegular;
  else if (name == "irregular")
    *out = SeaStateType::kIrregular;
  else
    return false;
  return true;
}

const char* seaStateTypeName(SeaStateType type) {
  switch (type) {
    case SeaStateType::kCalm:
      return "calm";
    case SeaStateType::kRegular:
      return "regular";
    case SeaStateType::kIrregular:
      return "irregular";
  }
  return "?";
}

void SeaStateConfig::validate(const std::string& prefix, ConfigErrors& errors) const {
  if (direction != 1 && direction != -1)
    errors.add(prefix + ".direction", "value " + std::to_string(direction) +
                                          " must be +1 (towards +y) or -1 (towards -y)");
  errors.requireInRange(prefix + ".ramp_time", ramp_time_s, 0.0, 1e4, "s");
  errors.requireInRange("gravity", gravity_m_s2, 1.0, 30.0, "m/s^2");
  const double g = gravity_m_s2;
  switch (type) {
    case SeaStateType::kCalm:
      break;
    case SeaStateType::kRegular: {
      errors.requireAboveAtMost(prefix + ".height", height_m, 0.0, 30.0, "m");
      errors.requireAboveAtMost(prefix + ".period", period_s, 0.0, 60.0, "s");
      if (!std::isfinite(phase_rad))
        errors.add(prefix + ".phase", "value " + formatValue(phase_rad) + " must be finite (rad)");
      if (std::isfinite(height_m) && std::isfinite(period_s) && period_s > 0 && height_m > 0 &&
          std::isfinite(g) && g > 0) {
        const double lambda = wavelength(2.0 * kPi / period_s, g);
        if (height_m / lambda > kBreakingSteepness)
          errors.add(prefix + ".height",
                     "value " + formatValue(height_m) +
                         " m gives steepness H/lambda = " + formatValue(height_m / lambda) +
                         " above the breaking limit 1/7 for period " + formatValue(period_s) +
                         " s (lambda = " + formatValue(lambda) + " m); allowed range (0, " +
                         formatValue(lambda * kBreakingSteepness) + "] m");
      }
      break;
    }
    case SeaStateType::kIrregular: {
      spectrum.validate(prefix, errors);
      errors.requireIntInRange(prefix + ".components", components, 20, 5000);
      errors.requireAboveAtMost(prefix + ".omega_min_factor", omega_min_factor, 0.0, 0.999, "");
      errors.requireAboveAtMost(prefix + ".omega_max_factor", omega_max_factor, 1.001, 20.0, "");
      errors.requireInRange(prefix + ".jitter", jitter, 0.0, 0.99, "");
      if (errors.empty() && spectrum.type != SpectrumType::kTable) {
        const double wp = WaveSpectrum(spectrum, g).peakOmega();
        const double lp = wavelength(wp, g);
        if (spectrum.hs_m / lp > kBreakingSteepness)
          errors.add(prefix + ".hs",
                     "value " + formatValue(spectrum.hs_m) +
                         " m gives steepness Hs/lambda_p = " + formatValue(spectrum.hs_m / lp) +
                         " above the breaking limit 1/7 (lambda_p = " + formatValue(lp) +
                         " m); allowed range (0, " + formatValue(lp * kBreakingSteepness) + "] m");
      }
      break;
    }
  }
}

std::vector<std::string> SeaStateConfig::warnings(const std::string& prefix) const {
  std::vector<std::string> out;
  const double g = gravity_m_s2;
  double h = 0, w = 0;
  if (type == SeaStateType::kRegular) {
    h = height_m;
    w = 2.0 * kPi / period_s;
  } else if (type == SeaStateType::kIrregular && spectrum.type != SpectrumType::kTable) {
    h = spectrum.hs_m;
    w = peakOmega();
  }
  if (w > 0 && h / wavelength(w, g) > kLinearSteepness)
    out.push_back(prefix + ": steepness " + formatValue(h / wavelength(w, g)) +
                  " exceeds 1/20; the linear incident/outer-flow theory is beyond its usual "
                  "validity");
  return out;
}

double SeaStateConfig::peakOmega() const {
  switch (type) {
    case SeaStateType::kCalm:
      return 0.0;
    case SeaStateType::kRegular:
      return 2.0 * kPi / period_s;
    case SeaStateType::kIrregular:
      return WaveSpectrum(spectrum, gravity_m_s2).peakOmega();
  }
  return 0.0;
}

double WaveComponents::variance() const {
  double v = 0;
  for (double a : amplitude_m) v += 0.5 * a * a;
  return v;
}

WaveComponents synthesiseComponents(const SeaStateConfig& config) {
  ConfigErrors errors;
  config.validate("waves", errors);
  errors.throwIfAny();
  WaveComponents c;
  c.direction = config.direction;
  c.gravity_m_s2 = config.gravity_m_s2;
  const double g = config.gravity_m_s2;
  const auto push = [&c, g](double a, double w, double theta) {
    c.amplitude_m.push_back(a);
    c.omega_rad_s.push_back(w);
    c.wavenumber_rad_m.push_back(w * w / g);
    c.phase_rad.push_back(theta);
  };
  switch (config.type) {
    case SeaStateType::kCalm:
      break;
    case SeaStateType::kRegular:
      push(0.5 * config.height_m, 2.0 * kPi / config.period_s, config.phase_rad);
      break;
    case SeaStateType::kIrregular: {
      const WaveSpectrum spectrum(config.spectrum, g);
      const double wp = spectrum.peakOmega();
      const double lo = config.omega_min_factor * wp, hi = config.omega_max_factor * wp;
      const int n = config.components;
      const double dw = (hi - lo) / n;
      PortableRandom rng(config.seed);
      std::vector<double> omega(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i)
        omega[static_cast<std::size_t>(i)] =
            lo + (i + 0.5) * dw + config.jitter * dw * (rng.uniform01() - 0.5);
      for (int i = 0; i < n; ++i) {
        const double w = omega[static_cast<std::size_t>(i)];
        push(std::sqrt(2.0 * spectrum.density(w) * dw), w, rng.phase());
      }
      break;
    }
  }
  return c;
}

}  // namespace svs
