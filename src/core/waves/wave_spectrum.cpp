// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/waves/wave_spectrum.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

// 8-point Gauss–Legendre nodes/weights on [-1, 1].
constexpr std::array<double, 8> kGlX = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGlW = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                        0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                        0.2223810344533745, 0.1012285362903763};

// Adds ∫_a^b ωⁿ S(ω) dω (n = 0, 1, 2) by one 8-point Gauss–Legendre panel.
template <typename F>
void addPanel(const F& s, double a, double b, SpectralMoments* m) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (std::size_t q = 0; q < kGlX.size(); ++q) {
    const double w = mid + half * kGlX[q];
    const double sw = s(w) * kGlW[q] * half;
    m->m0 += sw;
    m->m1 += sw * w;
    m->m2 += sw * w * w;
  }
}

}  // namespace

bool parseSpectrumType(const std::string& name, SpectrumType* out) {
  if (name == "pierson_moskowitz")
    *out = SpectrumType::kPiersonMoskowitz;
  else if (name == "bretschneider")
    *out = SpectrumType::kBretschneider;
  else if (name == "jonswap")
    *out = SpectrumType::kJonswap;
  else if (name == "table")
    *out = SpectrumType::kTable;
  else
    return false;
  return true;
}

const char* spectrumTypeName(SpectrumType type) {
  switch (type) {
    case SpectrumType::kPiersonMoskowitz:
      return "pierson_moskowitz";
    case SpectrumType::kBretschneider:
      return "bretschneider";
    case SpectrumType::kJonswap:
      return "jonswap";
    case SpectrumType::kTable:
      return "table";
  }
  return "?";
}

void SpectrumConfig::validate(const std::string& prefix, ConfigErrors& errors) const {
  if (type == SpectrumType::kTable) {
    const auto& w = table_omega_rad_s;
    const auto& s = table_s_m2s;
    const std::string key = prefix + ".table";
    if (w.size() != s.size()) {
      errors.add(key, "omega and S columns differ in length");
      return;
    }
    if (w.size() < 3) {
      errors.add(key, "has " + std::to_string(w.size()) +
                          " rows; at least 3 rows [omega rad/s, S m^2 s/rad] are required");
      return;
    }
    bool any_positive = false;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string row = key + "[" + std::to_string(i) + "]";
      if (!std::isfinite(w[i]) || w[i] <= 0)
        errors.add(row, "omega " + formatValue(w[i]) + " must be finite and > 0 rad/s");
      if (i > 0 && !(w[i] > w[i - 1]))
        errors.add(row, "omega " + formatValue(w[i]) + " must be greater than the previous row's " +
                            formatValue(w[i - 1]));
      if (!std::isfinite(s[i]) || s[i] < 0)
        errors.add(row, "S " + formatValue(s[i]) + " must be finite and >= 0 m^2 s/rad");
      any_positive = any_positive || s[i] > 0;
    }
    if (!any_positive) errors.add(key, "all spectral densities are zero");
    return;
  }
  errors.requireAboveAtMost(prefix + ".hs", hs_m, 0.0, 30.0, "m");
  if (type != SpectrumType::kPiersonMoskowitz)
    errors.requireAboveAtMost(prefix + ".tp", tp_s, 0.0, 30.0, "s");
  if (type == SpectrumType::kJonswap) {
    errors.requireInRange(prefix + ".gamma", gamma, 1.0, 10.0, "");
    errors.requireAboveAtMost(prefix + ".sigma_a", sigma_a, 0.0, 0.5, "");
    errors.requireAboveAtMost(prefix + ".sigma_b", sigma_b, 0.0, 0.5, "");
  }
}

double SpectralMoments::hm0() const { return 4.0 * std::sqrt(m0); }
double SpectralMoments::t1() const { return 2.0 * kPi * m0 / m1; }
double SpectralMoments::tz() const { return 2.0 * kPi * std::sqrt(m0 / m2); }

WaveSpectrum::WaveSpectrum(const SpectrumConfig& config, double gravity_m_s2)
    : config_(config), g_(gravity_m_s2) {
  ConfigErrors errors;
  config.validate("spectrum", errors);
  errors.requirePositive("gravity", gravity_m_s2, "m/s^2");
  errors.throwIfAny();
  switch (config_.type) {
    case SpectrumType::kPiersonMoskowitz:
      // Fully developed sea (α = 0.0081, β = 0.74): ωp² = (4/√5)·√α·g/Hs = 0.161 g/Hs.
      omega_p_ = std::sqrt(4.0 / std::sqrt(5.0) * 0.09 * g_ / config_.hs_m);
      break;
    case SpectrumType::kBretschneider:
    case SpectrumType::kJonswap:
      omega_p_ = 2.0 * kPi / config_.tp_s;
      break;
    case SpectrumType::kTable: {
      const auto& s = config_.table_s_m2s;
      const auto it = std::max_element(s.begin(), s.end());
      omega_p_ = config_.table_omega_rad_s[static_cast<std::size_t>(it - s.begin())];
      break;
    }
  }
  if (config_.type == SpectrumType::kJonswap) {
    // Normalise numerically: 4√m0 = Hs exactly (DNV-RP-C205's 1 − 0.287 ln γ is a fit).
    norm_ = 1.0;
    const double m0 = moments().m0;
    norm_ = config_.hs_m * config_.hs_m / 16.0 / m0;
  }
}

double WaveSpectrum::shape(double w) const {
  if (w <= 0) return 0.0;
  if (config_.type == SpectrumType::kTable) {
    const auto& x = config_.table_omega_rad_s;
    const auto& s = config_.table_s_m2s;
    if (w < x.front() || w > x.back()) return 0.0;
    const auto it = std::upper_bound(x.begin(), x.end(), w);
    if (it == x.end()) return s.back();
    const std::size_t i = static_cast<std::size_t>(it - x.begin());
    const double u = (w - x[i - 1]) / (x[i] - x[i - 1]);
    return (1.0 - u) * s[i - 1] + u * s[i];
  }
  // Two-parameter (Bretschneider / ITTC) form, DNV-RP-C205 eq. 3.5.3:
  // S = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−5/4 (ωp/ω)⁴); m0 = Hs²/16 exactly.
  const double hs = config_.hs_m, wp = omega_p_;
  const double r4 = std::pow(wp / w, 4);
  double s = 5.0 / 16.0 * hs * hs * r4 / w * std::exp(-1.25 * r4);
  if (config_.type == SpectrumType::kJonswap) {
    const double sigma = w <= wp ? config_.sigma_a : config_.sigma_b;
    const double d = (w - wp) / (sigma * wp);
    s *= std::pow(config_.gamma, std::exp(-0.5 * d * d));
  }
  return s;
}

double WaveSpectrum::density(double w) const { return norm_ * shape(w); }

SpectralMoments WaveSpectrum::moments(double lo, double hi) const {
  SpectralMoments m;
  if (!(hi > lo)) return m;
  const auto s = [this](double w) { return density(w); };
  if (config_.type == SpectrumType::kTable) {
    // Panels aligned with the table's breakpoints: exact for the piecewise-linear S.
    std::vector<double> cuts = {lo};
    for (double w : config_.table_omega_rad_s)
      if (w > lo && w < hi) cuts.push_back(w);
    cuts.push_back(hi);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) addPanel(s, cuts[i], cuts[i + 1], &m);
    return m;
  }
  // Log-spaced panels: the PM-family shape varies on the scale ω itself.
  const int panels = 400;
  const double r = std::pow(hi / lo, 1.0 / panels);
  double a = lo;
  for (int i = 0; i < panels; ++i) {
    const double b = (i == panels - 1) ? hi : a * r;
    addPanel(s, a, b, &m);
    a = b;
  }
  return m;
}

SpectralMoments WaveSpectrum::moments() const {
  if (config_.type == SpectrumType::kTable)
    return moments(config_.table_omega_rad_s.front(), config_.table_omega_rad_s.back());
  // Below 0.2 ωp the exponential kills S (< e^-780); above ω_c = 100 ωp, S is its ω⁻⁵ tail
  // C ω⁻⁵ to 1 part in 1e8, whose moments ∫ ωⁿ C ω⁻⁵ = C ω_c^{n−4}/(4−n) are added exactly.
  const double wc = 100.0 * omega_p_;
  SpectralMoments m = moments(0.2 * omega_p_, wc);
  const double c = density(wc) * std::pow(wc, 5);
  m.m0 += c * std::pow(wc, -4) / 4.0;
  m.m1 += c * std::pow(wc, -3) / 3.0;
  m.m2 += c * std::pow(wc, -2) / 2.0;
  return m;
}

}  // namespace svs
