// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The scenario: everything a run needs, read through a ParamSource so that the offline
/// runner (YAML) and the ROS node (parameter server) share one schema and one validation.
/// Keys are documented in docs/configuration.md.
#pragma once

#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/common/param_source.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_params.hpp"
#include "sloshing_vessel_sim/core/waves/sea_state.hpp"

namespace svs {

struct ScenarioConfig {
  double gravity_m_s2 = kStandardGravity;                ///< `gravity` [m/s²], [1, 30]
  double duration_s = 600.0;                    ///< `simulation.duration` [s], (0, 1e6]
  double time_step_s = 0.02;                    ///< `simulation.time_step` [s], (0, 1]
  std::vector<double> wave_probes_y_m = {0.0};  ///< `output.wave_probes_y` earth y [m]
  double output_interval_s = 0.05;              ///< `output.interval` [s], [time_step, 1e4]
  SeaStateConfig waves;                         ///< `waves.*`
  VesselScenario vessel;                        ///< `body.*`, `mooring.*`, `tanks[]`, ...

  void validate(ConfigErrors& errors) const;
};

/// Reads and validates every key. Unknown keys are errors. @throws ConfigError listing every
/// problem found (type errors, bad enum names, ranges, unknown keys).
ScenarioConfig loadScenarioConfig(ParamSource& params);

}  // namespace svs
