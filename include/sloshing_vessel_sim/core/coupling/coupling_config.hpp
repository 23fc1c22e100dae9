// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The coupler's settings (`coupling.*`, docs/method.md §7): a light header for the scenario.
#pragma once

#include <string>

#include "sloshing_vessel_sim/core/common/config_error.hpp"

namespace svs {

enum class CouplingMethod { kIsitimfb, kModeDecomposition };

bool parseCouplingMethod(const std::string& name, CouplingMethod* out);

struct CouplingConfig {
  CouplingMethod method = CouplingMethod::kModeDecomposition;
  double tolerance = 1e-10;         ///< ISITIMFB: |Δa| ≤ tol·(|a| + g) [-], (0, 1e-2]
  int max_iterations = 100;         ///< ISITIMFB iteration cap, [1, 10000]
  double initial_relaxation = 0.5;  ///< ISITIMFB first Aitken factor [-], (0, 1]
  bool cross_check = false;         ///< also solve by the other method, record the difference
  /// Threads of one stage: the tanks and the sea are evaluated concurrently (bit-identical to
  /// one thread); ≤ 0: one per core available (availableCores()), [0, 64].
  int threads = 0;
  void validate(const std::string& prefix, ConfigErrors& errors) const;
};

}  // namespace svs
