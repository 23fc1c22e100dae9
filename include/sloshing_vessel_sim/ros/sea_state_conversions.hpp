// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Conversions between core sea-state configs and sloshing_vessel_sim/SeaState messages.
#pragma once

#include <sloshing_vessel_sim/SeaState.h>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/waves/sea_state.hpp"

namespace svs_ros {

/// Builds a config from a request; fields the message does not carry (gravity, spectral
/// band, jitter, σa/σb) come from `base`. Problems (unknown type/spectrum names, ranges) are
/// appended to `errors` with keys `sea_state.<field>`.
svs::SeaStateConfig fromMsg(const sloshing_vessel_sim::SeaState& msg,
                            const svs::SeaStateConfig& base, svs::ConfigErrors& errors);

sloshing_vessel_sim::SeaState toMsg(const svs::SeaStateConfig& config);

}  // namespace svs_ros
