// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include <gtest/gtest.h>

#include <cmath>

#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"

namespace svs {
namespace {

TEST(RecordStatistics, SineHasVarianceHalfAmplitudeSquaredAndItsPeriod) {
  const double a = 0.3, T = 1.7, dt = 0.01, mean = 0.25;
  std::vector<double> x;
  for (int i = 0; i < 100000; ++i) x.push_back(mean + a * std::sin(2 * M_PI * i * dt / T + 0.3));
  const RecordStatistics s = computeRecordStatistics(x, dt);
  EXPECT_NEAR(s.mean, mean, 1e-4);
  EXPECT_NEAR(s.variance, a * a / 2, 1e-4);
  EXPECT_NEAR(s.zero_upcrossing_period_s, T, 1e-5);
  EXPECT_NEAR(s.max, mean + a, 1e-4);
  EXPECT_NEAR(s.min, mean - a, 1e-4);
  EXPECT_NEAR(s.significant_height(), 4 * a / std::sqrt(2.0), 1e-3);
}

TEST(RecordStatistics, EmptyAndConstantRecords) {
  EXPECT_EQ(computeRecordStatistics({}, 0.1).samples, 0u);
  const RecordStatistics c = computeRecordStatistics({1.0, 1.0, 1.0}, 0.1);
  EXPECT_EQ(c.variance, 0.0);
  EXPECT_EQ(c.upcrossings, 0u);
  EXPECT_EQ(c.zero_upcrossing_period_s, 0.0);
}

}  // namespace
}  // namespace svs
