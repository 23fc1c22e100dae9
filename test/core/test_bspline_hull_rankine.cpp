// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Quadratic B-spline Rankine problem on the hull (docs/outer_flow.md §10): the exact span
// moments against the constant-panel integrals (partition of unity) and dense quadrature, and the
// convergence of the box's A∞ against the constant panels.
#include "sloshing_vessel_sim/core/outer/bspline_hull_rankine.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/outer/hydrodynamic_coefficients.hpp"

#include <gtest/gtest.h>

#include "reference_gauss_legendre.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace svs {
namespace {

constexpr double kRho = 1025.0;

std::vector<Eigen::Vector2d> box() { return {{1.0, 0.0}, {1.0, -1.0}, {-1.0, -1.0}, {-1.0, 0.0}}; }

OuterPanels boxPanels(int n, double clustering) {
  OuterFlowConfig c;
  c.max_panel_length_m = 4.0 / n;
  c.panel_clustering = clustering;
  return makeOuterPanels(box(), c);
}

TEST(BsplineHullRankine, SpanMomentsMatchQuadrature) {
  // Closed-form moments against composite Gauss–Legendre (split at x = 0 for v = 0, where
  // ln|x| is integrable; 400 cells of 8 points, graded towards the split).
  struct Case {
    double x1, x2, v;
  };
  for (const Case& c : {Case{-0.3, 0.7, 0.2}, Case{0.5, 2.0, -0.4}, Case{-2.0, -0.1, 0.05},
                        Case{-0.25, 0.75, 0.0}, Case{0.1, 0.6, 0.0}, Case{3.0, 3.2, 1.5}}) {
    const RankineSpanMoments m = rankineSpanMoments(c.x1, c.x2, c.v);
    const test::ReferenceGaussLegendre gl(8);  // the tests' own Newton-iterated rule
    double s[3] = {0, 0, 0}, d[3] = {0, 0, 0};
    auto cellSum = [&](double a, double b, double sign) {
      for (int g = 0; g < 8; ++g) {
        const double xg = gl.x[static_cast<std::size_t>(g)], wg = gl.w[static_cast<std::size_t>(g)];
        const double x = 0.5 * (a + b) + 0.5 * (b - a) * xg, w = sign * 0.5 * (b - a) * wg;
        const double r2 = x * x + c.v * c.v;
        for (int k = 0; k < 3; ++k) {
          s[k] += w * std::pow(x, k) * 0.5 * std::log(r2);
          d[k] += w * std::pow(x, k) * (-c.v / r2);
        }
      }
    };
    // Geometric grading towards x = 0 where it lies inside (the log singularity for v = 0,
    // the near-singularity for small v).
    // ∫_a^b, a the end at the singular point (a > b allowed: the integral changes sign).
    auto graded = [&](double a, double b, double sign) {
      const int cells = 400;
      for (int q = 0; q < cells; ++q) {
        const double f0 = std::pow(static_cast<double>(q) / cells, 4.0),
                     f1 = std::pow(static_cast<double>(q + 1) / cells, 4.0);
        cellSum(a + f0 * (b - a), a + f1 * (b - a), sign);
      }
    };
    if (c.x1 < 0.0 && c.x2 > 0.0) {
      graded(0.0, c.x2, 1.0);   // ∫_0^{x2}
      graded(0.0, c.x1, -1.0);  // − ∫_0^{x1} = ∫_{x1}^0
    } else if (c.x2 <= 0.0) {
      graded(c.x2, c.x1, -1.0);  // nearest end to x = 0 first
    } else {
      graded(c.x1, c.x2, 1.0);
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m.source[k], s[k], 1e-11) << c.x1 << " " << c.x2 << " " << c.v << " k " << k;
      EXPECT_NEAR(m.dipole[k], d[k], 1e-11) << c.x1 << " " << c.x2 << " " << c.v << " k " << k;
    }
  }
}

TEST(BsplineHullRankine, SpanMomentsMatchTheConstantPanelIntegralsAndQuadrature) {
  const OuterPanels p = boxPanels(12, 0.5);
  const BsplineHullBasis b = bsplineHullBasis(p);
  EXPECT_EQ(b.unknowns, p.size() + 2 * 3);  // three segments, n + 2 functions each
  // Partition of unity: Σ_m B_m = 1, so the row sums are the constant-panel integrals of G0
  // and ∂G0/∂n over the whole contour (integrateRankinePanel, exact), and B(P) sums to 1.
  for (int i = 0; i < b.unknowns; ++i) {
    const Eigen::Vector2d x = b.collocation.col(i), xi(x.x(), -x.y());
    double s = 0.0, d = 0.0;
    for (int j = 0; j < p.size(); ++j) {
      const Eigen::Vector2d a = p.start_E.col(j), e = p.end_E.col(j), n = p.normal_E.col(j);
      const bool on = std::abs((x - a).dot(n)) < 1e-12;
      const RankinePanelIntegrals direct = integrateRankinePanel(x, a, e, n, on);
      const RankinePanelIntegrals image = integrateRankinePanel(xi, a, e, n, false);
      s += direct.source - image.source;
      d += direct.dipole - image.dipole;
    }
    EXPECT_NEAR(b.values.row(i).sum(), 1.0, 1e-13) << i;
    EXPECT_NEAR(b.source.row(i).sum(), s, 1e-12) << i;
    EXPECT_NEAR(b.lhs.row(i).sum(), 3.14159265358979323846 - d, 1e-12) << i;
  }
  // The first moments through the linear-reproduction identity Σ_m ξ_m B_m(σ) = σ (ξ_m the
  // Greville abscissae) on the bottom segment: Σ_m ξ_m S_im = ∫ σ G0 dσ, against a
  // 20000-point midpoint sum.
  const int i = 0;  // the first collocation point (on the +y side)
  const Eigen::Vector2d x = b.collocation.col(i), xi(x.x(), -x.y());
  // Bottom segment: from (1, −1) to (−1, −1), panels between those corners.
  int first = -1, last = -1;
  for (int j = 0; j < p.size(); ++j)
    if (std::abs(p.start_E(1, j) + 1.0) < 1e-12 && std::abs(p.end_E(1, j) + 1.0) < 1e-12) {
      if (first < 0) first = j;
      last = j;
    }
  ASSERT_GE(first, 0);
  const int spans = last - first + 1;
  // Its basis columns: after the first segment's functions.
  const int seg0 = first + 2;  // first segment: `first` spans → first + 2 functions
  std::vector<double> knots{0, 0, 0};
  double acc = 0.0;
  for (int j = first; j <= last; ++j) knots.push_back(acc += p.length_m(j));
  knots.push_back(acc);
  knots.push_back(acc);
  double identity = 0.0;
  for (int m = 0; m < spans + 2; ++m)
    identity += 0.5 * (knots[m + 1] + knots[m + 2]) * b.source(i, seg0 + m);
  double quad = 0.0;
  const int nq = 20000;
  for (int q = 0; q < nq; ++q) {
    const double sg = (q + 0.5) * acc / nq;
    const Eigen::Vector2d y(1.0 - sg, -1.0);
    quad += sg * (std::log((y - x).norm()) - std::log((y - xi).norm())) * acc / nq;
  }
  std::printf("[ MEASURED ] linear reproduction on the bottom: moments %.12f, midpoint sum %.12f\n",
              identity, quad);
  EXPECT_NEAR(identity, quad, 1e-8 * std::abs(quad));
}

TEST(BsplineHullRankine, BoxAddedMassConvergesFasterThanConstantPanels) {
  // A∞ of the box B/T = 2 (exact geometry: straight sides) with cosine-clustered panels.
  // Reference: the B-spline result on 640 panels. The constant panels on 1280 (a second
  // method) agree with it to their own error there (≈ 6e-6 in a33 and a22, 2.4e-5 in a44 by
  // their convergence), below every B-spline error asserted here but the last one.
  const Eigen::Matrix3d ref = bsplineRankineAddedMass(boxPanels(640, 1.0), kRho);
  const Eigen::Matrix3d ref_c = rankineAddedMass(boxPanels(1280, 1.0), kRho);
  std::printf("[ MEASURED ] references: constant 1280 / B-spline 640 − 1: a22 %.2e, a33 %.2e, "
              "a44 %.2e\n",
              ref_c(0, 0) / ref(0, 0) - 1, ref_c(1, 1) / ref(1, 1) - 1, ref_c(2, 2) / ref(2, 2) - 1);
  EXPECT_NEAR(ref_c(0, 0) / ref(0, 0), 1.0, 1e-5);
  EXPECT_NEAR(ref_c(1, 1) / ref(1, 1), 1.0, 1e-5);
  EXPECT_NEAR(ref_c(2, 2) / ref(2, 2), 1.0, 5e-5);
  double prev_b = 0.0;
  for (int n : {20, 40, 80, 160}) {
    const OuterPanels p = boxPanels(n, 1.0);
    int nb = 0;
    const Eigen::Matrix3d ab = bsplineRankineAddedMass(p, kRho, &nb);
    const Eigen::Matrix3d ac = rankineAddedMass(p, kRho);
    const double eb = std::abs(ab(1, 1) / ref(1, 1) - 1), ec = std::abs(ac(1, 1) / ref(1, 1) - 1);
    const double eb22 = std::abs(ab(0, 0) / ref(0, 0) - 1), ec22 = std::abs(ac(0, 0) / ref(0, 0) - 1);
    std::printf("[ MEASURED ] box A_inf, %3d panels: a33 error constant %.2e, B-spline (%d "
                "unknowns) %.2e; a22 %.2e vs %.2e\n",
                p.size(), ec, nb, eb, ec22, eb22);
    if (n == 40) {
      EXPECT_LT(eb, 0.1 * ec);
      EXPECT_LT(eb22, 0.1 * ec22);
    }
    if (prev_b > 0.0) {
      const double order = std::log2(prev_b / eb);
      std::printf("[ MEASURED ]   observed order (a33, B-spline) %.2f\n", order);
      EXPECT_GT(order, 2.3);
    }
    prev_b = eb;
    // Symmetric section: no sway–heave coupling.
    EXPECT_LT(std::abs(ab(0, 1)), 1e-9 * ab(1, 1));
  }
}

TEST(BsplineHullRankine, ATurningLimitKeepsACurvedHullOneSegment) {
  // A semicircle of radius 1 as a box hull (B 2, T 1, bilge radius 1, 256 chords per quarter):
  // heave A∞ = ρπ/2 (half the circle's in infinite fluid, φ = 0 on z = 0). On 8 panels of
  // 22.5° every node turns past the 20° corner rule, so the B-splines break into 8 segments;
  // with the 0.175 rad limit the contour gets 18 panels and one segment (N + 2 unknowns), and
  // what is left is the inscribed polygon's geometry, bounded by its area deficit θ²/6 per
  // chord angle θ.
  HullConfig hull;
  hull.breadth_m = 2.0;
  hull.draught_m = 1.0;
  hull.depth_m = 2.0;
  hull.bilge_radius_m = 1.0;
  hull.bilge_segments = 256;
  const HullSection section(hull);
  OuterFlowConfig c;
  c.max_panel_length_m = uprightWettedLength(section) / 8;
  c.panel_clustering = 0.0;
  const double exact = kRho * kPi / 2;
  int nb_plain = 0, nb_limited = 0;
  const OuterPanels plain = makeOuterPanels(meanContour(section, c), c);
  const double e_plain = bsplineRankineAddedMass(plain, kRho, &nb_plain)(1, 1) / exact - 1;
  c.max_panel_turn_rad = 0.175;
  const OuterPanels limited = makeOuterPanels(meanContour(section, c), c);
  const double e_limited = bsplineRankineAddedMass(limited, kRho, &nb_limited)(1, 1) / exact - 1;
  const double e_constant = rankineAddedMass(limited, kRho)(1, 1) / exact - 1;
  std::printf(
      "[ MEASURED ] semicircle heave A_inf: %d panels, %d unknowns: %+.2e; with the turn "
      "limit %d panels, %d unknowns: %+.2e (constant panels %+.2e)\n",
      plain.size(), nb_plain, e_plain, limited.size(), nb_limited, e_limited, e_constant);
  EXPECT_EQ(plain.size(), 8);
  EXPECT_EQ(nb_plain, 8 * 3);  // a segment per panel
  EXPECT_EQ(limited.size(), 18);
  EXPECT_EQ(nb_limited, 18 + 2);
  const double theta = kPi / limited.size();
  EXPECT_LT(std::abs(e_limited), theta * theta / 6);
  EXPECT_GT(std::abs(e_plain), 2 * std::abs(e_limited));
}

TEST(BsplineHullRankine, TimeDomainRadiationConvergesFasterThanConstantPanels) {
  // outer_flow.hull_elements: quadratic_bspline in the time-domain model: forced heave, sway
  // and roll of the box B/T = 2 at ω²B/2g = 0.49 (Δt = 0.05 s, 10 s of memory, cosine
  // clustering, no lid). Reference: the B-spline model on 80 panels; the constant panels
  // extrapolated from 40 and 80 panels (Richardson with their observed order) are the second
  // method. Roll (about the waterline centre, normalised by ρBT·B²) is where the corners matter
  // most: the reason the vessel default on sharp boxes is B-splines (docs/outer_flow.md §10).
  const double w = 2.19, rho_bt = kRho * 2.0, rho_btb2 = rho_bt * 4.0;
  auto coefficients = [&](int n, HullElements el) {
    OuterFlowConfig c;
    c.time_step_s = 0.05;
    c.memory_length_s = 10.0;
    c.max_panel_length_m = 4.0 / n;
    c.panel_clustering = 1.0;
    c.fine_kernel_time_s = 1.0;
    c.density_kg_m3 = kRho;
    c.hull_elements = el;
    const auto m = std::make_shared<const OuterFlowModel>(c, box());
    const std::complex<double> zh = radiationImpedance(m, 1, w)[1], zs = radiationImpedance(m, 0, w)[0],
                               zr = radiationImpedance(m, 2, w)[2];
    Eigen::Matrix<double, 6, 1> v;
    v << zh.real() / (w * w * rho_bt), -zh.imag() / (w * rho_bt * w), zs.real() / (w * w * rho_bt),
        -zs.imag() / (w * rho_bt * w), zr.real() / (w * w * rho_btb2), -zr.imag() / (w * rho_btb2 * w);
    return v;
  };
  const Eigen::Matrix<double, 6, 1> b20 = coefficients(20, HullElements::kQuadraticBspline),
                        b40 = coefficients(40, HullElements::kQuadraticBspline),
                        b80 = coefficients(80, HullElements::kQuadraticBspline),
                        c20 = coefficients(20, HullElements::kConstant),
                        c40 = coefficients(40, HullElements::kConstant),
                        c80 = coefficients(80, HullElements::kConstant);
  const char* names[6] = {"a33", "b33", "a22", "b22", "a44", "b44"};
  for (int k = 0; k < 6; ++k) {
    const double p_c = std::log2((c20[k] - c40[k]) / (c40[k] - c80[k]));
    const double c_inf = c80[k] - (c40[k] - c80[k]) / (std::pow(2.0, p_c) - 1.0);
    const double p_b = std::log2((b20[k] - b40[k]) / (b40[k] - b80[k]));
    std::printf("[ MEASURED ] %s/(rho B T [B^2] [w]): B-spline 20/40/80 panels %.6f %.6f %.6f (order "
                "%.2f); constant %.6f %.6f %.6f (order %.2f, extrapolated %.6f); errors at 20 "
                "panels: B-spline %+.3f%%, constant %+.3f%%\n",
                names[k], b20[k], b40[k], b80[k], p_b, c20[k], c40[k], c80[k], p_c, c_inf,
                100 * (b20[k] / b80[k] - 1), 100 * (c20[k] / b80[k] - 1));
    if (k < 4) {
      EXPECT_NEAR(b80[k] / c_inf, 1.0, 5e-4) << names[k];    // two methods, one limit
      EXPECT_NEAR(b20[k] / b80[k], 1.0, 2.5e-3) << names[k];  // 20 B-spline panels: < 0.25 %
    } else {
      // Roll converges more slowly for both (measured: constant order ≈ 1.5–1.8, so their
      // extrapolation carries ~0.1 % of uncertainty; B-spline 20 panels +0.4–0.5 %): the two
      // limits agree to 0.1–0.18 %, and at the default 40 spans B-splines are within 0.08 %.
      EXPECT_NEAR(b80[k] / c_inf, 1.0, 2e-3) << names[k];
      EXPECT_NEAR(b40[k] / b80[k], 1.0, 2e-3) << names[k];
    }
    EXPECT_GT(std::abs(c20[k] / b80[k] - 1), 4.0 * std::abs(b20[k] / b80[k] - 1)) << names[k];
  }
}

}  // namespace
}  // namespace svs
