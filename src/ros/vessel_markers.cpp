// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/vessel_markers.hpp"

#include <geometry_msgs/Point.h>
#include <std_msgs/ColorRGBA.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/hull/hull_section.hpp"

namespace svs_ros {

namespace {

using visualization_msgs::Marker;

// Marker namespaces (one id per tank in the tank namespaces, id 0 elsewhere).
constexpr char kNsHull[] = "hull";
constexpr char kNsHullOutline[] = "hull_outline";
constexpr char kNsTankWalls[] = "tank_walls";
constexpr char kNsTankLiquid[] = "tank_liquid";
constexpr char kNsTankSurface[] = "tank_free_surface";
constexpr char kNsSea[] = "sea";
constexpr char kNsSeaLine[] = "sea_line";
constexpr char kNsProbes[] = "wave_probes";
constexpr char kNsLoadPrefix[] = "load/";
// The arrow of hydrostatic + weight + the calm liquid weights (weight and hydrostatic are not
// drawn on their own: each is the whole displacement, ~10-100 times the wave loads).
constexpr char kStaticBalance[] = "static_balance";

std_msgs::ColorRGBA rgba(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

// Colours [0-1]. The hull is translucent so the (opaque) liquid shows through it.
const std_msgs::ColorRGBA kHullColor = rgba(0.5f, 0.52f, 0.56f, 0.4f);
const std_msgs::ColorRGBA kHullLineColor = rgba(0.3f, 0.31f, 0.34f, 1.0f);
const std_msgs::ColorRGBA kWallColor = rgba(0.08f, 0.08f, 0.1f, 1.0f);
const std_msgs::ColorRGBA kLiquidColor = rgba(0.05f, 0.3f, 0.85f, 1.0f);
const std_msgs::ColorRGBA kLiquidTopColor = rgba(0.35f, 0.7f, 1.0f, 1.0f);
const std_msgs::ColorRGBA kSurfaceLineColor = rgba(0.85f, 0.95f, 1.0f, 1.0f);
const std_msgs::ColorRGBA kSeaColor = rgba(0.0f, 0.45f, 0.7f, 0.55f);
const std_msgs::ColorRGBA kSeaLineColor = rgba(0.0f, 0.3f, 0.45f, 1.0f);
const std_msgs::ColorRGBA kProbeColor = rgba(1.0f, 0.55f, 0.0f, 1.0f);
const std::array<std_msgs::ColorRGBA, 8> kLoadColors = {
    rgba(0.9f, 0.1f, 0.1f, 1.0f),  rgba(0.1f, 0.7f, 0.1f, 1.0f), rgba(0.95f, 0.6f, 0.0f, 1.0f),
    rgba(0.6f, 0.2f, 0.8f, 1.0f),  rgba(0.0f, 0.7f, 0.7f, 1.0f), rgba(0.8f, 0.0f, 0.5f, 1.0f),
    rgba(0.45f, 0.3f, 0.1f, 1.0f), rgba(0.3f, 0.3f, 0.3f, 1.0f)};

// Unit direction of the light used to shade the triangle lists by hand (per-vertex colours;
// rviz lights TRIANGLE_LIST markers flatly): from the camera side (+x), a little from above.
const Eigen::Vector3d& lightDirection() {
  static const Eigen::Vector3d l = Eigen::Vector3d(1.0, -0.35, 0.6).normalized();
  return l;
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

using svs::cross2;

/// Shoelace area of a closed polygon [m²]; > 0 counter-clockwise.
double signedArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) a += cross2(p[i], p[(i + 1) % n]);
  return 0.5 * a;
}

/// Crossing-number test of q against the closed polygon p.
bool insidePolygon(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& q) {
  bool inside = false;
  for (std::size_t i = 0, n = p.size(), j = n - 1; i < n; j = i++) {
    if ((p[i].y() > q.y()) != (p[j].y() > q.y())) {
      const double y_cross =
          p[i].x() + (q.y() - p[i].y()) * (p[j].x() - p[i].x()) / (p[j].y() - p[i].y());
      if (q.x() < y_cross) inside = !inside;
    }
  }
  return inside;
}

/// Ear clipping of the closed polygon `p` (either orientation): appends 3 points per triangle
/// to `tri`. `work` is scratch. Collinear vertices (a calm free surface) are dropped without a
/// triangle. Returns false (with `tri` partly filled: the caller resets it) if the polygon is
/// degenerate or not simple so that no ear is found. O(n²) for the shapes drawn here.
bool earClip(const std::vector<Eigen::Vector2d>& p, double length_scale, std::vector<int>* work,
             std::vector<Eigen::Vector2d>* tri) {
  const int n = static_cast<int>(p.size());
  if (n < 3) return false;
  const double area = signedArea(p);
  const double eps = 1e-12 * length_scale * length_scale;
  if (std::abs(area) <= eps) return false;
  const double s = area > 0.0 ? 1.0 : -1.0;
  std::vector<int>& v = *work;
  v.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
  // q inside or on triangle (a, b, c) of orientation s.
  auto in_triangle = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    return s * cross2(b - a, q - a) >= -eps && s * cross2(c - b, q - b) >= -eps &&
           s * cross2(a - c, q - c) >= -eps;
  };
  std::size_t cursor = 0;
  while (v.size() > 3) {
    const std::size_t m = v.size();
    bool clipped = false;
    for (std::size_t step = 0; step < m && !clipped; ++step) {
      const std::size_t i = (cursor + step) % m;
      const Eigen::Vector2d& a = p[static_cast<std::size_t>(v[(i + m - 1) % m])];
      const Eigen::Vector2d& b = p[static_cast<std::size_t>(v[i])];
      const Eigen::Vector2d& c = p[static_cast<std::size_t>(v[(i + 1) % m])];
      if (s * cross2(b - a, c - b) <= eps) continue;  // reflex or straight
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        if (j == i || j == (i + 1) % m || j == (i + m - 1) % m) continue;
        const Eigen::Vector2d& q = p[static_cast<std::size_t>(v[j])];
        if (q == a || q == b || q == c) continue;
        empty = !in_triangle(q, a, b, c);
      }
      if (!empty) continue;
      tri->push_back(a);
      tri->push_back(b);
      tri->push_back(c);
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
      cursor = i % v.size();
      clipped = true;
    }
    if (clipped) continue;
    // No ear: drop a straight (collinear, not folded back) vertex, if any.
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const Eigen::Vector2d& a = p[static_cast<std::size_t>(v[(i + m - 1) % m])];
      const Eigen::Vector2d& b = p[static_cast<std::size_t>(v[i])];
      const Eigen::Vector2d& c = p[static_cast<std::size_t>(v[(i + 1) % m])];
      if (std::abs(cross2(b - a, c - b)) <= eps && (b - a).dot(c - b) >= 0.0) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        cursor = i % v.size();
        clipped = true;
      }
    }
    if (!clipped) return false;
  }
  const Eigen::Vector2d& a = p[static_cast<std::size_t>(v[0])];
  const Eigen::Vector2d& b = p[static_cast<std::size_t>(v[1])];
  const Eigen::Vector2d& c = p[static_cast<std::size_t>(v[2])];
  if (std::abs(cross2(b - a, c - a)) > eps) {
    tri->push_back(a);
    tri->push_back(b);
    tri->push_back(c);
  }
  return true;
}

/// A marker with the fields every one here shares (action ADD, identity pose, opaque white).
Marker makeMarker(const std::string& frame, const std::string& ns, int id, int type,
                  bool frame_locked) {
  Marker m;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color = rgba(1.0f, 1.0f, 1.0f, 1.0f);
  m.frame_locked = frame_locked;
  return m;
}

/// Appends triangle (a, b, c) [m] to a TRIANGLE_LIST with per-vertex colours: `base` shaded by
/// the face's angle to lightDirection() (either side lit: rviz draws both faces).
void pushTriangle(Marker* m, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c, const std_msgs::ColorRGBA& base) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  const double f = len > 0.0 ? 0.45 + 0.55 * std::abs(n.dot(lightDirection())) / len : 0.45;
  const std_msgs::ColorRGBA shaded =
      rgba(static_cast<float>(f * base.r), static_cast<float>(f * base.g),
           static_cast<float>(f * base.b), base.a);
  for (const Eigen::Vector3d* p : {&a, &b, &c}) {
    m->points.push_back(point(p->x(), p->y(), p->z()));
    m->colors.push_back(shaded);
  }
}

/// rviz flags an empty TRIANGLE_LIST as an error: give it one zero-area triangle instead.
void keepNonEmpty(Marker* m) {
  if (!m->points.empty()) return;
  for (int i = 0; i < 3; ++i) {
    m->points.push_back(point(0.0, 0.0, 0.0));
    m->colors.push_back(m->color);
  }
}

/// The closed polygon `poly` (y-z [m]) extruded over x in [x0, x1]: both caps from the 2-D
/// triangles `tri` (3 points each) and one quad per edge, coloured `side` (or `top` for the
/// edges with index in [top_begin, top_end), e.g. the free surface).
void pushExtrusion(Marker* m, const std::vector<Eigen::Vector2d>& poly,
                   const std::vector<Eigen::Vector2d>& tri, double x0, double x1,
                   const std_msgs::ColorRGBA& side, const std_msgs::ColorRGBA& top,
                   std::size_t top_begin, std::size_t top_end) {
  auto at = [](double x, const Eigen::Vector2d& p) { return Eigen::Vector3d(x, p.x(), p.y()); };
  for (std::size_t i = 0; i + 2 < tri.size(); i += 3) {
    pushTriangle(m, at(x1, tri[i]), at(x1, tri[i + 1]), at(x1, tri[i + 2]), side);
    pushTriangle(m, at(x0, tri[i]), at(x0, tri[i + 2]), at(x0, tri[i + 1]), side);
  }
  for (std::size_t i = 0, n = poly.size(); i < n; ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % n];
    if (p == q) continue;
    const std_msgs::ColorRGBA& c = i >= top_begin && i < top_end ? top : side;
    pushTriangle(m, at(x0, p), at(x0, q), at(x1, q), c);
    pushTriangle(m, at(x0, p), at(x1, q), at(x1, p), c);
  }
}

/// The tank's inner outline in the tank frame [m]: closed, counter-clockwise, from the left
/// end of the bottom; the lower and upper chamfers cut the corners (TankConfig).
std::vector<Eigen::Vector2d> tankOutline_T(const svs::TankConfig& c) {
  const double b = 0.5 * c.breadth_m, h = c.height_m;
  const svs::ChamferConfig& lo = c.lower_chamfer;
  const svs::ChamferConfig& up = c.upper_chamfer;
  std::vector<Eigen::Vector2d> w;
  if (lo.present()) {
    w.emplace_back(-b + lo.width_m, 0.0);
    w.emplace_back(b - lo.width_m, 0.0);
    w.emplace_back(b, lo.height_m);
  } else {
    w.emplace_back(-b, 0.0);
    w.emplace_back(b, 0.0);
  }
  if (up.present()) {
    w.emplace_back(b, h - up.height_m);
    w.emplace_back(b - up.width_m, h);
    w.emplace_back(-b + up.width_m, h);
    w.emplace_back(-b, h - up.height_m);
  } else {
    w.emplace_back(b, h);
    w.emplace_back(-b, h);
  }
  if (lo.present()) w.emplace_back(-b, lo.height_m);
  return w;
}

}  // namespace

struct VesselMarkers::Impl {
  struct Tank {
    std::vector<Eigen::Vector2d> outline_T;  // inner wall outline, tank frame [m], CCW
    std::vector<double> arc;                 // arc length at each outline vertex [m]
    double perimeter = 0.0;                  // [m]
    Eigen::Vector2d position_B = Eigen::Vector2d::Zero();  // tank origin in B [m]
    double calm_weight = 0.0;                              // ρ_l g A_calm [N/m]
    std::string load_name;                                 // "tank.<name>"
    int liquid = -1, surface = -1;                         // marker indices in msg
  };
  struct Load {
    std::string name;
    int marker = -1;
  };

  MarkerConfig config;
  visualization_msgs::MarkerArray msg;
  visualization_msgs::MarkerArray first;  // DELETEALL + msg: the first update only
  bool first_update = true;

  double scale = 1.0;        // section size: line widths, sphere and arrow sizes [m]
  double half_length = 0.5;  // half the extrusion along x [m]
  double front_x = 0.5;      // x of the liquid's front face, just in front of the hull [m]
  double lines_x = 0.5;      // x of the tank wall and free-surface lines [m]

  std::vector<Eigen::Vector2d> hull_B;  // hull outline in B [m], CCW; empty: no hull
  std::vector<Tank> tanks;
  int sea_sheet = -1, sea_line = -1, probes = -1;
  Eigen::VectorXd sea_y, sea_eta, probe_y, probe_eta;
  std::vector<char> sea_inside;
  std::vector<Load> loads;
  double gravity_m_s2 = svs::kStandardGravity;

  // Scratch, reused every update.
  std::vector<Eigen::Vector2d> poly, tri;
  std::vector<int> work;

  Marker& marker(int index) { return msg.markers[static_cast<std::size_t>(index)]; }
  int add(Marker m) {
    msg.markers.push_back(std::move(m));
    return static_cast<int>(msg.markers.size()) - 1;
  }

  /// Perimeter coordinate of the point of tank t's outline closest to r (tank frame) [m].
  static double arcOf(const Tank& t, const Eigen::Vector2d& r) {
    double best = std::numeric_limits<double>::infinity(), s = 0.0;
    for (std::size_t e = 0, n = t.outline_T.size(); e < n; ++e) {
      const Eigen::Vector2d& a = t.outline_T[e];
      const Eigen::Vector2d d = t.outline_T[(e + 1) % n] - a;
      const double u = std::clamp((r - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      const double dist = (a + u * d - r).squaredNorm();
      if (dist < best) {
        best = dist;
        s = t.arc[e] + u * d.norm();
      }
    }
    return s;
  }

  /// Tank bottom height at tank-frame y (bottom and lower chamfers; the wall foot beyond) [m].
  static double bottomZ(const svs::TankConfig& c, double y) {
    const double b = 0.5 * c.breadth_m, ay = std::min(std::abs(y), b);
    if (!c.lower_chamfer.present()) return 0.0;
    const double y0 = b - c.lower_chamfer.width_m;
    return ay <= y0 ? 0.0 : c.lower_chamfer.height_m * (ay - y0) / c.lower_chamfer.width_m;
  }

  /// Fallback fill under the markers when the liquid polygon cannot be ear-clipped (not
  /// simple): vertical strips from each free-surface segment down to the bottom, split at the
  /// chamfer corners; under an overturning crest the strips overlap (the pocket is filled).
  void stripFill(const svs::TankConfig& c, const Eigen::Matrix2Xd& m) {
    const double b = 0.5 * c.breadth_m;
    const double w = c.lower_chamfer.present() ? c.lower_chamfer.width_m : 0.0;
    const double kinks[2] = {-b + w, b - w};
    for (Eigen::Index i = 0; i + 1 < m.cols(); ++i) {
      const Eigen::Vector2d p(std::clamp(m(0, i), -b, b), m(1, i));
      const Eigen::Vector2d q(std::clamp(m(0, i + 1), -b, b), m(1, i + 1));
      // Segment parameters of the pieces' ends: 0, the kinks crossed (in order), 1.
      std::array<double, 4> ts = {0.0, 1.0, 1.0, 1.0};
      std::size_t nt = 1;
      for (double k : kinks) {
        const double u = q.x() != p.x() ? (k - p.x()) / (q.x() - p.x()) : -1.0;
        if (u > 0.0 && u < 1.0) ts[nt++] = u;
      }
      if (nt == 3 && ts[1] > ts[2]) std::swap(ts[1], ts[2]);
      ts[nt] = 1.0;
      for (std::size_t j = 0; j < nt; ++j) {
        const Eigen::Vector2d s0 = p + ts[j] * (q - p);
        const Eigen::Vector2d s1 = p + ts[j + 1] * (q - p);
        const Eigen::Vector2d b0(s0.x(), bottomZ(c, s0.x())), b1(s1.x(), bottomZ(c, s1.x()));
        tri.push_back(b0);
        tri.push_back(b1);
        tri.push_back(s1);
        tri.push_back(b0);
        tri.push_back(s1);
        tri.push_back(s0);
      }
    }
  }

  void updateLiquid(const svs::VesselSimulation& sim, int k) {
    Tank& t = tanks[static_cast<std::size_t>(k)];
    const svs::TankConfig& c = sim.tankConfig(k);
    const Eigen::Matrix2Xd& m = sim.tankState(k).markers;  // tank frame, −y wall to +y wall
    const std::size_t n = static_cast<std::size_t>(m.cols());
    Marker& liquid = marker(t.liquid);
    Marker& surface = marker(t.surface);
    liquid.points.clear();
    liquid.colors.clear();
    surface.points.clear();
    if (n < 2) {  // no free surface: nothing to draw
      keepNonEmpty(&liquid);
      surface.points.assign(2, point(lines_x, t.position_B.x(), t.position_B.y()));
      return;
    }
    // The liquid polygon (tank frame): the markers left to right, then the walls from the
    // +y contact point down round the bottom and up to the −y contact point (clockwise).
    poly.clear();
    for (std::size_t i = 0; i < n; ++i) poly.emplace_back(m(0, i), m(1, i));
    const double s_right = arcOf(t, poly.back()), s_left = arcOf(t, poly.front());
    const double back_len = std::fmod(s_right - s_left + 2.0 * t.perimeter, t.perimeter);
    const double tol = 1e-9 * t.perimeter;
    const std::size_t nw = t.outline_T.size();
    std::size_t e = 0;  // outline vertex at or before s_right
    while (e + 1 < nw && t.arc[e + 1] <= s_right) ++e;
    for (std::size_t j = 0; j < nw; ++j) {
      const std::size_t v = (e + nw - j) % nw;
      const double d = std::fmod(s_right - t.arc[v] + 2.0 * t.perimeter, t.perimeter);
      if (d >= back_len - tol) break;
      if (d > tol) poly.push_back(t.outline_T[v]);
    }
    tri.clear();
    if (!earClip(poly, scale, &work, &tri)) {
      tri.clear();
      stripFill(c, m);
    }
    // Tank frame -> body frame.
    for (Eigen::Vector2d& p : poly) p += t.position_B;
    for (Eigen::Vector2d& p : tri) p += t.position_B;
    pushExtrusion(&liquid, poly, tri, -front_x, front_x, kLiquidColor, kLiquidTopColor, 0, n - 1);
    for (std::size_t i = 0; i < n; ++i)
      surface.points.push_back(point(lines_x, poly[i].x(), poly[i].y()));
  }

  void updateSea(const svs::VesselSimulation& sim, const Eigen::Vector3d& q) {
    const double t = sim.time();
    sim.waves().elevation(sea_y, t, &sea_eta);
    Marker& line = marker(sea_line);
    Marker& sheet = marker(sea_sheet);
    const std::size_t n = static_cast<std::size_t>(sea_y.size());
    for (std::size_t i = 0; i < n; ++i) {
      geometry_msgs::Point& p = line.points[i];
      p.y = sea_y[static_cast<Eigen::Index>(i)];
      p.z = sea_eta[static_cast<Eigen::Index>(i)];
    }
    // The sheet is cut where it is inside the hull (at the body's current pose).
    const double ca = std::cos(q[2]), sa = std::sin(q[2]);
    auto inside = [&](const Eigen::Vector2d& r_E) {
      if (hull_B.empty()) return false;
      const Eigen::Vector2d d(r_E.x() - q[0], r_E.y() - q[1]);
      return insidePolygon(hull_B,
                           Eigen::Vector2d(ca * d.x() + sa * d.y(), -sa * d.x() + ca * d.y()));
    };
    auto sample = [&](std::size_t i) {
      return Eigen::Vector2d(sea_y[static_cast<Eigen::Index>(i)],
                             sea_eta[static_cast<Eigen::Index>(i)]);
    };
    for (std::size_t i = 0; i < n; ++i) sea_inside[i] = inside(sample(i)) ? 1 : 0;
    sheet.points.clear();
    sheet.colors.clear();
    const double h = half_length;
    auto quad = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      const Eigen::Vector3d a0(-h, a.x(), a.y()), a1(h, a.x(), a.y());
      const Eigen::Vector3d b0(-h, b.x(), b.y()), b1(h, b.x(), b.y());
      pushTriangle(&sheet, a0, b0, b1, kSeaColor);
      pushTriangle(&sheet, a0, b1, a1, kSeaColor);
    };
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const Eigen::Vector2d a = sample(i), b = sample(i + 1);
      const bool in_a = sea_inside[i] != 0, in_b = sea_inside[i + 1] != 0;
      if (in_a && in_b) continue;
      if (!in_a && !in_b) {
        quad(a, b);
        continue;
      }
      // One end inside: bisect for the hull crossing, keep the outside part.
      double lo = 0.0, hi = 1.0;  // inside(a + lo (b − a)) == in_a
      for (int it = 0; it < 20; ++it) {
        const double mid = 0.5 * (lo + hi);
        (inside(a + mid * (b - a)) == in_a ? lo : hi) = mid;
      }
      if (in_a)
        quad(a + hi * (b - a), b);
      else
        quad(a, a + lo * (b - a));
    }
    keepNonEmpty(&sheet);  // e.g. all of [sea_y_min, sea_y_max] inside the hull
    if (probes >= 0) {
      sim.waves().elevation(probe_y, t, &probe_eta);
      Marker& spheres = marker(probes);
      for (std::size_t i = 0; i < spheres.points.size(); ++i)
        spheres.points[i].z = probe_eta[static_cast<Eigen::Index>(i)];
    }
  }

  void updateLoads(const Eigen::Vector3d& q,
                   const std::vector<std::pair<std::string, Eigen::Vector3d>>& named) {
    if (config.load_scale_m_per_n <= 0.0) return;
    const double x = lines_x + 0.004 * scale;
    if (!named.empty()) {
      // What is drawn: every named load but weight and hydrostatic (each is the whole
      // displacement, 10-100 times the wave loads); the tank loads less their calm liquid
      // weight (the sloshing part); static_balance = hydrostatic + weight + the calm liquid
      // weights (the restoring force about the equilibrium). The arrows sum to the total load.
      bool has_balance = false;
      for (const auto& l : named) has_balance |= l.first == "weight" || l.first == "hydrostatic";
      Eigen::Vector2d balance = Eigen::Vector2d::Zero();
      for (const auto& l : named) {
        const Eigen::Vector2d f(l.second[0], l.second[1]);
        if (l.first == "weight" || l.first == "hydrostatic") {
          balance += f;
          continue;
        }
        Eigen::Vector2d shown = f;
        for (const Tank& t : tanks)
          if (l.first == t.load_name) {
            shown.y() += t.calm_weight;
            if (has_balance) balance.y() -= t.calm_weight;
          }
        drawLoad(l.first, shown, x, q);
      }
      if (has_balance) drawLoad(kStaticBalance, balance, x, q);
    }
    for (const Load& l : loads) {  // between load updates: the last loads follow the body
      Marker& a = marker(l.marker);
      const Eigen::Vector2d d(a.points[1].y - a.points[0].y, a.points[1].z - a.points[0].z);
      a.points[0] = point(x, q[0], q[1]);
      a.points[1] = point(x, q[0] + d.x(), q[1] + d.y());
    }
  }

  /// Sets the arrow of load `name` (created at its first appearance) to force f [N/m] at the
  /// body's current origin, (x, q_y, q_z) [m].
  void drawLoad(const std::string& name, const Eigen::Vector2d& f, double x,
                const Eigen::Vector3d& q) {
    auto it =
        std::find_if(loads.begin(), loads.end(), [&](const Load& l) { return l.name == name; });
    if (it == loads.end()) {
      Marker a = makeMarker(config.world_frame, kNsLoadPrefix + name, 0, Marker::ARROW, false);
      a.scale.x = 0.012 * scale;  // shaft diameter [m]
      a.scale.y = 0.03 * scale;   // head diameter [m]
      a.scale.z = 0.04 * scale;   // head length [m]
      a.color = kLoadColors[loads.size() % kLoadColors.size()];
      a.points.resize(2);
      loads.push_back({name, add(std::move(a))});
      it = loads.end() - 1;
    }
    Marker& a = marker(it->marker);
    Eigen::Vector2d d = config.load_scale_m_per_n * f;  // arrow [m]
    const bool visible = d.norm() > 1e-6 * scale;
    // A zero-length arrow has no direction: a tiny upward one, transparent.
    a.color.a = visible ? 1.0f : 0.0f;
    if (!visible) d = Eigen::Vector2d(0.0, 1e-6 * scale);
    a.points[0] = point(x, q[0], q[1]);
    a.points[1] = point(x, q[0] + d.x(), q[1] + d.y());
  }
};

VesselMarkers::VesselMarkers(const svs::VesselSimulation& sim, const MarkerConfig& config)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.config = config;
  d.gravity_m_s2 = sim.scenario().gravity_m_s2;
  const svs::ScenarioConfig& scenario = sim.scenario();

  // The hull, when the scenario has one: the outer flow needs body.hull; without it (tank-only,
  // prescribed motion) the scenario's hull is only the unused default and is not drawn.
  if (const svs::HullHydrodynamics* sea = sim.hydrodynamics()) {
    const Eigen::Matrix2Xd& outline = sea->hull().outline_B();
    for (Eigen::Index i = 0; i < outline.cols(); ++i) d.hull_B.emplace_back(outline.col(i));
  }
  double y_min = 0.0, y_max = 0.0, z_min = 0.0, z_max = 0.0;
  bool any = false;
  auto extend = [&](const Eigen::Vector2d& p) {
    y_min = any ? std::min(y_min, p.x()) : p.x();
    y_max = any ? std::max(y_max, p.x()) : p.x();
    z_min = any ? std::min(z_min, p.y()) : p.y();
    z_max = any ? std::max(z_max, p.y()) : p.y();
    any = true;
  };
  for (const Eigen::Vector2d& p : d.hull_B) extend(p);
  const double hull_breadth = any ? y_max - y_min : 0.0;
  for (const svs::TankConfig& c : scenario.vessel.tanks) {
    extend(c.position_B + Eigen::Vector2d(-0.5 * c.breadth_m, 0.0));
    extend(c.position_B + Eigen::Vector2d(0.5 * c.breadth_m, c.height_m));
  }
  d.scale = any ? std::max({y_max - y_min, z_max - z_min, 1e-3}) : 1.0;
  const double length = config.extrusion_m > 0.0 ? config.extrusion_m
                        : hull_breadth > 0.0     ? hull_breadth
                                                 : d.scale;
  d.half_length = 0.5 * length;
  d.front_x = d.half_length + 0.004 * d.scale;
  d.lines_x = d.front_x + 0.004 * d.scale;

  if (!d.hull_B.empty()) {
    Marker solid = makeMarker(config.base_frame, kNsHull, 0, Marker::TRIANGLE_LIST, true);
    solid.color = kHullColor;
    std::vector<Eigen::Vector2d> tri;
    std::vector<int> work;
    if (!earClip(d.hull_B, d.scale, &work, &tri)) {  // not expected for a valid hull: a fan
      tri.clear();
      Eigen::Vector2d centre = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2d& p : d.hull_B) centre += p;
      centre /= static_cast<double>(d.hull_B.size());
      for (std::size_t i = 0, n = d.hull_B.size(); i < n; ++i) {
        tri.push_back(centre);
        tri.push_back(d.hull_B[i]);
        tri.push_back(d.hull_B[(i + 1) % n]);
      }
    }
    pushExtrusion(&solid, d.hull_B, tri, -d.half_length, d.half_length, kHullColor, kHullColor, 0,
                  0);
    d.add(std::move(solid));
    Marker line = makeMarker(config.base_frame, kNsHullOutline, 0, Marker::LINE_STRIP, true);
    line.scale.x = 0.006 * d.scale;  // line width [m]
    line.color = kHullLineColor;
    for (const Eigen::Vector2d& p : d.hull_B) line.points.push_back(point(0.0, p.x(), p.y()));
    line.points.push_back(line.points.front());
    d.add(std::move(line));
  }

  for (int k = 0; k < sim.numTanks(); ++k) {
    const svs::TankConfig& c = sim.tankConfig(k);
    Impl::Tank t;
    t.outline_T = tankOutline_T(c);
    t.arc.resize(t.outline_T.size());
    for (std::size_t i = 0, n = t.outline_T.size(); i < n; ++i) {
      t.arc[i] = t.perimeter;
      t.perimeter += (t.outline_T[(i + 1) % n] - t.outline_T[i]).norm();
    }
    t.position_B = c.position_B;
    t.calm_weight = c.liquid_density_kg_m3 * d.gravity_m_s2 * c.calmLiquidArea();
    t.load_name = "tank." + c.name;

    Marker walls = makeMarker(config.base_frame, kNsTankWalls, k, Marker::LINE_STRIP, true);
    walls.scale.x = 0.008 * d.scale;
    walls.color = kWallColor;
    for (const Eigen::Vector2d& p : t.outline_T)
      walls.points.push_back(point(d.lines_x, p.x() + t.position_B.x(), p.y() + t.position_B.y()));
    walls.points.push_back(walls.points.front());
    d.add(std::move(walls));

    const std::size_t n = static_cast<std::size_t>(sim.tankState(k).markers.cols());
    Marker liquid = makeMarker(config.base_frame, kNsTankLiquid, k, Marker::TRIANGLE_LIST, true);
    liquid.color = kLiquidColor;
    // Capacity for the worst case (strip fill: up to 3 sub-strips per segment) and caps.
    const std::size_t cap = 3 * (12 * n + 4 * (n + t.outline_T.size()));
    liquid.points.reserve(cap);
    liquid.colors.reserve(cap);
    t.liquid = d.add(std::move(liquid));
    Marker surface = makeMarker(config.base_frame, kNsTankSurface, k, Marker::LINE_STRIP, true);
    surface.scale.x = 0.005 * d.scale;
    surface.color = kSurfaceLineColor;
    surface.points.reserve(n);
    t.surface = d.add(std::move(surface));
    d.tanks.push_back(std::move(t));
  }
  d.poly.reserve(64);
  d.tri.reserve(1024);

  const int points = std::max(config.sea_points, 2);
  d.sea_y = Eigen::VectorXd::LinSpaced(points, config.sea_y_min_m, config.sea_y_max_m);
  d.sea_eta = Eigen::VectorXd::Zero(points);
  d.sea_inside.assign(static_cast<std::size_t>(points), 0);
  Marker sheet = makeMarker(config.world_frame, kNsSea, 0, Marker::TRIANGLE_LIST, false);
  sheet.color = kSeaColor;
  sheet.points.reserve(static_cast<std::size_t>(6 * points));
  sheet.colors.reserve(static_cast<std::size_t>(6 * points));
  d.sea_sheet = d.add(std::move(sheet));
  Marker line = makeMarker(config.world_frame, kNsSeaLine, 0, Marker::LINE_STRIP, false);
  line.scale.x = 0.006 * d.scale;
  line.color = kSeaLineColor;
  line.points.assign(static_cast<std::size_t>(points), point(0.0, 0.0, 0.0));
  d.sea_line = d.add(std::move(line));

  const std::vector<double>& probes = scenario.wave_probes_y_m;
  if (!probes.empty()) {
    d.probe_y =
        Eigen::Map<const Eigen::VectorXd>(probes.data(), static_cast<Eigen::Index>(probes.size()));
    d.probe_eta = Eigen::VectorXd::Zero(d.probe_y.size());
    Marker spheres = makeMarker(config.world_frame, kNsProbes, 0, Marker::SPHERE_LIST, false);
    spheres.scale.x = spheres.scale.y = spheres.scale.z = 0.025 * d.scale;  // diameter [m]
    spheres.color = kProbeColor;
    for (double y : probes) spheres.points.push_back(point(d.half_length, y, 0.0));
    d.probes = d.add(std::move(spheres));
  }
}

VesselMarkers::~VesselMarkers() = default;

const visualization_msgs::MarkerArray& VesselMarkers::update(
    const svs::VesselSimulation& sim, const ros::Time& stamp,
    const std::vector<std::pair<std::string, Eigen::Vector3d>>& loads) {
  Impl& d = *impl_;
  const Eigen::Vector3d q = sim.pose();
  for (int k = 0; k < static_cast<int>(d.tanks.size()); ++k) d.updateLiquid(sim, k);
  d.updateSea(sim, q);
  d.updateLoads(q, loads);
  for (Marker& m : d.msg.markers) m.header.stamp = stamp;
  if (!d.first_update) {
    if (!d.first.markers.empty()) d.first.markers = {};  // published by now
    return d.msg;
  }
  // The first message clears whatever an earlier run (another scenario) left in rviz.
  d.first_update = false;
  d.first.markers.clear();
  Marker clear;
  clear.header.frame_id = d.config.world_frame;
  clear.header.stamp = stamp;
  clear.action = Marker::DELETEALL;
  clear.pose.orientation.w = 1.0;
  d.first.markers.push_back(clear);
  d.first.markers.insert(d.first.markers.end(), d.msg.markers.begin(), d.msg.markers.end());
  return d.first;
}

}  // namespace svs_ros
