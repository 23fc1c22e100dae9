// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Test-only Gauss–Legendre rule on [−1, 1] by Newton iteration on P_n, independent of the
// production quadrature (src/core/bem/quadrature.cpp, Golub–Welsch), so reference integrals in
// the tests do not share code with what they check.
#pragma once

#include <cmath>
#include <vector>

namespace svs {
namespace test {

struct ReferenceGaussLegendre {
  std::vector<double> x, w;
  explicit ReferenceGaussLegendre(int n) : x(static_cast<std::size_t>(n)), w(x.size()) {
    constexpr double kPi = 3.14159265358979323846;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
      double dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[static_cast<std::size_t>(i)] = z;
      w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

}  // namespace test
}  // namespace svs
