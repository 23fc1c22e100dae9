#include "sloshing_vessel_sim/core/geometry/bspline_curve.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace svs {

namespace {

// 10-point Gauss-Legendre on [-1, 1] (Abramowitz & Stegun 25.4.30), for arc length only; the BEM
// takes its rules from bem/quadrature.hpp. Kept local so geometry does not depend on bem.
constexpr int kArcGaussPoints = 10;
constexpr double kArcX[kArcGaussPoints] = {
    -0.9739065285171717, -0.8650633666889845, -0.6794095682990244, -0.4333953941292472,
    -0.1488743389816312, 0.1488743389816312,  0.4333953941292472,  0.6794095682990244,
    0.8650633666889845,  0.9739065285171717};
constexpr double kArcW[kArcGaussPoints] = {
    0.0666713443086881, 0.1494513491505806, 0.2190863625159820, 0.2692667193099963,
    0.2955242247147529, 0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
    0.1494513491505806, 0.0666713443086881};

}  // namespace

void BsplineCurveConfig::validate() const {
  if (order < 2 || order > kMaxBsplineOrder) {
    std::ostringstream os;
    os << "BsplineCurveConfig.order = " << order << " is outside the allowed range [2, "
       << kMaxBsplineOrder << "]";
    throw std::invalid_argument(os.str());
  }
}

std::string BsplineCurveConfig::print() const {
  std::ostringstream os;
  os << "BsplineCurveConfig{order: " << order << ", parameterisation: "
     << (parameterisation == CurveParameterisation::kChordLength ? "chord_length" : "centripetal")
     << "}";
  return os.str();
}

BsplineCurve::BsplineCurve(const BsplineCurveConfig& config) : config_(config) {
  config_.validate();
}

void BsplineCurve::interpolate(const Eigen::Ref<const Eigen::Matrix2Xd>& nodes) {
  const int n = static_cast<int>(nodes.cols());
  if (n < 2) {
    throw std::invalid_argument(
        "BsplineCurve::interpolate: number of nodes = " + std::to_string(n) + ", need at least 2");
  }
  if (!nodes.allFinite()) {
    throw std::invalid_argument("BsplineCurve::interpolate: a node coordinate is not finite");
  }
  if (fitted_ && n == nodes_.cols()) {
    // Bitwise identical nodes (e.g. a tank bottom that does not move): the fit is unchanged.
    bool same = true;
    for (int i = 0; i < n && same; ++i) {
      const double xy[2] = {nodes(0, i), nodes(1, i)};
      same = std::memcmp(xy, nodes_.col(i).data(), sizeof(xy)) == 0;
    }
    if (same) return;
  }
  fitted_ = false;
  order_ = std::min(config_.order, n);
  // Same-size resizes are no-ops in Eigen: refitting with the same n allocates nothing.
  nodes_.resize(2, n);
  nodes_ = nodes;
  node_params_.resize(n);
  node_params_(0) = 0.0;
  for (int i = 1; i < n; ++i) {
    const double chord = (nodes_.col(i) - nodes_.col(i - 1)).norm();
    if (!(chord > 0.0)) {
      throw std::invalid_argument("BsplineCurve::interpolate: nodes " + std::to_string(i - 1) +
                                  " and " + std::to_string(i) + " coincide");
    }
    node_params_(i) =
        node_params_(i - 1) + (config_.parameterisation == CurveParameterisation::kChordLength
                                   ? chord
                                   : std::sqrt(chord));
  }
  buildKnots();
  factoriseCollocation();
  fitted_ = true;
  ++fit_count_;
}

void BsplineCurve::buildKnots() {
  const int n = numNodes();
  const int p = degree();
  knots_.resize(n + order_);
  for (int i = 0; i <= p; ++i) {
    knots_(i) = node_params_(0);
    knots_(n + i) = node_params_(n - 1);
  }
  // Generalised not-a-knot (de Boor ch. XIII): n - p - 1 interior knots.
  for (int j = 1; j <= n - p - 1; ++j) {
    if (p % 2 == 1) {
      knots_(p + j) = node_params_(j + (p - 1) / 2);
    } else {
      knots_(p + j) = 0.5 * (node_params_(j + p / 2 - 1) + node_params_(j + p / 2));
    }
  }
}

int BsplineCurve::findSpan(double u) const {
  // Piegl & Tiller A2.1, returning the span index instead of the knot index.
  const int n = numNodes();
  const int p = degree();
  if (u >= knots_(n)) return numSpans() - 1;
  if (u <= knots_(p)) return 0;
  int low = p;
  int high = n;
  int mid = (low + high) / 2;
  while (u < knots_(mid) || u >= knots_(mid + 1)) {
    if (u < knots_(mid)) {
      high = mid;
    } else {
      low = mid;
    }
    mid = (low + high) / 2;
  }
  return mid - p;
}

void BsplineCurve::basisInSpan(int span, double u, int num_derivatives,
                               BsplineBasisValues* out) const {
  // Piegl & Tiller A2.3 with fixed-size arrays (no allocation).
  const int p = degree();
  const int i = span + p;  // knot index
  const int nd = std::min(num_derivatives, 2);
  double ndu[kMaxBsplineOrder][kMaxBsplineOrder];
  double left[kMaxBsplineOrder];
  double right[kMaxBsplineOrder];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots_(i + 1 - j);
    right[j] = knots_(i + j) - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  out->first = span;
  out->count = p + 1;
  for (int j = 0; j <= p; ++j) out->d[0][j] = ndu[j][p];
  for (int k = 1; k <= 2; ++k) {
    for (int j = 0; j <= p; ++j) out->d[k][j] = 0.0;
  }
  const int nk = std::min(nd, p);
  double a[2][kMaxBsplineOrder] = {};
  for (int r = 0; r <= p; ++r) {
    int s1 = 0;
    int s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= nk; ++k) {
      double d = 0.0;
      const int rk = r - k;
      const int pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = (rk >= -1) ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      out->d[k][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= nk; ++k) {
    for (int j = 0; j <= p; ++j) out->d[k][j] *= factor;
    factor *= (p - k);
  }
}

void BsplineCurve::factoriseCollocation() {
  // A_ij = B_j(u_i) is totally positive and banded (de Boor 1976, "Total positivity of the spline
  // collocation matrix"), so Gaussian elimination without pivoting is stable and keeps the band.
  const int n = numNodes();
  collocation_.setZero(n, n);
  int lower = 0;
  int upper = 0;
  BsplineBasisValues b;
  for (int i = 0; i < n; ++i) {
    basisInSpan(findSpan(node_params_(i)), node_params_(i), 0, &b);
    for (int j = 0; j < b.count; ++j) collocation_(i, b.first + j) = b.d[0][j];
    lower = std::max(lower, i - b.first);
    upper = std::max(upper, b.first + b.count - 1 - i);
  }
  for (int k = 0; k < n; ++k) {
    const double pivot = collocation_(k, k);
    if (!(std::abs(pivot) > 1e-300)) {
      throw std::invalid_argument("BsplineCurve: singular collocation matrix (degenerate nodes)");
    }
    for (int i = k + 1; i <= std::min(n - 1, k + lower); ++i) {
      const double m = collocation_(i, k) / pivot;
      collocation_(i, k) = m;
      for (int j = k + 1; j <= std::min(n - 1, k + upper); ++j) {
        collocation_(i, j) -= m * collocation_(k, j);
      }
    }
  }
  band_lower_ = lower;
  band_upper_ = upper;
  // C = A^{-1} = U^{-1} L^{-1} with contiguous column operations (vectorised):
  // (1) V = U^{-1}, upper triangular, from V U = I, column i from columns j < i;
  // (2) C L = V, column i from columns j > i (unit lower L), in place.
  cardinal_.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    cardinal_(i, i) = 1.0;
    for (int j = std::max(0, i - upper); j < i; ++j) {
      cardinal_.col(i).head(j + 1) -= collocation_(j, i) * cardinal_.col(j).head(j + 1);
    }
    cardinal_.col(i).head(i + 1) /= collocation_(i, i);
  }
  for (int i = n - 2; i >= 0; --i) {
    for (int j = i + 1; j <= std::min(n - 1, i + lower); ++j) {
      cardinal_.col(i) -= collocation_(j, i) * cardinal_.col(j);
    }
  }
  control_points_.resize(2, n);
  control_points_.noalias() = nodes_ * cardinal_.transpose();
  // d/ds at the nodes: (B'(u_i) C v) / |x'(u_i)|.
  node_ds_.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    basisInSpan(findSpan(node_params_(i)), node_params_(i), 1, &b);
    Eigen::Vector2d dx = Eigen::Vector2d::Zero();
    for (int j = 0; j < b.count; ++j) dx += b.d[1][j] * control_points_.col(b.first + j);
    const double inv_speed = 1.0 / dx.norm();
    for (int j = 0; j < b.count; ++j) {
      node_ds_.row(i) += (b.d[1][j] * inv_speed) * cardinal_.row(b.first + j);
    }
  }
}

void BsplineCurve::multiplyByCardinal(Eigen::Ref<Eigen::MatrixXd> block) const {
  // Y = B C = B A^{-1}  <=>  Y L U = B: (1) Z U = B (Z = Y L), columns ascending;
  // (2) Y L = Z, columns descending (L unit lower). In place, column axpys.
  const int n = numNodes();
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - band_upper_); j < i; ++j) {
      block.col(i) -= collocation_(j, i) * block.col(j);
    }
    block.col(i) /= collocation_(i, i);
  }
  for (int i = n - 2; i >= 0; --i) {
    for (int j = i + 1; j <= std::min(n - 1, i + band_lower_); ++j) {
      block.col(i) -= collocation_(j, i) * block.col(j);
    }
  }
}

void BsplineCurve::evaluate(double u, int num_derivatives, Eigen::Vector2d out[3]) const {
  BsplineBasisValues b;
  basisInSpan(findSpan(u), u, num_derivatives, &b);
  for (int k = 0; k <= num_derivatives; ++k) {
    out[k].setZero();
    for (int j = 0; j < b.count; ++j) out[k] += b.d[k][j] * control_points_.col(b.first + j);
  }
}

Eigen::Vector2d BsplineCurve::point(double u) const {
  Eigen::Vector2d v[3];
  evaluate(u, 0, v);
  return v[0];
}

Eigen::Vector2d BsplineCurve::derivative(double u) const {
  Eigen::Vector2d v[3];
  evaluate(u, 1, v);
  return v[1];
}

Eigen::Vector2d BsplineCurve::secondDerivative(double u) const {
  Eigen::Vector2d v[3];
  evaluate(u, 2, v);
  return v[2];
}

Eigen::Vector2d BsplineCurve::unitTangent(double u) const { return derivative(u).normalized(); }

Eigen::Vector2d BsplineCurve::outwardNormal(double u) const {
  const Eigen::Vector2d t = unitTangent(u);
  return Eigen::Vector2d(t.y(), -t.x());
}

double BsplineCurve::curvature(double u) const {
  Eigen::Vector2d v[3];
  evaluate(u, 2, v);
  const double speed = v[1].norm();
  return (v[1].x() * v[2].y() - v[1].y() * v[2].x()) / (speed * speed * speed);
}

double BsplineCurve::arcLength(double u0, double u1) const {
  if (u1 < u0) return -arcLength(u1, u0);
  double total = 0.0;
  const int e0 = findSpan(u0);
  const int e1 = findSpan(u1);
  for (int e = e0; e <= e1; ++e) {
    const double a = std::max(u0, spanBegin(e));
    const double b = std::min(u1, spanEnd(e));
    if (b <= a) continue;
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    BsplineBasisValues bv;
    for (int g = 0; g < kArcGaussPoints; ++g) {
      const double u = mid + half * kArcX[g];
      basisInSpan(e, u, 1, &bv);
      Eigen::Vector2d dx = Eigen::Vector2d::Zero();
      for (int j = 0; j < bv.count; ++j) dx += bv.d[1][j] * control_points_.col(bv.first + j);
      total += half * kArcW[g] * dx.norm();
    }
  }
  return total;
}

void ScalarBspline::fit(const BsplineCurve& curve,
                        const Eigen::Ref<const Eigen::VectorXd>& values) {
  if (values.size() != curve.numNodes()) {
    throw std::invalid_argument(
        "ScalarBspline::fit: values.size() = " + std::to_string(values.size()) +
        " but the curve has " + std::to_string(curve.numNodes()) + " nodes");
  }
  curve_ = &curve;
  coefficients_.resize(values.size());
  coefficients_.noalias() = curve.cardinalMatrix() * values;
}

double ScalarBspline::value(double u) const {
  BsplineBasisValues b;
  curve_->basisInSpan(curve_->findSpan(u), u, 0, &b);
  double f = 0.0;
  for (int j = 0; j < b.count; ++j) f += b.d[0][j] * coefficients_(b.first + j);
  return f;
}

double ScalarBspline::derivative(double u) const {
  BsplineBasisValues b;
  curve_->basisInSpan(curve_->findSpan(u), u, 1, &b);
  double f = 0.0;
  for (int j = 0; j < b.count; ++j) f += b.d[1][j] * coefficients_(b.first + j);
  return f;
}

double ScalarBspline::tangentialDerivative(double u) const {
  return derivative(u) / curve_->derivative(u).norm();
}

}  // namespace svs
