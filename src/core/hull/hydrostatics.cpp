// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/hull/hydrostatics.hpp"

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace svs {
namespace {

constexpr int kMaxGaussPoints = 16;

// Number of panels of a piece: open pieces have m − 1, the closed (submerged) loop m.
Eigen::Index numPanels(const Eigen::Matrix2Xd& p, bool closed) {
  return closed ? p.cols() : p.cols() - 1;
}

}  // namespace

void PressureIntegrationOptions::validate(const std::string& p, ConfigErrors& e) const {
  e.requireInRange(p + ".density", density_kg_m3, 1.0, 20000.0, "kg/m^3");
  e.requireInRange(p + ".gravity", gravity_m_s2, 1.0, 30.0, "m/s^2");
  e.requireIntInRange(p + ".gauss_points", gauss_points, 1, kMaxGaussPoints);
  e.requireInRange(p + ".max_subpanel_length", max_subpanel_length_m, 0.0, 1e4, "m");
}

Eigen::Vector3d hydrostaticLoad(const WettedSurface& wetted, double rho, double g) {
  Eigen::Vector3d load = Eigen::Vector3d::Zero();
  const Eigen::Vector2d o = wetted.origin_E();
  for (const Eigen::Matrix2Xd& p : wetted.pieces_E) {
    const Eigen::Index m = p.cols(), panels = numPanels(p, wetted.closed());
    for (Eigen::Index i = 0; i < panels; ++i) {
      const Eigen::Vector2d a = p.col(i), b = p.col((i + 1) % m), t = b - a;
      const Eigen::Vector2d ln(t.y(), -t.x());  // L · n, n out of the fluid (into the hull)
      const double pa = -rho * g * a.y(), pb = -rho * g * b.y();
      // p and (r − o) × n are linear along the panel: ∫ p ds and ∫ p c ds in closed form.
      load.head<2>() += 0.5 * (pa + pb) * ln;
      const double ca = cross2(a - o, ln), cb = cross2(b - o, ln);
      load[2] += (pa * ca + pb * cb) / 3.0 + (pa * cb + pb * ca) / 6.0;
    }
  }
  return load;
}

FroudeKrylovLoad froudeKrylovLoad(const WettedSurface& wetted, const IncidentWaveField& waves,
                                  double t_s, const PressureIntegrationOptions& options) {
  FroudeKrylovLoad out;
  if (wetted.pieces_E.empty()) return out;
  const int ng = options.gauss_points;
  if (ng < 1 || ng > kMaxGaussPoints)
    throw std::invalid_argument("froudeKrylovLoad: gauss_points = " + std::to_string(ng) +
                                " is outside [1, " + std::to_string(kMaxGaussPoints) + "]");
  // Rules of 1…ng points: a panel shorter than a sub-panel gets ⌈ng ℓ/h⌉ points, at least 2
  // (finely chorded bilge arcs would otherwise carry most of the points). The point density
  // stays ≤ ng per h, and the 2-point rule on ℓ ≤ h/2 errs by ~(kℓ)⁴/4320.
  std::vector<double> rule_x[kMaxGaussPoints + 1], rule_w[kMaxGaussPoints + 1];
  for (int k = 1; k <= ng; ++k) gaussLegendreSymmetric(k, &rule_x[k], &rule_w[k]);
  double length = 0;
  for (const Eigen::Matrix2Xd& p : wetted.pieces_E) {
    const Eigen::Index m = p.cols(), panels = numPanels(p, wetted.closed());
    for (Eigen::Index i = 0; i < panels; ++i) length += (p.col((i + 1) % m) - p.col(i)).norm();
  }
  const double h = options.max_subpanel_length_m > 0 ? options.max_subpanel_length_m : length / 32;

  // Quadrature points, weights × unit normal (w n) and moment arms ((r − o) × n).
  std::vector<double> y, z, wny, wnz, wc;
  const Eigen::Vector2d o = wetted.origin_E();
  for (const Eigen::Matrix2Xd& p : wetted.pieces_E) {
    const Eigen::Index m = p.cols(), panels = numPanels(p, wetted.closed());
    for (Eigen::Index i = 0; i < panels; ++i) {
      const Eigen::Vector2d a = p.col(i), b = p.col((i + 1) % m), t = b - a;
      const double len = t.norm();
      if (len == 0.0) continue;
      const Eigen::Vector2d n(t.y() / len, -t.x() / len);
      const int sub = std::max(1, static_cast<int>(std::ceil(len / h)));
      const int order =
          sub > 1 ? ng
                  : std::min(ng, std::max(2, static_cast<int>(std::ceil(ng * len / h))));
      const std::vector<double>& gx = rule_x[order];
      const std::vector<double>& gw = rule_w[order];
      for (int s = 0; s < sub; ++s) {
        for (int k = 0; k < order; ++k) {
          const double u = (s + 0.5 * (1.0 + gx[k])) / sub;
          const Eigen::Vector2d r = a + u * t;
          const double w = 0.5 * gw[k] * len / sub;
          y.push_back(r.x());
          z.push_back(std::min(r.y(), 0.0));  // rounding only: wetted points are below z = 0
          wny.push_back(w * n.x());
          wnz.push_back(w * n.y());
          wc.push_back(w * cross2(r - o, n));
        }
      }
    }
  }
  const Eigen::Index np = static_cast<Eigen::Index>(y.size());
  WaveKinematics kin;
  waves.kinematics(Eigen::Map<const Eigen::VectorXd>(y.data(), np),
                   Eigen::Map<const Eigen::VectorXd>(z.data(), np), t_s, &kin);
  const double rho = options.density_kg_m3;
  for (Eigen::Index i = 0; i < np; ++i) {
    const double pl = -rho * kin.phi_t[i];
    const double pq = -0.5 * rho * (kin.phi_y[i] * kin.phi_y[i] + kin.phi_z[i] * kin.phi_z[i]);
    out.linear += pl * Eigen::Vector3d(wny[i], wnz[i], wc[i]);
    out.quadratic += pq * Eigen::Vector3d(wny[i], wnz[i], wc[i]);
  }
  out.num_points = static_cast<int>(np);
  return out;
}

HullPressureLoads hullPressureLoads(const HullSection& hull, const Eigen::Vector3d& q,
                                    const IncidentWaveField* waves, double t_s,
                                    const PressureIntegrationOptions& options) {
  HullPressureLoads loads;
  loads.wetted = computeWettedSurface(hull, q);
  loads.hydrostatic = hydrostaticLoad(loads.wetted, options.density_kg_m3, options.gravity_m_s2);
  if (waves != nullptr) loads.froude_krylov = froudeKrylovLoad(loads.wetted, *waves, t_s, options);
  return loads;
}

UprightHydrostatics uprightHydrostatics(const HullSection& hull) {
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d::Zero());
  if (!w.ok())
    throw std::invalid_argument("upright hydrostatics need exactly two waterline points: " +
                                w.message);
  UprightHydrostatics h;
  const DisplacedSection d = displacedSection(w);
  h.displaced_area_m2 = d.area_m2;
  h.centre_of_buoyancy_B = d.centroid_E;  // E and B coincide at q = 0
  h.keel_z_B = hull.keelZ_B();
  const Eigen::Vector2d w0 = w.firstWaterlinePoint_E(), w1 = w.lastWaterlinePoint_E();
  h.waterplane_breadth_m = std::abs(w0.x() - w1.x());
  h.waterplane_centre_y_B = 0.5 * (w0.x() + w1.x());
  h.waterplane_inertia_m3 = std::pow(h.waterplane_breadth_m, 3) / 12.0;
  h.kb_m = h.centre_of_buoyancy_B.y() - h.keel_z_B;
  h.bm_m = h.waterplane_inertia_m3 / h.displaced_area_m2;
  h.km_m = h.kb_m + h.bm_m;
  return h;
}

}  // namespace svs
