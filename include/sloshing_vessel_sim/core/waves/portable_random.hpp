// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Bit-reproducible random numbers for wave phases.
///
/// std::mt19937_64's output sequence is fixed by the C++ standard, but the distributions
/// (std::uniform_real_distribution, ...) are not: their algorithms differ between standard
/// libraries. We therefore map the raw 64-bit words ourselves: the top 53 bits scaled by
/// 2⁻⁵³ give a double in [0, 1) exactly, identical on every IEEE-754 platform.
#pragma once

#include <cstdint>
#include <random>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1): (word >> 11) · 2⁻⁵³.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [0, 2π).
  double phase() { return uniform01() * kTwoPi; }
  std::uint64_t raw() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace svs
