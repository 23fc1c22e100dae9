// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Validation of the outer flow's settings: the one place their ranges are stated.
#include "sloshing_vessel_sim/core/outer/outer_flow_config.hpp"

#include <cmath>
#include <string>

namespace svs {
namespace {

// The two values a scenario sets from its own keys (simulation.time_step, gravity).
void validateStepAndGravity(const OuterFlowConfig& c, const std::string& p, ConfigErrors& e) {
  e.requireAboveAtMost(p + ".time_step", c.time_step_s, 0.0, 10.0, "s");
  e.requireInRange(p + ".gravity", c.gravity_m_s2, 0.1, 100.0, "m/s^2");
}

}  // namespace

void OuterFlowConfig::validate(const std::string& p, ConfigErrors& e) const {
  validateStepAndGravity(*this, p, e);
  validateSettings(p, e);
}

void OuterFlowConfig::validateSettings(const std::string& p, ConfigErrors& e) const {
  const bool step_valid = std::isfinite(time_step_s) && time_step_s > 0.0;
  e.requireInRange(p + ".memory_length", memory_length_s, step_valid ? time_step_s : 0.0, 1e5,
                   step_valid ? "s (at least the time step)" : "s");
  e.requireAboveAtMost(p + ".max_panel_length", max_panel_length_m, 0.0, 1e3, "m");
  e.requireInRange(p + ".panel_clustering", panel_clustering, 0.0, 1.0, "");
  e.requireInRange(p + ".max_panel_turn", max_panel_turn_rad, 0.0, 0.3, "rad");
  e.requireIntInRange(p + ".space_gauss_points", space_gauss_points, 1, 16);
  e.requireIntInRange(p + ".time_gauss_points", time_gauss_points, 1, 8);
  e.requireIntInRange(p + ".lid_time_gauss_points", lid_time_gauss_points, 1, 8);
  e.requireInRange(p + ".fine_kernel_time", fine_kernel_time_s, 0.0, 1e5, "s");
  e.requireInRange(p + ".density", density_kg_m3, 1.0, 20000.0, "kg/m^3");
  e.requireAboveAtMost(p + ".lid_fraction", lid_fraction, 0.0, 1.0, "");
  if (step_valid && std::isfinite(memory_length_s) && memory_length_s / time_step_s > 2e5)
    e.add(p + ".memory_length",
          "more than 200000 memory steps (" + formatValue(memory_length_s / time_step_s) + ")");
  if (memory_window != MemoryWindow::kNone && memory_window != MemoryWindow::kBohman)
    e.add(p + ".memory_window", "value " + std::to_string(static_cast<int>(memory_window)) +
                                    " is not one of none | bohman");
  if (hull_elements != HullElements::kConstant && hull_elements != HullElements::kQuadraticBspline)
    e.add(p + ".hull_elements", "value " + std::to_string(static_cast<int>(hull_elements)) +
                                    " is not one of constant | quadratic_bspline");
  switch (irregular_frequency_removal) {
    case IrregularFrequencyRemoval::kNone:
      break;
    case IrregularFrequencyRemoval::kExtendedLid:
      if (lid_panels != 0) e.requireIntInRange(p + ".lid_panels", lid_panels, 2, 1000);
      e.requireInRange(p + ".lid_point_depth_factor", lid_point_depth_factor, 0.25, 10.0, "");
      e.requireAboveAtMost(p + ".lid_frequency_factor", lid_frequency_factor, 0.0, 100.0, "");
      break;
    default:
      e.add(p + ".irregular_frequency_removal",
            "value " + std::to_string(static_cast<int>(irregular_frequency_removal)) +
                " is not one of none | extended_lid");
  }
}

void HullHydrodynamicsConfig::validate(const std::string& p, ConfigErrors& e) const {
  validateStepAndGravity(outer, p, e);
  validateSettings(p, e);
}

void HullHydrodynamicsConfig::validateSettings(const std::string& p, ConfigErrors& e) const {
  hull.validate("body.hull", e);
  outer.validateSettings(p, e);
  e.requireIntInRange(p + ".froude_krylov_gauss_points", froude_krylov_gauss_points, 1, 16);
  if (slow_position_period_s)
    e.requireInRange(p + ".slow_position_period", *slow_position_period_s, 0.0, 1e5, "s");
  if (second_order_loads) {
    if (memory_mode == OuterMemoryMode::kExact)
      e.add(p + ".second_order_loads",
            "true needs memory: mean_position (the exact memory mode integrates its own "
            "quadratic pressure on S(t))");
    if (outer.hull_elements != HullElements::kConstant)
      e.add(p + ".second_order_loads",
            "true needs hull_elements: constant (the loads use panel values of phi_S)");
    if (slow_position_period_s && *slow_position_period_s == 0.0)
      e.add(p + ".second_order_loads",
            "true needs slow_position_period > 0 (they expand the pressure about S_0 at the "
            "slow position, valid for wave-frequency displacements from it; held at the start "
            "a drifting body leaves that range)");
  }
}

}  // namespace svs
