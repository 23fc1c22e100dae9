// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Quadratic B-spline Rankine problem on the hull (docs/outer_flow.md §9b).
#include "sloshing_vessel_sim/core/outer/bspline_hull_rankine.hpp"

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

/// Segments break where consecutive panels turn by more than this (as panelsAtPose's corners).
const double kCornerCos = std::cos(20.0 * kPi / 180.0);

}  // namespace

RankineSpanMoments rankineSpanMoments(double x1, double x2, double v) {
  const double theta = v == 0.0 ? 0.0 : std::atan2(v * (x2 - x1), v * v + x1 * x2);
  auto lg = [v](double x) {
    const double r2 = x * x + v * v;
    return r2 > 0.0 ? std::log(r2) : 0.0;
  };
  const double l1 = lg(x1), l2 = lg(x2), dx = x2 - x1;
  RankineSpanMoments m;
  m.source[0] = 0.5 * (x2 * l2 - x1 * l1) - dx + v * theta;
  m.source[1] = 0.25 * ((x2 * x2 + v * v) * l2 - (x1 * x1 + v * v) * l1 - (x2 * x2 - x1 * x1));
  m.source[2] = (x2 * x2 * x2 * l2 - x1 * x1 * x1 * l1) / 6.0 -
                (x2 * x2 * x2 - x1 * x1 * x1) / 9.0 + v * v * dx / 3.0 - v * v * v * theta / 3.0;
  m.dipole[0] = -theta;
  m.dipole[1] = -0.5 * v * (l2 - l1);
  m.dipole[2] = -(v * dx - v * v * theta);
  return m;
}

namespace {

/// The three non-zero clamped quadratic B-splines on span k of knot vector t (span k is
/// [t[k+2], t[k+3]]), at s: B_{k}, B_{k+1}, B_{k+2} (NURBS book A2.2).
std::array<double, 3> basisOnSpan(const std::vector<double>& t, int k, double s) {
  const int i = k + 2;
  std::array<double, 3> n{1.0, 0.0, 0.0};
  double left[3], right[3];
  for (int j = 1; j <= 2; ++j) {
    left[j] = s - t[static_cast<std::size_t>(i + 1 - j)];
    right[j] = t[static_cast<std::size_t>(i + j)] - s;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[static_cast<std::size_t>(r)] / (right[r + 1] + left[j - r]);
      n[static_cast<std::size_t>(r)] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[static_cast<std::size_t>(j)] = saved;
  }
  return n;
}

struct Segment {
  int first_panel = 0, spans = 0, first_basis = 0;
  std::vector<double> knots;  // clamped, local arclength from the segment start
};

}  // namespace

BsplineHullBasis bsplineHullBasis(const OuterPanels& p, const Eigen::Vector2d& origin) {
  const int np = p.size();
  if (np < 1) throw std::invalid_argument("bsplineHullBasis: no panels");
  // Segments between corners.
  std::vector<Segment> segs;
  for (int j = 0; j < np; ++j) {
    const Eigen::Vector2d tj = (p.end_E.col(j) - p.start_E.col(j)) / p.length_m(j);
    bool corner = j == 0;
    if (j > 0) {
      const Eigen::Vector2d tp = (p.end_E.col(j - 1) - p.start_E.col(j - 1)) / p.length_m(j - 1);
      corner = tj.dot(tp) < kCornerCos;
    }
    if (corner) segs.push_back({j, 0, 0, {}});
    ++segs.back().spans;
  }
  int nb = 0;
  for (Segment& s : segs) {
    s.first_basis = nb;
    nb += s.spans + 2;
    s.knots = {0.0, 0.0, 0.0};
    double acc = 0.0;
    for (int k = 0; k < s.spans; ++k) {
      acc += p.length_m(s.first_panel + k);
      s.knots.push_back(acc);
    }
    s.knots.push_back(acc);
    s.knots.push_back(acc);
  }
  BsplineHullBasis b;
  b.unknowns = nb;
  for (const Segment& sg : segs) {
    for (int k = 0; k < sg.spans; ++k) {
      b.panel_first_basis.push_back(sg.first_basis + k);
      b.panel_segment.push_back(static_cast<int>(b.segment_knots.size()));
      b.panel_span.push_back(k);
    }
    b.segment_knots.push_back(sg.knots);
  }
  b.collocation.resize(2, nb);
  b.collocation_panel.reserve(static_cast<std::size_t>(nb));
  b.collocation_u.reserve(static_cast<std::size_t>(nb));
  b.normal.resize(2, nb);
  b.modes.resize(nb, 3);
  b.values.setZero(nb, nb);
  b.weighted_modes.setZero(nb, 3);
  auto modesAt = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& n) {
    const double y = x.x() - origin.x(), z = x.y() - origin.y();
    return Eigen::RowVector3d(n.x(), n.y(), y * n.y() - z * n.x());
  };
  // Collocation: Greville points, the two at the segment ends a quarter span inwards; B_m there.
  for (const Segment& s : segs) {
    for (int m = 0; m < s.spans + 2; ++m) {
      double xi = 0.5 * (s.knots[static_cast<std::size_t>(m + 1)] +
                         s.knots[static_cast<std::size_t>(m + 2)]);
      if (m == 0) xi = 0.25 * s.knots[3];
      if (m == s.spans + 1)
        xi = s.knots.back() - 0.25 * (s.knots.back() - s.knots[static_cast<std::size_t>(s.spans + 1)]);
      int k = 0;
      while (k + 1 < s.spans && xi > s.knots[static_cast<std::size_t>(k + 3)]) ++k;
      const int j = s.first_panel + k;
      const double local = xi - s.knots[static_cast<std::size_t>(k + 2)];
      const Eigen::Vector2d x =
          p.start_E.col(j) + local / p.length_m(j) * (p.end_E.col(j) - p.start_E.col(j));
      const int i = s.first_basis + m;
      b.collocation.col(i) = x;
      b.collocation_panel.push_back(j);
      b.collocation_u.push_back(local / p.length_m(j));
      b.normal.col(i) = p.normal_E.col(j);
      b.modes.row(i) = modesAt(x, p.normal_E.col(j));
      const auto v = basisOnSpan(s.knots, k, xi);
      for (int r = 0; r < 3; ++r) b.values(i, s.first_basis + k + r) = v[static_cast<std::size_t>(r)];
    }
  }
  // ∫ B_m n_k (3-point Gauss per span: B n_k is at most cubic).
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  for (const Segment& s : segs)
    for (int k = 0; k < s.spans; ++k) {
      const int j = s.first_panel + k;
      const double L = p.length_m(j), s0 = s.knots[static_cast<std::size_t>(k + 2)];
      for (int g = 0; g < 3; ++g) {
        const double sg = 0.5 * L * (1.0 + gx[g]);
        const Eigen::Vector2d x = p.start_E.col(j) + sg / L * (p.end_E.col(j) - p.start_E.col(j));
        const auto v = basisOnSpan(s.knots, k, s0 + sg);
        const Eigen::RowVector3d nk = modesAt(x, p.normal_E.col(j));
        for (int r = 0; r < 3; ++r)
          b.weighted_modes.row(s.first_basis + k + r) += 0.5 * L * gw[g] * v[static_cast<std::size_t>(r)] * nk;
      }
    }
  Eigen::MatrixXd dipole;
  bsplineRankineRows(p, b, b.collocation, &b.source, &dipole);
  b.lhs = kPi * b.values - dipole;
  return b;
}

std::array<double, 3> BsplineHullBasis::basisOnPanel(const OuterPanels& p, int j,
                                                     double u) const {
  const std::vector<double>& t =
      segment_knots[static_cast<std::size_t>(panel_segment[static_cast<std::size_t>(j)])];
  const int k = panel_span[static_cast<std::size_t>(j)];
  return basisOnSpan(t, k, t[static_cast<std::size_t>(k + 2)] + u * p.length_m(j));
}

std::array<double, 3> BsplineHullBasis::slopeOnPanel(const OuterPanels& p, int j,
                                                     double u) const {
  // Each B is a quadratic in u on the span: its derivative from the values at u = 0, ½, 1 is
  // exact, B'(u) = B0 (4u − 3) + B½ (4 − 8u) + B1 (4u − 1).
  const auto b0 = basisOnPanel(p, j, 0.0), bh = basisOnPanel(p, j, 0.5),
             b1 = basisOnPanel(p, j, 1.0);
  std::array<double, 3> d{};
  for (std::size_t r = 0; r < 3; ++r)
    d[r] = (b0[r] * (4 * u - 3) + bh[r] * (4 - 8 * u) + b1[r] * (4 * u - 1)) / p.length_m(j);
  return d;
}

void bsplineRankineRows(const OuterPanels& p, const BsplineHullBasis& b,
                        const Eigen::Matrix2Xd& field, Eigen::MatrixXd* source,
                        Eigen::MatrixXd* dipole) {
  // Exact moments: B on a span = c0 + c1 σ + c2 σ² (σ from the span start).
  const Eigen::Index nf = field.cols();
  source->setZero(nf, b.unknowns);
  dipole->setZero(nf, b.unknowns);
  for (int j = 0; j < p.size(); ++j) {
    const double L = p.length_m(j);
    const Eigen::Vector2d a = p.start_E.col(j), t = (p.end_E.col(j) - a) / L, n = p.normal_E.col(j);
    const auto f0 = b.basisOnPanel(p, j, 0.0), fh = b.basisOnPanel(p, j, 0.5),
               fl = b.basisOnPanel(p, j, 1.0);
    std::array<std::array<double, 3>, 3> c;  // c[r] = (c0, c1, c2) of B_{first + r}
    for (int r = 0; r < 3; ++r) {
      const double c2 = 2.0 * (f0[r] - 2.0 * fh[r] + fl[r]) / (L * L);
      c[static_cast<std::size_t>(r)] = {f0[r], (fl[r] - f0[r]) / L - c2 * L, c2};
    }
    const int first = b.panel_first_basis[static_cast<std::size_t>(j)];
    for (Eigen::Index i = 0; i < nf; ++i) {
      const Eigen::Vector2d x = field.col(i);
      for (int image = 0; image < 2; ++image) {
        const Eigen::Vector2d xp = image ? Eigen::Vector2d(x.x(), -x.y()) : x;
        const double u = (xp - a).dot(t);
        double v = (xp - a).dot(n);
        if (std::abs(v) < 1e-12 * L) v = 0.0;
        const RankineSpanMoments mo = rankineSpanMoments(-u, L - u, v);
        const double sign = image ? -1.0 : 1.0;  // G0 = ln r − ln r₁
        for (int r = 0; r < 3; ++r) {
          const auto& cc = c[static_cast<std::size_t>(r)];
          // In x = σ − u: q0 + q1 x + q2 x².
          const double q0 = cc[0] + cc[1] * u + cc[2] * u * u, q1 = cc[1] + 2.0 * cc[2] * u,
                       q2 = cc[2];
          (*source)(i, first + r) +=
              sign * (q0 * mo.source[0] + q1 * mo.source[1] + q2 * mo.source[2]);
          (*dipole)(i, first + r) +=
              sign * (q0 * mo.dipole[0] + q1 * mo.dipole[1] + q2 * mo.dipole[2]);
        }
      }
    }
  }
}

Eigen::Matrix3d bsplineRankineAddedMass(const OuterPanels& panels, double density,
                                        int* unknowns) {
  const BsplineHullBasis b = bsplineHullBasis(panels);
  if (unknowns != nullptr) *unknowns = b.unknowns;
  const Eigen::MatrixXd rhs = b.source * b.values.partialPivLu().solve(Eigen::MatrixXd(b.modes));
  const Eigen::MatrixXd coef = b.lhs.partialPivLu().solve(rhs);
  return -density * b.weighted_modes.transpose() * coef;
}

GaussPointColumns gaussPointColumns(const OuterPanels& panels, const BsplineHullBasis* basis,
                                    const std::vector<double>& gx) {
  GaussPointColumns c;
  const int n = panels.size(), ng = static_cast<int>(gx.size());
  const int per = c.per = basis != nullptr ? 3 : 1;
  c.col.resize(static_cast<std::size_t>(n) * ng * per);
  c.wt.assign(c.col.size(), 1.0);
  for (int j = 0; j < n; ++j)
    for (int g = 0; g < ng; ++g) {
      const std::size_t o = static_cast<std::size_t>(j * ng + g) * per;
      if (basis == nullptr) {
        c.col[o] = j;
        continue;
      }
      const auto v = basis->basisOnPanel(panels, j, 0.5 * (1.0 + gx[static_cast<std::size_t>(g)]));
      for (int r = 0; r < 3; ++r) {
        c.col[o + r] = basis->panel_first_basis[static_cast<std::size_t>(j)] + r;
        c.wt[o + r] = v[static_cast<std::size_t>(r)];
      }
    }
  return c;
}

}  // namespace svs
