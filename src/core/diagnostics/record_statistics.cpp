// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace svs {

double RecordStatistics::significant_height() const { return 4.0 * std::sqrt(variance); }

RecordStatistics computeRecordStatistics(const std::vector<double>& x, double dt_s) {
  RecordStatistics s;
  s.samples = x.size();
  if (x.empty()) return s;
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.variance = x.size() > 1 ? ss / static_cast<double>(x.size() - 1) : 0.0;
  const auto mm = std::minmax_element(x.begin(), x.end());
  s.min = *mm.first;
  s.max = *mm.second;
  // Up-crossing instants by linear interpolation between samples.
  double first = 0, last = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - s.mean, b = x[i] - s.mean;
    if (a < 0 && b >= 0) {
      const double t = (static_cast<double>(i - 1) + a / (a - b)) * dt_s;
      if (s.upcrossings == 0) first = t;
      last = t;
      ++s.upcrossings;
    }
  }
  if (s.upcrossings >= 2)
    s.zero_upcrossing_period_s = (last - first) / static_cast<double>(s.upcrossings - 1);
  return s;
}

}  // namespace svs
