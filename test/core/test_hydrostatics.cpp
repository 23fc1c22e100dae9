// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Hull section, body-exact wetted surface, nonlinear hydrostatics and Froude–Krylov loads,
// each checked against a reference computed here independently of the code under test:
// closed forms for the box (restoring coefficients, wall-sided GZ, FK integrals), and a
// Sutherland–Hodgman clipping of the rotated outline with shoelace area/centroid for the
// large-angle and general-shape cases. Figures are printed with "[ MEASURED ]".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/hull/hull_section.hpp"
#include "sloshing_vessel_sim/core/hull/hydrostatics.hpp"
#include "sloshing_vessel_sim/core/hull/wetted_surface.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

namespace svs {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

using Pt = Eigen::Vector2d;
using Poly = std::vector<Pt>;

PressureIntegrationOptions water() {
  PressureIntegrationOptions o;
  o.density_kg_m3 = kRho;
  o.gravity_m_s2 = kG;
  return o;
}

HullConfig box(double b, double t, double d, double r = 0.0) {
  HullConfig c;
  c.type = HullType::kBox;
  c.breadth_m = b;
  c.draught_m = t;
  c.depth_m = d;
  c.bilge_radius_m = r;
  return c;
}

// ---- independent reference: rigid transform, clipping, shoelace ---------------------------

Poly atPose(const Poly& body, double y_o, double z_o, double alpha) {
  Poly out;
  for (const Pt& r : body)
    out.emplace_back(y_o + std::cos(alpha) * r.x() - std::sin(alpha) * r.y(),
                     z_o + std::sin(alpha) * r.x() + std::cos(alpha) * r.y());
  return out;
}

// Sutherland–Hodgman: the part of polygon p in the half-plane z <= 0.
Poly clipBelowWaterline(const Poly& p) {
  Poly out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Pt& a = p[i];
    const Pt& b = p[(i + 1) % p.size()];
    const bool ina = a.y() <= 0, inb = b.y() <= 0;
    if (ina) out.push_back(a);
    if (ina != inb) {
      const double t = a.y() / (a.y() - b.y());
      out.emplace_back(a.x() + t * (b.x() - a.x()), 0.0);
    }
  }
  return out;
}

struct AreaCentroid {
  double area = 0;
  Pt centroid = Pt::Zero();
};

AreaCentroid shoelace(const Poly& p) {
  AreaCentroid r;
  double a2 = 0, cy = 0, cz = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Pt& u = p[i];
    const Pt& v = p[(i + 1) % p.size()];
    const double c = u.x() * v.y() - u.y() * v.x();
    a2 += c;
    cy += (u.x() + v.x()) * c;
    cz += (u.y() + v.y()) * c;
  }
  r.area = 0.5 * a2;
  if (a2 != 0) r.centroid = Pt(cy / (3 * a2), cz / (3 * a2));
  return r;
}

// Hydrostatic load of the clipped polygon: buoyancy ρ g A up through its centroid.
Eigen::Vector3d referenceHydrostatics(const Poly& body, double y_o, double z_o, double alpha) {
  const AreaCentroid ac = shoelace(clipBelowWaterline(atPose(body, y_o, z_o, alpha)));
  return Eigen::Vector3d(0.0, kRho * kG * ac.area, kRho * kG * ac.area * (ac.centroid.x() - y_o));
}

Poly rectangle(double b, double t, double d) {
  return {Pt(-b / 2, -t), Pt(b / 2, -t), Pt(b / 2, d - t), Pt(-b / 2, d - t)};
}

Poly circle(double r, int n) {
  Poly p;
  for (int i = 0; i < n; ++i)
    p.emplace_back(r * std::cos(2 * kPi * i / n), r * std::sin(2 * kPi * i / n));
  return p;
}

HullConfig offsets(const Poly& p) {
  HullConfig c;
  c.type = HullType::kOffsets;
  c.offsets_B = p;
  return c;
}

Eigen::Vector3d hydro(const HullSection& h, double y_o, double z_o, double alpha) {
  return hydrostaticLoad(computeWettedSurface(h, Eigen::Vector3d(y_o, z_o, alpha)), kRho, kG);
}

// ---- 1. box at rest ------------------------------------------------------------------------

TEST(Hydrostatics, BoxAtRestFloatsOnItsDisplacement) {
  const double b = 20, t = 5, d = 12;
  const HullSection hull(box(b, t, d));
  const Eigen::Vector3d f = hydro(hull, 0, 0, 0);
  const double buoyancy = kRho * kG * b * t;
  std::printf(
      "[ MEASURED ] box at rest: F_z/(rho g B T) - 1 = %.2e, F_y = %.2e N/m, M = %.2e N m/m\n",
      f[1] / buoyancy - 1, f[0], f[2]);
  EXPECT_NEAR(f[1], buoyancy, 1e-14 * buoyancy);
  EXPECT_NEAR(f[0], 0.0, 1e-14 * buoyancy);
  EXPECT_NEAR(f[2], 0.0, 1e-14 * buoyancy * b);

  const UprightHydrostatics u = uprightHydrostatics(hull);
  EXPECT_NEAR(u.displaced_area_m2, b * t, 1e-12);
  EXPECT_NEAR(u.centre_of_buoyancy_B.x(), 0.0, 1e-12);
  EXPECT_NEAR(u.centre_of_buoyancy_B.y(), -t / 2, 1e-12);
  EXPECT_NEAR(u.kb_m, t / 2, 1e-12);
  EXPECT_NEAR(u.waterplane_breadth_m, b, 1e-12);
  EXPECT_NEAR(u.waterplane_inertia_m3, b * b * b / 12, 1e-9);
  EXPECT_NEAR(u.bm_m, b * b / (12 * t), 1e-12);
}

TEST(WettedSurface, UprightBoxContourRunsWithTheFluidOnTheLeft) {
  const double b = 2, t = 0.5, d = 1;
  const WettedSurface w = computeWettedSurface(HullSection(box(b, t, d)), Eigen::Vector3d::Zero());
  ASSERT_TRUE(w.ok()) << w.message;
  const Eigen::Matrix2Xd& c = w.contour_E();
  ASSERT_EQ(c.cols(), 4);
  const Poly expected = {Pt(1, 0), Pt(1, -0.5), Pt(-1, -0.5), Pt(-1, 0)};
  for (int i = 0; i < 4; ++i) EXPECT_LT((c.col(i) - expected[i]).norm(), 1e-15) << i;
  EXPECT_EQ(w.firstWaterlinePoint_E(), Pt(1, 0));
  EXPECT_EQ(w.lastWaterlinePoint_E(), Pt(-1, 0));
  // Normal n = (t_z, −t_y) of the bottom panel points up, into the hull.
  const Pt tb = c.col(2) - c.col(1);
  EXPECT_GT(-tb.x(), 0.0);
  EXPECT_NEAR(displacedSection(w).area_m2, b * t, 1e-15);
}

// ---- 2. heave restoring --------------------------------------------------------------------

TEST(Hydrostatics, HeaveRestoringOfAWallSidedBox) {
  const double b = 20, t = 5, d = 12;
  const HullSection hull(box(b, t, d));
  const double h = 1e-4 * t;
  const double c33 = -(hydro(hull, 0, h, 0)[1] - hydro(hull, 0, -h, 0)[1]) / (2 * h);
  std::printf("[ MEASURED ] C33 (finite difference) / (rho g B) - 1 = %.2e\n",
              c33 / (kRho * kG * b) - 1);
  EXPECT_NEAR(c33, kRho * kG * b, 1e-8 * kRho * kG * b);
  EXPECT_NEAR(uprightHydrostatics(hull).c33(kRho, kG), kRho * kG * b, 1e-9);
  // Exactly linear from bottom emergence to deck immersion, then constant / zero.
  double worst = 0;
  for (double z = -0.99 * (d - t); z <= 0.99 * t; z += 0.37) {
    const double ref = kRho * kG * b * (t - z);
    worst = std::max(worst, std::abs(hydro(hull, 0, z, 0)[1] - ref) / (kRho * kG * b * t));
  }
  std::printf("[ MEASURED ] heave linearity, worst |F_z - rho g B (T - z_o)|/(rho g B T) = %.2e\n",
              worst);
  EXPECT_LT(worst, 1e-14);
  EXPECT_NEAR(hydro(hull, 0, -(d - t) - 3, 0)[1], kRho * kG * b * d, 1e-12 * kRho * kG * b * d);
  EXPECT_EQ(hydro(hull, 0, t + 0.1, 0)[1], 0.0);
}

// ---- 3. roll restoring ---------------------------------------------------------------------

// Total roll moment about o: hydrostatic plus the weight m g = ρ g ∇ acting at G = (0, z_G).
double rollMomentWithWeight(const HullSection& hull, double z_o, double alpha, double mass,
                            double z_g) {
  const double weight_moment = mass * kG * z_g * std::sin(alpha);  // (R r_G) × (0, −m g)
  return hydro(hull, 0, z_o, alpha)[2] + weight_moment;
}

TEST(Hydrostatics, RollRestoringOfABox) {
  const double b = 20, t = 5, d = 12, z_g = 2;  // KG = T + z_G = 7 m
  const HullSection hull(box(b, t, d));
  const double mass = kRho * b * t;
  const double gm = t / 2 + b * b / (12 * t) - (t + z_g);
  const double c44_ref = kRho * kG * b * t * gm;
  const double h = 1e-4;
  const double c44 = -(rollMomentWithWeight(hull, 0, h, mass, z_g) -
                       rollMomentWithWeight(hull, 0, -h, mass, z_g)) /
                     (2 * h);
  std::printf("[ MEASURED ] GM = %.6f m, C44 (finite difference) / (rho g V GM) - 1 = %.2e\n", gm,
              c44 / c44_ref - 1);
  EXPECT_NEAR(c44, c44_ref, 1e-7 * c44_ref);
  EXPECT_NEAR(uprightHydrostatics(hull).c44(kRho, kG, z_g), c44_ref, 1e-9 * c44_ref);
  EXPECT_NEAR(uprightHydrostatics(hull).gm(z_g), gm, 1e-12);
}

// ---- 4. large-angle righting arm -----------------------------------------------------------

TEST(Hydrostatics, WallSidedRightingArmOfABox) {
  const double b = 20, t = 5, d = 12, z_g = 2;
  const HullSection hull(box(b, t, d));
  const double mass = kRho * b * t, bm = b * b / (12 * t), gm = t / 2 + bm - (t + z_g);
  // Wall-sided up to min(deck immersion, bilge emergence): tan φ <= min(2(D−T)/B, 2T/B) = 0.5.
  double worst = 0;
  for (double deg = -26; deg <= 26; deg += 2) {
    const double phi = deg * kPi / 180;
    ASSERT_LE(std::abs(std::tan(phi)), std::min(2 * (d - t) / b, 2 * t / b));
    // Wall-sided heel about o keeps the displacement: no heave adjustment needed.
    EXPECT_NEAR(hydro(hull, 0, 0, phi)[1], mass * kG, 1e-13 * mass * kG);
    const double gz = -rollMomentWithWeight(hull, 0, phi, mass, z_g) / (mass * kG);
    const double gz_ref = std::sin(phi) * (gm + 0.5 * bm * std::tan(phi) * std::tan(phi));
    worst = std::max(worst, std::abs(gz - gz_ref));
  }
  std::printf("[ MEASURED ] wall-sided GZ, |phi| <= 26 deg: worst |GZ - GZ_ref| = %.2e m\n", worst);
  EXPECT_LT(worst, 1e-12 * b);
}

// Equilibrium heave at heel φ with the code under test: Newton on F_z(z_o) = m g, the slope
// by central differences.
double codeEquilibriumHeave(const HullSection& hull, double phi, double weight) {
  double z = 0;
  for (int it = 0; it < 50; ++it) {
    const double r = hydro(hull, 0, z, phi)[1] - weight, h = 1e-6;
    const double slope = (hydro(hull, 0, z + h, phi)[1] - hydro(hull, 0, z - h, phi)[1]) / (2 * h);
    const double dz = r / slope;
    z -= dz;
    if (std::abs(dz) < 1e-13) break;
  }
  return z;
}

// The same with the reference: bisection on the clipped area.
double referenceEquilibriumHeave(const Poly& body, double phi, double area) {
  double lo = -50, hi = 50;  // area(lo) = whole section, area(hi) = 0
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double a = shoelace(clipBelowWaterline(atPose(body, 0, mid, phi))).area;
    (a > area ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Hydrostatics, LargeAngleRightingArmMatchesPolygonClipping) {
  const double b = 20, t = 5, d = 12, z_g = 2;
  const HullSection hull(box(b, t, d));
  const Poly rect = rectangle(b, t, d);
  const double mass = kRho * b * t;
  std::printf("[ MEASURED ] %7s %12s %12s %12s %10s\n", "heel", "z_o", "GZ_code", "GZ_ref",
              "|diff|");
  double worst_gz = 0, worst_z = 0;
  for (double deg : {27.0, 30.0, 35.0, 40.0, 50.0, 60.0, 75.0, 90.0, 120.0, 150.0, 179.0}) {
    const double phi = deg * kPi / 180;
    const double z_code = codeEquilibriumHeave(hull, phi, mass * kG);
    const double z_ref = referenceEquilibriumHeave(rect, phi, b * t);
    const double gz = -rollMomentWithWeight(hull, z_code, phi, mass, z_g) / (mass * kG);
    const Eigen::Vector3d ref = referenceHydrostatics(rect, 0, z_ref, phi);
    const double gz_ref = -(ref[2] + mass * kG * z_g * std::sin(phi)) / (mass * kG);
    std::printf("[ MEASURED ] %7.1f %12.8f %12.8f %12.8f %10.2e\n", deg, z_code, gz, gz_ref,
                std::abs(gz - gz_ref));
    worst_gz = std::max(worst_gz, std::abs(gz - gz_ref));
    worst_z = std::max(worst_z, std::abs(z_code - z_ref));
    // At the same pose the code and the clipping agree to rounding.
    const Eigen::Vector3d code = hydro(hull, 0, z_ref, phi);
    EXPECT_NEAR(code[1], ref[1], 1e-12 * ref[1]);
    EXPECT_NEAR(code[2], ref[2], 1e-12 * ref[1] * b);
    EXPECT_NEAR(code[0], 0.0, 1e-12 * ref[1]);
  }
  std::printf(
      "[ MEASURED ] beyond wall-sided: worst |GZ - GZ_clip| = %.2e m, |z_o - z_clip| = %.2e m\n",
      worst_gz, worst_z);
  EXPECT_LT(worst_z, 1e-10 * t);
  EXPECT_LT(worst_gz, 1e-10 * b);
}

TEST(WettedSurface, DeckEdgeImmersionPutsTheDeckCornerInTheContour) {
  const double b = 20, t = 5, d = 12;
  const HullSection hull(box(b, t, d));
  const double phi = 40 * kPi / 180;  // tan φ = 0.84 > 2(D−T)/B = 0.7
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d(0, 0, phi));
  ASSERT_TRUE(w.ok()) << w.message;
  // The −y deck corner (−B/2, D−T) is below water; the contour ends on the deck.
  const Pt corner(-std::cos(phi) * b / 2 - std::sin(phi) * (d - t),
                  -std::sin(phi) * b / 2 + std::cos(phi) * (d - t));
  ASSERT_LT(corner.y(), 0.0);
  const Eigen::Matrix2Xd& c = w.contour_E();
  EXPECT_LT((c.col(c.cols() - 2) - corner).norm(), 1e-12);
  EXPECT_EQ(c(1, 0), 0.0);
  EXPECT_EQ(c(1, c.cols() - 1), 0.0);
  // The +y bilge has emerged (tan φ > 2T/B): the contour starts on the bottom, turns at the
  // −y bilge and the −y deck edge, and ends on the deck. Resampling keeps both corners.
  WettedMeshOptions opt;
  opt.num_nodes = 40;
  const WettedMesh mesh = resampleWettedContour(w, opt);
  ASSERT_EQ(mesh.nodes_E.cols(), 40);
  ASSERT_EQ(c.cols(), 4);
  ASSERT_EQ(mesh.corner_nodes.size(), 4u);
  for (int k = 1; k < 3; ++k) EXPECT_EQ(mesh.nodes_E.col(mesh.corner_nodes[k]), Pt(c.col(k))) << k;
  EXPECT_EQ(mesh.nodes_E.col(0), Pt(c.col(0)));
  EXPECT_EQ(mesh.nodes_E.col(39), Pt(c.col(c.cols() - 1)));
  // Nodes lie on the contour polygon, in order (arc length increases).
  double prev = -1;
  for (int i = 0; i < 40; ++i) {
    double s = 0, best = 1e300, s_best = 0;
    for (Eigen::Index j = 0; j + 1 < c.cols(); ++j) {
      const Pt a = c.col(j), e = c.col(j + 1) - c.col(j);
      const double u = std::clamp((Pt(mesh.nodes_E.col(i)) - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const double dist = (a + u * e - Pt(mesh.nodes_E.col(i))).norm();
      if (dist < best) best = dist, s_best = s + u * e.norm();
      s += e.norm();
    }
    EXPECT_LT(best, 1e-12);
    EXPECT_GT(s_best, prev);
    prev = s_best;
  }
}

TEST(WettedSurface, CosineClusteringRefinesTowardsTheWaterlineAndCorners) {
  const WettedSurface w =
      computeWettedSurface(HullSection(box(2, 0.5, 1)), Eigen::Vector3d::Zero());
  WettedMeshOptions opt;
  opt.num_nodes = 31;
  const WettedMesh cos_mesh = resampleWettedContour(w, opt);
  opt.clustering = NodeClustering::kUniform;
  const WettedMesh uni = resampleWettedContour(w, opt);
  const double first_cos = (cos_mesh.nodes_E.col(1) - cos_mesh.nodes_E.col(0)).norm();
  const double first_uni = (uni.nodes_E.col(1) - uni.nodes_E.col(0)).norm();
  EXPECT_LT(first_cos, 0.5 * first_uni);
  // Edge lengths 0.5, 2, 0.5 over 30 intervals: 5, 20, 5 intervals.
  EXPECT_EQ(uni.corner_nodes, (std::vector<int>{0, 5, 25, 30}));
  opt.num_nodes = 3;
  EXPECT_THROW(resampleWettedContour(w, opt), std::invalid_argument);
}

TEST(WettedSurface, ATurningLimitRefinesTheBilgeArcsOnly) {
  // B 4, T 1, bilge radius 0.5 in 256 chords per quarter circle (the polyline's own turning,
  // 0.0061 rad per vertex, is the tolerance); each interval's turning is measured on the exact
  // arcs, centres (±1.5, −0.5).
  HullConfig hc = box(4, 1, 2, 0.5);
  hc.bilge_segments = 256;
  const WettedSurface w = computeWettedSurface(HullSection(hc), Eigen::Vector3d::Zero());
  ASSERT_TRUE(w.ok()) << w.message;
  WettedMeshOptions opt;
  opt.num_nodes = 21;
  const WettedMesh plain = resampleWettedContour(w, opt);
  opt.max_turn_rad = 0.1;
  const WettedMesh fine = resampleWettedContour(w, opt);
  ASSERT_EQ(plain.nodes_E.cols(), 21);
  // The exact contour's tangent angle at a point of it (clockwise round the hull from the +y
  // waterline: −π/2 down the +y side, −π along the bottom, −3π/2 up the −y side; θ − π/2 on an
  // arc at angle θ about its centre), so an interval turns by |ψ(b) − ψ(a)|.
  auto psi = [](const Pt& p) {
    if (std::abs(p.x()) > 1.5 && p.y() < -0.5)
      return std::atan2(p.y() + 0.5, p.x() - (p.x() > 0 ? 1.5 : -1.5)) - kPi / 2;
    return p.x() >= 1.5 ? -kPi / 2 : p.x() <= -1.5 ? -1.5 * kPi : -kPi;
  };
  auto turning = [&](const Pt& a, const Pt& b) { return std::abs(psi(b) - psi(a)); };
  // The largest turning and the longest interval of a mesh.
  auto extremes = [&](const WettedMesh& mesh) {
    double worst = 0, longest = 0;
    for (Eigen::Index i = 0; i + 1 < mesh.nodes_E.cols(); ++i) {
      worst = std::max(worst, turning(mesh.nodes_E.col(i), mesh.nodes_E.col(i + 1)));
      longest = std::max(longest, (mesh.nodes_E.col(i + 1) - mesh.nodes_E.col(i)).norm());
    }
    return std::make_pair(worst, longest);
  };
  const auto [worst_plain, longest_plain] = extremes(plain);
  const auto [worst_fine, longest_fine] = extremes(fine);
  EXPECT_GT(worst_plain, 0.3);  // without the limit, a few chords per bilge
  EXPECT_LE(worst_fine, 0.1 + 0.0062);
  // The straight parts are not refined: the longest interval (mid-bottom) stays, and the
  // extra nodes are about what the two arcs need, π / 0.1 ≈ 32, less their plain share.
  EXPECT_GT(longest_fine, 0.9 * longest_plain);
  EXPECT_LE(longest_fine, longest_plain + 1e-12);
  EXPECT_LE(fine.nodes_E.cols(), 21 + 33);
  EXPECT_GE(fine.nodes_E.cols(), 21 + 24);
  EXPECT_EQ(fine.nodes_E.col(0), plain.nodes_E.col(0));
  EXPECT_EQ(fine.nodes_E.col(fine.nodes_E.cols() - 1), plain.nodes_E.col(20));
}

TEST(WettedSurface, DrySubmergedAndMultipleCrossings) {
  const HullSection hull(box(2, 0.5, 1));
  const WettedSurface dry = computeWettedSurface(hull, Eigen::Vector3d(0, 0.6, 0));
  EXPECT_EQ(dry.status, WettedStatus::kDry);
  EXPECT_THROW(dry.contour_E(), std::logic_error);
  const WettedSurface sub = computeWettedSurface(hull, Eigen::Vector3d(1, -1.5, 0.3));
  EXPECT_EQ(sub.status, WettedStatus::kSubmerged);
  EXPECT_NEAR(hydrostaticLoad(sub, kRho, kG)[1], kRho * kG * 2, 1e-12 * kRho * kG * 2);
  EXPECT_NEAR(hydrostaticLoad(sub, kRho, kG)[2], 0.0, 1e-10);  // buoyancy through o (centroid)
  // A catamaran section: two demihulls 1 m × 0.5 m draught, joined by a deck above water.
  const Poly cat = {Pt(-2, -0.5), Pt(-1, -0.5), Pt(-1, 0.3), Pt(1, 0.3),
                    Pt(1, -0.5),  Pt(2, -0.5),  Pt(2, 0.6),  Pt(-2, 0.6)};
  const HullSection catamaran(offsets(cat));
  const WettedSurface w = computeWettedSurface(catamaran, Eigen::Vector3d(0, 0, 0.05));
  EXPECT_EQ(w.status, WettedStatus::kMultipleCrossings);
  EXPECT_EQ(w.num_crossings, 4);
  EXPECT_NE(w.message.find("4 points"), std::string::npos) << w.message;
  EXPECT_THROW(resampleWettedContour(w, WettedMeshOptions()), std::invalid_argument);
  const Eigen::Vector3d f = hydrostaticLoad(w, kRho, kG);
  const Eigen::Vector3d ref = referenceHydrostatics(cat, 0, 0, 0.05);
  EXPECT_NEAR(f[1], ref[1], 1e-12 * ref[1]);
  EXPECT_NEAR(f[2], ref[2], 1e-12 * ref[1]);
  EXPECT_NEAR(displacedSection(w).area_m2, ref[1] / (kRho * kG), 1e-12);
  EXPECT_THROW(uprightHydrostatics(catamaran), std::invalid_argument);
}

// ---- 5. Froude–Krylov ----------------------------------------------------------------------

struct FkCase {
  double b, t, period, a, phase;
  int direction;
};

// Closed-form integral of p = −ρ φ_t = ρ g a e^{kz} cos(c − d k y), c = ω t + θ, over the
// upright box (n into the hull): bottom n = (0, 1), +y side n = (−1, 0), −y side n = (1, 0).
Eigen::Vector3d referenceFk(const FkCase& f, double time) {
  const double w = 2 * kPi / f.period, k = w * w / kG, c = w * time + f.phase, hb = f.b / 2;
  const int dd = f.direction;
  const double amp = kRho * kG * f.a, e = std::exp(-k * f.t);
  // ∫_{-b}^{b} cos(c − d k y) dy = 2 cos c sin(k b)/k; ∫ y cos(c − d k y) dy = 2 d sin c
  // (sin(k b)/k² − b cos(k b)/k).
  const double fz = amp * e * 2 * std::cos(c) * std::sin(k * hb) / k;
  const double m_bottom =
      amp * e * 2 * dd * std::sin(c) * (std::sin(k * hb) / (k * k) - hb * std::cos(k * hb) / k);
  // Sides: ∫_{-T}^0 e^{kz} dz = (1 − e^{−kT})/k; ∫_{-T}^0 z e^{kz} dz = −1/k² + e^{−kT}(T/k +
  // 1/k²).
  const double iz = (1 - e) / k, izz = -1 / (k * k) + e * (f.t / k + 1 / (k * k));
  const double cp = std::cos(c - dd * k * hb), cm = std::cos(c + dd * k * hb);
  const double fy = -amp * cp * iz + amp * cm * iz;
  // (r − o) × n: +y side (b, z) × (−1, 0) = z; −y side (−b, z) × (1, 0) = −z.
  const double m_sides = amp * cp * izz - amp * cm * izz;
  return Eigen::Vector3d(fy, fz, m_bottom + m_sides);
}

IncidentWaveField regularWave(const FkCase& f) {
  SeaStateConfig s;
  s.type = SeaStateType::kRegular;
  s.height_m = 2 * f.a;
  s.period_s = f.period;
  s.phase_rad = f.phase;
  s.direction = f.direction;
  s.ramp_time_s = 0.0;
  s.gravity_m_s2 = kG;
  return IncidentWaveField(s, 0.0);
}

TEST(FroudeKrylov, UprightBoxInARegularWaveMatchesTheClosedForm) {
  const double b = 20, t = 5;
  const double k1 = 1 / t, period_kt1 = 2 * kPi / std::sqrt(kG * k1);
  const std::vector<FkCase> cases = {{b, t, 30.0, 0.5, 0.3, 1},
                                     {b, t, 30.0, 0.5, 1.1, -1},
                                     {b, t, period_kt1, 0.5, 0.3, 1},
                                     {b, t, period_kt1, 0.5, -2.0, -1},
                                     {b, t, 2.5, 0.2, 0.7, 1}};  // kT = 3.2, kB = 12.9
  const HullSection hull(box(b, t, 12));
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d::Zero());
  for (const FkCase& f : cases) {
    const IncidentWaveField waves = regularWave(f);
    const double k = std::pow(2 * kPi / f.period, 2) / kG;
    const double scale = kRho * kG * f.a * b;
    double worst = 0;
    for (double time : {0.37, 3.1, 7.9, 12.25}) {
      const FroudeKrylovLoad fk = froudeKrylovLoad(w, waves, time, water());
      const Eigen::Vector3d ref = referenceFk(f, time);
      for (int i = 0; i < 3; ++i)
        worst = std::max(worst, std::abs(fk.linear[i] - ref[i]) / (i == 2 ? scale * b : scale));
      // Quadratic part: |∇φ|² = (a ω)² e^{2kz}, uniform in y: only the bottom gives a net load.
      const double w2 = std::pow(f.a * 2 * kPi / f.period, 2);
      const double q_ref = -0.5 * kRho * w2 * std::exp(-2 * k * t) * b;
      EXPECT_NEAR(fk.quadratic[1], q_ref, 1e-10 * std::abs(q_ref) + 1e-12);
      EXPECT_NEAR(fk.quadratic[0], 0.0, 1e-10 * kRho * w2 * t);
      EXPECT_NEAR(fk.quadratic[2], 0.0, 1e-10 * kRho * w2 * t * b);
    }
    std::printf(
        "[ MEASURED ] FK box B=%g T=%g kT=%.4f kB=%.3f d=%+d: worst error / (rho g a B) = %.2e\n",
        b, t, k * t, k * b, f.direction, worst);
    EXPECT_LT(worst, 1e-11);
  }
}

TEST(FroudeKrylov, QuadratureConvergesWithSubpanelLength) {
  const FkCase f{20, 5, 2.5, 0.2, 0.7, 1};  // kB = 12.9: the hardest case above
  const HullSection hull(box(f.b, f.t, 12));
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d::Zero());
  const IncidentWaveField waves = regularWave(f);
  const Eigen::Vector3d ref = referenceFk(f, 3.1);
  PressureIntegrationOptions o = water();
  o.gauss_points = 2;
  double prev = 0;
  std::printf("[ MEASURED ] FK 2-point Gauss, sub-panel h: error in F_z / (rho g a B)\n");
  for (double h : {2.0, 1.0, 0.5, 0.25}) {
    o.max_subpanel_length_m = h;
    const double err =
        std::abs(froudeKrylovLoad(w, waves, 3.1, o).linear[1] - ref[1]) / (kRho * kG * f.a * f.b);
    std::printf("[ MEASURED ]   h = %5.2f m: %.3e%s\n", h, err,
                prev > 0 ? ("  ratio " + std::to_string(prev / err)).c_str() : "");
    if (prev > 0) {
      EXPECT_GT(prev / err, 12.0);  // 4th order: ratio 16
    }
    prev = err;
  }
}

// Independent reference for a heeled, heaved, swayed box: composite Simpson (2000 intervals
// per edge) of p = ρ g a e^{kz} cos(ω t − d k y + θ) over the edges of the clipped rectangle
// that are not on the waterline. The clipped polygon runs counter-clockwise around the hull,
// so the normal into the hull is the left normal (−t_z, t_y).
Eigen::Vector3d referenceFkByClipping(const FkCase& f, double d, const Eigen::Vector3d& q,
                                      double time) {
  const double w = 2 * kPi / f.period, k = w * w / kG;
  const Poly p = clipBelowWaterline(atPose(rectangle(f.b, f.t, d), q[0], q[1], q[2]));
  Eigen::Vector3d load = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Pt a = p[i], b = p[(i + 1) % p.size()], t = b - a;
    if (a.y() == 0.0 && b.y() == 0.0) continue;  // the waterline chord
    const Pt n = Pt(-t.y(), t.x()) / t.norm();
    const int m = 2000;
    for (int j = 0; j <= m; ++j) {
      const double u = static_cast<double>(j) / m, wt = (j == 0 || j == m) ? 1 : (j % 2 ? 4 : 2);
      const Pt r = a + u * t;
      const double pr = kRho * kG * f.a * std::exp(k * r.y()) *
                        std::cos(w * time - f.direction * k * r.x() + f.phase);
      const double ds = wt * t.norm() / (3.0 * m);
      load[0] += ds * pr * n.x();
      load[1] += ds * pr * n.y();
      load[2] += ds * pr * ((r.x() - q[0]) * n.y() - (r.y() - q[1]) * n.x());
    }
  }
  return load;
}

TEST(FroudeKrylov, HeeledBoxMatchesAnIndependentQuadratureOfTheClippedSection) {
  const double b = 20, t = 5, d = 12;
  const HullSection hull(box(b, t, d));
  const FkCase f{b, t, 6.0, 0.5, 0.4, 1};  // kB = 2.2
  const IncidentWaveField waves = regularWave(f);
  double worst = 0;
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(2.0, -0.5, 0.3), Eigen::Vector3d(-1, 0.4, -0.8),
                                   Eigen::Vector3d(0.5, 0.0, 1.2), Eigen::Vector3d(0, 1.0, 2.6)}) {
    const WettedSurface w = computeWettedSurface(hull, q);
    ASSERT_TRUE(w.ok()) << w.message;
    for (double time : {1.3, 4.4}) {
      const Eigen::Vector3d fk = froudeKrylovLoad(w, waves, time, water()).linear;
      const Eigen::Vector3d ref = referenceFkByClipping(f, d, q, time);
      const double s = kRho * kG * f.a * b;
      for (int i = 0; i < 3; ++i)
        worst = std::max(worst, std::abs(fk[i] - ref[i]) / (i == 2 ? s * b : s));
    }
  }
  std::printf(
      "[ MEASURED ] FK heeled box vs clipped-section Simpson: worst error / (rho g a B) = "
      "%.2e\n",
      worst);
  EXPECT_LT(worst, 1e-10);
}

TEST(FroudeKrylov, ShortBilgeChordsKeepTheAccuracyWithFewerPoints) {
  // The full-scale section (B = 46 m, T = 11 m, bilge radius 2.5 m in 32 chords of 0.12 m per
  // bilge) in the shortest wave of the LNG scenario's JONSWAP band (ω = 1.88 rad/s, kB = 16.6):
  // the coupled run's 4-point rule with the automatic sub-panel (1/32 of the contour) against
  // 16 points on sub-panels of 1/4000 of it, upright and heeled. Chords shorter than a
  // sub-panel get ⌈4ℓ/h⌉ ≥ 2 points instead of 4.
  const HullSection hull(box(46, 11, 29, 2.5));
  const FkCase f{46, 11, 2 * kPi / 1.88, 1.0, 0.3, 1};
  const IncidentWaveField waves = regularWave(f);
  PressureIntegrationOptions fine = water();
  fine.gauss_points = 16;
  double worst = 0;
  int points = 0;
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, -0.5, 0.15),
                                   Eigen::Vector3d(-2, 0.8, -0.3)}) {
    const WettedSurface w = computeWettedSurface(hull, q);
    ASSERT_TRUE(w.ok()) << w.message;
    PressureIntegrationOptions coarse = water();
    coarse.gauss_points = 4;
    double length = 0;
    for (const Eigen::Matrix2Xd& piece : w.pieces_E)
      for (Eigen::Index i = 0; i + 1 < piece.cols(); ++i)
        length += (piece.col(i + 1) - piece.col(i)).norm();
    fine.max_subpanel_length_m = length / 4000;
    for (double time : {1.3, 4.4}) {
      const FroudeKrylovLoad a = froudeKrylovLoad(w, waves, time, coarse);
      const FroudeKrylovLoad r = froudeKrylovLoad(w, waves, time, fine);
      points = a.num_points;
      const double s = kRho * kG * f.a * f.b;
      for (int i = 0; i < 3; ++i)
        worst = std::max({worst, std::abs(a.linear[i] - r.linear[i]) / (i == 2 ? s * f.b : s),
                          std::abs(a.quadratic[i] - r.quadratic[i]) / (i == 2 ? s * f.b : s)});
    }
  }
  std::printf("[ MEASURED ] FK bilge box (64 bilge chords), 4-point rule: %d points, worst error "
              "vs 16 points on h/125 = %.2e of rho g a B\n",
              points, worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(points, 250);  // 4 points on every chord: 376
}

// ---- 6. offsets hulls ----------------------------------------------------------------------

TEST(OffsetsHull, BoxAsOffsetsGivesTheSameLoads) {
  const double b = 20, t = 5, d = 12;
  const HullSection as_box(box(b, t, d));
  // Same rectangle, counter-clockwise, starting at a different corner, closing point repeated.
  Poly pts = {Pt(b / 2, d - t), Pt(-b / 2, d - t), Pt(-b / 2, -t), Pt(b / 2, -t), Pt(b / 2, d - t)};
  const HullSection as_offsets(offsets(pts));
  EXPECT_EQ(as_offsets.numVertices(), 4);
  const FkCase f{b, t, 6.0, 0.5, 0.4, -1};
  const IncidentWaveField waves = regularWave(f);
  double worst = 0;
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.5, -0.7, 0.2),
                                   Eigen::Vector3d(-3, 2, -0.6), Eigen::Vector3d(0.2, 0.5, 2.5)}) {
    const HullPressureLoads l1 = hullPressureLoads(as_box, q, &waves, 4.2, water());
    const HullPressureLoads l2 = hullPressureLoads(as_offsets, q, &waves, 4.2, water());
    const double s = kRho * kG * b * t;
    for (int i = 0; i < 3; ++i) {
      const double sc = i == 2 ? s * b : s;
      worst = std::max({worst, std::abs(l1.hydrostatic[i] - l2.hydrostatic[i]) / sc,
                        std::abs(l1.froude_krylov.linear[i] - l2.froude_krylov.linear[i]) / sc,
                        std::abs(l1.total()[i] - l2.total()[i]) / sc});
    }
  }
  std::printf("[ MEASURED ] box vs offsets box: worst relative difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(OffsetsHull, CircleBuoyancyAndRollInvariance) {
  const double r = 3.0;
  std::printf("[ MEASURED ] %6s %14s %14s %14s\n", "N", "area err", "max|M|/rgR^3", "|code-clip|");
  double prev = 0;
  for (int n : {64, 128, 256, 512}) {
    const Poly pts = circle(r, n);
    const HullSection hull(offsets(pts));
    // Upright: the polygon's lower half, exactly (N/2)(R²/2) sin(2π/N); the circle's π R²/2.
    const double poly_half = 0.5 * n * 0.5 * r * r * std::sin(2 * kPi / n);
    const Eigen::Vector3d f0 = hydro(hull, 0, 0, 0);
    EXPECT_NEAR(f0[1], kRho * kG * poly_half, 1e-12 * kRho * kG * poly_half);
    const double area_err = f0[1] / (kRho * kG * kPi * r * r / 2) - 1;
    EXPECT_LT(std::abs(area_err), 2 * std::pow(2 * kPi / n, 2) / 6);
    // Any roll about the centre: buoyancy through the centre, zero moment (to O(N⁻²)), zero
    // sway force; the code agrees with the clipping reference to rounding.
    double max_m = 0, max_diff = 0;
    for (int i = 0; i < 37; ++i) {
      const double alpha = -kPi + 2 * kPi * i / 37.0 + 0.013;
      for (const Pt& pos : {Pt(0, 0), Pt(4.2, -1.1), Pt(-7, 1.9)}) {
        const Eigen::Vector3d fc = hydro(hull, pos.x(), pos.y(), alpha);
        const Eigen::Vector3d fr = referenceHydrostatics(pts, pos.x(), pos.y(), alpha);
        const double s = kRho * kG * r * r * r;
        max_m = std::max(max_m, std::abs(fc[2]) / s);
        max_diff = std::max({max_diff, (fc - fr).cwiseAbs().maxCoeff() / s});
        EXPECT_NEAR(fc[0], 0.0, 1e-13 * s);
        // Circular segment: area R² acos(h/R) − h √(R² − h²), h = z_o.
        const double h = pos.y();
        const double seg = r * r * std::acos(h / r) - h * std::sqrt(r * r - h * h);
        EXPECT_NEAR(fc[1] / (kRho * kG), seg, 2 * std::pow(2 * kPi / n, 2) * seg);
      }
    }
    std::printf("[ MEASURED ] %6d %14.3e %14.3e %14.3e%s\n", n, area_err, max_m, max_diff,
                prev > 0 ? ("  ratio " + std::to_string(prev / max_m)).c_str() : "");
    EXPECT_LT(max_diff, 1e-12);
    EXPECT_LT(max_m, 10 * std::pow(2 * kPi / n, 2));
    if (prev > 0) {
      EXPECT_GT(prev / max_m, 3.0);  // at least second order in 1/N (measured: third)
    }
    prev = max_m;
  }
}

TEST(OffsetsHull, SemicircleWithADeckOnTheWaterline) {
  // Lower half of a 128-gon closed by a flat deck exactly on z = 0: points on z = 0 count as
  // dry, so the deck is not wetted and the two deck ends are the waterline points.
  const double r = 3.0;
  const int n = 128;
  Poly pts;
  for (int i = n / 2; i <= n; ++i)
    pts.emplace_back(r * std::cos(2 * kPi * i / n), i == n ? 0.0 : r * std::sin(2 * kPi * i / n));
  pts.front().y() = 0.0;
  const HullSection hull(offsets(pts));
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d::Zero());
  ASSERT_EQ(w.status, WettedStatus::kTwoCrossings) << wettedStatusName(w.status);
  EXPECT_EQ(w.firstWaterlinePoint_E(), Pt(r, 0));
  EXPECT_EQ(w.lastWaterlinePoint_E(), Pt(-r, 0));
  const double poly_half = 0.5 * n * 0.5 * r * r * std::sin(2 * kPi / n);
  const Eigen::Vector3d f = hydrostaticLoad(w, kRho, kG);
  EXPECT_NEAR(f[1], kRho * kG * poly_half, 1e-12 * kRho * kG * poly_half);
  EXPECT_NEAR(f[2], 0.0, 1e-12 * kRho * kG * r * r * r);
  const UprightHydrostatics u = uprightHydrostatics(hull);
  EXPECT_NEAR(u.waterplane_breadth_m, 2 * r, 1e-15);
  // Semicircle: z_B = −4R/(3π) to O(N⁻²).
  EXPECT_NEAR(u.centre_of_buoyancy_B.y(), -4 * r / (3 * kPi), 1e-3 * r);
}

TEST(OffsetsHull, BilgeArcSamplingConvergesToTheExactSection) {
  const double b = 20, t = 5, d = 12, rb = 2;
  const double exact = b * t - (4 - kPi) * rb * rb / 2;  // two bilges below the waterline
  double prev = 0;
  for (int n : {4, 8, 16, 32}) {
    HullConfig c = box(b, t, d, rb);
    c.bilge_segments = n;
    const double area = uprightHydrostatics(HullSection(c)).displaced_area_m2;
    const double err = std::abs(area - exact);
    std::printf("[ MEASURED ] bilge r = %g m, %2d chords per quarter: area error %.3e m^2%s\n", rb,
                n, err, prev > 0 ? ("  ratio " + std::to_string(prev / err)).c_str() : "");
    // Inscribed chords: 2 × n × (r²/2)(θ − sin θ), θ = π/(2n).
    const double th = kPi / (2 * n);
    EXPECT_NEAR(err, 2 * n * 0.5 * rb * rb * (th - std::sin(th)), 1e-10);
    if (prev > 0) {
      EXPECT_GT(prev / err, 3.9);
    }
    prev = err;
  }
}

// ---- 7. bad configurations -----------------------------------------------------------------

std::vector<std::string> errorsOf(const HullConfig& c) {
  ConfigErrors e;
  c.validate("body.hull", e);
  return e.messages();
}

TEST(HullConfig, BadBoxesAreRejectedWithEveryError) {
  HullConfig c = box(-1, 0.5, std::nan(""));
  c.bilge_segments = 0;
  EXPECT_EQ(errorsOf(c),
            (std::vector<std::string>{
                "body.hull.breadth: value -1 is outside the allowed range (0, 500] m",
                "body.hull.depth: value nan is outside the allowed range (0, 500] m",
                "body.hull.bilge_segments: value 0 is outside the allowed range [1, 1000]"}));
  try {
    HullSection hull(c);
    FAIL() << "no throw";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.errors().size(), 3u);
    EXPECT_NE(std::string(e.what()).find("body.hull.breadth"), std::string::npos);
  }
  EXPECT_EQ(
      errorsOf(box(1, 2, 1, 0.8)),
      (std::vector<std::string>{
          "body.hull.draught: value 2 is outside the allowed range (0, 1) m (below the depth)",
          "body.hull.bilge_radius: value 0.8 is outside the allowed range [0, 0.5] m"}));
  EXPECT_EQ(errorsOf(box(1, 1, 1)).size(), 1u);  // draught = depth: no freeboard
  EXPECT_EQ(errorsOf(box(501, 0.5, 1)).size(), 1u);
  EXPECT_TRUE(errorsOf(box(1, 0.5, 1, 0.5)).empty());
  HullType type;
  EXPECT_TRUE(parseHullType("offsets", &type));
  EXPECT_EQ(type, HullType::kOffsets);
  EXPECT_FALSE(parseHullType("barge", &type));
  EXPECT_STREQ(hullTypeName(HullType::kBox), "box");
}

TEST(HullConfig, BadOffsetsAreRejectedWithEveryError) {
  EXPECT_EQ(errorsOf(offsets({Pt(0, -1), Pt(1, 1)})),
            (std::vector<std::string>{
                "body.hull.points: needs at least 3 distinct outline points, got 2"}));
  EXPECT_EQ(
      errorsOf(offsets({Pt(0, -1), Pt(std::nan(""), 0), Pt(1, 2000)})),
      (std::vector<std::string>{
          "body.hull.points[1][0]: value nan is outside the allowed range [-1000, 1000] m",
          "body.hull.points[2][1]: value 2000 is outside the allowed range [-1000, 1000] m"}));
  EXPECT_EQ(errorsOf(offsets({Pt(-1, -1), Pt(1, -1), Pt(1, -1), Pt(0, 1)})),
            (std::vector<std::string>{"body.hull.points[2]: repeats point 1 (1, -1); consecutive "
                                      "points must differ"}));
  // Clockwise square.
  EXPECT_EQ(errorsOf(offsets({Pt(-1, -1), Pt(-1, 1), Pt(1, 1), Pt(1, -1)})),
            (std::vector<std::string>{
                "body.hull.points: the outline must be counter-clockwise (hull on the left) with "
                "a positive area; its signed area is -4 m^2"}));
  // Bow tie (signed area 0 and self-intersecting): both reported.
  EXPECT_EQ(errorsOf(offsets({Pt(-1, -1), Pt(1, 1), Pt(1, -1), Pt(-1, 1)})),
            (std::vector<std::string>{
                "body.hull.points: the outline must be counter-clockwise (hull on the left) with "
                "a positive area; its signed area is 0 m^2",
                "body.hull.points: the outline intersects itself: edge 0-1 meets edge 2-3"}));
  // Entirely below the waterline.
  EXPECT_EQ(errorsOf(offsets({Pt(-1, -2), Pt(1, -2), Pt(1, -1), Pt(-1, -1)})),
            (std::vector<std::string>{
                "body.hull.points: the outline must reach the calm waterline z = 0 from below "
                "(min z < 0 <= max z; its z spans [-2, -1] m)"}));
  EXPECT_THROW(HullSection(offsets({Pt(-1, -1), Pt(-1, 1), Pt(1, 1), Pt(1, -1)})), ConfigError);
  EXPECT_TRUE(errorsOf(offsets(circle(1, 16))).empty());
}

TEST(PressureIntegrationOptions, BadValuesAreRejected) {
  PressureIntegrationOptions o;
  o.density_kg_m3 = 0;
  o.gauss_points = 17;
  o.max_subpanel_length_m = -1;
  ConfigErrors e;
  o.validate("outer", e);
  EXPECT_EQ(e.messages(),
            (std::vector<std::string>{
                "outer.density: value 0 is outside the allowed range [1, 20000] kg/m^3",
                "outer.gauss_points: value 17 is outside the allowed range [1, 16]",
                "outer.max_subpanel_length: value -1 is outside the allowed range [0, 10000] m"}));
}

}  // namespace
}  // namespace svs
