// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Sea-state configuration and its synthesis into linear (Airy, deep-water) components.
///
/// Conventions (docs/notation.md, docs/method.md §2, §6): earth frame E, y horizontal, z up,
/// calm surface z = 0. A component i has amplitude a_i, angular frequency ω_i, wavenumber
/// k_i = ω_i²/g (deep water), phase θ_i and propagates towards `direction`·y:
///   η_i = a_i cos(ω_i t − d k_i y + θ_i).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/waves/wave_spectrum.hpp"

namespace svs {

enum class SeaStateType { kCalm, kRegular, kIrregular };
bool parseSeaStateType(const std::string& name, SeaStateType* out);
const char* seaStateTypeName(SeaStateType type);

struct SeaStateConfig {
  SeaStateType type = SeaStateType::kRegular;
  /// Propagation direction along earth y: +1 travels towards +y (waves come from −y,
  /// starboard in ROS base_link), −1 towards −y.
  int direction = 1;
  double ramp_time_s = 10.0;  ///< half-cosine start-up / cross-fade time [s], [0, 1e4]
  double gravity_m_s2 = kStandardGravity;

  // Regular (Airy) wave.
  double height_m = 0.05;  ///< crest-to-trough height H [m], (0, 30], H/λ <= 1/7
  double period_s = 1.3;   ///< period T [s], (0, 60]
  double phase_rad = 0.0;  ///< phase θ at t = 0, y = 0 [rad], finite

  // Irregular sea.
  SpectrumConfig spectrum;
  int components = 200;           ///< number of components N, [20, 5000]
  std::uint64_t seed = 1;         ///< random-phase seed
  double omega_min_factor = 0.5;  ///< band lower edge / ωp [-], (0, 1)
  double omega_max_factor = 4.0;  ///< band upper edge / ωp [-], (1, 20]
  double jitter = 0.5;            ///< frequency jitter as a fraction of Δω [-], [0, 0.99]

  /// Appends one message per bad field (keys `prefix`.name). Steepness above the breaking
  /// limit H/λ = 1/7 (regular) or Hs/λp = 1/7 (irregular) is an error.
  void validate(const std::string& prefix, ConfigErrors& errors) const;
  /// Non-fatal remarks (e.g. steepness beyond the linear outer theory's comfort, 1/20).
  std::vector<std::string> warnings(const std::string& prefix) const;
  /// Peak (regular: the) angular frequency [rad/s]; 0 for calm.
  double peakOmega() const;
};

/// The synthesised linear components of one sea state (structure of arrays).
struct WaveComponents {
  std::vector<double> amplitude_m;
  std::vector<double> omega_rad_s;
  std::vector<double> wavenumber_rad_m;
  std::vector<double> phase_rad;
  int direction = 1;
  double gravity_m_s2 = kStandardGravity;

  std::size_t size() const { return amplitude_m.size(); }
  /// Σ a_i²/2 [m²]: the record variance these components give over a long time.
  double variance() const;
};

/// Builds the components of a sea state. Deterministic: same config (and seed) gives
/// bit-identical components on every platform.
/// Irregular: the band [ω_min, ω_max] is cut into N equal bins of width Δω; ω_i is the bin
/// centre shifted by jitter·Δω·(u−½), u uniform in [0,1); a_i = √(2 S(ω_i) Δω) and θ_i
/// uniform in [0, 2π), drawn after all jitters from one PortableRandom(seed).
/// @throws ConfigError if the config is invalid.
WaveComponents synthesiseComponents(const SeaStateConfig& config);

}  // namespace svs
