// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/hull/wetted_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

std::string poseText(const Eigen::Vector3d& q) {
  return "pose y_o = " + formatValue(q[0]) + " m, z_o = " + formatValue(q[1]) +
         " m, alpha = " + formatValue(q[2]) + " rad";
}

Eigen::Matrix2Xd toMatrix(const std::vector<Eigen::Vector2d>& p) {
  Eigen::Matrix2Xd m(2, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) m.col(i) = p[i];
  return m;
}

double polylineLength(const Eigen::Matrix2Xd& p) {
  double s = 0;
  for (Eigen::Index i = 1; i < p.cols(); ++i) s += (p.col(i) - p.col(i - 1)).norm();
  return s;
}

}  // namespace

const char* wettedStatusName(WettedStatus status) {
  switch (status) {
    case WettedStatus::kTwoCrossings:
      return "two_crossings";
    case WettedStatus::kDry:
      return "dry";
    case WettedStatus::kSubmerged:
      return "submerged";
    case WettedStatus::kMultipleCrossings:
      return "multiple_crossings";
  }
  return "?";
}

const Eigen::Matrix2Xd& WettedSurface::contour_E() const {
  if (!ok()) throw std::logic_error("wetted surface has no single contour: " + message);
  return pieces_E.front();
}

Eigen::Vector2d WettedSurface::firstWaterlinePoint_E() const {
  const Eigen::Matrix2Xd& c = contour_E();
  return c.col(0);
}

Eigen::Vector2d WettedSurface::lastWaterlinePoint_E() const {
  const Eigen::Matrix2Xd& c = contour_E();
  return c.col(c.cols() - 1);
}

Eigen::Matrix2Xd outlineAtPose_E(const HullSection& hull, const Eigen::Vector3d& q) {
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return (r * hull.outline_B()).colwise() + q.head<2>();
}

WettedSurface computeWettedSurface(const HullSection& hull, const Eigen::Vector3d& q) {
  WettedSurface w;
  w.pose = q;
  const Eigen::Matrix2Xd outline = outlineAtPose_E(hull, q);
  const Eigen::Index n = outline.cols();
  // Walk the outline backwards (clockwise around the hull = fluid on the left).
  std::vector<Eigen::Vector2d> walk(n);
  for (Eigen::Index k = 0; k < n; ++k) walk[k] = outline.col((n - k) % n);
  auto wet = [&walk](Eigen::Index k) { return walk[k].y() < 0.0; };

  Eigen::Index num_wet = 0;
  for (Eigen::Index k = 0; k < n; ++k) num_wet += wet(k) ? 1 : 0;
  if (num_wet == 0) {
    w.status = WettedStatus::kDry;
    w.message = "the hull is entirely above the calm waterline z = 0 at " + poseText(q);
    return w;
  }
  if (num_wet == n) {
    w.status = WettedStatus::kSubmerged;
    w.message = "the hull is entirely below the calm waterline z = 0 at " + poseText(q);
    w.pieces_E.push_back(toMatrix(walk));
    return w;
  }
  // Start the walk at a vertex that is wet and whose predecessor is dry.
  Eigen::Index start = 0;
  for (Eigen::Index k = 0; k < n; ++k)
    if (wet(k) && !wet((k + n - 1) % n)) {
      start = k;
      break;
    }
  const double tol = 1e-12 * hull.lengthScale();
  std::vector<Eigen::Vector2d> piece;
  // Waterline point on edge a → b (one wet, one dry); z set to 0 exactly.
  auto crossing = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double t = a.y() / (a.y() - b.y());
    return Eigen::Vector2d(a.x() + t * (b.x() - a.x()), 0.0);
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index k = (start + j) % n, km = (k + n - 1) % n;
    const Eigen::Vector2d& a = walk[km];
    const Eigen::Vector2d& b = walk[k];
    if (wet(k) && !wet(km)) {  // entering the water: a new piece starts on the waterline
      piece.clear();
      piece.push_back(crossing(a, b));
    }
    if (wet(k)) {
      // A wet vertex within `tol` of the previous point (e.g. just below a waterline point)
      // adds nothing but a degenerate panel.
      if ((b - piece.back()).norm() > tol) piece.push_back(b);
      const Eigen::Index kn = (k + 1) % n;
      if (!wet(kn)) {  // leaving the water: close the piece on the waterline
        const Eigen::Vector2d x = crossing(b, walk[kn]);
        if (piece.size() > 1 && (x - piece.back()).norm() <= tol)
          piece.back() = x;
        else
          piece.push_back(x);
        Eigen::Matrix2Xd m = toMatrix(piece);
        w.num_crossings += 2;
        if (polylineLength(m) > tol) w.pieces_E.push_back(std::move(m));
      }
    }
  }
  const std::size_t np = w.pieces_E.size();
  if (np == 0) {
    w.status = WettedStatus::kDry;
    w.message = "the hull only grazes the calm waterline z = 0 at " + poseText(q);
    w.num_crossings = 0;
  } else if (np == 1) {
    w.status = WettedStatus::kTwoCrossings;
    w.num_crossings = 2;
  } else {
    w.status = WettedStatus::kMultipleCrossings;
    w.num_crossings = static_cast<int>(2 * np);
    w.message = "the hull outline crosses the calm waterline z = 0 at " + std::to_string(2 * np) +
                " points (" + std::to_string(np) + " wetted pieces) at " + poseText(q) +
                "; loads are integrated over every piece, but a single wetted contour (BEM "
                "mesh) needs exactly 2 crossings in this version";
  }
  return w;
}

DisplacedSection displacedSection(const WettedSurface& wetted) {
  DisplacedSection d;
  // Shoelace and centroid sums relative to a reference point on z = 0 (rounding), cyclic over
  // each piece: the closing chord of an open piece lies on z = 0 and adds exactly nothing.
  const Eigen::Vector2d ref(wetted.pose[0], 0.0);
  double a2 = 0, sy = 0, sz = 0;
  for (const Eigen::Matrix2Xd& p : wetted.pieces_E) {
    const Eigen::Index m = p.cols();
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Vector2d u = p.col(i) - ref, v = p.col((i + 1) % m) - ref;
      const double c = u.x() * v.y() - u.y() * v.x();
      a2 += c;
      sy += (u.x() + v.x()) * c;
      sz += (u.y() + v.y()) * c;
    }
  }
  // Pieces run clockwise around the displaced region: the signed sums are negative.
  d.area_m2 = -0.5 * a2;
  if (a2 != 0.0) d.centroid_E = ref + Eigen::Vector2d(sy / (3.0 * a2), sz / (3.0 * a2));
  return d;
}

namespace {

// The signed turning of the polygon c at its interior vertex k [rad] (> 0 counter-clockwise).
double turningAt(const Eigen::Matrix2Xd& c, Eigen::Index k) {
  const Eigen::Vector2d t0 = c.col(k) - c.col(k - 1), t1 = c.col(k + 1) - c.col(k);
  return std::atan2(t0.x() * t1.y() - t0.y() * t1.x(), t0.dot(t1));
}

// The clustering map of a node parameter u ∈ [0, 1] to the fraction of the edge's arc length.
double clusteredFraction(NodeClustering clustering, double u) {
  return clustering == NodeClustering::kCosine ? 0.5 * (1.0 - std::cos(kPi * u)) : u;
}

// The interior node parameters u ∈ (0, 1) of the contour edge between vertices a < b (arc
// lengths s), before the clustering map: u = k / intervals without a turning limit. With
// options.max_turn_rad > 0 they equidistribute n(u) = max(intervals, θ'(u) / max_turn) on a
// fine grid in u, θ(σ) the tangent's accumulated |turning| along the edge (each vertex's turn
// spread linearly between the midpoints of its two segments), so no interval turns by more
// than max_turn and a straight edge keeps its uniform parameters.
std::vector<double> edgeNodeParameters(const Eigen::Matrix2Xd& c, const std::vector<double>& s,
                                       Eigen::Index a, Eigen::Index b, int intervals,
                                       const WettedMeshOptions& options) {
  std::vector<double> u;
  // θ at the segment midpoints a..b−1 (piecewise linear between them, flat beyond).
  std::vector<double> mid, theta;
  for (Eigen::Index k = a; k < b; ++k) {
    double turned = theta.empty() ? 0.0 : theta.back();
    if (k > a) turned += std::abs(turningAt(c, k));
    mid.push_back(0.5 * (s[k] + s[k + 1]) - s[a]);
    theta.push_back(turned);
  }
  if (options.max_turn_rad <= 0.0 || theta.back() == 0.0) {
    for (int k = 1; k < intervals; ++k) u.push_back(static_cast<double>(k) / intervals);
    return u;
  }
  const double len = s[b] - s[a];
  auto thetaAt = [&](double sigma) {
    if (sigma <= mid.front()) return theta.front();
    if (sigma >= mid.back()) return theta.back();
    const std::size_t k =
        static_cast<std::size_t>(std::upper_bound(mid.begin(), mid.end(), sigma) - mid.begin());
    const double gap = mid[k] - mid[k - 1];  // 0 only between repeated vertices
    return gap > 0.0 ? theta[k - 1] + (theta[k] - theta[k - 1]) * (sigma - mid[k - 1]) / gap
                     : theta[k];
  };
  constexpr int kGrid = 4096;
  std::vector<double> cum(kGrid + 1, 0.0);  // ∫ n du at the grid points
  double previous = 0.0;
  for (int g = 1; g <= kGrid; ++g) {
    const double u = static_cast<double>(g) / kGrid;
    const double th = thetaAt(clusteredFraction(options.clustering, u) * len);
    const double turn_density = (th - previous) * kGrid / options.max_turn_rad;
    cum[static_cast<std::size_t>(g)] =
        cum[static_cast<std::size_t>(g - 1)] + std::max<double>(intervals, turn_density) / kGrid;
    previous = th;
  }
  const int total = std::max(intervals, static_cast<int>(std::ceil(cum.back() - 1e-9)));
  for (int k = 1; k < total; ++k) {
    const double target = cum.back() * k / total;
    const std::size_t g =
        static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), target) - cum.begin());
    const double w = (target - cum[g - 1]) / (cum[g] - cum[g - 1]);
    u.push_back((static_cast<double>(g - 1) + w) / kGrid);
  }
  return u;
}

}  // namespace

WettedMesh resampleWettedContour(const WettedSurface& wetted, const WettedMeshOptions& options) {
  if (!wetted.ok())
    throw std::invalid_argument("cannot mesh the wetted surface (" +
                                std::string(wettedStatusName(wetted.status)) +
                                "): " + wetted.message);
  const Eigen::Matrix2Xd& c = wetted.contour_E();
  const Eigen::Index m = c.cols();
  // Cumulative arc length and corner vertices.
  std::vector<double> s(m, 0.0);
  for (Eigen::Index i = 1; i < m; ++i) s[i] = s[i - 1] + (c.col(i) - c.col(i - 1)).norm();
  std::vector<Eigen::Index> corners{0};
  for (Eigen::Index i = 1; i + 1 < m; ++i)
    if (std::abs(turningAt(c, i)) > options.corner_angle_rad) corners.push_back(i);
  corners.push_back(m - 1);
  const int edges = static_cast<int>(corners.size()) - 1;
  const int n = options.num_nodes;
  if (n < edges + 1)
    throw std::invalid_argument("wetted mesh: num_nodes = " + std::to_string(n) +
                                " is fewer than the " + std::to_string(edges + 1) +
                                " corner and waterline nodes of the contour");
  // Intervals per edge: the nearest integer to (N − 1) L_e / L, at least one, then the sum
  // corrected one interval at a time where the rounding was worst (symmetric contours get
  // symmetric meshes).
  const double total = s[m - 1];
  std::vector<double> share(edges);
  std::vector<int> intervals(edges);
  int sum = 0;
  for (int e = 0; e < edges; ++e) {
    share[e] = (n - 1) * (s[corners[e + 1]] - s[corners[e]]) / total;
    intervals[e] = std::max(1, static_cast<int>(std::lround(share[e])));
    sum += intervals[e];
  }
  while (sum != n - 1) {
    int best = -1;
    for (int e = 0; e < edges; ++e) {
      if (sum > n - 1 && intervals[e] == 1) continue;
      const double d = intervals[e] - share[e];
      if (best < 0 ||
          (sum > n - 1 ? d > intervals[best] - share[best] : d < intervals[best] - share[best]))
        best = e;
    }
    const int step = sum > n - 1 ? -1 : 1;
    intervals[best] += step;
    sum += step;
  }

  WettedMesh mesh;
  std::vector<Eigen::Vector2d> nodes;
  Eigen::Index seg = 0;  // polygon segment holding the current arc length
  auto pointAt = [&](double target) {
    while (seg + 2 < m && s[seg + 1] < target) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double u = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    return Eigen::Vector2d(c.col(seg) + u * (c.col(seg + 1) - c.col(seg)));
  };
  for (int e = 0; e < edges; ++e) {
    const double s0 = s[corners[e]], len = s[corners[e + 1]] - s0;
    mesh.corner_nodes.push_back(static_cast<int>(nodes.size()));
    nodes.emplace_back(c.col(corners[e]));  // corners exactly
    for (const double u :
         edgeNodeParameters(c, s, corners[e], corners[e + 1], intervals[e], options)) {
      nodes.push_back(pointAt(s0 + clusteredFraction(options.clustering, u) * len));
    }
  }
  mesh.corner_nodes.push_back(static_cast<int>(nodes.size()));
  nodes.emplace_back(c.col(m - 1));
  mesh.nodes_E.resize(2, static_cast<Eigen::Index>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i)
    mesh.nodes_E.col(static_cast<Eigen::Index>(i)) = nodes[i];
  return mesh;
}

}  // namespace svs
