// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Sea-state synthesis: reproducibility, record statistics vs the spectrum, input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sloshing_vessel_sim/core/diagnostics/record_statistics.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"
#include "sloshing_vessel_sim/core/waves/portable_random.hpp"
#include "sloshing_vessel_sim/core/waves/sea_state.hpp"

namespace svs {
namespace {

SeaStateConfig irregular(std::uint64_t seed) {
  SeaStateConfig c;
  c.type = SeaStateType::kIrregular;
  c.spectrum.type = SpectrumType::kJonswap;
  c.spectrum.hs_m = 2.5;
  c.spectrum.tp_s = 9.0;
  c.spectrum.gamma = 3.3;
  c.components = 200;
  c.seed = seed;
  return c;
}

TEST(PortableRandom, EngineIsTheStandardsMt19937_64) {
  // [rand.predef]: the 10000th consecutive invocation of a default-constructed
  // mt19937_64 (seed 5489) produces 9981545732273789042.
  PortableRandom r(5489u);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = r.raw();
  EXPECT_EQ(x, 9981545732273789042ull);
}

TEST(PortableRandom, MapsTop53BitsToUnitInterval) {
  PortableRandom a(7u), b(7u);
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t w = a.raw();
    const double u = b.uniform01();
    EXPECT_EQ(u, static_cast<double>(w >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(SeaState, SameSeedGivesBitIdenticalComponents) {
  const WaveComponents a = synthesiseComponents(irregular(42)),
                       b = synthesiseComponents(irregular(42));
  ASSERT_EQ(a.size(), 200u);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.phase_rad.data(), b.phase_rad.data(), a.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.omega_rad_s.data(), b.omega_rad_s.data(), a.size() * sizeof(double)));
  EXPECT_EQ(0, std::memcmp(a.amplitude_m.data(), b.amplitude_m.data(), a.size() * sizeof(double)));
}

TEST(SeaState, DifferentSeedGivesDifferentSea) {
  const WaveComponents a = synthesiseComponents(irregular(1)),
                       b = synthesiseComponents(irregular(2));
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same += a.phase_rad[i] == b.phase_rad[i];
  EXPECT_EQ(same, 0);
  int same_omega = 0;
  for (std::size_t i = 0; i < a.size(); ++i) same_omega += a.omega_rad_s[i] == b.omega_rad_s[i];
  EXPECT_EQ(same_omega, 0);  // jitter differs too
}

TEST(SeaState, FirstPhasesArePinned) {
  // Pins the mapping seed -> phases: a platform or library change that alters the sea
  // for a given seed must fail here. Values: mt19937_64(seed 1); the first 200 words are
  // the jitters, words 201.. the phases, each (w >> 11)·2⁻⁵³·2π.
  PortableRandom r(1u);
  for (int i = 0; i < 200; ++i) r.raw();
  const WaveComponents c = synthesiseComponents(irregular(1));
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(c.phase_rad[static_cast<std::size_t>(i)],
              static_cast<double>(r.raw() >> 11) * 0x1.0p-53 * kTwoPi);
}

TEST(SeaState, ThreeHourRecordVarianceMatchesSpectrum) {
  SeaStateConfig c = irregular(3);
  c.ramp_time_s = 0.0;
  const WaveSpectrum spectrum(c.spectrum, c.gravity_m_s2);
  const double m0 = spectrum.moments().m0;
  const IncidentWaveField field(c, 0.0);
  const double dt = 0.5, duration = 3 * 3600.0;
  std::vector<double> eta;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(1), e;
  for (double t = 0; t < duration; t += dt) {
    field.elevation(y, t, &e);
    eta.push_back(e[0]);
  }
  const RecordStatistics rs = computeRecordStatistics(eta, dt);
  // Tz's reference is the synthesis band's m0/m2: the ω⁻⁵ tail beyond the band carries a
  // few % of m2 (docs/waves.md), which the components cannot reproduce.
  const double wp = spectrum.peakOmega();
  const double tz_band = spectrum.moments(c.omega_min_factor * wp, c.omega_max_factor * wp).tz();
  std::printf("[ MEASURED ] 3-h record: variance %.5f m^2 vs m0 %.5f m^2 (%+.2f %%); Tz %.3f s vs "
              "band %.3f s (%+.2f %%), full spectrum %.3f s\n",
              rs.variance, m0, 100 * (rs.variance / m0 - 1), rs.zero_upcrossing_period_s, tz_band,
              100 * (rs.zero_upcrossing_period_s / tz_band - 1), spectrum.moments().tz());
  EXPECT_NEAR(rs.variance / m0, 1.0, 0.05);
  EXPECT_NEAR(rs.zero_upcrossing_period_s / tz_band, 1.0, 0.03);
}

TEST(SeaState, RegularWaveComponent) {
  SeaStateConfig c;
  c.type = SeaStateType::kRegular;
  c.height_m = 0.1;
  c.period_s = 2.0;
  const WaveComponents w = synthesiseComponents(c);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_DOUBLE_EQ(w.amplitude_m[0], 0.05);
  EXPECT_DOUBLE_EQ(w.omega_rad_s[0], M_PI);
  EXPECT_DOUBLE_EQ(w.wavenumber_rad_m[0], M_PI * M_PI / c.gravity_m_s2);
}

TEST(SeaState, RejectsBadInputsWithEveryErrorListed) {
  SeaStateConfig c;
  c.type = SeaStateType::kRegular;
  c.height_m = 0.5;  // T = 1 s: lambda = 1.561 m, H/lambda = 0.32 > 1/7
  c.period_s = 1.0;
  c.direction = 2;
  c.ramp_time_s = -1.0;
  ConfigErrors e;
  c.validate("waves", e);
  ASSERT_EQ(e.messages().size(), 3u);
  EXPECT_EQ(e.messages()[0], "waves.direction: value 2 must be +1 (towards +y) or -1 (towards -y)");
  EXPECT_EQ(e.messages()[1], "waves.ramp_time: value -1 is outside the allowed range [0, 10000] s");
  EXPECT_NE(e.messages()[2].find("waves.height: value 0.5 m gives steepness H/lambda = 0.32"),
            std::string::npos)
      << e.messages()[2];
  EXPECT_NE(e.messages()[2].find("above the breaking limit 1/7"), std::string::npos);
  try {
    synthesiseComponents(c);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& err) {
    EXPECT_EQ(err.errors().size(), 3u);
  }

  SeaStateConfig i = irregular(1);
  i.components = 5;
  i.jitter = 1.5;
  i.spectrum.hs_m = std::nan("");
  ConfigErrors ie;
  i.validate("waves", ie);
  ASSERT_EQ(ie.messages().size(), 3u);
  EXPECT_EQ(ie.messages()[0], "waves.hs: value nan is outside the allowed range (0, 30] m");
  EXPECT_EQ(ie.messages()[1], "waves.components: value 5 is outside the allowed range [20, 5000]");
  EXPECT_EQ(ie.messages()[2], "waves.jitter: value 1.5 is outside the allowed range [0, 0.99]");

  SeaStateConfig steep = irregular(1);
  steep.spectrum.hs_m = 20.0;
  steep.spectrum.tp_s = 8.0;  // lambda_p = 99.9 m: Hs/lambda_p = 0.2
  ConfigErrors se;
  steep.validate("waves", se);
  ASSERT_EQ(se.messages().size(), 1u);
  EXPECT_NE(se.messages()[0].find("waves.hs: value 20 m gives steepness Hs/lambda_p"),
            std::string::npos);
}

TEST(SeaState, WarnsBeyondLinearSteepness) {
  SeaStateConfig c;
  c.type = SeaStateType::kRegular;
  c.height_m = 0.2;
  c.period_s = 1.3;  // lambda 2.64 m: H/lambda = 0.076 > 1/20
  ConfigErrors e;
  c.validate("waves", e);
  EXPECT_TRUE(e.empty());
  ASSERT_EQ(c.warnings("waves").size(), 1u);
  c.height_m = 0.05;
  EXPECT_TRUE(c.warnings("waves").empty());
}

}  // namespace
}  // namespace svs
