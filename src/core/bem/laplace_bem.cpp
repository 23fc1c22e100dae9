#include "sloshing_vessel_sim/core/bem/laplace_bem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"

namespace svs {

namespace {

constexpr double kInvTwoPi = 0.15915494309189533577;  // 1 / (2 pi)

template <typename T>
void requireRange(bool ok, const char* field, T value, const char* range) {
  if (!ok) {
    std::ostringstream os;
    os << "LaplaceBemConfig." << field << " = " << value << " is outside the allowed range "
       << range;
    throw std::invalid_argument(os.str());
  }
}

// Everything the panel integrators need for one collocation point (docs/bem.md §4).
struct RowContext {
  Eigen::Vector2d x;
  int row = 0;
  int coef_offset = 0;  // first B-spline coefficient of the segment being integrated
  Eigen::MatrixXd* h_coef_t = nullptr;
  Eigen::MatrixXd* g_coef_t = nullptr;
  const LaplaceBemConfig* config = nullptr;
  BemAssemblyReport* report = nullptr;
};

// Adds w * B_j * kernel for the basis functions of one quadrature point. Kernels (eq. 2):
//   G = -(1/2pi) ln r,  dG/dn_y = -(1/2pi) (r . n) / r^2,  r = y - x.
inline void accumulateRegular(const RowContext& ctx, const Eigen::Vector2d& y,
                              const Eigen::Vector2d& n, double w_jac, const double* basis,
                              int first, int count) {
  const Eigen::Vector2d r = y - ctx.x;
  const double r2 = r.squaredNorm();
  const double g = -kInvTwoPi * 0.5 * std::log(r2) * w_jac;
  const double h = -kInvTwoPi * r.dot(n) / r2 * w_jac;
  double* gcol = ctx.g_coef_t->col(ctx.row).data() + ctx.coef_offset + first;
  double* hcol = ctx.h_coef_t->col(ctx.row).data() + ctx.coef_offset + first;
  for (int j = 0; j < count; ++j) {
    gcol[j] += g * basis[j];
    hcol[j] += h * basis[j];
  }
}

// Position, unit outward normal and speed |dx/du| at u in span e.
inline void evalGeometry(const BsplineCurve& curve, int e, double u, BsplineBasisValues* bv,
                         Eigen::Vector2d* y, Eigen::Vector2d* n, double* speed) {
  curve.basisInSpan(e, u, 1, bv);
  Eigen::Vector2d dy = Eigen::Vector2d::Zero();
  y->setZero();
  const auto& cp = curve.controlPoints();
  for (int j = 0; j < bv->count; ++j) {
    *y += bv->d[0][j] * cp.col(bv->first + j);
    dy += bv->d[1][j] * cp.col(bv->first + j);
  }
  *speed = dy.norm();
  *n = Eigen::Vector2d(dy.y(), -dy.x()) / *speed;
}

// Near-singular panels (docs/bem.md §4.3): bisect [a, b] in the parameter until the distance
// from x to the piece is at least near_singular_ratio times its length, then apply the regular
// Gauss rule on each piece. The distance is measured to the Gauss points and the end points.
void integrateAdaptive(const BsplineCurve& curve, int e, double a, double b, int depth,
                       const RowContext& ctx) {
  const QuadratureRule& gl = gaussLegendre(ctx.config->gauss_points);
  const int ng = gl.size();
  Eigen::Vector2d ys[kMaxQuadraturePoints];
  Eigen::Vector2d ns[kMaxQuadraturePoints];
  double wj[kMaxQuadraturePoints];
  BsplineBasisValues bvs[kMaxQuadraturePoints];
  double length = 0.0;
  double dist = std::numeric_limits<double>::infinity();
  for (int g = 0; g < ng; ++g) {
    double speed = 0.0;
    evalGeometry(curve, e, a + (b - a) * gl.nodes[g], &bvs[g], &ys[g], &ns[g], &speed);
    wj[g] = gl.weights[g] * (b - a) * speed;
    length += wj[g];
    dist = std::min(dist, (ys[g] - ctx.x).norm());
  }
  const Eigen::Vector2d ya = curve.point(a);
  const Eigen::Vector2d yb = curve.point(b);
  dist = std::min({dist, (ya - ctx.x).norm(), (yb - ctx.x).norm()});
  if (dist < ctx.config->near_singular_ratio * length &&
      depth < ctx.config->max_subdivision_depth) {
    const double m = 0.5 * (a + b);
    integrateAdaptive(curve, e, a, m, depth + 1, ctx);
    integrateAdaptive(curve, e, m, b, depth + 1, ctx);
    return;
  }
  ctx.report->max_depth_reached = std::max(ctx.report->max_depth_reached, depth);
  for (int g = 0; g < ng; ++g) {
    accumulateRegular(ctx, ys[g], ns[g], wj[g], bvs[g].d[0].data(), bvs[g].first, bvs[g].count);
  }
}

// Panel piece from u_s (where x = curve(u_s) sits) to u_o (docs/bem.md §4.2). With
// u = u_s + (u_o - u_s) xi, L = |u_o - u_s| and f = B_j |dx/du|:
//   int f ln r du = L [ int_0^1 f ln(r / xi) dxi + int_0^1 f ln xi dxi ],
// the first integrand is smooth (r / xi -> L |dx/du(u_s)|), done by Gauss-Legendre; the second by
// the Gauss-log rule (weight -ln xi). The double-layer kernel (r . n)/r^2 is bounded on a smooth
// panel (-> curvature / 2), so Gauss-Legendre suffices; its free term comes from the rigid mode.
void integrateSingularPiece(const BsplineCurve& curve, int e, double u_s, double u_o,
                            const RowContext& ctx) {
  const double span = u_o - u_s;
  const double len = std::abs(span);
  const QuadratureRule& gl = gaussLegendre(ctx.config->gauss_points);
  const QuadratureRule& glog = gaussLog(ctx.config->log_gauss_points);
  BsplineBasisValues bv;
  Eigen::Vector2d y;
  Eigen::Vector2d n;
  double speed = 0.0;
  double* gcol = ctx.g_coef_t->col(ctx.row).data() + ctx.coef_offset;
  double* hcol = ctx.h_coef_t->col(ctx.row).data() + ctx.coef_offset;
  for (int g = 0; g < gl.size(); ++g) {
    const double xi = gl.nodes[g];
    evalGeometry(curve, e, u_s + span * xi, &bv, &y, &n, &speed);
    const Eigen::Vector2d r = y - ctx.x;
    const double rn = r.norm();
    const double w = gl.weights[g] * len * speed;
    const double gk = -kInvTwoPi * std::log(rn / xi) * w;
    const double hk = -kInvTwoPi * r.dot(n) / (rn * rn) * w;
    for (int j = 0; j < bv.count; ++j) {
      gcol[bv.first + j] += gk * bv.d[0][j];
      hcol[bv.first + j] += hk * bv.d[0][j];
    }
  }
  for (int g = 0; g < glog.size(); ++g) {
    evalGeometry(curve, e, u_s + span * glog.nodes[g], &bv, &y, &n, &speed);
    // int_0^1 f ln xi dxi = -sum w_log f(xi_log); G carries -(1/2pi).
    const double gk = kInvTwoPi * glog.weights[g] * len * speed;
    for (int j = 0; j < bv.count; ++j) gcol[bv.first + j] += gk * bv.d[0][j];
  }
  ++ctx.report->singular_panels;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Configuration and model

void LaplaceBemConfig::validate() const {
  curve.validate();
  requireRange(gauss_points >= 2 && gauss_points <= kMaxQuadraturePoints, "gauss_points",
               gauss_points, "[2, 32]");
  requireRange(log_gauss_points >= 2 && log_gauss_points <= kMaxQuadraturePoints,
               "log_gauss_points", log_gauss_points, "[2, 32]");
  requireRange(near_singular_ratio >= 0.25 && near_singular_ratio <= 20.0, "near_singular_ratio",
               near_singular_ratio, "[0.25, 20]");
  requireRange(max_subdivision_depth >= 0 && max_subdivision_depth <= 30, "max_subdivision_depth",
               max_subdivision_depth, "[0, 30]");
  requireRange(closure_tolerance > 0.0 && closure_tolerance <= 1e-2, "closure_tolerance",
               closure_tolerance, "(0, 1e-2]");
}

std::string LaplaceBemConfig::print() const {
  std::ostringstream os;
  os << "LaplaceBemConfig{curve: " << curve.print() << ", gauss_points: " << gauss_points
     << ", log_gauss_points: " << log_gauss_points
     << ", near_singular_ratio: " << near_singular_ratio
     << ", max_subdivision_depth: " << max_subdivision_depth
     << ", closure_tolerance: " << closure_tolerance << ", compute_residual: " << compute_residual
     << ", estimate_condition_number: " << estimate_condition_number << "}";
  return os.str();
}

LaplaceBemModel::LaplaceBemModel(const LaplaceBemConfig& config,
                                 std::vector<BoundarySegmentSpec> segments)
    : config_(config), segments_(std::move(segments)) {
  config_.validate();
  const int ns = numSegments();
  if (ns < 1) throw std::invalid_argument("LaplaceBemModel: number of segments = 0, need >= 1");
  for (int s = 0; s < ns; ++s) {
    if (segments_[s].num_nodes < 2) {
      throw std::invalid_argument("LaplaceBemModel: segments[" + std::to_string(s) + "] ('" +
                                  segments_[s].name +
                                  "').num_nodes = " + std::to_string(segments_[s].num_nodes) +
                                  " is outside the allowed range [2, inf)");
    }
    phi_offset_.push_back(num_phi_);
    q_offset_.push_back(num_q_);
    num_phi_ += segments_[s].num_nodes - 1;
    num_q_ += segments_[s].num_nodes;
    max_nodes_ = std::max(max_nodes_, segments_[s].num_nodes);
  }
  if (ns == 1 && numSpans(0) < 2) {
    // The corner of a one-segment loop is the start and the end of one span; the singular rule
    // handles one singular end per panel piece.
    throw std::invalid_argument("LaplaceBemModel: a single-segment boundary needs more than " +
                                std::to_string(segmentOrder(0)) + " nodes");
  }
  phi_known_.assign(num_phi_, false);
  q_known_.assign(num_q_, false);
  unknown_kind_.assign(num_phi_, UnknownKind::kPhi);
  unknown_q_slot_.assign(num_phi_, -1);
  for (int s = 0; s < ns; ++s) {
    const bool dirichlet = segments_[s].condition == BoundaryCondition::kDirichlet;
    for (int k = 0; k < numNodes(s); ++k) q_known_[qIndex(s, k)] = !dirichlet;
    for (int k = 1; k + 1 < numNodes(s); ++k) {
      const int p = phi_offset_[s] + k;
      phi_known_[p] = dirichlet;
      if (dirichlet) {
        unknown_kind_[p] = UnknownKind::kQ;
        unknown_q_slot_[p] = qIndex(s, k);
      }
    }
    // Corner at the start of segment s, shared with the end of the previous segment.
    const int prev = (s + ns - 1) % ns;
    const bool prev_dirichlet = segments_[prev].condition == BoundaryCondition::kDirichlet;
    const int p = phi_offset_[s];
    if (dirichlet && prev_dirichlet) {
      throw std::invalid_argument(
          "LaplaceBemModel: Dirichlet-Dirichlet corner between segments '" + segments_[prev].name +
          "' and '" + segments_[s].name +
          "' is not supported (two unknown normal derivatives at one point; see docs/bem.md §5)");
    }
    if (dirichlet || prev_dirichlet) {
      phi_known_[p] = true;
      unknown_kind_[p] = UnknownKind::kQ;
      unknown_q_slot_[p] = dirichlet ? qIndex(s, 0) : qIndex(prev, numNodes(prev) - 1);
      MixedCorner c;
      c.point = p;
      c.dirichlet_segment = dirichlet ? s : prev;
      c.dirichlet_node = dirichlet ? 0 : numNodes(prev) - 1;
      c.neumann_segment = dirichlet ? prev : s;
      c.neumann_node = dirichlet ? numNodes(prev) - 1 : 0;
      mixed_corners_.push_back(c);
    }
  }
}

int LaplaceBemModel::segmentOrder(int s) const {
  return std::min(config_.curve.order, numNodes(s));
}

BoundaryMesh makeBoundaryMesh(const LaplaceBemModel& model) {
  return BoundaryMesh(model.segments(), model.config().curve);
}

LaplaceBemData::LaplaceBemData(const LaplaceBemModel& model) {
  const int np = model.numPhi();
  const int nq = model.numQ();
  H.setZero(np, np);
  G.setZero(np, nq);
  A.setZero(np, np);
  lu = Eigen::PartialPivLU<Eigen::MatrixXd>(np);
  h_coef_t.setZero(nq, np);
  g_coef_t.setZero(nq, np);
  product.setZero(model.maxNodesPerSegment(), np);
  int spans = 0;
  for (int s = 0; s < model.numSegments(); ++s) {
    span_offset.push_back(spans);
    spans += model.numSpans(s);
  }
  panel_points.setZero(5, spans * model.config().gauss_points);
  panel_basis.setZero(kMaxBsplineOrder, spans * model.config().gauss_points);
  span_info.setZero(5, spans);
  free_term.setZero(np);
  corner_a.assign(model.mixedCorners().size(), 0.0);
  corner_b.assign(model.mixedCorners().size(), 0.0);
  corner_ds.setZero(static_cast<int>(model.mixedCorners().size()), model.maxNodesPerSegment());
  rhs.setZero(np);
  x.setZero(np);
  residual.setZero(np);
  phi_work.setZero(np);
  q_work.setZero(nq);
}

// ---------------------------------------------------------------------------------------------
// Assembly

namespace {

void checkMesh(const LaplaceBemModel& model, const BoundaryMesh& mesh, BemAssemblyReport* report) {
  if (mesh.numSegments() != model.numSegments()) {
    throw std::invalid_argument("assembleInfluenceMatrices: mesh has " +
                                std::to_string(mesh.numSegments()) + " segments, model has " +
                                std::to_string(model.numSegments()));
  }
  for (int s = 0; s < model.numSegments(); ++s) {
    if (mesh.numNodes(s) != model.numNodes(s) || mesh.curve(s).order() != model.segmentOrder(s)) {
      throw std::invalid_argument("assembleInfluenceMatrices: segment " + std::to_string(s) +
                                  " of the mesh does not match the model (nodes or order)");
    }
  }
  if (!mesh.allSegmentsSet()) {
    throw std::invalid_argument("assembleInfluenceMatrices: a mesh segment has no nodes set");
  }
  report->closure_gap_m = mesh.closureGap();
  const double tol = model.config().closure_tolerance * mesh.lengthScale();
  if (report->closure_gap_m > tol) {
    std::ostringstream os;
    os << "assembleInfluenceMatrices: boundary not closed, gap = " << report->closure_gap_m
       << " m > closure_tolerance * length scale = " << tol << " m";
    throw std::invalid_argument(os.str());
  }
  report->signed_area_m2 = mesh.signedNodePolygonArea();
  if (!(report->signed_area_m2 > 0.0)) {
    std::ostringstream os;
    os << "assembleInfluenceMatrices: boundary is clockwise or degenerate (signed area = "
       << report->signed_area_m2 << " m^2); list segments counter-clockwise, fluid on the left";
    throw std::invalid_argument(os.str());
  }
}

// Regular Gauss points of every span, shared by all collocation points.
void cachePanelPoints(const LaplaceBemModel& model, const BoundaryMesh& mesh,
                      LaplaceBemData* data) {
  const QuadratureRule& gl = gaussLegendre(model.config().gauss_points);
  const int ng = gl.size();
  BsplineBasisValues bv;
  Eigen::Vector2d y;
  Eigen::Vector2d n;
  double speed = 0.0;
  for (int s = 0; s < model.numSegments(); ++s) {
    const BsplineCurve& curve = mesh.curve(s);
    for (int e = 0; e < curve.numSpans(); ++e) {
      const int span = data->span_offset[s] + e;
      const double a = curve.spanBegin(e);
      const double b = curve.spanEnd(e);
      double length = 0.0;
      for (int g = 0; g < ng; ++g) {
        const int col = span * ng + g;
        evalGeometry(curve, e, a + (b - a) * gl.nodes[g], &bv, &y, &n, &speed);
        const double wj = gl.weights[g] * (b - a) * speed;
        data->panel_points.col(col) << y, n, wj;
        for (int j = 0; j < bv.count; ++j) data->panel_basis(j, col) = bv.d[0][j];
        length += wj;
      }
      data->span_info.col(span) << length, curve.point(a), curve.point(b);
    }
  }
}

}  // namespace

BemAssemblyReport assembleInfluenceMatrices(const LaplaceBemModel& model, const BoundaryMesh& mesh,
                                            LaplaceBemData* data) {
  BemAssemblyReport report;
  checkMesh(model, mesh, &report);
  data->assembled = false;
  data->factorised = false;
  cachePanelPoints(model, mesh, data);
  data->h_coef_t.setZero();
  data->g_coef_t.setZero();

  const LaplaceBemConfig& cfg = model.config();
  const int ns = model.numSegments();
  const int ng = cfg.gauss_points;
  RowContext ctx;
  ctx.h_coef_t = &data->h_coef_t;
  ctx.g_coef_t = &data->g_coef_t;
  ctx.config = &cfg;
  ctx.report = &report;

  for (int s = 0; s < ns; ++s) {
    const int prev = (s + ns - 1) % ns;
    for (int k = 0; k + 1 < model.numNodes(s); ++k) {
      ctx.row = model.phiIndex(s, k);
      ctx.x = mesh.curve(s).nodes().col(k);
      // Where x lies on the boundary: node k of s, and for a corner also the end of prev.
      const int on_segment[2] = {s, k == 0 ? prev : -1};
      const double on_param[2] = {mesh.curve(s).nodeParameters()(k),
                                  mesh.curve(prev).parameterEnd()};
      for (int s2 = 0; s2 < ns; ++s2) {
        const BsplineCurve& curve = mesh.curve(s2);
        ctx.coef_offset = model.qOffset(s2);
        const double ptol = 1e-12 * (curve.parameterEnd() - curve.parameterBegin());
        for (int e = 0; e < curve.numSpans(); ++e) {
          const double a = curve.spanBegin(e);
          const double b = curve.spanEnd(e);
          bool singular = false;
          for (int m = 0; m < 2; ++m) {
            if (on_segment[m] != s2) continue;
            const double us = on_param[m];
            if (us < a - ptol || us > b + ptol) continue;
            singular = true;
            const double uc = std::clamp(us, a, b);
            if (uc - a > ptol) integrateSingularPiece(curve, e, uc, a, ctx);
            if (b - uc > ptol) integrateSingularPiece(curve, e, uc, b, ctx);
          }
          if (singular) continue;
          const int span = data->span_offset[s2] + e;
          const auto info = data->span_info.col(span);
          double dist =
              std::min((info.segment<2>(1) - ctx.x).norm(), (info.segment<2>(3) - ctx.x).norm());
          for (int g = 0; g < ng; ++g) {
            dist = std::min(dist, (data->panel_points.col(span * ng + g).head<2>() - ctx.x).norm());
          }
          if (dist < cfg.near_singular_ratio * info(0)) {
            ++report.near_singular_panels;
            integrateAdaptive(curve, e, a, b, 0, ctx);
            continue;
          }
          const int first = e;  // span e carries B_e .. B_{e+p}
          const int count = curve.order();
          for (int g = 0; g < ng; ++g) {
            const auto pt = data->panel_points.col(span * ng + g);
            accumulateRegular(ctx, pt.head<2>(), pt.segment<2>(2), pt(4),
                              data->panel_basis.col(span * ng + g).data(), first, count);
          }
        }
      }
    }
  }

  // Coefficients -> nodal values: c = C v on each segment, so H_nodal = H_coef C (eq. 6).
  data->H.setZero();
  for (int s = 0; s < ns; ++s) {
    const int n = model.numNodes(s);
    const int off = model.qOffset(s);
    const Eigen::MatrixXd& c = mesh.curve(s).cardinalMatrix();
    auto prod = data->product.topRows(n);
    prod.noalias() = c.transpose() * data->g_coef_t.middleRows(off, n);
    data->G.middleCols(off, n) = prod.transpose();
    prod.noalias() = c.transpose() * data->h_coef_t.middleRows(off, n);
    for (int k = 0; k < n; ++k) data->H.col(model.phiIndex(s, k)) += prod.row(k).transpose();
  }
  // Rigid mode (eq. 7): Phi = 1, q = 0 solves the BIE, so each row of H sums to zero. This sets
  // the free term c(x) plus the principal value on the diagonal, at smooth points and corners.
  // The free term implied by the direct quadrature, c = -sum_j H_raw(p, j), is kept as a check
  // (it must equal interior angle / 2 pi).
  for (int p = 0; p < model.numPhi(); ++p) {
    const double raw_sum = data->H.row(p).sum();
    data->free_term(p) = -raw_sum;
    data->H(p, p) -= raw_sum;
  }
  // System matrix: the unknown of point p is Phi_p (column of H) or a q (column of -G).
  for (int p = 0; p < model.numPhi(); ++p) {
    if (model.unknownKind(p) == LaplaceBemModel::UnknownKind::kPhi) {
      data->A.col(p) = data->H.col(p);
    } else {
      data->A.col(p) = -data->G.col(model.unknownQSlot(p));
    }
  }
  if (cfg.mixed_corner == MixedCornerEquation::kCompatibility) {
    // Replace the collocation row of each Dirichlet-Neumann corner by the compatibility
    // relation q_D - a sum_j D_wall(k, j) Phi_j = b q_wall (docs/bem.md eq. 9); the known
    // Phi_j and q_wall go to the right-hand side in solveBoundaryValues.
    const auto& corners = model.mixedCorners();
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const auto& mc = corners[c];
      const BsplineCurve& wall = mesh.curve(mc.neumann_segment);
      const BsplineCurve& dir = mesh.curve(mc.dirichlet_segment);
      const double uw = wall.nodeParameters()(mc.neumann_node);
      const double ud = dir.nodeParameters()(mc.dirichlet_node);
      const Eigen::Vector2d n_d = dir.outwardNormal(ud);
      data->corner_a[c] = n_d.dot(wall.unitTangent(uw));
      data->corner_b[c] = n_d.dot(wall.outwardNormal(uw));
      data->A.row(mc.point).setZero();
      data->A(mc.point, mc.point) = 1.0;
      const auto d_row = wall.nodeArcDerivativeMatrix().row(mc.neumann_node);
      data->corner_ds.row(static_cast<int>(c)).head(wall.numNodes()) = d_row;
      for (int j = 0; j < wall.numNodes(); ++j) {
        const int pj = model.phiIndex(mc.neumann_segment, j);
        if (!model.phiKnown(pj)) data->A(mc.point, pj) -= data->corner_a[c] * d_row(j);
      }
    }
  }
  data->assembled = true;
  return report;
}

// ---------------------------------------------------------------------------------------------
// Factorisation and solve

BemFactorisationReport factoriseSystem(const LaplaceBemModel& model, LaplaceBemData* data) {
  BemFactorisationReport report;
  data->factorised = false;
  if (!data->assembled) {
    report.message = "factoriseSystem: system not assembled";
    return report;
  }
  data->lu.compute(data->A);
  const auto diag = data->lu.matrixLU().diagonal();
  const double max_pivot = diag.cwiseAbs().maxCoeff();
  const double min_pivot = diag.cwiseAbs().minCoeff();
  report.pivot_ratio = max_pivot > 0.0 ? min_pivot / max_pivot : 0.0;
  if (model.config().estimate_condition_number) report.rcond = data->lu.rcond();
  if (!std::isfinite(report.pivot_ratio) || !(report.pivot_ratio > 1e-14)) {
    report.message = "factoriseSystem: system matrix is singular to working precision";
    return report;
  }
  report.ok = true;
  data->factorised = true;
  return report;
}

BemSolveReport solveBoundaryValues(const LaplaceBemModel& model, LaplaceBemData* data,
                                   Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> q) {
  BemSolveReport report;
  if (phi.size() != model.numPhi() || q.size() != model.numQ()) {
    throw std::invalid_argument("solveBoundaryValues: phi.size() = " + std::to_string(phi.size()) +
                                " (need " + std::to_string(model.numPhi()) +
                                "), q.size() = " + std::to_string(q.size()) + " (need " +
                                std::to_string(model.numQ()) + ")");
  }
  if (!data->factorised) {
    report.message = "solveBoundaryValues: system not factorised";
    return report;
  }
  // Known values; unknown entries are zeroed so that b = G q_known - H Phi_known (eq. 8).
  for (int p = 0; p < model.numPhi(); ++p) data->phi_work(p) = model.phiKnown(p) ? phi(p) : 0.0;
  for (int i = 0; i < model.numQ(); ++i) data->q_work(i) = model.qKnown(i) ? q(i) : 0.0;
  if (!data->phi_work.allFinite() || !data->q_work.allFinite()) {
    report.message = "solveBoundaryValues: a known boundary value is not finite";
    return report;
  }
  data->rhs.noalias() = data->G * data->q_work;
  data->rhs.noalias() -= data->H * data->phi_work;
  if (model.config().mixed_corner == MixedCornerEquation::kCompatibility) {
    const auto& corners = model.mixedCorners();
    for (std::size_t c = 0; c < corners.size(); ++c) {
      const auto& mc = corners[c];
      const auto d_row = data->corner_ds.row(static_cast<int>(c));
      double known = 0.0;
      for (int j = 0; j < model.numNodes(mc.neumann_segment); ++j) {
        const int pj = model.phiIndex(mc.neumann_segment, j);
        if (model.phiKnown(pj)) known += d_row(j) * data->phi_work(pj);
      }
      data->rhs(mc.point) =
          data->corner_a[c] * known +
          data->corner_b[c] * data->q_work(model.qIndex(mc.neumann_segment, mc.neumann_node));
    }
  }
  data->x = data->lu.solve(data->rhs);
  for (int p = 0; p < model.numPhi(); ++p) {
    if (model.unknownKind(p) == LaplaceBemModel::UnknownKind::kPhi) {
      phi(p) = data->x(p);
    } else {
      q(model.unknownQSlot(p)) = data->x(p);
    }
  }
  if (model.config().compute_residual) {
    data->residual.noalias() = data->A * data->x;
    data->residual -= data->rhs;
    const double bnorm = data->rhs.norm();
    report.relative_residual = data->residual.norm() / (bnorm > 0.0 ? bnorm : 1.0);
  }
  if (!data->x.allFinite()) {
    report.message = "solveBoundaryValues: solution is not finite";
    return report;
  }
  report.ok = true;
  return report;
}

}  // namespace svs
