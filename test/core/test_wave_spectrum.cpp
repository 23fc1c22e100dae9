// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Spectra against closed forms (Pierson–Moskowitz family) and DNV-RP-C205 (JONSWAP).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/waves/wave_spectrum.hpp"

namespace svs {
namespace {

constexpr double kG = 9.80665;

SpectrumConfig jonswap(double hs, double tp, double gamma) {
  SpectrumConfig c;
  c.type = SpectrumType::kJonswap;
  c.hs_m = hs;
  c.tp_s = tp;
  c.gamma = gamma;
  return c;
}

// Two-parameter PM/Bretschneider moments in closed form:
// m_n = (Hs²/16) ωp^n (5/4)^{n/4} Γ(1 − n/4)   (substitute x = 5/4 (ωp/ω)⁴).
double pmMoment(double hs, double wp, int n) {
  return hs * hs / 16.0 * std::pow(wp, n) * std::pow(1.25, n / 4.0) * std::tgamma(1.0 - n / 4.0);
}

TEST(WaveSpectrum, BretschneiderMomentsMatchClosedForm) {
  SpectrumConfig c;
  c.type = SpectrumType::kBretschneider;
  c.hs_m = 3.0;
  c.tp_s = 9.0;
  const WaveSpectrum s(c, kG);
  const double wp = 2 * kPi / c.tp_s;
  const SpectralMoments m = s.moments();
  EXPECT_NEAR(m.m0 / pmMoment(3.0, wp, 0), 1.0, 1e-7);
  EXPECT_NEAR(m.m1 / pmMoment(3.0, wp, 1), 1.0, 1e-7);
  EXPECT_NEAR(m.m2 / pmMoment(3.0, wp, 2), 1.0, 1e-7);
  // T1/Tp = 1/((5/4)^{1/4} Γ(3/4)) = 0.7718..., Tz/Tp = 1/√((5/4)^{1/2} √π) = 0.7104...
  EXPECT_NEAR(m.t1() / c.tp_s, 1.0 / (std::pow(1.25, 0.25) * std::tgamma(0.75)), 1e-7);
  EXPECT_NEAR(m.tz() / c.tp_s, 1.0 / std::sqrt(std::sqrt(1.25) * std::sqrt(kPi)), 1e-7);
  EXPECT_NEAR(m.hm0(), 3.0, 3.0 * 1e-7);
}

TEST(WaveSpectrum, PiersonMoskowitzIsTheClassicalWindSeaForm) {
  // Original PM (1964): S = α g² ω⁻⁵ exp(−β (g/(U ω))⁴), α = 0.0081, β = 0.74, with
  // Hs = 2√(α/β) U²/g. Our one-parameter form takes only Hs.
  const double U = 12.0, alpha = 0.0081, beta = 0.74;
  SpectrumConfig c;
  c.type = SpectrumType::kPiersonMoskowitz;
  c.hs_m = 2.0 * std::sqrt(alpha / beta) * U * U / kG;
  const WaveSpectrum s(c, kG);
  for (double w : {0.3, 0.5, 0.62, 0.8, 1.2, 2.0}) {
    const double ref =
        alpha * kG * kG * std::pow(w, -5) * std::exp(-beta * std::pow(kG / (U * w), 4));
    EXPECT_NEAR(s.density(w) / ref, 1.0, 2e-3) << "omega " << w;
  }
}

TEST(WaveSpectrum, JonswapGammaOneIsBretschneider) {
  SpectrumConfig b;
  b.type = SpectrumType::kBretschneider;
  b.hs_m = 2.0;
  b.tp_s = 8.0;
  const WaveSpectrum sb(b, kG), sj(jonswap(2.0, 8.0, 1.0), kG);
  for (double w = 0.3; w < 3.0; w += 0.1) EXPECT_NEAR(sj.density(w), sb.density(w), 1e-12);
}

TEST(WaveSpectrum, JonswapHm0EqualsHsAndMatchesDnvNormalisation) {
  for (double gamma = 1.0; gamma <= 7.0; gamma += 0.5) {
    const WaveSpectrum s(jonswap(4.0, 10.0, gamma), kG);
    // Independent check of Hm0: plain trapezoid rule on a fine uniform grid.
    double m0 = 0.0;
    const double dw = 1e-4;
    for (double w = dw; w < 20.0; w += dw) m0 += s.density(w) * dw;
    EXPECT_NEAR(4.0 * std::sqrt(m0) / 4.0, 1.0, 0.01) << "gamma " << gamma;
    // DNV-RP-C205 (3.5.5.2): A_γ = 1 − 0.287 ln γ approximates the normalisation.
    EXPECT_NEAR(s.normalisation() / (1.0 - 0.287 * std::log(gamma)), 1.0, 0.03) << gamma;
  }
}

TEST(WaveSpectrum, JonswapPeriodsMatchDnvFits) {
  std::printf("[ MEASURED ] %6s %10s %10s %10s %10s\n", "gamma", "Tz/Tp", "DNV", "T1/Tp", "DNV");
  for (double gamma : {1.0, 3.3, 5.0}) {
    const WaveSpectrum s(jonswap(4.0, 10.0, gamma), kG);
    const SpectralMoments m = s.moments();
    // DNV-RP-C205 (3.5.5.4): fits valid for 1 <= γ < 7.
    const double g = gamma;
    const double tz_dnv = 0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g;
    const double t1_dnv = 0.7303 + 0.04936 * g - 0.006556 * g * g + 0.0003610 * g * g * g;
    std::printf("[ MEASURED ] %6.2f %10.4f %10.4f %10.4f %10.4f\n", gamma, m.tz() / 10.0, tz_dnv,
                m.t1() / 10.0, t1_dnv);
    EXPECT_NEAR(m.tz() / 10.0, tz_dnv, 0.005 * tz_dnv) << "gamma " << gamma;
    EXPECT_NEAR(m.t1() / 10.0, t1_dnv, 0.005 * t1_dnv) << "gamma " << gamma;
  }
}

TEST(WaveSpectrum, TableMomentsAreExactForPiecewiseLinear) {
  SpectrumConfig c;
  c.type = SpectrumType::kTable;
  c.table_omega_rad_s = {0.5, 1.0, 1.5};
  c.table_s_m2s = {0.0, 2.0, 0.0};  // triangle: m0 = 1, m1 = 1 (symmetric about 1)
  const WaveSpectrum s(c, kG);
  const SpectralMoments m = s.moments();
  EXPECT_NEAR(m.m0, 1.0, 1e-13);
  EXPECT_NEAR(m.m1, 1.0, 1e-13);
  // m2 = ∫ ω² S: triangle about 1 with half-width 0.5: 1 + variance = 1 + 0.5²/6.
  EXPECT_NEAR(m.m2, 1.0 + 0.25 / 6.0, 1e-13);
  EXPECT_DOUBLE_EQ(s.peakOmega(), 1.0);
  EXPECT_EQ(s.density(0.4), 0.0);
  EXPECT_DOUBLE_EQ(s.density(0.75), 1.0);
}

TEST(WaveSpectrum, RejectsBadInputsNamingFieldValueAndRange) {
  SpectrumConfig c = jonswap(-1.0, std::nan(""), 12.0);
  ConfigErrors e;
  c.validate("waves", e);
  ASSERT_EQ(e.messages().size(), 3u);
  EXPECT_EQ(e.messages()[0], "waves.hs: value -1 is outside the allowed range (0, 30] m");
  EXPECT_EQ(e.messages()[1], "waves.tp: value nan is outside the allowed range (0, 30] s");
  EXPECT_EQ(e.messages()[2], "waves.gamma: value 12 is outside the allowed range [1, 10]");
  EXPECT_THROW(WaveSpectrum(c, kG), ConfigError);

  SpectrumConfig t;
  t.type = SpectrumType::kTable;
  t.table_omega_rad_s = {1.0, 0.5, 2.0};
  t.table_s_m2s = {1.0, 1.0, -1.0};
  ConfigErrors te;
  t.validate("waves", te);
  ASSERT_EQ(te.messages().size(), 2u);
  EXPECT_NE(te.messages()[0].find("waves.table[1]"), std::string::npos);
  EXPECT_NE(te.messages()[1].find("waves.table[2]: S -1"), std::string::npos);
}

}  // namespace
}  // namespace svs
