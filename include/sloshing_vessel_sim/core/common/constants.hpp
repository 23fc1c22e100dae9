// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The mathematical and physical constants the core uses, one definition each.
#pragma once

namespace svs {

inline constexpr double kPi = 3.14159265358979323846;  ///< π
inline constexpr double kTwoPi = 2.0 * kPi;            ///< 2π (exact: a power-of-two multiple)
/// Standard gravity g_n [m/s²] (3rd CGPM, 1901): the default of every `gravity` setting.
inline constexpr double kStandardGravity = 9.80665;

}  // namespace svs
