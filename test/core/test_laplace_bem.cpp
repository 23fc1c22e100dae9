// Tests of the 2-D Laplace BEM against manufactured harmonic functions (docs/bem.md §6).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "sloshing_vessel_sim/core/bem/laplace_bem.hpp"
#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
// Allocation counter for the "re-solve allocates nothing" test: the executable's malloc
// interposes the C library's one (ELF symbol interposition); only counts while enabled.
extern "C" void* __libc_malloc(std::size_t size);
namespace {
volatile bool g_count_allocations = false;
volatile long g_allocations = 0;
}  // namespace
extern "C" void* malloc(std::size_t size) {
  if (g_count_allocations) g_allocations = g_allocations + 1;
  return __libc_malloc(size);
}
#define SVS_CAN_COUNT_ALLOCATIONS 1
#endif

namespace svs {
namespace {

// ---------------------------------------------------------------------------------------------
// Manufactured harmonic functions Phi(y, z) with their gradients.
struct Harmonic {
  const char* name;
  std::function<double(double, double)> phi;
  std::function<Eigen::Vector2d(double, double)> grad;
};

Harmonic coshMode(double k, double h) {
  // cosh(k (z + h)) cos(k y): a standing sloshing mode shape.
  return {"cosh(k(z+h))cos(ky)",
          [=](double y, double z) { return std::cosh(k * (z + h)) * std::cos(k * y); },
          [=](double y, double z) {
            return Eigen::Vector2d(-k * std::cosh(k * (z + h)) * std::sin(k * y),
                                   k * std::sinh(k * (z + h)) * std::cos(k * y));
          }};
}

Harmonic saddle() {
  return {"y^2 - z^2", [](double y, double z) { return y * y - z * z; },
          [](double y, double z) { return Eigen::Vector2d(2 * y, -2 * z); }};
}

Harmonic cubicHarmonic() {
  // Re((y + i z)^3) = y^3 - 3 y z^2.
  return {"Re((y+iz)^3)", [](double y, double z) { return y * y * y - 3 * y * z * z; },
          [](double y, double z) { return Eigen::Vector2d(3 * y * y - 3 * z * z, -6 * y * z); }};
}

Harmonic logSource(double y0, double z0) {
  // ln |r - r0| with r0 outside the domain.
  return {
      "ln|r-r0|",
      [=](double y, double z) { return 0.5 * std::log((y - y0) * (y - y0) + (z - z0) * (z - z0)); },
      [=](double y, double z) {
        const double r2 = (y - y0) * (y - y0) + (z - z0) * (z - z0);
        return Eigen::Vector2d((y - y0) / r2, (z - z0) / r2);
      }};
}

Harmonic linearField() {
  return {"2y - 3z + 1", [](double y, double z) { return 2 * y - 3 * z + 1; },
          [](double, double) { return Eigen::Vector2d(2, -3); }};
}

// ---------------------------------------------------------------------------------------------
// Polygonal boundaries, counter-clockwise, one straight segment per side.
struct Side {
  Eigen::Vector2d a, b;
  BoundaryCondition bc;
  int nodes;
  const char* name;
};

// Node positions along a side; `stretch` > 0 clusters nodes towards both ends (cosine mapping
// blended with uniform), so non-uniform panels are exercised as well.
Eigen::Matrix2Xd sideNodes(const Side& side, double stretch) {
  Eigen::Matrix2Xd x(2, side.nodes);
  for (int k = 0; k < side.nodes; ++k) {
    const double t = static_cast<double>(k) / (side.nodes - 1);
    const double tc = 0.5 * (1.0 - std::cos(kPi * t));
    const double tt = (1.0 - stretch) * t + stretch * tc;
    x.col(k) = side.a + tt * (side.b - side.a);
  }
  return x;
}

Eigen::Vector2d sideNormal(const Side& side) {
  const Eigen::Vector2d t = (side.b - side.a).normalized();
  return Eigen::Vector2d(t.y(), -t.x());
}

// Tank rectangle [-l/2, l/2] x [-h, 0]: bottom, right wall, free surface, left wall.
std::vector<Side> rectangleTank(double l, double h, int n_horizontal, int n_vertical) {
  const double a = 0.5 * l;
  return {{{-a, -h}, {a, -h}, BoundaryCondition::kNeumann, n_horizontal, "bottom"},
          {{a, -h}, {a, 0}, BoundaryCondition::kNeumann, n_vertical, "right wall"},
          {{a, 0}, {-a, 0}, BoundaryCondition::kDirichlet, n_horizontal, "free surface"},
          {{-a, 0}, {-a, -h}, BoundaryCondition::kNeumann, n_vertical, "left wall"}};
}

// Rectangle with 45 degree chamfers of size c at the lower corners and, if c_top > 0, chamfers
// of size c_top that end at the free surface z = 0 (LNG-type section).
std::vector<Side> chamferedTank(double l, double h, double c, double c_top, int n) {
  const double a = 0.5 * l;
  std::vector<Side> s;
  s.push_back({{-a + c, -h}, {a - c, -h}, BoundaryCondition::kNeumann, n, "bottom"});
  s.push_back({{a - c, -h}, {a, -h + c}, BoundaryCondition::kNeumann, n / 2 + 1, "chamfer SE"});
  if (c_top > 0) {
    s.push_back({{a, -h + c}, {a, -c_top}, BoundaryCondition::kNeumann, n, "right wall"});
    s.push_back(
        {{a, -c_top}, {a - c_top, 0}, BoundaryCondition::kNeumann, n / 2 + 1, "chamfer NE"});
    s.push_back(
        {{a - c_top, 0}, {-a + c_top, 0}, BoundaryCondition::kDirichlet, n, "free surface"});
    s.push_back(
        {{-a + c_top, 0}, {-a, -c_top}, BoundaryCondition::kNeumann, n / 2 + 1, "chamfer NW"});
    s.push_back({{-a, -c_top}, {-a, -h + c}, BoundaryCondition::kNeumann, n, "left wall"});
  } else {
    s.push_back({{a, -h + c}, {a, 0}, BoundaryCondition::kNeumann, n, "right wall"});
    s.push_back({{a, 0}, {-a, 0}, BoundaryCondition::kDirichlet, n, "free surface"});
    s.push_back({{-a, 0}, {-a, -h + c}, BoundaryCondition::kNeumann, n, "left wall"});
  }
  s.push_back({{-a, -h + c}, {-a + c, -h}, BoundaryCondition::kNeumann, n / 2 + 1, "chamfer SW"});
  return s;
}

struct Problem {
  std::vector<Side> sides;
  LaplaceBemModel model;
  BoundaryMesh mesh;
  LaplaceBemData data;

  static std::vector<BoundarySegmentSpec> specs(const std::vector<Side>& sides) {
    std::vector<BoundarySegmentSpec> out;
    for (const auto& s : sides) out.push_back({s.nodes, s.bc, s.name});
    return out;
  }
  Problem(const std::vector<Side>& s, const LaplaceBemConfig& cfg, double stretch = 0.0)
      : sides(s), model(cfg, specs(s)), mesh(makeBoundaryMesh(model)), data(model) {
    for (std::size_t i = 0; i < sides.size(); ++i) {
      mesh.setSegmentNodes(static_cast<int>(i), sideNodes(sides[i], stretch));
    }
  }
  void assembleAndFactorise() {
    assembleInfluenceMatrices(model, mesh, &data);
    const BemFactorisationReport f = factoriseSystem(model, &data);
    ASSERT_TRUE(f.ok) << f.message;
  }
  // Exact boundary data of `f`: Phi at every point, q at every slot.
  void exactValues(const Harmonic& f, Eigen::VectorXd* phi, Eigen::VectorXd* q) const {
    phi->resize(model.numPhi());
    q->resize(model.numQ());
    for (int s = 0; s < model.numSegments(); ++s) {
      const Eigen::Vector2d n = sideNormal(sides[s]);
      for (int k = 0; k < model.numNodes(s); ++k) {
        const Eigen::Vector2d x = mesh.curve(s).nodes().col(k);
        (*phi)(model.phiIndex(s, k)) = f.phi(x.x(), x.y());
        (*q)(model.qIndex(s, k)) = f.grad(x.x(), x.y()).dot(n);
      }
    }
  }
};

struct Errors {
  // Max |computed - exact| over the unknowns (Phi on Neumann parts, q on Dirichlet parts),
  // relative to max |Phi| and max |q| on the boundary.
  double phi = 0.0;
  double q = 0.0;
  // The same away from the corners (nodes 0, 1, n-2, n-1 of each segment left out).
  double interior = 0.0;
  double max() const { return std::max(phi, q); }
};

// Solves with exact known data and compares the unknowns with the exact values.
Errors solveAndCompare(Problem* pb, const Harmonic& f, BemSolveReport* out_report = nullptr) {
  Eigen::VectorXd phi_exact, q_exact;
  pb->exactValues(f, &phi_exact, &q_exact);
  Eigen::VectorXd phi = phi_exact;
  Eigen::VectorXd q = q_exact;
  const LaplaceBemModel& m = pb->model;
  for (int p = 0; p < m.numPhi(); ++p) {
    if (!m.phiKnown(p)) phi(p) = 12345.0;  // must be ignored and overwritten
  }
  for (int i = 0; i < m.numQ(); ++i) {
    if (!m.qKnown(i)) q(i) = -777.0;
  }
  const BemSolveReport rep = solveBoundaryValues(m, &pb->data, phi, q);
  EXPECT_TRUE(rep.ok) << rep.message;
  if (out_report) *out_report = rep;
  Errors e;
  const double phi_scale = phi_exact.cwiseAbs().maxCoeff();
  const double q_scale = q_exact.cwiseAbs().maxCoeff();
  for (int s = 0; s < m.numSegments(); ++s) {
    for (int k = 0; k < m.numNodes(s); ++k) {
      const bool interior = k >= 2 && k + 2 < m.numNodes(s);
      const int p = m.phiIndex(s, k);
      const int i = m.qIndex(s, k);
      double err = 0.0;
      if (!m.phiKnown(p)) {
        err = std::abs(phi(p) - phi_exact(p)) / phi_scale;
        e.phi = std::max(e.phi, err);
      }
      if (!m.qKnown(i)) {
        err = std::max(err, std::abs(q(i) - q_exact(i)) / q_scale);
        e.q = std::max(e.q, std::abs(q(i) - q_exact(i)) / q_scale);
      }
      if (interior) e.interior = std::max(e.interior, err);
    }
  }
  return e;
}

LaplaceBemConfig configWithOrder(int order) {
  LaplaceBemConfig cfg;
  cfg.curve.order = order;
  return cfg;
}

// ---------------------------------------------------------------------------------------------

TEST(Quadrature, RulesAreExactForPolynomials) {
  // Gauss-Legendre: int_0^1 x^k = 1/(k+1); Gauss-log: int_0^1 x^k (-ln x) = 1/(k+1)^2.
  for (int n : {1, 2, 5, 8, 16, 32}) {
    const QuadratureRule& gl = gaussLegendre(n);
    const QuadratureRule& lg = gaussLog(n);
    for (int k = 0; k < 2 * n; ++k) {
      double s_gl = 0.0;
      double s_lg = 0.0;
      for (int g = 0; g < n; ++g) {
        s_gl += gl.weights[g] * std::pow(gl.nodes[g], k);
        s_lg += lg.weights[g] * std::pow(lg.nodes[g], k);
      }
      EXPECT_NEAR(s_gl, 1.0 / (k + 1), 1e-14) << "n=" << n << " k=" << k;
      EXPECT_NEAR(s_lg, 1.0 / ((k + 1.0) * (k + 1.0)), 1e-14) << "n=" << n << " k=" << k;
    }
  }
  EXPECT_THROW(gaussLog(0), std::invalid_argument);
  EXPECT_THROW(gaussLegendre(kMaxQuadraturePoints + 1), std::invalid_argument);
}

TEST(LaplaceBemConfig, ValidationNamesFieldAndRange) {
  LaplaceBemConfig cfg;
  cfg.gauss_points = 1;
  try {
    cfg.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gauss_points = 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[2, 32]"), std::string::npos) << e.what();
  }
  cfg = LaplaceBemConfig();
  cfg.near_singular_ratio = 0.0;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
  cfg = LaplaceBemConfig();
  cfg.curve.order = 9;
  EXPECT_THROW(cfg.validate(), std::invalid_argument);
}

TEST(LaplaceBemModel, UnknownNumberingOfTankCorners) {
  const LaplaceBemModel model(LaplaceBemConfig(), Problem::specs(rectangleTank(1, 0.5, 6, 4)));
  EXPECT_EQ(model.numPhi(), 5 + 3 + 5 + 3);
  EXPECT_EQ(model.numQ(), 6 + 4 + 6 + 4);
  using K = LaplaceBemModel::UnknownKind;
  // Bottom/right wall corner: Neumann-Neumann, Phi unknown.
  EXPECT_EQ(model.unknownKind(model.phiIndex(1, 0)), K::kPhi);
  // Right wall / free surface: Phi known, unknown q on the free-surface side.
  const int p = model.phiIndex(2, 0);
  EXPECT_TRUE(model.phiKnown(p));
  EXPECT_EQ(model.unknownKind(p), K::kQ);
  EXPECT_EQ(model.unknownQSlot(p), model.qIndex(2, 0));
  EXPECT_TRUE(model.qKnown(model.qIndex(1, 3)));  // wall side of that corner
  // Free surface / left wall.
  const int p2 = model.phiIndex(3, 0);
  EXPECT_EQ(model.unknownQSlot(p2), model.qIndex(2, 5));
  // Dirichlet-Dirichlet corners are rejected.
  std::vector<BoundarySegmentSpec> dd = {{4, BoundaryCondition::kDirichlet, "a"},
                                         {4, BoundaryCondition::kDirichlet, "b"},
                                         {4, BoundaryCondition::kNeumann, "c"}};
  EXPECT_THROW(LaplaceBemModel(LaplaceBemConfig(), dd), std::invalid_argument);
}

TEST(LaplaceBem, RejectsClockwiseOrOpenBoundary) {
  auto sides = rectangleTank(1, 0.5, 6, 4);
  Problem pb(sides, LaplaceBemConfig());
  // Open: move the first node of the bottom.
  Eigen::Matrix2Xd bottom = sideNodes(sides[0], 0.0);
  bottom(0, 0) += 1e-3;
  pb.mesh.setSegmentNodes(0, bottom);
  EXPECT_THROW(assembleInfluenceMatrices(pb.model, pb.mesh, &pb.data), std::invalid_argument);
  // Clockwise: mirror z -> -z keeps closure but reverses orientation.
  for (int s = 0; s < 4; ++s) {
    Eigen::Matrix2Xd x = sideNodes(sides[s], 0.0);
    x.row(1) *= -1.0;
    pb.mesh.setSegmentNodes(s, x);
  }
  EXPECT_THROW(assembleInfluenceMatrices(pb.model, pb.mesh, &pb.data), std::invalid_argument);
}

// Free term (docs/bem.md §4.4, deal.II step-34): the direct quadrature of PV int dG/dn must give
// c = interior angle / (2 pi): 1/2 on smooth parts, 1/4 at rectangle corners, 3/8 at 135 degree
// chamfer corners. This checks the double-layer integration near and at the collocation point.
TEST(LaplaceBem, FreeTermEqualsInteriorAngle) {
  for (int order : {2, 4}) {
    Problem pb(chamferedTank(1.0, 0.6, 0.15, 0.0, 12), configWithOrder(order), 0.3);
    pb.assembleAndFactorise();
    for (int s = 0; s < pb.model.numSegments(); ++s) {
      const Eigen::Vector2d t_in = (pb.sides[s].b - pb.sides[s].a).normalized();
      const auto& prev = pb.sides[(s + pb.model.numSegments() - 1) % pb.model.numSegments()];
      const Eigen::Vector2d t_prev = (prev.b - prev.a).normalized();
      // Interior angle between the incoming and outgoing sides (fluid on the left).
      const double turn =
          std::atan2(t_prev.x() * t_in.y() - t_prev.y() * t_in.x(), t_prev.dot(t_in));
      const double interior = kPi - turn;
      EXPECT_NEAR(pb.data.free_term(pb.model.phiIndex(s, 0)), interior / (2 * kPi), 1e-9)
          << "order " << order << " corner at start of " << pb.sides[s].name;
      for (int k = 1; k + 1 < pb.model.numNodes(s); ++k) {
        EXPECT_NEAR(pb.data.free_term(pb.model.phiIndex(s, k)), 0.5, 1e-9)
            << "order " << order << " node " << k << " of " << pb.sides[s].name;
      }
    }
    // Rigid mode: rows of H sum to zero (by construction; guards the numbering of H columns).
    EXPECT_LT((pb.data.H * Eigen::VectorXd::Ones(pb.model.numPhi())).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// Green's identity H Phi = G q for Phi = const and Phi linear: on straight sides both are
// represented exactly by either basis, so the residual is the quadrature error alone.
TEST(LaplaceBem, GreenIdentityForConstantAndLinearFields) {
  const Harmonic constant{"1", [](double, double) { return 1.0; },
                          [](double, double) { return Eigen::Vector2d(0, 0); }};
  for (int order : {2, 3, 4, 5}) {
    for (const auto& sides :
         {rectangleTank(1.0, 0.5, 9, 6), chamferedTank(1.2, 0.8, 0.2, 0.15, 10)}) {
      Problem pb(sides, configWithOrder(order), 0.4);
      pb.assembleAndFactorise();
      for (const Harmonic& f : {constant, linearField()}) {
        Eigen::VectorXd phi, q;
        pb.exactValues(f, &phi, &q);
        const Eigen::VectorXd res = pb.data.H * phi - pb.data.G * q;
        EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-11)
            << "order " << order << " field " << f.name << " sides " << sides.size();
      }
    }
  }
}

// Tank configuration: Neumann walls and bottom, Dirichlet free surface.
TEST(LaplaceBem, RectangleTankManufacturedSolutions) {
  const double l = 1.0;
  const double h = 0.6;
  const std::vector<Harmonic> fields = {coshMode(1.5 * kPi / l, h), saddle(), cubicHarmonic(),
                                        logSource(0.2, 0.35)};
  // Tolerances: cubic B-splines with 24 nodes per side; measured errors are 1e-6..1e-5.
  Problem pb(rectangleTank(l, h, 24, 16), LaplaceBemConfig(), 0.2);
  pb.assembleAndFactorise();
  for (const auto& f : fields) {
    BemSolveReport rep;
    const Errors e = solveAndCompare(&pb, f, &rep);
    std::printf("[ MEASURED ] [rectangle cubic 24/16] %-22s  Phi err %.2e  q err %.2e  residual %.1e\n", f.name,
                e.phi, e.q, rep.relative_residual);
    EXPECT_LT(e.phi, 2e-5) << f.name;
    EXPECT_LT(e.q, 2e-4) << f.name;
    EXPECT_LT(rep.relative_residual, 1e-12);
  }
}

TEST(LaplaceBem, ChamferedTankManufacturedSolutions) {
  const std::vector<Harmonic> fields = {coshMode(1.3 * kPi, 0.7), cubicHarmonic(),
                                        logSource(-0.3, 0.3)};
  for (double c_top : {0.0, 0.15}) {
    Problem pb(chamferedTank(1.0, 0.7, 0.2, c_top, 20), LaplaceBemConfig(), 0.2);
    pb.assembleAndFactorise();
    for (const auto& f : fields) {
      const Errors e = solveAndCompare(&pb, f);
      std::printf("[ MEASURED ] [chamfered c_top=%.2f cubic n=20] %-22s  Phi err %.2e  q err %.2e\n", c_top,
                  f.name, e.phi, e.q);
      // The 45 degree contact corners of c_top > 0 are harder for q than right angles.
      EXPECT_LT(e.phi, 5e-5) << f.name;
      EXPECT_LT(e.q, c_top > 0 ? 2e-3 : 5e-4) << f.name;
    }
  }
}

// Measured convergence order: 8 -> 16 -> 32 -> 64 nodes per side (docs/bem.md §7). The tank
// rectangle, uniform nodes; linear straight elements (order 2) against cubic B-splines (order 4),
// and cubic with the compatibility equation at the free-surface/wall corners.
TEST(LaplaceBem, ConvergenceOrderCubicBeatsLinear) {
  const double l = 1.0;
  const double h = 0.6;
  const std::vector<Harmonic> fields = {coshMode(1.5 * kPi / l, h), logSource(0.2, 0.35)};
  const int sizes[] = {8, 16, 32, 64};
  struct Variant {
    const char* name;
    int order;
    MixedCornerEquation corner;
  };
  const Variant variants[] = {{"linear", 2, MixedCornerEquation::kCollocation},
                              {"cubic", 4, MixedCornerEquation::kCollocation},
                              {"cubic+compat", 4, MixedCornerEquation::kCompatibility}};
  for (const auto& f : fields) {
    std::printf("[ MEASURED ] Convergence, rectangle %.1f x %.1f, Phi = %s\n", l, h, f.name);
    std::printf(
        "[ MEASURED ]   max rel. error of Phi on walls/bottom and q on the free surface; in brackets "
        "the same without the 2 nodes next to each corner\n");
    std::printf("[ MEASURED ]   n/side | %-28s | %-28s | %-28s\n", "linear (order 2)   rate",
                "cubic (order 4)    rate", "cubic, compat. corner rate");
    double prev[3][2] = {{0}};
    double rate[3][2][3] = {{{0}}};  // [variant][all, interior][refinement]
    for (int i = 0; i < 4; ++i) {
      const int n = sizes[i];
      std::printf("[ MEASURED ]   %6d", n);
      for (int v = 0; v < 3; ++v) {
        LaplaceBemConfig cfg = configWithOrder(variants[v].order);
        cfg.mixed_corner = variants[v].corner;
        Problem pb(rectangleTank(l, h, n, n), cfg, 0.0);
        pb.assembleAndFactorise();
        const Errors e = solveAndCompare(&pb, f);
        const double err[2] = {e.max(), e.interior};
        for (int a = 0; a < 2; ++a) {
          if (i > 0) rate[v][a][i - 1] = std::log2(prev[v][a] / err[a]);
          prev[v][a] = err[a];
        }
        if (i == 0) {
          std::printf(" | %.2e [%.2e]   --  ", err[0], err[1]);
        } else {
          std::printf(" | %.2e [%.2e] %4.2f", err[0], err[1], rate[v][0][i - 1]);
        }
      }
      std::printf("\n");
    }
    std::printf(
        "[ MEASURED ]   interior rates (last two): linear %.2f %.2f, cubic %.2f %.2f, compat %.2f %.2f\n",
        rate[0][1][1], rate[0][1][2], rate[1][1][1], rate[1][1][2], rate[2][1][1], rate[2][1][2]);
    // Observed orders on the two finest refinements (16->32, 32->64).
    for (int i = 1; i < 3; ++i) {
      EXPECT_GT(rate[0][0][i], 1.6) << f.name << " linear";
      EXPECT_LT(rate[0][0][i], 2.5) << f.name << " linear";
      // Cubic: order 4 away from the corners; the collocated free-surface q at the
      // free-surface/wall corner limits the max-norm order to ~2.5-4 (docs/bem.md §7).
      EXPECT_GT(rate[1][1][i], 3.5) << f.name << " cubic interior";
      EXPECT_GT(rate[1][0][i], 2.4) << f.name << " cubic all nodes";
      EXPECT_GT(rate[2][0][i], 2.7) << f.name << " cubic compatibility";
    }
    // At 64 nodes per side the cubic panels are two to three orders of magnitude more accurate.
    EXPECT_LT(prev[1][0], 0.01 * prev[0][0]) << f.name;
  }
}

// Curved boundary: a disk of radius 0.5 split into four arcs (Dirichlet on the upper arc), so the
// "corners" are smooth points and the geometry itself is approximated by the panels. Exact q uses
// the exact radial normal. Cubic panels converge at ~4, linear at ~1.5.
TEST(LaplaceBem, CurvedBoundaryDiskConvergence) {
  const double radius = 0.5;  // away from the degenerate scale of ln r (radius 1)
  const Harmonic f = logSource(0.3, 0.7);
  std::printf("\nDisk R = 0.5, four arcs, Phi = %s\n  n/arc | linear   rate | cubic    rate\n",
              f.name);
  double prev[2] = {0, 0};
  double rate[2][3] = {{0}};
  const int sizes[] = {8, 16, 32, 64};
  for (int i = 0; i < 4; ++i) {
    const int n = sizes[i];
    double err[2];
    for (int v = 0; v < 2; ++v) {
      std::vector<BoundarySegmentSpec> specs;
      for (int s = 0; s < 4; ++s) {
        specs.push_back(
            {n, s == 1 ? BoundaryCondition::kDirichlet : BoundaryCondition::kNeumann, "arc"});
      }
      const LaplaceBemModel model(configWithOrder(v == 0 ? 2 : 4), specs);
      BoundaryMesh mesh = makeBoundaryMesh(model);
      LaplaceBemData data(model);
      Eigen::VectorXd phi(model.numPhi()), q(model.numQ()), phi_ex(model.numPhi()),
          q_ex(model.numQ());
      for (int s = 0; s < 4; ++s) {
        Eigen::Matrix2Xd x(2, n);
        for (int k = 0; k < n; ++k) {
          // Arcs start at -pi/4 + s pi/2; nodes smoothly non-uniform.
          const double t = static_cast<double>(k) / (n - 1);
          const double th = -0.25 * kPi + 0.5 * kPi * (s + t - 0.05 * std::sin(2 * kPi * t));
          x.col(k) << radius * std::cos(th), radius * std::sin(th);
          phi_ex(model.phiIndex(s, k)) = f.phi(x(0, k), x(1, k));
          q_ex(model.qIndex(s, k)) = f.grad(x(0, k), x(1, k)).dot(x.col(k) / radius);
        }
        mesh.setSegmentNodes(s, x);
      }
      assembleInfluenceMatrices(model, mesh, &data);
      ASSERT_TRUE(factoriseSystem(model, &data).ok);
      phi = phi_ex;
      q = q_ex;
      ASSERT_TRUE(solveBoundaryValues(model, &data, phi, q).ok);
      err[v] = std::max((phi - phi_ex).cwiseAbs().maxCoeff() / phi_ex.cwiseAbs().maxCoeff(),
                        (q - q_ex).cwiseAbs().maxCoeff() / q_ex.cwiseAbs().maxCoeff());
      if (i > 0) rate[v][i - 1] = std::log2(prev[v] / err[v]);
      prev[v] = err[v];
    }
    std::printf("  %5d | %.2e %4.2f | %.2e %4.2f\n", n, err[0], i ? rate[0][i - 1] : 0.0, err[1],
                i ? rate[1][i - 1] : 0.0);
  }
  for (int i = 1; i < 3; ++i) {
    // Linear: measured 1.5 (the polygon's normal jumps at the nodes where q is collocated).
    EXPECT_GT(rate[0][i], 1.2) << "linear";
    EXPECT_LT(rate[0][i], 2.5) << "linear";
    EXPECT_GT(rate[1][i], 3.3) << "cubic";
  }
}

// Shallow fill h/l = 0.05: free-surface nodes lie closer to the bottom than a panel length.
// (a) Fields the cubic basis represents exactly on straight sides (cubic polynomials) isolate the
//     quadrature: with bisection the error is round-off, without it the near-singular Gauss
//     error shows. (b) Smooth fields: the error stays at the discretisation level.
TEST(LaplaceBem, ThinLayerNearSingularIntegration) {
  const double l = 1.0;
  const double h = 0.05;
  LaplaceBemConfig adaptive;
  LaplaceBemConfig no_bisection;
  no_bisection.max_subdivision_depth = 0;
  for (int n : {16, 32}) {
    Problem pa(rectangleTank(l, h, n, 4), adaptive, 0.0);
    pa.assembleAndFactorise();
    Problem pn(rectangleTank(l, h, n, 4), no_bisection, 0.0);
    pn.assembleAndFactorise();
    for (const Harmonic& fn : {cubicHarmonic(), saddle()}) {
      const Errors ea = solveAndCompare(&pa, fn);
      const Errors en = solveAndCompare(&pn, fn);
      std::printf("[thin layer h/l=0.05, n=%d] %-20s with bisection %.2e, without %.2e\n", n,
                  fn.name, ea.max(), en.max());
      EXPECT_LT(ea.max(), 1e-10) << fn.name;
      EXPECT_GT(en.max(), 100 * ea.max()) << fn.name;  // bisection is what makes it exact
    }
    for (const Harmonic& fn : {coshMode(2.0 * kPi / l, h), logSource(0.1, 0.08)}) {
      const Errors ea = solveAndCompare(&pa, fn);
      std::printf("[thin layer h/l=0.05, n=%d] %-20s error %.2e\n", n, fn.name, ea.max());
      EXPECT_LT(ea.max(), n == 16 ? 5e-3 : 1e-3) << fn.name;
    }
  }
}

// A re-solve with a new right-hand side (the Phi_t problem) reuses the factorisation and matches
// a fresh assemble + factorise + solve; re-assembly after moving the free surface reuses storage.
TEST(LaplaceBem, ResolveMatchesFreshSolveAndAllocatesNothing) {
  const auto sides = rectangleTank(1.0, 0.6, 20, 12);
  Problem pb(sides, LaplaceBemConfig(), 0.2);
  pb.assembleAndFactorise();
  Eigen::VectorXd phi1, q1, phi2, q2;
  pb.exactValues(coshMode(1.5 * kPi, 0.6), &phi1, &q1);
  pb.exactValues(logSource(0.2, 0.35), &phi2, &q2);
  Eigen::VectorXd phi_a = phi1, q_a = q1, phi_b = phi2, q_b = q2;

#ifdef SVS_CAN_COUNT_ALLOCATIONS
  g_allocations = 0;
  g_count_allocations = true;
#endif
  const BemSolveReport r1 = solveBoundaryValues(pb.model, &pb.data, phi_a, q_a);
  const BemSolveReport r2 = solveBoundaryValues(pb.model, &pb.data, phi_b, q_b);
#ifdef SVS_CAN_COUNT_ALLOCATIONS
  g_count_allocations = false;
  EXPECT_EQ(g_allocations, 0) << "solveBoundaryValues allocated";
#endif
  ASSERT_TRUE(r1.ok && r2.ok);

  Problem fresh(sides, LaplaceBemConfig(), 0.2);
  fresh.assembleAndFactorise();
  Eigen::VectorXd phi_c = phi2, q_c = q2;
  ASSERT_TRUE(solveBoundaryValues(fresh.model, &fresh.data, phi_c, q_c).ok);
  EXPECT_LT((phi_b - phi_c).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((q_b - q_c).cwiseAbs().maxCoeff(), 1e-13);

  // Move the free surface (a small wave), reassemble in place: storage must be reused.
  Eigen::Matrix2Xd fs = sideNodes(sides[2], 0.2);
  for (int k = 1; k + 1 < fs.cols(); ++k) fs(1, k) += 0.02 * std::sin(2 * kPi * fs(0, k));
  const double* h_before = pb.data.H.data();
  const double* a_before = pb.data.A.data();
#ifdef SVS_CAN_COUNT_ALLOCATIONS
  g_allocations = 0;
  g_count_allocations = true;
#endif
  pb.mesh.setSegmentNodes(2, fs);
  assembleInfluenceMatrices(pb.model, pb.mesh, &pb.data);
#ifdef SVS_CAN_COUNT_ALLOCATIONS
  g_count_allocations = false;
  const long assembly_allocations = g_allocations;
  EXPECT_EQ(assembly_allocations, 0) << "refit + assembly allocated";
  g_allocations = 0;
  g_count_allocations = true;
#endif
  const BemFactorisationReport fr = factoriseSystem(pb.model, &pb.data);
#ifdef SVS_CAN_COUNT_ALLOCATIONS
  g_count_allocations = false;
  std::printf("[allocations] factoriseSystem: %ld (information)\n", g_allocations);
#endif
  EXPECT_TRUE(fr.ok);
  EXPECT_EQ(pb.data.H.data(), h_before);
  EXPECT_EQ(pb.data.A.data(), a_before);
}

// Timings (information only, never asserted).
TEST(LaplaceBem, TimingsInformationOnly) {
  std::printf("\nTimings (cubic, rectangle 1 x 0.6, single thread):\n");
  std::printf("  total nodes | assemble [ms] | factorise [ms] | solve [ms]\n");
  for (int n_side : {11, 21, 41}) {
    Problem pb(rectangleTank(1.0, 0.6, n_side, n_side), LaplaceBemConfig(), 0.0);
    using Clock = std::chrono::steady_clock;
    const int reps = n_side > 30 ? 5 : 20;
    auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) assembleInfluenceMatrices(pb.model, pb.mesh, &pb.data);
    auto t1 = Clock::now();
    for (int r = 0; r < reps; ++r) factoriseSystem(pb.model, &pb.data);
    auto t2 = Clock::now();
    Eigen::VectorXd phi, q;
    pb.exactValues(saddle(), &phi, &q);
    for (int r = 0; r < reps; ++r) solveBoundaryValues(pb.model, &pb.data, phi, q);
    auto t3 = Clock::now();
    auto ms = [&](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count() / reps;
    };
    std::printf("  %11d | %13.3f | %14.3f | %10.4f\n", pb.model.numPhi(), ms(t0, t1), ms(t1, t2),
                ms(t2, t3));
  }
}

}  // namespace
}  // namespace svs
