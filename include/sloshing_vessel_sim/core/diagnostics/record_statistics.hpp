// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Statistics of a sampled time record (wave elevation, motions).
#pragma once

#include <cstddef>
#include <vector>

namespace svs {

struct RecordStatistics {
  std::size_t samples = 0;
  double mean = 0;
  double variance = 0;  ///< sample variance about the mean
  double min = 0, max = 0;
  double zero_upcrossing_period_s = 0;  ///< mean time between up-crossings of the mean; 0 if < 2
  std::size_t upcrossings = 0;
  double significant_height() const;  ///< 4 σ
};

/// Statistics of x sampled every dt [s].
RecordStatistics computeRecordStatistics(const std::vector<double>& x, double dt_s);

}  // namespace svs
