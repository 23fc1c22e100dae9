// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// `vessel_sim hydro`: the section's frequency-domain coefficients from its own time-domain
/// outer flow (hydrodynamicCoefficients(): forced sway, heave and roll, and the fixed section
/// in regular waves) at a list of wave periods -> DIR/hydro.csv, one row per period:
///
///   period, omega, a22 a23 a24 a32 a33 a34 a42 a43 a44, b22 … b44,
///   F2_abs F2_phase F3_abs F3_phase F4_abs F4_phase
///
/// (2 sway, 3 heave, 4 roll about the body origin o; a_jk, b_jk the load j per motion k, per
/// metre of section; F_j the excitation per metre of wave amplitude, phase in rad of
/// F e^{iωt} against the wave elevation at y = 0; the wave direction is `waves.direction`).
/// The scenario's `body.hull`, `outer_flow.*` and `simulation.time_step` define the model;
/// `outer_flow.enabled` must be true. With `outer_flow.memory: exact` (and
/// `irregular_frequency_removal: none`) a_jk and b_jk come from forced runs of the body-exact
/// mode (exactRadiationImpedance()) at the requested amplitudes, the first harmonic of the load
/// over that of the motion; F_j is the fixed body's, the same in both modes.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace svs {

struct HydroTableRequest {
  std::string scenario_path;
  std::vector<std::string> overrides;  ///< --set, applied before the model is built
  std::vector<std::string> periods;    ///< wave periods [s] (YAML scalars)
  int jobs = 0;                        ///< worker threads; 0 = all cores
  /// "Y,Z,R": forced sway and heave amplitudes [m] and roll [rad], each in (0, 100] (roll
  /// (0, 1]); required with outer_flow.memory: exact, refused otherwise.
  std::string amplitudes;
  std::string out_dir = "out/hydro";
};

/// Validates the scenario and every period first (exit 2 listing every error, nothing
/// written), builds the outer-flow model once, then runs the periods in parallel. Returns the
/// process exit code.
int runHydroTable(const HydroTableRequest& request, std::ostream& out, std::ostream& status);

}  // namespace svs
