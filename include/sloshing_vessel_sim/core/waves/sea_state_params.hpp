// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Reads a SeaStateConfig from a ParamSource (scenario YAML or ROS parameters).
/// Keys (all under `prefix`, default "waves"; docs/configuration.md):
///   type, direction, ramp_time, height, period, phase, spectrum, hs, tp, gamma, sigma_a,
///   sigma_b, table, components, seed, omega_min_factor, omega_max_factor, jitter.
#pragma once

#include <string>

#include "sloshing_vessel_sim/core/common/param_source.hpp"
#include "sloshing_vessel_sim/core/waves/sea_state.hpp"

namespace svs {

/// Reads every key (absent keys keep `defaults`' values) and validates; all problems are
/// appended to `errors` (type errors, unknown enum names, out-of-range values).
SeaStateConfig loadSeaStateConfig(ParamSource& params, const std::string& prefix,
                                  const SeaStateConfig& defaults, ConfigErrors& errors);

}  // namespace svs
