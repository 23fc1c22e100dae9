// Quadrature rules on [0, 1] for the boundary element method (docs/bem.md §4).
//
// - Gauss-Legendre: integral_0^1 f(x) dx, exact for polynomials of degree 2n-1.
// - Gauss-log:      integral_0^1 f(x) (-ln x) dx, exact for polynomials of degree 2n-1; used
//   for the ln r kernel on a panel that contains the collocation point, after the
//   singularity subtraction ln r = ln(r / s) + ln s (s = parameter distance to the point).
//
// Rules are computed once (first use, thread-safe static initialisation) by the Golub-Welsch
// eigenvalue method; the log-weight recurrence comes from Gautschi's modified Chebyshev algorithm
// with shifted-Legendre modified moments (Gautschi, "Orthogonal Polynomials: Computation and
// Approximation", OUP 2004, §2.1.7 and Example 2.27), which is well conditioned for this weight.
#pragma once

#include <vector>

namespace svs {

struct QuadratureRule {
  std::vector<double> nodes;    ///< in [0, 1], increasing
  std::vector<double> weights;  ///< sum to the integral of the weight function over [0, 1]
  int size() const { return static_cast<int>(nodes.size()); }
};

constexpr int kMaxQuadraturePoints = 32;

/// Gauss-Legendre rule with n points on [0, 1], 1 <= n <= kMaxQuadraturePoints.
/// @throws std::invalid_argument outside that range.
const QuadratureRule& gaussLegendre(int n);

/// The Gauss-Legendre rule with n points mapped to [-1, 1] (nodes x, weights w), for callers
/// that integrate on the symmetric interval (outer flow, hull pressure integration).
/// @throws std::invalid_argument outside 1 <= n <= kMaxQuadraturePoints.
void gaussLegendreSymmetric(int n, std::vector<double>* x, std::vector<double>* w);

/// Gauss rule for the weight -ln(x) on [0, 1], 1 <= n <= kMaxQuadraturePoints.
/// @throws std::invalid_argument outside that range.
const QuadratureRule& gaussLog(int n);

}  // namespace svs
