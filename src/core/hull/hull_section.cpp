// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/hull/hull_section.hpp"

#include <algorithm>
#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"

namespace svs {
namespace {

constexpr double kMaxCoordinate_m = 1000.0;

// Proper or touching intersection of closed segments [a, b] and [c, d].
bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto onSegment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                      const Eigen::Vector2d& r) {
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && onSegment(a, b, c)) || (d2 == 0 && onSegment(a, b, d)) ||
         (d3 == 0 && onSegment(c, d, a)) || (d4 == 0 && onSegment(c, d, b));
}

double shoelace(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// The offsets with a repeated closing point removed.
std::vector<Eigen::Vector2d> openOffsets(const std::vector<Eigen::Vector2d>& offsets) {
  std::vector<Eigen::Vector2d> p = offsets;
  if (p.size() >= 2 && p.front() == p.back()) p.pop_back();
  return p;
}

void validateOffsets(const std::string& p, const std::vector<Eigen::Vector2d>& offsets,
                     ConfigErrors& e) {
  const std::string key = p + ".points";
  const std::vector<Eigen::Vector2d> pts = openOffsets(offsets);
  if (pts.size() < 3) {
    e.add(key, "needs at least 3 distinct outline points, got " + std::to_string(pts.size()));
    return;
  }
  bool finite = true;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      const std::string k = key + "[" + std::to_string(i) + "][" + std::to_string(c) + "]";
      const double v = pts[i][c];
      if (!(std::isfinite(v) && std::abs(v) <= kMaxCoordinate_m)) finite = false;
      e.requireInRange(k, v, -kMaxCoordinate_m, kMaxCoordinate_m, "m");
    }
  }
  if (!finite) return;  // the geometric checks below need finite points
  bool distinct = true;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::size_t j = (i + 1) % pts.size();
    if (pts[i] == pts[j]) {
      distinct = false;
      e.add(key + "[" + std::to_string(j) + "]",
            "repeats point " + std::to_string(i) + " (" + formatValue(pts[i].x()) + ", " +
                formatValue(pts[i].y()) + "); consecutive points must differ");
    }
  }
  if (!distinct) return;
  const double area = shoelace(pts);
  if (!(area > 0))
    e.add(key,
          "the outline must be counter-clockwise (hull on the left) with a positive area; "
          "its signed area is " +
              formatValue(area) + " m^2");
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    bool found = false;
    for (std::size_t j = i + 1; j < n && !found; ++j) {
      // Adjacent edges share a vertex: skip them (they are tested by the duplicate check).
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;
      if (segmentsIntersect(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n])) {
        e.add(key, "the outline intersects itself: edge " + std::to_string(i) + "-" +
                       std::to_string((i + 1) % n) + " meets edge " + std::to_string(j) + "-" +
                       std::to_string((j + 1) % n));
        found = true;
      }
    }
    if (found) break;  // one message is enough
  }
  double zmin = pts[0].y(), zmax = pts[0].y();
  for (const auto& q : pts) zmin = std::min(zmin, q.y()), zmax = std::max(zmax, q.y());
  if (!(zmin < 0.0 && zmax >= 0.0))
    e.add(key,
          "the outline must reach the calm waterline z = 0 from below (min z < 0 <= max z; "
          "its z spans [" +
              formatValue(zmin) + ", " + formatValue(zmax) + "] m)");
}

}  // namespace

bool parseHullType(const std::string& name, HullType* out) {
  if (name == "box") {
    *out = HullType::kBox;
    return true;
  }
  if (name == "offsets") {
    *out = HullType::kOffsets;
    return true;
  }
  return false;
}

const char* hullTypeName(HullType type) {
  switch (type) {
    case HullType::kBox:
      return "box";
    case HullType::kOffsets:
      return "offsets";
  }
  return "?";
}

void HullConfig::validate(const std::string& p, ConfigErrors& e) const {
  switch (type) {
    case HullType::kBox: {
      e.requireAboveAtMost(p + ".breadth", breadth_m, 0.0, 500.0, "m");
      e.requireAboveAtMost(p + ".depth", depth_m, 0.0, 500.0, "m");
      e.requireIntInRange(p + ".bilge_segments", bilge_segments, 1, 1000);
      if (!e.empty()) return;  // the checks below are relative to breadth and depth
      if (!(std::isfinite(draught_m) && draught_m > 0.0 && draught_m < depth_m))
        e.add(p + ".draught", "value " + formatValue(draught_m) +
                                  " is outside the allowed range (0, " + formatValue(depth_m) +
                                  ") m (below the depth)");
      e.requireInRange(p + ".bilge_radius", bilge_radius_m, 0.0, std::min(0.5 * breadth_m, depth_m),
                       "m");
      break;
    }
    case HullType::kOffsets:
      validateOffsets(p, offsets_B, e);
      break;
  }
}

Eigen::Matrix2Xd boxOutline_B(const HullConfig& c) {
  const double hb = 0.5 * c.breadth_m, t = c.draught_m, deck = c.depth_m - c.draught_m;
  const double r = c.bilge_radius_m;
  std::vector<Eigen::Vector2d> p;
  auto push = [&p](double y, double z) {
    const Eigen::Vector2d q(y, z);
    if (p.empty() || (q - p.back()).norm() > 0.0) p.push_back(q);
  };
  // Counter-clockwise around the hull: bottom (+y), starboard-side bilge, +y side up, deck (−y),
  // −y side down, −y bilge. Corner points are exact.
  const int n = r > 0.0 ? c.bilge_segments : 0;
  push(-hb + r, -t);
  push(hb - r, -t);
  for (int i = 1; i < n; ++i) {
    const double th = -0.5 * kPi + 0.5 * kPi * i / n;
    push(hb - r + r * std::cos(th), -t + r + r * std::sin(th));
  }
  push(hb, -t + r);
  push(hb, deck);
  push(-hb, deck);
  push(-hb, -t + r);
  for (int i = 1; i < n; ++i) {
    const double th = kPi + 0.5 * kPi * i / n;
    push(-hb + r + r * std::cos(th), -t + r + r * std::sin(th));
  }
  if ((p.front() - p.back()).norm() == 0.0) p.pop_back();
  Eigen::Matrix2Xd out(2, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out.col(i) = p[i];
  return out;
}

HullSection::HullSection(const HullConfig& config, const std::string& prefix) : config_(config) {
  ConfigErrors errors;
  config.validate(prefix, errors);
  errors.throwIfAny();
  if (config.type == HullType::kBox) {
    outline_B_ = boxOutline_B(config);
  } else {
    const std::vector<Eigen::Vector2d> pts = openOffsets(config.offsets_B);
    outline_B_.resize(2, pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) outline_B_.col(i) = pts[i];
  }
  const Eigen::Vector2d lo = outline_B_.rowwise().minCoeff(), hi = outline_B_.rowwise().maxCoeff();
  length_scale_ = (hi - lo).norm();
}

double HullSection::sectionArea() const {
  double a = 0;
  const Eigen::Index n = outline_B_.cols();
  for (Eigen::Index i = 0; i < n; ++i) a += cross2(outline_B_.col(i), outline_B_.col((i + 1) % n));
  return 0.5 * a;
}

double HullSection::keelZ_B() const { return outline_B_.row(1).minCoeff(); }

}  // namespace svs
