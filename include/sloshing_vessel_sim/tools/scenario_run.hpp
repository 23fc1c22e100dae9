// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// `vessel_sim run`: advances a scenario and writes DIR/timeseries.csv and DIR/summary.json
/// (written to temporary names and renamed at the end, so a failed run leaves no half-written
/// files). With tanks, the body moves as prescribed (`body.motion: prescribed`) or freely on
/// its moorings (`free`); the incident sea is recorded at the wave probes either way.
#pragma once

#include <ostream>
#include <string>

#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/tools/time_series.hpp"

namespace svs {

/// Returns the process exit code. `status` receives the live status line (rewritten in place
/// with a carriage return when `interactive`, else a line every few seconds); `out` the report.
/// With `record`, the rows written to timeseries.csv are also kept there (for `sweep`).
int runScenario(const ScenarioConfig& scenario, const std::string& out_dir, std::ostream& out,
                std::ostream& status, bool interactive, TimeSeries* record = nullptr);

}  // namespace svs
