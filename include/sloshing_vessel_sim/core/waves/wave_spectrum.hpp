// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Wave energy spectra S(ω) [m²·s/rad] (one-sided, in angular frequency).
///
/// Forms (docs/waves.md for the formulas and references):
///  - Pierson–Moskowitz (fully developed sea, one parameter Hs; ωp = 0.4019·√(g/Hs)),
///  - Bretschneider / ITTC two-parameter (Hs, Tp),
///  - JONSWAP (Hs, Tp, γ, σa, σb), normalised numerically so that Hm0 = 4√m0 = Hs,
///  - a user table S(ω), linearly interpolated and zero outside the table.
#pragma once

#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs {

enum class SpectrumType { kPiersonMoskowitz, kBretschneider, kJonswap, kTable };

/// Parses "pierson_moskowitz" | "bretschneider" | "jonswap" | "table"; false if unknown.
bool parseSpectrumType(const std::string& name, SpectrumType* out);
const char* spectrumTypeName(SpectrumType type);

struct SpectrumConfig {
  SpectrumType type = SpectrumType::kJonswap;
  double hs_m = 0.1;      ///< significant wave height Hm0 [m], (0, 30]
  double tp_s = 1.5;      ///< peak period [s], (0, 30]; ignored for Pierson–Moskowitz
  double gamma = 3.3;     ///< JONSWAP peak enhancement [-], [1, 10]
  double sigma_a = 0.07;  ///< JONSWAP width for ω <= ωp [-], (0, 0.5]
  double sigma_b = 0.09;  ///< JONSWAP width for ω > ωp [-], (0, 0.5]
  /// User table rows (ω [rad/s], S [m²·s/rad]), ω strictly increasing, S >= 0.
  std::vector<double> table_omega_rad_s;
  std::vector<double> table_s_m2s;

  /// Appends one message per bad field; `prefix` is the dotted key of this struct.
  void validate(const std::string& prefix, ConfigErrors& errors) const;
};

/// Spectral moments m_n = ∫ ωⁿ S(ω) dω and the periods built from them.
struct SpectralMoments {
  double m0 = 0, m1 = 0, m2 = 0;  ///< [m²], [m²/s], [m²/s²]
  double hm0() const;             ///< 4√m0 [m]
  double t1() const;              ///< mean period 2π m0/m1 [s]
  double tz() const;              ///< zero-upcrossing period 2π √(m0/m2) [s]
};

class WaveSpectrum {
 public:
  /// @throws ConfigError if `config` is invalid.
  WaveSpectrum(const SpectrumConfig& config, double gravity_m_s2);

  /// S(ω) [m²·s/rad]; 0 for ω <= 0.
  double density(double omega_rad_s) const;
  /// Peak angular frequency ωp [rad/s] (for a table: the ω of its largest S).
  double peakOmega() const { return omega_p_; }
  /// Moments by composite Gauss–Legendre quadrature over [lo, hi] [rad/s].
  SpectralMoments moments(double omega_lo, double omega_hi) const;
  /// Moments over (0, ∞) (truncated where S has decayed below 1e-14 of its peak share).
  SpectralMoments moments() const;
  /// JONSWAP normalisation factor actually applied (1 for other forms). DNV-RP-C205 gives
  /// the approximation 1 − 0.287 ln γ; we integrate instead so that Hm0 = Hs exactly.
  double normalisation() const { return norm_; }
  const SpectrumConfig& config() const { return config_; }

 private:
  double shape(double omega) const;  // un-normalised spectrum
  SpectrumConfig config_;
  double g_;
  double omega_p_ = 0;
  double norm_ = 1;
};

}  // namespace svs
