// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The runner's current main job: synthesise the scenario's sea state, record the incident
/// elevation at the wave probes, print its statistics against the spectrum's, and write
/// DIR/timeseries.csv and DIR/summary.json (written to temporary names and renamed at the
/// end, so a failed run leaves no half-written files).
#pragma once

#include <ostream>
#include <string>

#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"

namespace svs {

/// Returns the process exit code. `status` receives the live status line (rewritten in place
/// with a carriage return when `interactive`, else a line every few seconds); `out` the report.
int runWaveScenario(const ScenarioConfig& scenario, const std::string& out_dir, std::ostream& out,
                    std::ostream& status, bool interactive);

}  // namespace svs
