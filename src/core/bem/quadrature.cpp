#include "sloshing_vessel_sim/core/bem/quadrature.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace svs {

namespace {

// Golub & Welsch (1969): the nodes are the eigenvalues of the Jacobi matrix of the recurrence
// p_{k+1} = (x - alpha_k) p_k - beta_k p_{k-1}, the weights beta_0 * (first eigenvector comp.)^2.
QuadratureRule golubWelsch(const std::vector<double>& alpha, const std::vector<double>& beta) {
  const int n = static_cast<int>(alpha.size());
  Eigen::VectorXd diag(n);
  Eigen::VectorXd sub(n > 1 ? n - 1 : 0);
  for (int k = 0; k < n; ++k) diag(k) = alpha[k];
  for (int k = 1; k < n; ++k) sub(k - 1) = std::sqrt(beta[k]);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
  QuadratureRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  for (int k = 0; k < n; ++k) {
    rule.nodes[k] = solver.eigenvalues()(k);
    const double v0 = solver.eigenvectors()(0, k);
    rule.weights[k] = beta[0] * v0 * v0;
  }
  return rule;
}

// Monic shifted Legendre on [0, 1]: a_k = 1/2, b_k = k^2 / (4 (4 k^2 - 1)).
double legendreA(int /*k*/) { return 0.5; }
double legendreB(int k) { return k == 0 ? 1.0 : (k * k) / (4.0 * (4.0 * k * k - 1.0)); }

QuadratureRule makeGaussLegendre(int n) {
  std::vector<double> alpha(n), beta(n);
  for (int k = 0; k < n; ++k) {
    alpha[k] = legendreA(k);
    beta[k] = legendreB(k);
  }
  QuadratureRule rule = golubWelsch(alpha, beta);
  // Polish the nodes by Newton on P_n(2x-1) (three-term recurrence) for full double accuracy;
  // recompute weights w = 1 / ((1 - t^2) P_n'(t)^2) mapped to [0, 1].
  for (int k = 0; k < n; ++k) {
    double t = 2.0 * rule.nodes[k] - 1.0;
    double dp = 1.0;
    for (int it = 0; it < 5; ++it) {
      double p0 = 1.0;
      double p1 = t;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * t * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      const double pn = (n == 1) ? t : p1;
      const double pnm1 = (n == 1) ? 1.0 : p0;
      dp = n * (t * pn - pnm1) / (t * t - 1.0);
      t -= pn / dp;
    }
    rule.nodes[k] = 0.5 * (t + 1.0);
    rule.weights[k] = 1.0 / ((1.0 - t * t) * dp * dp);  // = 2/((1-t^2)P'^2) * 1/2
  }
  return rule;
}

QuadratureRule makeGaussLog(int n) {
  // Modified moments m_k = integral_0^1 pi_k(x) (-ln x) dx of the monic shifted Legendre
  // polynomials pi_k = P_k(2x-1) (k!)^2/(2k)!: m_0 = 1, m_k = (-1)^k / (k (k+1)) (k!)^2/(2k)!.
  const int m = 2 * n;
  std::vector<double> mom(m);
  mom[0] = 1.0;
  double ratio = 1.0;  // (k!)^2 / (2k)!
  for (int k = 1; k < m; ++k) {
    ratio *= static_cast<double>(k) * k / ((2.0 * k - 1.0) * (2.0 * k));
    mom[k] = ((k % 2 == 0) ? 1.0 : -1.0) / (k * (k + 1.0)) * ratio;
  }
  // Modified Chebyshev algorithm (Gautschi 2004, Algorithm 2.1).
  std::vector<double> alpha(n), beta(n);
  std::vector<double> sigma_prev(m, 0.0), sigma(mom), sigma_next(m, 0.0);
  alpha[0] = legendreA(0) + mom[1] / mom[0];
  beta[0] = mom[0];
  for (int k = 1; k < n; ++k) {
    for (int l = k; l < m - k; ++l) {
      sigma_next[l] = sigma[l + 1] - (alpha[k - 1] - legendreA(l)) * sigma[l] -
                      beta[k - 1] * sigma_prev[l] + legendreB(l) * sigma[l - 1];
    }
    alpha[k] = legendreA(k) + sigma_next[k + 1] / sigma_next[k] - sigma[k] / sigma[k - 1];
    beta[k] = sigma_next[k] / sigma[k - 1];
    sigma_prev.swap(sigma);
    sigma.swap(sigma_next);
  }
  return golubWelsch(alpha, beta);
}

template <QuadratureRule (*Make)(int)>
const QuadratureRule& cachedRule(int n, const char* name) {
  if (n < 1 || n > kMaxQuadraturePoints) {
    throw std::invalid_argument(std::string(name) + ": number of points = " + std::to_string(n) +
                                " is outside the allowed range [1, " +
                                std::to_string(kMaxQuadraturePoints) + "]");
  }
  static const std::array<QuadratureRule, kMaxQuadraturePoints + 1> table = [] {
    std::array<QuadratureRule, kMaxQuadraturePoints + 1> t;
    for (int k = 1; k <= kMaxQuadraturePoints; ++k) t[k] = Make(k);
    return t;
  }();
  return table[n];
}

}  // namespace

const QuadratureRule& gaussLegendre(int n) {
  return cachedRule<makeGaussLegendre>(n, "gaussLegendre");
}

const QuadratureRule& gaussLog(int n) { return cachedRule<makeGaussLog>(n, "gaussLog"); }

void gaussLegendreSymmetric(int n, std::vector<double>* x, std::vector<double>* w) {
  const QuadratureRule& r = gaussLegendre(n);
  x->resize(r.nodes.size());
  w->resize(r.nodes.size());
  for (std::size_t i = 0; i < r.nodes.size(); ++i) {
    (*x)[i] = 2.0 * r.nodes[i] - 1.0;
    (*w)[i] = 2.0 * r.weights[i];
  }
}

}  // namespace svs
