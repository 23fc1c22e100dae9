// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "sloshing_vessel_sim/core/hull/hydrostatics.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/waves/sea_state_params.hpp"

namespace svs {

void ScenarioConfig::validate(ConfigErrors& errors) const {
  errors.requireInRange("gravity", gravity_m_s2, 1.0, 30.0, "m/s^2");
  errors.requireAboveAtMost("simulation.duration", duration_s, 0.0, 1e6, "s");
  errors.requireAboveAtMost("simulation.time_step", time_step_s, 0.0, 1.0, "s");
  if (wave_probes_y_m.size() > 64)
    errors.add("output.wave_probes_y", "has " + std::to_string(wave_probes_y_m.size()) +
                                           " entries; at most 64 are allowed");
  if (std::isfinite(time_step_s) && time_step_s > 0) {
    errors.requireInRange("output.interval", output_interval_s, time_step_s, 1e4, "s");
    // The outer flow's step and memory relative to the hull (√(B_wp/g)): within
    // kMaxOuterTimeStepScale and kMaxMemoryLengthScale every case measured decays
    // (docs/stability_matrix.md); beyond the step the lid's own step grows. A hull that cannot be
    // built reports its own error.
    if (vessel.outer_flow_enabled && std::isfinite(gravity_m_s2) && gravity_m_s2 > 0) {
      double scale = 0.0;
      try {
        scale = uprightHydrostatics(HullSection(vessel.sea.hull)).froudeTime(gravity_m_s2);
      } catch (const std::exception&) {
      }
      // Only the hull's bounds: values outside the fixed ranges are already reported above.
      if (scale > 0.0 && time_step_s <= 1.0)
        errors.requireAboveAtMost(
            "simulation.time_step", time_step_s, 0.0, kMaxOuterTimeStepScale * scale,
            "s (with the outer flow, at most " + formatValue(kMaxOuterTimeStepScale) +
                " sqrt(B_wp/g) for this hull: at longer steps its free response grows, "
                "docs/stability_matrix.md)");
      const double memory = vessel.sea.outer.memory_length_s;
      if (scale > 0.0 && memory >= time_step_s && memory <= 1e5)
        errors.requireInRange("outer_flow.memory_length", memory, time_step_s,
                              kMaxMemoryLengthScale * scale,
                              "s (at most " + formatValue(kMaxMemoryLengthScale) +
                                  " sqrt(B_wp/g) for this hull, the longest measured stable; "
                                  "docs/stability_matrix.md)");
    }
  }
  for (std::size_t i = 0; i < wave_probes_y_m.size(); ++i)
    errors.requireInRange("output.wave_probes_y[" + std::to_string(i) + "]", wave_probes_y_m[i],
                          -1e4, 1e4, "m");
}

ScenarioConfig loadScenarioConfig(ParamSource& p) {
  ScenarioConfig c;
  ConfigErrors& errors = p.errors();
  c.gravity_m_s2 = p.getDouble("gravity", c.gravity_m_s2);
  c.duration_s = p.getDouble("simulation.duration", c.duration_s);
  c.time_step_s = p.getDouble("simulation.time_step", c.time_step_s);
  if (p.has("output.wave_probes_y")) c.wave_probes_y_m = p.getList("output.wave_probes_y");
  c.output_interval_s =
      p.getDouble("output.interval", c.time_step_s > 0 ? std::max(c.time_step_s, 0.05) : 0.05);
  SeaStateConfig wave_defaults;
  wave_defaults.gravity_m_s2 = c.gravity_m_s2;
  c.waves = loadSeaStateConfig(p, "waves", wave_defaults, errors);
  c.vessel = loadVesselScenario(p, c.gravity_m_s2, c.time_step_s, errors);
  c.validate(errors);
  for (const auto& key : p.unusedKeys())
    errors.add(key, "unknown key (misspelt, or not used by this version)");
  errors.throwIfAny();
  return c;
}

}  // namespace svs
