// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Tests of the 2-D transient free-surface Green function against independent references:
// direct quadrature of the k-integral (4.2), finite differences, the power series (4.9) in
// long double, the linear free-surface condition with the Rankine part, and the large-time
// asymptotics (docs/transient_green_function.md §7).
#include "sloshing_vessel_sim/core/bem/transient_green_function.hpp"

#include <gtest/gtest.h>

#include "reference_gauss_legendre.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <vector>

namespace svs {
namespace {

constexpr double kG = 9.80665;

// ---------------------------------------------------------------------------------------------
// Reference 1: composite 20-point Gauss–Legendre quadrature of (4.2) with k = u²:
//   F   = −4√g ∫ sin(au) e^{−Au²} cos(Bu²) du,     F_t = −4g ∫ u cos(au) e^{−Au²} cos(Bu²) du,
//   F_z = −4√g ∫ u² sin(au) e^{−Au²} cos(Bu²) du,  F_y = +4√g ∫ u² sin(au) e^{−Au²} sin(Bu²) du,
// a = √g t, truncated where e^{−Au²} < e^{−50}, panels short enough that the phase
// au + Bu² advances by at most 1.5 rad per panel. Only valid for A > 0.
struct QuadResult {
  double F, Ft, Fz, Fy;
  double F_abs;  // 4√g ∫ |integrand of F|: the conditioning scale of the cancellation
};

QuadResult quadrature(double dy, double depth_sum, double t, double g = kG) {
  static const test::ReferenceGaussLegendre gl(20);
  const double A = -depth_sum, B = dy, a = std::sqrt(g) * t;
  const double U = std::sqrt(50.0 / A);
  const double max_rate = a + 2.0 * std::abs(B) * U + 2.0 * std::sqrt(A);
  const long n_panels = std::max(200L, static_cast<long>(std::ceil(U * max_rate / 1.5)));
  const double h = U / static_cast<double>(n_panels);
  long double sF = 0, sFt = 0, sFz = 0, sFy = 0, sAbs = 0;
  for (long p = 0; p < n_panels; ++p) {
    const double u0 = p * h;
    for (int i = 0; i < 20; ++i) {
      const double u = u0 + 0.5 * h * (1.0 + gl.x[i]);
      const double wt = 0.5 * h * gl.w[i];
      const double e = std::exp(-A * u * u);
      const double su = std::sin(a * u), cu = std::cos(a * u);
      const double cb = std::cos(B * u * u), sb = std::sin(B * u * u);
      sF += wt * su * e * cb;
      sFt += wt * u * cu * e * cb;
      sFz += wt * u * u * su * e * cb;
      sFy += wt * u * u * su * e * sb;
      sAbs += wt * std::abs(su * e * cb);
    }
  }
  const double sg = std::sqrt(g);
  return {static_cast<double>(-4.0L * sg * sF), static_cast<double>(-4.0L * g * sFt),
          static_cast<double>(-4.0L * sg * sFz), static_cast<double>(4.0L * sg * sFy),
          static_cast<double>(4.0L * sg * sAbs)};
}

// Reference 2: the power series (4.9), F = −4√(g/r₁) Re Σ (−1)^n 2^n (β/2)^{2n+1}/(2n+1)!!
// ŵ^{−n−1}, ŵ = w/r₁, in long double. Entire in β but cancelling ~e^{β²/4}: use for β ≤ 8.
double seriesF(double dy, double depth_sum, double t, double g = kG) {
  using C = std::complex<long double>;
  const long double A = -depth_sum, B = dy;
  const long double r1 = std::sqrt(A * A + B * B);
  const C w_hat_inv = std::conj(C(A / r1, -B / r1));  // |ŵ| = 1
  const long double beta = t * std::sqrt(static_cast<long double>(g) / r1);
  const long double x = beta / 2;
  long double coef = x;  // 2^n x^{2n+1}/(2n+1)!!
  C pw = w_hat_inv;
  C sum = 0;
  for (int n = 0; n < 400; ++n) {
    sum += (n % 2 == 0 ? 1.0L : -1.0L) * coef * pw;
    coef *= 2 * x * x / (2 * n + 3);
    pw *= w_hat_inv;
    if (coef < 1e-30L * std::abs(sum) && n > 5) break;
  }
  return static_cast<double>(-4.0L * std::sqrt(static_cast<long double>(g) / r1) * sum.real());
}

// Rankine part R = ln r − ln r₁ of (4.1) and its z-derivative at the field point.
double rankineDz(double y, double z, double xi, double eta) {
  const double r2 = (y - xi) * (y - xi) + (z - eta) * (z - eta);
  const double r12 = (y - xi) * (y - xi) + (z + eta) * (z + eta);
  return (z - eta) / r2 - (z + eta) / r12;
}

// (dy, depth_sum) for given r₁, μ and sign of y − ξ.
struct Sep {
  double dy, ds;
};
Sep separation(double r1, double mu, double sign = 1.0) {
  return {sign * r1 * std::sqrt(std::max(0.0, 1.0 - mu * mu)), -r1 * mu};
}
double timeFor(double beta, double r1, double g = kG) { return beta * std::sqrt(r1 / g); }

const std::vector<double> kBetas = {0.1,  0.3,  0.7,  1.0,  2.0,  3.0,  5.0, 7.0,
                                    10.0, 11.9, 12.1, 15.0, 20.0, 25.0, 30.0};
const std::vector<double> kMus = {0.01, 0.03, 0.1, 0.3, 0.5, 0.8, 0.95, 1.0};
const std::vector<double> kR1 = {0.4, 3.0};

// ---------------------------------------------------------------------------------------------
TEST(TransientGreenFunction, RejectsBadGravity) {
  EXPECT_THROW(TransientGreenFunction(0.0), std::invalid_argument);
  EXPECT_THROW(TransientGreenFunction(-9.81), std::invalid_argument);
  EXPECT_THROW(TransientGreenFunction(std::nan("")), std::invalid_argument);
  EXPECT_DOUBLE_EQ(TransientGreenFunction().gravity(), kG);
}

// 1. Closed form (both regimes) against direct quadrature of the k-integral.
TEST(TransientGreenFunction, MatchesQuadrature) {
  const TransientGreenFunction gf;
  double max_rel_F = 0, max_rel_Ft = 0, max_rel_Fz = 0, max_rel_Fy = 0;
  int n = 0;
  for (double r1 : kR1) {
    for (double mu : kMus) {
      for (double sign : {1.0, -1.0}) {
        if (mu == 1.0 && sign < 0) continue;
        for (double beta : kBetas) {
          const Sep s = separation(r1, mu, sign);
          const double t = timeFor(beta, r1);
          const QuadResult q = quadrature(s.dy, s.ds, t);
          const TransientGreenValue v = gf.evaluateSeparation(s.dy, s.ds, t);
          // Relative to |F|, but never to less than 1e-3 of the integrand's L1 scale: at an
          // isolated zero of F a relative error is meaningless, and the quadrature itself
          // is only accurate to ~1e-15 of that scale.
          const double sF = std::max(std::abs(q.F), 1e-3 * q.F_abs);
          const double c = std::sqrt(kG / r1);
          // Derivatives: scale by their own size or by the natural scale c²/r₁-ish.
          const double sFt = std::max(std::abs(q.Ft), 1e-3 * c * c);
          const double sFz = std::max(std::hypot(q.Fz, q.Fy), 1e-3 * c / r1);
          const double eF = std::abs(v.F - q.F) / sF;
          const double eFt = std::abs(v.dF_dt - q.Ft) / sFt;
          const double eFz = std::abs(v.dF_dz - q.Fz) / sFz;
          const double eFy = std::abs(v.dF_dy - q.Fy) / sFz;
          max_rel_F = std::max(max_rel_F, eF);
          max_rel_Ft = std::max(max_rel_Ft, eFt);
          max_rel_Fz = std::max(max_rel_Fz, eFz);
          max_rel_Fy = std::max(max_rel_Fy, eFy);
          EXPECT_LT(eF, 1e-8) << "r1=" << r1 << " mu=" << mu << " beta=" << beta << " F=" << v.F
                              << " quad=" << q.F;
          EXPECT_LT(eFt, 1e-8) << "r1=" << r1 << " mu=" << mu << " beta=" << beta;
          EXPECT_LT(eFz, 1e-8) << "r1=" << r1 << " mu=" << mu << " beta=" << beta;
          EXPECT_LT(eFy, 1e-8) << "r1=" << r1 << " mu=" << mu << " beta=" << beta;
          ++n;
        }
      }
    }
  }
  std::printf(
      "[info] quadrature check, %d points: max rel err F %.2e, F_t %.2e, F_z %.2e, "
      "F_y %.2e\n",
      n, max_rel_F, max_rel_Ft, max_rel_Fz, max_rel_Fy);
}

// 1b. Closed form against the long-double power series (independent of libcerf), including
// points exactly on the free surface (μ = 0) where quadrature does not converge.
TEST(TransientGreenFunction, MatchesPowerSeries) {
  const TransientGreenFunction gf;
  double max_rel = 0;
  for (double mu : {0.0, 0.001, 0.01, 0.3, 1.0}) {
    for (double sign : {1.0, -1.0}) {
      for (double beta : {0.05, 0.5, 1.0, 2.0, 4.0, 6.0, 8.0}) {
        const double r1 = 1.7;
        const Sep s = separation(r1, mu, sign);
        const double t = timeFor(beta, r1);
        const double ref = seriesF(s.dy, s.ds, t);
        const double scale = std::max(std::abs(ref), 1e-3 * std::sqrt(kG / r1));
        const double e = std::abs(gf.evaluateSeparation(s.dy, s.ds, t).F - ref) / scale;
        max_rel = std::max(max_rel, e);
        EXPECT_LT(e, 1e-10) << "mu=" << mu << " beta=" << beta << " sign=" << sign;
      }
    }
  }
  std::printf("[info] power-series check: max rel err F %.2e\n", max_rel);
}

// 2. Derivatives against central finite differences of F, with the O(h²) order checked.
TEST(TransientGreenFunction, DerivativesMatchFiniteDifferences) {
  const TransientGreenFunction gf;
  double max_e[4] = {0, 0, 0, 0};
  for (double mu : {0.0, 0.05, 0.4, 0.9}) {
    for (double beta : {0.3, 2.0, 6.0, 11.0, 13.0, 25.0}) {
      const double r1 = 1.3;
      const Sep s = separation(r1, mu);
      const double t = timeFor(beta, r1);
      const TransientGreenValue v = gf.evaluateSeparation(s.dy, s.ds, t);
      // Step ~ (eps)^{1/3} of the shortest length scale: r₁, and the wavelength of the phase
      // ζ² = gt²/(4w), whose derivative in w is ~β²/(4r₁).
      const double L = r1 / std::max(1.0, 0.25 * beta * beta);
      const double h = 2e-5 * L;
      const double ht = 2e-5 * t / std::max(1.0, 0.25 * beta * beta);
      auto F = [&](double dy, double ds, double tt) { return gf.evaluateSeparation(dy, ds, tt).F; };
      const double fy = (F(s.dy + h, s.ds, t) - F(s.dy - h, s.ds, t)) / (2 * h);
      // At μ = 0 the z-difference must be one-sided (z + η ≤ 0): second-order backward.
      const double fz =
          mu > 0.0 && s.ds + h < 0.0
              ? (F(s.dy, s.ds + h, t) - F(s.dy, s.ds - h, t)) / (2 * h)
              : (3 * F(s.dy, s.ds, t) - 4 * F(s.dy, s.ds - h, t) + F(s.dy, s.ds - 2 * h, t)) /
                    (2 * h);
      const double ft = (F(s.dy, s.ds, t + ht) - F(s.dy, s.ds, t - ht)) / (2 * ht);
      const double fp = gf.evaluateSeparation(s.dy, s.ds, t + ht).dF_dt;
      const double fm = gf.evaluateSeparation(s.dy, s.ds, t - ht).dF_dt;
      const double ftt = (fp - fm) / (2 * ht);
      const double sc_x = std::max({std::abs(v.dF_dy), std::abs(v.dF_dz), 1e-6});
      const double e[4] = {std::abs(fy - v.dF_dy) / sc_x, std::abs(fz - v.dF_dz) / sc_x,
                           std::abs(ft - v.dF_dt) / std::max(std::abs(v.dF_dt), 1e-6),
                           std::abs(ftt - v.d2F_dt2) / std::max(std::abs(v.d2F_dt2), 1e-6)};
      for (int k = 0; k < 4; ++k) {
        max_e[k] = std::max(max_e[k], e[k]);
        EXPECT_LT(e[k], 1e-6) << "component " << k << " mu=" << mu << " beta=" << beta;
      }
    }
  }
  std::printf("[info] FD check: max rel err F_y %.2e, F_z %.2e, F_t %.2e, F_tt %.2e\n", max_e[0],
              max_e[1], max_e[2], max_e[3]);

  // Convergence order of the central difference in y: error ratio h vs h/2 must be ~4.
  const Sep s = separation(1.0, 0.3);
  const double t = timeFor(3.0, 1.0);
  const double exact = gf.evaluateSeparation(s.dy, s.ds, t).dF_dy;
  auto cd = [&](double h) {
    return (gf.evaluateSeparation(s.dy + h, s.ds, t).F -
            gf.evaluateSeparation(s.dy - h, s.ds, t).F) /
           (2 * h);
  };
  const double e1 = std::abs(cd(2e-2) - exact), e2 = std::abs(cd(1e-2) - exact);
  EXPECT_NEAR(e1 / e2, 4.0, 0.1);
}

// 3. Symmetry: F(P, Q) = F(Q, P), F even in y − ξ (F_y odd); source-point derivatives.
TEST(TransientGreenFunction, Symmetry) {
  const TransientGreenFunction gf;
  const std::vector<Eigen::Vector2d> pts = {
      {0.0, -0.5}, {1.2, -0.1}, {-2.0, -3.0}, {0.7, 0.0}, {5.0, -0.02}};
  for (double t : {0.05, 0.4, 2.0, 9.0}) {
    for (const auto& P : pts) {
      for (const auto& Q : pts) {
        const TransientGreenValue a = gf.evaluate(P, Q, t), b = gf.evaluate(Q, P, t);
        const double tol = 1e-13 * std::max(1.0, std::abs(a.F));
        EXPECT_NEAR(a.F, b.F, tol);
        EXPECT_NEAR(a.dF_dt, b.dF_dt, 1e-13 * std::max(1.0, std::abs(a.dF_dt)));
        // Swapping P and Q flips y − ξ: F_y is odd, F_z even.
        EXPECT_NEAR(a.dF_dy, -b.dF_dy, 1e-12 * std::max(1.0, std::abs(a.dF_dy)));
        EXPECT_NEAR(a.dF_dz, b.dF_dz, 1e-12 * std::max(1.0, std::abs(a.dF_dz)));
        // Source-point derivatives from their definitions, by central differences in ξ, η.
        if (Q.y() < -1e-3) {
          const double h = 1e-6;
          const Eigen::Vector2d ex(h, 0.0), ey(0.0, h);
          const double fxi = (gf.evaluate(P, Q + ex, t).F - gf.evaluate(P, Q - ex, t).F) / (2 * h);
          const double feta = (gf.evaluate(P, Q + ey, t).F - gf.evaluate(P, Q - ey, t).F) / (2 * h);
          const double sc = std::max({1.0, std::abs(a.dF_dy), std::abs(a.dF_dz)});
          EXPECT_NEAR(a.dF_dxi(), fxi, 1e-6 * sc);
          EXPECT_NEAR(a.dF_deta(), feta, 1e-6 * sc);
        }
      }
    }
  }
}

// 4. Linear free-surface condition with the Rankine part (docs §4.2):
//    for t > 0:   F_tt + g F_z = 0 on z = 0 (the Rankine part carries only δ(t));
//    at t = 0:    F = 0 and F_t(0+) = −g ∂_z(ln r − ln r₁)|_{z=0} (= 2gη/R²),
//    which is what makes G_tt + g G_z = 0 hold as a distribution in t.
TEST(TransientGreenFunction, FreeSurfaceCondition) {
  const TransientGreenFunction gf;
  double max_res_closed = 0, max_res_fd = 0, max_res_impulse = 0;
  for (double xi : {0.0, 0.3, 2.5}) {
    for (double eta : {-0.05, -0.5, -2.0}) {
      const double y = 0.0, z = 0.0;
      const double dy = y - xi, ds = z + eta;
      const double r1 = std::hypot(dy, ds);
      // Impulsive start, against the independent Rankine formula.
      const TransientGreenValue v0 = gf.evaluateSeparation(dy, ds, 0.0);
      EXPECT_EQ(v0.F, 0.0);
      const double target = -kG * rankineDz(y, z, xi, eta);
      EXPECT_NEAR(target, 2 * kG * eta / (dy * dy + eta * eta), 1e-12 * std::abs(target));
      const double res0 = std::abs(v0.dF_dt - target) / std::abs(target);
      // ... and F(δt)/δt from the evaluator at tiny t (second-order: F = F_t δ + O(δ³)).
      const double dt = 1e-4 * std::sqrt(r1 / kG);
      const double res0b =
          std::abs(gf.evaluateSeparation(dy, ds, dt).F / dt - target) / std::abs(target);
      max_res_impulse = std::max({max_res_impulse, res0, res0b});
      EXPECT_LT(res0, 1e-14);
      EXPECT_LT(res0b, 1e-7);
      for (double beta : {0.2, 1.0, 4.0, 11.0, 14.0, 40.0}) {
        const double t = timeFor(beta, r1);
        const TransientGreenValue v = gf.evaluateSeparation(dy, ds, t);
        const double sc = std::max(std::abs(v.d2F_dt2), std::abs(kG * v.dF_dz));
        const double res = std::abs(v.d2F_dt2 + kG * v.dF_dz) / sc;
        max_res_closed = std::max(max_res_closed, res);
        EXPECT_LT(res, 1e-10) << "beta=" << beta;
        // Independent of the analytic derivatives: second differences of F in t and a
        // one-sided (z ≤ 0) second-order difference in z.
        const double ht = 1e-3 * t / std::max(1.0, 0.25 * beta * beta);
        const double hz = 1e-4 * r1 / std::max(1.0, 0.25 * beta * beta);
        auto F = [&](double d, double tt) { return gf.evaluateSeparation(dy, d, tt).F; };
        const double ftt = (F(ds, t + ht) - 2 * F(ds, t) + F(ds, t - ht)) / (ht * ht);
        const double fz = (3 * F(ds, t) - 4 * F(ds - hz, t) + F(ds - 2 * hz, t)) / (2 * hz);
        const double res_fd = std::abs(ftt + kG * fz) / sc;
        max_res_fd = std::max(max_res_fd, res_fd);
        EXPECT_LT(res_fd, 1e-4) << "beta=" << beta;
      }
    }
  }
  std::printf(
      "[info] free surface: |F_tt+gF_z|/scale closed form %.2e, finite-difference %.2e;"
      " impulsive start F_t(0+) vs -g dR/dz rel %.2e\n",
      max_res_closed, max_res_fd, max_res_impulse);
}

// 5. Waterline: w → 0 limits, points on the surface, continuity as η → 0, no NaN/Inf.
TEST(TransientGreenFunction, WaterlineLimits) {
  const TransientGreenFunction gf;
  // w = 0 exactly: documented Abel limit.
  for (double t : {0.01, 1.0, 30.0}) {
    const TransientGreenValue v = gf.evaluateSeparation(0.0, 0.0, t);
    EXPECT_DOUBLE_EQ(v.F, -4.0 / t);
    EXPECT_DOUBLE_EQ(v.dF_dt, 4.0 / (t * t));
    EXPECT_DOUBLE_EQ(v.d2F_dt2, -8.0 / (t * t * t));
    EXPECT_DOUBLE_EQ(v.dF_dz, 8.0 / (kG * t * t * t));
    EXPECT_EQ(v.dF_dy, 0.0);
    // Approach along the vertical: F(A) + 4/t = −8A/(g t³) + O(A²) once β = t√(g/A) ≫ 1,
    // i.e. the limit is not uniform in t: it needs A ≪ g t²/4 (docs §4.3).
    double prev = 0;
    for (double q : {1e-3, 1e-4, 1e-5, 1e-6}) {
      const double A = q * kG * t * t;
      const TransientGreenValue va = gf.evaluateSeparation(0.0, -A, t);
      const double d = std::abs(va.F - v.F);
      EXPECT_NEAR(d, 8.0 * A / (kG * t * t * t), 0.02 * d + 1e-15 * std::abs(v.F));
      if (prev > 0) {
        EXPECT_NEAR(prev / d, 10.0, 0.3);
      }
      prev = d;
      EXPECT_NEAR(va.dF_dz, v.dF_dz, 0.02 * std::abs(v.dF_dz));
      EXPECT_NEAR(va.dF_dt, v.dF_dt, 0.02 * std::abs(v.dF_dt));
    }
  }
  // Both points on the surface (μ = 0), separated: finite, equal to the series (covered in
  // MatchesPowerSeries) and continuous as η → 0 from below, with |ΔF| = O(|η|).
  for (double dy : {0.2, 1.0, -3.0}) {
    for (double t : {0.3, 1.5}) {
      const double f0 = gf.evaluateSeparation(dy, 0.0, t).F;
      ASSERT_TRUE(std::isfinite(f0));
      double prev = 0;
      for (double eta : {1e-4, 1e-5, 1e-6, 1e-7}) {
        const double d = std::abs(gf.evaluateSeparation(dy, -eta, t).F - f0);
        if (prev > 0) {
          EXPECT_NEAR(prev / d, 10.0, 0.5) << "dy=" << dy << " t=" << t;
        }
        prev = d;
      }
      // ... with the slope given by the one-sided F_z on the surface.
      EXPECT_NEAR(prev, 1e-7 * std::abs(gf.evaluateSeparation(dy, 0.0, t).dF_dz), 0.05 * prev);
    }
  }
  // Approaching the waterline point along the surface: F grows like |dy|^{−1/2} but stays
  // within the documented envelope, and stays finite.
  for (double dy : {1e-1, 1e-3, 1e-6, 1e-9}) {
    const double t = 1.0;
    const TransientGreenValue v = gf.evaluateSeparation(dy, 0.0, t);
    EXPECT_TRUE(std::isfinite(v.F) && std::isfinite(v.dF_dy) && std::isfinite(v.d2F_dt2));
    EXPECT_LE(std::abs(v.F), 1.0001 * gf.envelope(dy, 0.0, t)) << dy;
  }
  // Extreme but finite inputs: never NaN or Inf.
  const std::vector<double> lengths = {0.0, 1e-300, 1e-200, 1e-100, 1e-10, 1.0, 1e10, 1e200};
  const std::vector<double> times = {0.0, 1e-300, 1e-100, 1e-10, 1.0, 1e10, 1e100, 1e200};
  for (double a : lengths) {
    for (double b : lengths) {
      for (double sb : {1.0, -1.0}) {
        for (double t : times) {
          const TransientGreenValue v = gf.evaluateSeparation(sb * b, -a, t);
          const bool ok = std::isfinite(v.F) && std::isfinite(v.dF_dy) && std::isfinite(v.dF_dz) &&
                          std::isfinite(v.dF_dt) && std::isfinite(v.d2F_dt2);
          EXPECT_TRUE(ok) << "A=" << a << " B=" << sb * b << " t=" << t << " -> " << v.F << " "
                          << v.dF_dy << " " << v.dF_dz << " " << v.dF_dt << " " << v.d2F_dt2;
        }
      }
    }
  }
  // Causality and non-finite input.
  const TransientGreenValue neg = gf.evaluateSeparation(1.0, -1.0, -0.5);
  EXPECT_EQ(neg.F, 0.0);
  EXPECT_EQ(neg.dF_dt, 0.0);
  EXPECT_TRUE(std::isnan(gf.evaluateSeparation(std::nan(""), -1.0, 1.0).F));
}

// 6. Large-time behaviour against the documented asymptotic forms (§6):
//    μ > 0: F = −4/t − 8A/(g t³) + O(t⁻⁵);  μ = 0: F = −4/t + F_Stokes + 48B²/(g²t⁵) + O(t⁻⁹),
//    F_Stokes = −2√(πg/r₁) e^{−β²μ/4} × (unit oscillation); and the seam at β = 12.
//    (The μ = 0 remainder is O(t⁻⁹): Re ε³ = 0 there.)
TEST(TransientGreenFunction, LargeTimeAsymptotics) {
  const TransientGreenFunction gf;
  {  // μ = 0.6: error of the two-term form decays like t⁻⁵ (ratio 32 per doubling).
    const double r1 = 1.0, mu = 0.6;
    const Sep s = separation(r1, mu);
    const double A = -s.ds;
    auto err = [&](double t) {
      return std::abs(gf.evaluateSeparation(s.dy, s.ds, t).F -
                      (-4.0 / t - 8.0 * A / (kG * t * t * t)));
    };
    for (double beta : {40.0, 80.0}) {
      const double t = timeFor(beta, r1);
      EXPECT_NEAR(err(t) / err(2 * t), 32.0, 1.5) << beta;
      EXPECT_NEAR(gf.evaluateSeparation(s.dy, s.ds, t).F * t, -4.0, 1e-2);
    }
  }
  {  // μ = 0 (both points on the surface, B = 2 m): the Cauchy–Poisson term does not decay.
    const double B = 2.0, r1 = 2.0;
    auto stokes = [&](double t) {
      const std::complex<double> w(0.0, -B);
      const std::complex<double> zeta2 = kG * t * t / (4.0 * w);
      return -2.0 * std::sqrt(kPi * kG) *
             (std::complex<double>(0.0, 1.0) * std::exp(-zeta2) / std::sqrt(w)).real();
    };
    // At A = 0, Re ε³ = 0, so after the n = 2 term the remainder is the n = 4 term
    // −8 c₄ ε⁴/t = −6720 B⁴/(g⁴ t⁹) (to ~1 % at β ≥ 15).
    for (double beta : {15.0, 20.0}) {
      const double t = timeFor(beta, r1);
      const double rem = gf.evaluateSeparation(B, 0.0, t).F -
                         (-4.0 / t + stokes(t) + 48.0 * B * B / (kG * kG * std::pow(t, 5)));
      const double n4 = -6720.0 * std::pow(B, 4) / (std::pow(kG, 4) * std::pow(t, 9));
      EXPECT_NEAR(rem, n4, 0.03 * std::abs(n4)) << beta;
    }
    // The oscillation amplitude stays at 2√(πg/r₁) for all t (sampled near late crests).
    double peak = 0;
    for (int i = 0; i < 20000; ++i) {
      const double t = 100.0 + 0.001 * i;
      peak = std::max(peak, std::abs(gf.evaluateSeparation(B, 0.0, t).F + 4.0 / t));
    }
    EXPECT_NEAR(peak, 2.0 * std::sqrt(kPi * kG / r1), 1e-3 * peak);
  }
  {  // Seam between the Dawson and the asymptotic regime (β = 12): continuous to 5e-11.
    double max_jump = 0;
    for (double mu : {0.0, 0.01, 0.2, 0.7, 1.0}) {
      const double r1 = 0.8;
      const Sep s = separation(r1, mu);
      const double t0 = timeFor(12.0, r1);
      const TransientGreenValue a = gf.evaluateSeparation(s.dy, s.ds, t0 * (1 - 1e-13));
      const TransientGreenValue b = gf.evaluateSeparation(s.dy, s.ds, t0 * (1 + 1e-13));
      const double jF = std::abs(a.F - b.F) / std::abs(b.F);
      const double jT = std::abs(a.dF_dt - b.dF_dt) / std::max(std::abs(b.dF_dt), 1e-3);
      const double sx = std::max({std::abs(b.dF_dz), std::abs(b.dF_dy), 1e-3});
      const double jZ = std::abs(a.dF_dz - b.dF_dz) / sx;
      const double jY = std::abs(a.dF_dy - b.dF_dy) / sx;
      const double jTT = std::abs(a.d2F_dt2 - b.d2F_dt2) / std::max(std::abs(b.d2F_dt2), 1e-3);
      max_jump = std::max({max_jump, jF, jT, jZ, jY, jTT});
      EXPECT_LT(std::max({jF, jT, jZ, jY, jTT}), 5e-11) << "mu=" << mu;
    }
    std::printf("[info] seam beta=12: max relative jump %.2e\n", max_jump);
  }
}

// The envelope helper bounds |F| on a grid and is within a modest factor of it late on.
TEST(TransientGreenFunction, EnvelopeBoundsF) {
  const TransientGreenFunction gf;
  double worst_ratio = 0;
  for (double mu : {0.0, 0.001, 0.01, 0.05, 0.2, 0.5, 1.0}) {
    const double r1 = 1.1;
    const Sep s = separation(r1, mu);
    double late_max = 0, late_env = 0;
    for (int i = 1; i <= 4000; ++i) {
      const double beta = 0.025 * i;  // up to 100
      const double t = timeFor(beta, r1);
      const double f = std::abs(gf.evaluateSeparation(s.dy, s.ds, t).F);
      const double e = gf.envelope(r1, mu, t);
      worst_ratio = std::max(worst_ratio, f / e);
      EXPECT_LE(f, e) << "mu=" << mu << " beta=" << beta;
      if (beta > 80) {
        late_max = std::max(late_max, f);
        late_env = std::max(late_env, e);
      }
    }
    EXPECT_LT(late_env / late_max, 1.5) << "mu=" << mu;
  }
  std::printf("[info] envelope: max |F|/envelope on grid %.3f\n", worst_ratio);
}

// Cost per evaluation (information only, never asserted), per regime.
TEST(TransientGreenFunction, TimingInformation) {
  const TransientGreenFunction gf;
  const int n = 200000;
  std::vector<double> dy(n), ds(n);
  std::vector<TransientGreenValue> out(n);
  struct Case {
    const char* name;
    double beta, mu_lo, mu_hi;
  };
  const Case cases[] = {
      {"Dawson regime, beta in [1.1, 11]", 0.0, 0.0, 1.0},
      {"asymptotic, beta = 30, mu in [0.3, 1] (Stokes skipped)", 30.0, 0.3, 1.0},
      {"asymptotic, beta = 30, mu in [0, 0.05] (Stokes active)", 30.0, 0.0, 0.05}};
  for (const Case& c : cases) {
    // Dawson case: r₁ from 0.01 to 1 m at t = 1.1/√g s, so β = t√(g/r₁) spans 1.1–11.
    const double t = c.beta > 0 ? timeFor(c.beta, 1.0) : 1.1 / std::sqrt(kG);
    for (int i = 0; i < n; ++i) {
      const double mu = c.mu_lo + (c.mu_hi - c.mu_lo) * ((i * 37) % 1000) / 999.0;
      const double r1 = c.beta > 0 ? 1.0 : 0.01 + 0.99 * ((i * 91) % 997) / 996.0;
      const Sep s = separation(r1, mu, (i % 2) ? 1.0 : -1.0);
      dy[i] = s.dy;
      ds[i] = s.ds;
    }
    const auto t0 = std::chrono::steady_clock::now();
    gf.evaluateBatch(dy.data(), ds.data(), t, n, out.data());
    const auto t1 = std::chrono::steady_clock::now();
    double sink = 0;
    for (const auto& v : out) sink += v.F + v.dF_dy + v.dF_dz + v.dF_dt + v.d2F_dt2;
    std::printf("[info] %-56s %.0f ns per evaluation (checksum %.3e)\n", c.name,
                std::chrono::duration<double, std::nano>(t1 - t0).count() / n, sink);
  }
}

}  // namespace
}  // namespace svs
