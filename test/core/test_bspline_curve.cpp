// Tests of the interpolating B-spline curve and the scalar field in the same basis.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/geometry/bspline_curve.hpp"

namespace svs {
namespace {

// Nodes on a circle of radius R, angles theta0..theta1, smoothly non-uniform (deterministic).
Eigen::Matrix2Xd circleArc(double radius, double theta0, double theta1, int n) {
  Eigen::Matrix2Xd x(2, n);
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / (n - 1);
    const double tt = t - 0.08 * std::sin(2.0 * kPi * t);
    const double th = theta0 + (theta1 - theta0) * tt;
    x.col(k) << radius * std::cos(th), radius * std::sin(th);
  }
  return x;
}

BsplineCurve fitted(const Eigen::Matrix2Xd& x, int order,
                    CurveParameterisation param = CurveParameterisation::kChordLength) {
  BsplineCurveConfig cfg;
  cfg.order = order;
  cfg.parameterisation = param;
  BsplineCurve c(cfg);
  c.interpolate(x);
  return c;
}

TEST(BsplineCurve, ConfigValidationNamesFieldAndRange) {
  BsplineCurveConfig cfg;
  cfg.order = 1;
  try {
    cfg.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("order = 1"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[2, 8]"), std::string::npos) << msg;
  }
  cfg.order = 9;
  EXPECT_THROW(BsplineCurve{cfg}, std::invalid_argument);
}

TEST(BsplineCurve, RejectsBadNodes) {
  BsplineCurve c;
  EXPECT_THROW(c.interpolate(Eigen::Matrix2Xd::Zero(2, 1)), std::invalid_argument);
  Eigen::Matrix2Xd x(2, 3);
  x << 0, 1, 1, 0, 0, 0;  // nodes 1 and 2 coincide
  EXPECT_THROW(c.interpolate(x), std::invalid_argument);
  x << 0, 1, NAN, 0, 0, 1;
  EXPECT_THROW(c.interpolate(x), std::invalid_argument);
}

TEST(BsplineCurve, InterpolatesNodesExactly) {
  for (int order : {2, 3, 4, 5, 6}) {
    for (auto param : {CurveParameterisation::kChordLength, CurveParameterisation::kCentripetal}) {
      const Eigen::Matrix2Xd x = circleArc(2.0, 0.1, 2.5, 11);
      const BsplineCurve c = fitted(x, order, param);
      for (int k = 0; k < x.cols(); ++k) {
        EXPECT_LT((c.point(c.nodeParameters()(k)) - x.col(k)).norm(), 1e-13)
            << "order " << order << " node " << k;
      }
    }
  }
}

TEST(BsplineCurve, LowersOrderForFewNodes) {
  Eigen::Matrix2Xd x(2, 2);
  x << 0, 3, 0, 4;
  const BsplineCurve c = fitted(x, 4);
  EXPECT_EQ(c.order(), 2);
  EXPECT_NEAR(c.totalArcLength(), 5.0, 1e-14);
  EXPECT_LT((c.point(2.5) - Eigen::Vector2d(1.5, 2.0)).norm(), 1e-14);
}

// Chord-length parameter on a straight line with uneven nodes is an affine function of the
// position, so every order reproduces the line exactly, with arc-length parameter and |x'| = 1.
TEST(BsplineCurve, ReproducesStraightLineWithUnevenNodes) {
  Eigen::Matrix2Xd x(2, 7);
  const double s[] = {0.0, 0.1, 0.35, 0.4, 0.9, 1.6, 2.0};
  const Eigen::Vector2d a(1.0, -2.0), d = Eigen::Vector2d(3.0, 4.0).normalized();
  for (int k = 0; k < 7; ++k) x.col(k) = a + s[k] * d;
  for (int order : {2, 3, 4, 6}) {
    const BsplineCurve c = fitted(x, order);
    for (double u = 0.0; u <= 2.0; u += 0.05) {
      EXPECT_LT((c.point(u) - (a + u * d)).norm(), 1e-13) << "order " << order << " u " << u;
      EXPECT_NEAR(c.derivative(u).norm(), 1.0, 1e-12);
      EXPECT_LT(c.secondDerivative(u).norm(), 1e-10);
    }
    EXPECT_NEAR(c.totalArcLength(), 2.0, 1e-13);
    // Outward normal convention: tangent turned clockwise, (t_z, -t_y).
    EXPECT_LT((c.outwardNormal(1.0) - Eigen::Vector2d(d.y(), -d.x())).norm(), 1e-12);
  }
}

// The scalar field in the same basis reproduces polynomials in the parameter up to the degree
// exactly (not-a-knot spline = polynomial when the data are one).
TEST(ScalarBspline, ReproducesPolynomialsOfTheDegree) {
  const Eigen::Matrix2Xd x = circleArc(1.0, 0.0, 3.0, 9);
  for (int order : {2, 3, 4, 5}) {
    const BsplineCurve c = fitted(x, order);
    const int p = order - 1;
    auto f = [p](double u) { return std::pow(u - 0.3, p) - 2.0 * u + 0.5; };
    auto df = [p](double u) { return p * std::pow(u - 0.3, p - 1) - 2.0; };
    Eigen::VectorXd v(c.numNodes());
    for (int k = 0; k < c.numNodes(); ++k) v(k) = f(c.nodeParameters()(k));
    ScalarBspline sf;
    sf.fit(c, v);
    for (double u = c.parameterBegin(); u <= c.parameterEnd(); u += 0.037) {
      EXPECT_NEAR(sf.value(u), f(u), 1e-12) << "order " << order << " u " << u;
      EXPECT_NEAR(sf.derivative(u), df(u), 1e-10) << "order " << order << " u " << u;
    }
    // Node derivative matrix: d/ds = (d/du) / |x'|.
    const Eigen::VectorXd ds = c.nodeArcDerivativeMatrix() * v;
    for (int k = 0; k < c.numNodes(); ++k) {
      const double u = c.nodeParameters()(k);
      EXPECT_NEAR(ds(k), df(u) / c.derivative(u).norm(), 1e-10);
    }
  }
}

// Circle arc: position error O(h^4) for cubic (O(h^2) linear), arc length and curvature converge,
// the normal of a counter-clockwise arc points away from the centre.
TEST(BsplineCurve, CircleConvergenceOrders) {
  const double radius = 1.5;
  const double t0 = 0.2;
  const double t1 = 0.2 + 1.5 * kPi;
  std::printf("Circle arc R = %.1f, 3/4 turn: max radial error and arc-length error\n", radius);
  std::printf("  nodes | linear radial   rate | cubic radial    rate | cubic arc len   rate\n");
  double prev[3] = {0, 0, 0};
  double rate[3][3] = {{0}};
  double curvature_err[4] = {0, 0, 0, 0};
  const int sizes[] = {8, 16, 32, 64};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Matrix2Xd x = circleArc(radius, t0, t1, sizes[i]);
    double err[3] = {0, 0, 0};
    for (int v = 0; v < 2; ++v) {
      const BsplineCurve c = fitted(x, v == 0 ? 2 : 4);
      for (int e = 0; e < c.numSpans(); ++e) {
        for (double f : {0.25, 0.5, 0.75}) {
          const double u = c.spanBegin(e) + f * (c.spanEnd(e) - c.spanBegin(e));
          err[v] = std::max(err[v], std::abs(c.point(u).norm() - radius) / radius);
        }
      }
      if (v == 1) {
        err[2] = std::abs(c.totalArcLength() - radius * (t1 - t0)) / (radius * (t1 - t0));
        // Normal and curvature at a mid-span point (away from the ends).
        const double u = 0.5 * (c.parameterBegin() + c.parameterEnd());
        const Eigen::Vector2d p = c.point(u);
        EXPECT_GT(c.outwardNormal(u).dot(p.normalized()), 0.99);
        curvature_err[i] = std::abs(c.curvature(u) * radius - 1.0);
      }
    }
    for (int v = 0; v < 3; ++v) {
      if (i > 0) rate[v][i - 1] = std::log2(prev[v] / err[v]);
      prev[v] = err[v];
    }
    std::printf("  %5d | %.3e %6.2f | %.3e %6.2f | %.3e %6.2f\n", sizes[i], err[0],
                i > 0 ? rate[0][i - 1] : 0.0, err[1], i > 0 ? rate[1][i - 1] : 0.0, err[2],
                i > 0 ? rate[2][i - 1] : 0.0);
  }
  for (int i = 1; i < 3; ++i) {
    EXPECT_NEAR(rate[0][i], 2.0, 0.3) << "linear radial";
    EXPECT_GT(rate[1][i], 3.5) << "cubic radial";
    EXPECT_GT(rate[2][i], 3.5) << "cubic arc length";
  }
  // Curvature involves x'', one order per derivative lost: O(h^2) for the cubic.
  std::printf("  cubic relative curvature error at mid-arc: %.2e %.2e %.2e %.2e\n",
              curvature_err[0], curvature_err[1], curvature_err[2], curvature_err[3]);
  EXPECT_LT(curvature_err[3], 1e-3);
  EXPECT_GT(std::log2(curvature_err[2] / curvature_err[3]), 1.5);
}

// Refitting with the same node count keeps the storage (no allocation in the MEL hot path).
TEST(BsplineCurve, RefitReusesStorage) {
  BsplineCurve c;
  c.interpolate(circleArc(1.0, 0.0, 2.0, 20));
  const double* cardinal = c.cardinalMatrix().data();
  const double* knots = c.knots().data();
  c.interpolate(circleArc(1.3, 0.1, 2.2, 20));
  EXPECT_EQ(c.cardinalMatrix().data(), cardinal);
  EXPECT_EQ(c.knots().data(), knots);
  EXPECT_NEAR(c.point(c.nodeParameters()(5)).norm(), 1.3, 1e-13);
}

}  // namespace
}  // namespace svs
