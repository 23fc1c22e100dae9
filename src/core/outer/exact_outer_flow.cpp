// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// `exact` memory mode of the outer flow: body-exact S(t), memory over the past surfaces
// (docs/outer_flow.md §8).
#include "sloshing_vessel_sim/core/outer/exact_outer_flow.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"

namespace svs {

std::vector<double> backwardDifference(int order) {
  switch (order) {
    case 0: return {0.0};
    case 1: return {1.0, -1.0};
    case 2: return {1.5, -2.0, 0.5};
    case 3: return {11.0 / 6.0, -3.0, 1.5, -1.0 / 3.0};
    default: return {25.0 / 12.0, -4.0, 3.0, -4.0 / 3.0, 0.25};
  }
}

ExactOuterFlow::ExactOuterFlow(const OuterFlowModel& model, const ExactOuterFlowOptions& options)
    : config_(model.config()),
      options_(options),
      green_(std::isfinite(config_.gravity_m_s2) && config_.gravity_m_s2 > 0
                 ? config_.gravity_m_s2
                 : TransientGreenFunction::kStandardGravity),
      mean_lid_(model.lidPanels()),
      mean_interior_(model.interiorPoints()),
      lid_alpha_(model.lidAlpha()),
      lid_beta_(model.lidBeta()),
      n_(model.panelCount()),
      u_(model.unknownCount()),
      m_(model.lidPanels().size()) {
  if (n_ < 2)
    throw ConfigError({"outer_flow: exact mode needs at least 2 hull panels, got " +
                       std::to_string(n_)});
  memory_steps_ = std::max(
      1, static_cast<int>(std::floor(config_.memory_length_s / config_.time_step_s + 1e-9)));
  gaussLegendreSymmetric(config_.space_gauss_points, &gx_, &gw_);
  for (int k = 0; k <= memory_steps_; ++k) {
    lag_rules_.push_back(lagSamples(config_, k));
    // The lid columns as in the mean mode (OuterFlowModel::memoryKernels).
    lid_lag_rules_.push_back(lagSamples(config_, k, true, config_.lid_time_gauss_points));
  }
  reset();
}

ExactSurface ExactOuterFlow::surfaceAt(const OuterPanels& panels,
                                       const Eigen::Vector3d& pose) const {
  ExactSurface s;
  s.panels = panels;
  const Eigen::Vector2d origin = pose.head<2>();
  if (config_.hull_elements == HullElements::kQuadraticBspline)
    s.basis = std::make_shared<const BsplineHullBasis>(bsplineHullBasis(panels, origin));
  s.elements = hullElements(panels, s.basis.get());
  if (m_ > 0) {
    // The lid's nodes and the interior points carried horizontally with the body; the nodes
    // stay on z = 0 and the interior points at their depth below it (a rotated point near the
    // waterline could otherwise rise above the free surface, where F is not defined).
    Eigen::Matrix2d r;
    r << std::cos(pose[2]), -std::sin(pose[2]), std::sin(pose[2]), std::cos(pose[2]);
    std::vector<Eigen::Vector2d> nodes;
    for (int j = 0; j <= m_; ++j) {
      const Eigen::Vector2d x = j < m_ ? mean_lid_.start_E.col(j) : mean_lid_.end_E.col(m_ - 1);
      nodes.emplace_back((r * x + origin).x(), 0.0);
    }
    s.lid = panelsFromNodes(nodes, origin);
    s.interior = (r * mean_interior_).colwise() + origin;
    s.interior.row(1) = mean_interior_.row(1);
  }
  return s;
}

void ExactOuterFlow::reset() {
  steps_ = 0;
  head_ = 0;
  ring_.assign(static_cast<std::size_t>(std::max(memory_steps_, 4)), Record{});
  tail_ = UniformTailSum(memory_steps_);
  phi_.setZero(u_);
  phi_t_.setZero(u_);
  lid_.setZero(m_);
}

const ExactOuterFlow::Record& ExactOuterFlow::record(int lag) const {
  const int r = static_cast<int>(ring_.size());
  return ring_[static_cast<std::size_t>((head_ + lag - 1) % r)];
}

namespace {

// How the unknowns of one surface carry φ: one value per panel (constant elements) or the
// quadratic B-spline coefficients (docs/outer_flow.md §9b). Every place where a step depends on
// the element type asks this map.
class ElementMap {
 public:
  ElementMap(const OuterPanels& panels, const BsplineHullBasis* basis,
             const std::vector<double>& gx, int unknowns)
      : panels_(panels),
        basis_(basis),
        n_(panels.size()),
        columns_(gaussPointColumns(panels, basis, gx)) {
    // φ(Q±) = Σ wl_w x(wl_idx): the spline's end coefficient, or (1 + a) φ_e − a φ_f from the
    // two end panels (e = 0, f = 1 at Q+; N−1, N−2 at Q−).
    for (int s = 0; s < 2; ++s) {
      if (basis_ != nullptr) {
        wl_idx_[s][0] = wl_idx_[s][1] = s == 0 ? 0 : unknowns - 1;
        wl_w_[s][0] = 1.0;
        wl_w_[s][1] = 0.0;
        continue;
      }
      const int e = endPanel(s), f = s == 0 ? 1 : n_ - 2;
      const Eigen::Vector2d ce = panels_.centre_E.col(e);
      spacing_[s] = (panels_.centre_E.col(f) - ce).norm();
      const Eigen::Vector2d q = s == 0 ? panels_.start_E.col(0) : panels_.end_E.col(n_ - 1);
      const double a = (q - ce).norm() / spacing_[s];
      wl_idx_[s][0] = e;
      wl_idx_[s][1] = f;
      wl_w_[s][0] = 1.0 + a;
      wl_w_[s][1] = -a;
    }
  }

  int perGaussPoint() const { return columns_.per; }
  int column(std::size_t o) const { return columns_.col[o]; }
  double weight(std::size_t o) const { return columns_.wt[o]; }
  int endPanel(int s) const { return s == 0 ? 0 : n_ - 1; }
  int waterlineIndex(int s, int m) const { return wl_idx_[s][m]; }
  double waterlineWeight(int s, int m) const { return wl_w_[s][m]; }

  /// x at hull Gauss point q.
  double atGauss(const Eigen::VectorXd& x, int q) const {
    double v = 0.0;
    for (int r = 0; r < columns_.per; ++r) {
      const std::size_t o = static_cast<std::size_t>(q) * columns_.per + r;
      v += columns_.wt[o] * x(columns_.col[o]);
    }
    return v;
  }

  /// The Rankine parts on the hull (hull rows) and at the interior points: πI − D0 and S0 on
  /// the panels, or πB − D0 and the sources on the coefficients.
  void rankine(const Eigen::Matrix2Xd& interior, bool with_interior, Eigen::MatrixXd* hh_lhs,
               Eigen::MatrixXd* hh_src, Eigen::MatrixXd* ih_lhs, Eigen::MatrixXd* ih_src) const {
    if (basis_ == nullptr) {
      rankineMatrices(panels_, hh_lhs, hh_src);
      if (with_interior) rankineRows(panels_, interior, ih_lhs, ih_src);
      return;
    }
    *hh_lhs = basis_->lhs;
    *hh_src = basis_->source;
    if (with_interior) {
      bsplineRankineRows(panels_, *basis_, interior, ih_src, ih_lhs);
      *ih_lhs = -*ih_lhs;
    }
  }

  /// The normal data b's coefficients β (b itself on panels, B⁻¹ b with B-splines).
  Eigen::VectorXd coefficients(const Eigen::VectorXd& values) {
    if (basis_ == nullptr) return values;
    if (!factorised_) {
      values_lu_.compute(basis_->values);
      factorised_ = true;
    }
    return values_lu_.solve(values);
  }
  /// φ at the collocation points from the unknowns.
  Eigen::VectorXd values(const Eigen::VectorXd& x) const {
    return basis_ != nullptr ? Eigen::VectorXd(basis_->values * x) : x;
  }

  /// The terms of −V t_y ∂φ/∂s at waterline s, linear in the unknowns, into `terms`.
  void waterlineSlopeTerms(int s, double v, double tx,
                           std::vector<std::pair<int, double>>* terms) const {
    const int e = endPanel(s);
    if (basis_ != nullptr) {
      const auto d = basis_->slopeOnPanel(panels_, e, s == 0 ? 0.0 : 1.0);
      for (int r = 0; r < 3; ++r)
        terms->emplace_back(basis_->panel_first_basis[static_cast<std::size_t>(e)] + r,
                            -v * tx * d[static_cast<std::size_t>(r)]);
      return;
    }
    const int f = wl_idx_[s][1];
    const double sg = (s == 0 ? 1.0 : -1.0) / spacing_[s];  // ∂φ/∂s = sg (φ_f − φ_e)
    terms->emplace_back(f, -v * tx * sg);
    terms->emplace_back(e, v * tx * sg);
  }
  /// ∂φ/∂s at waterline s for the unknowns φ.
  double waterlineSlope(int s, const Eigen::VectorXd& phi) const {
    const int e = endPanel(s);
    if (basis_ != nullptr) return slope(phi, e, s == 0 ? 0.0 : 1.0);
    const int f = wl_idx_[s][1];
    return (s == 0 ? phi(f) - phi(e) : phi(e) - phi(f)) / spacing_[s];
  }
  /// ∂φ_n at waterline s: the end coefficient (the end value) with B-splines, the end panel's.
  double waterlineNormal(int s, const Eigen::VectorXd& b, const Eigen::VectorXd& beta) const {
    return basis_ != nullptr ? beta(wl_idx_[s][0]) : b(endPanel(s));
  }
  /// ∂φ/∂s at collocation point i (the spline's slope, or the central difference of the
  /// neighbouring panels), and the panel it lies on.
  double collocationSlope(int i, const Eigen::VectorXd& phi, const Eigen::Vector2d& ci,
                          int* panel) const {
    if (basis_ != nullptr) {
      *panel = basis_->collocation_panel[static_cast<std::size_t>(i)];
      return slope(phi, *panel, basis_->collocation_u[static_cast<std::size_t>(i)]);
    }
    *panel = i;
    const int im = std::max(0, i - 1), ip = std::min(n_ - 1, i + 1);
    const double span =
        (panels_.centre_E.col(ip) - ci).norm() + (ci - panels_.centre_E.col(im)).norm();
    return (phi(ip) - phi(im)) / span;
  }

 private:
  // The spline's slope along the travel direction at fraction u of panel j.
  double slope(const Eigen::VectorXd& phi, int j, double u) const {
    const auto d = basis_->slopeOnPanel(panels_, j, u);
    double v = 0.0;
    for (int r = 0; r < 3; ++r)
      v += d[static_cast<std::size_t>(r)] *
           phi(basis_->panel_first_basis[static_cast<std::size_t>(j)] + r);
    return v;
  }

  const OuterPanels& panels_;
  const BsplineHullBasis* basis_;
  int n_;
  GaussPointColumns columns_;  // the unknowns and weights of every hull Gauss point
  int wl_idx_[2][2];
  double wl_w_[2][2];
  double spacing_[2] = {1.0, 1.0};
  Eigen::PartialPivLU<Eigen::MatrixXd> values_lu_;
  bool factorised_ = false;
};

constexpr double kWaterlineSign[2] = {1.0, -1.0};  // σ at Q+, Q−

}  // namespace

// One step's surface S(t+Δt), its quadrature and its element map.
struct ExactOuterFlow::Step {
  Step(const ExactSurface& surface, const std::vector<double>& gx, int unknowns)
      : panels(surface.panels),
        el(surface.elements),
        lid(surface.lid),
        interior(surface.interior),
        map(surface.panels, surface.basis.get(), gx, unknowns) {}
  const OuterPanels& panels;
  const OuterHullElements& el;
  const OuterPanels& lid;
  const Eigen::Matrix2Xd& interior;
  ElementMap map;
  int ng = 0, nq = 0, nl = 0, nqa = 0, nz = 0;  // Gauss points per panel, hull, lid, +2, rows
  std::vector<double> c;                        // backward-difference coefficients
  double dt = 0.0, g = 0.0;
  Record rec;                                         // the new step's record
  std::vector<double> qw, qny, qnz, lw;               // hull Gauss weights and normals, lid weights
  Eigen::Matrix2Xd field;                             // collocation points, then interior points
  double v_wl[2] = {0.0, 0.0};                        // waterline velocities V±
  Eigen::VectorXd beta;                               // b's coefficients
  std::vector<std::pair<int, double>> rate_terms[2];  // φ_τ(Q±) = Σ terms x + rate_const
  double rate_const[2] = {0.0, 0.0};
  // The backward difference of a quantity along the stored steps (older(lag), lag ≥ 1).
  template <class T, class Older>
  T ddt(T newest, Older older) const {
    T d = newest * c[0];
    for (std::size_t m = 1; m < c.size(); ++m) d += c[m] * older(static_cast<int>(m));
    return T(d / dt);
  }
};

void ExactOuterFlow::sourcePoints(const Step& st, int k, double s, double py, double pz, double* dy,
                                  double* ds) const {
  // Source points of lag k's data at the sample time s: the geometry of step n+1−k, or (with
  // interpolate_geometry) the surface at τ = t − s, linear between the neighbouring steps.
  const int stored = std::min(steps_, static_cast<int>(ring_.size()));
  const Record& a = k == 0 ? st.rec : record(k);
  const double f = s / st.dt - k;  // in [−1, 1]
  const Record* nb = nullptr;
  if (options_.interpolate_geometry) {
    if (f < 0.0 && k >= 1) nb = k == 1 ? &st.rec : &record(k - 1);
    if (f > 0.0 && k + 1 <= stored) nb = &record(k + 1);
  }
  if (nb == nullptr) {
    for (int q = 0; q < st.nqa + 2; ++q) {
      dy[q] = py - a.qy[q];
      ds[q] = pz + a.qz[q];
    }
    return;
  }
  const double u = std::abs(f);
  for (int q = 0; q < st.nqa + 2; ++q) {
    dy[q] = py - (a.qy[q] + u * (nb->qy[q] - a.qy[q]));
    ds[q] = pz + (a.qz[q] + u * (nb->qz[q] - a.qz[q]));
  }
}

void ExactOuterFlow::addLagZero(const Step& st, Eigen::MatrixXd* lhs_out, Eigen::MatrixXd* src_out,
                                Eigen::VectorXd* rhs_out) const {
  Eigen::MatrixXd& lhs = *lhs_out;
  Eigen::MatrixXd& src = *src_out;
  Eigen::VectorXd& rhs = *rhs_out;
  const int per = st.map.perGaussPoint();
  std::vector<double> dy(st.nqa + 2), ds(st.nqa + 2);
  std::vector<TransientGreenValue> out(st.nqa + 2);
  for (int i = 0; i < st.nz; ++i) {
    const double py = st.field(0, i), pz = st.field(1, i);
    double wl_f[2] = {0.0, 0.0}, wl_ft[2] = {0.0, 0.0};
    for (const LagSample& ls : lag_rules_[0]) {
      sourcePoints(st, 0, ls.s, py, pz, dy.data(), ds.data());
      green_.evaluateBatch(dy.data(), ds.data(), ls.s, st.nqa + 2, out.data());
      for (int q = 0; q < st.nq; ++q) {
        const double sd =
            ls.w * st.qw[q] * (st.qny[q] * out[q].dF_dxi() + st.qnz[q] * out[q].dF_deta());
        const double ss = ls.w * st.qw[q] * out[q].F;
        for (int r = 0; r < per; ++r) {
          const std::size_t o = static_cast<std::size_t>(q) * per + r;
          lhs(i, st.map.column(o)) -= st.map.weight(o) * sd;
          src(i, st.map.column(o)) += st.map.weight(o) * ss;
        }
      }
      // The lid layer: kernel (∂/∂η + β ∂/∂t + α) F.
      for (int q = 0; q < st.nl; ++q) {
        const TransientGreenValue& o = out[st.nq + q];
        lhs(i, u_ + q / st.ng) -=
            ls.w * st.lw[q] * (o.dF_deta() + lid_beta_ * o.dF_dt + lid_alpha_ * o.F);
      }
      for (int s = 0; s < 2; ++s) {
        wl_f[s] += ls.w * out[st.nqa + s].F;
        wl_ft[s] += ls.w * out[st.nqa + s].dF_dt;
      }
    }
    for (int s = 0; s < 2; ++s) {
      const double k = kWaterlineSign[s] * st.v_wl[s] / st.g;
      for (int m = 0; m < 2; ++m)
        lhs(i, st.map.waterlineIndex(s, m)) -= k * wl_ft[s] * st.map.waterlineWeight(s, m);
      for (const auto& [j, w] : st.rate_terms[s]) lhs(i, j) -= k * wl_f[s] * w;
      rhs(i) += k * wl_f[s] * st.rate_const[s];
    }
  }
}

void ExactOuterFlow::addMemory(const Step& st, Eigen::VectorXd* rhs_out) const {
  Eigen::VectorXd& rhs = *rhs_out;
  const int K = memory_steps_, nq = st.nq, nl = st.nl, nqa = st.nqa;
  std::vector<double> dy(nqa + 2), ds(nqa + 2);
  std::vector<TransientGreenValue> out(nqa + 2);
  const int lags = std::min(K, steps_);
  for (int k = 1; k <= lags; ++k) {
    const Record& r = record(k);
    // memory_window: the lag's sum less its uniform −4/t part (4 h_k Q, which the tail carries
    // on beyond K) times the window, as OuterFlowModel::applyMemoryWindow().
    const double window = memoryWindowWeight(config_.memory_window, k, K);
    const double uniform = config_.uniform_tail ? 4.0 * uniformTailWeight(k) * r.flux : 0.0;
    // The lid's columns take the product rule at every lag (lagSamples(…, true)); where the
    // hull's rule is the sampled one, they are summed apart.
    const bool lid_apart = nl > 0 && lag_rules_[static_cast<std::size_t>(k)].size() !=
                                         lid_lag_rules_[static_cast<std::size_t>(k)].size();
    for (int i = 0; i < st.nz; ++i) {
      const double py = st.field(0, i), pz = st.field(1, i);
      double acc = 0.0;
      for (const LagSample& ls : lag_rules_[static_cast<std::size_t>(k)]) {
        sourcePoints(st, k, ls.s, py, pz, dy.data(), ds.data());
        green_.evaluateBatch(dy.data(), ds.data(), ls.s, nqa + 2, out.data());
        double sum = 0.0;
        // ∂F/∂n_Q = −n_y F_y + n_z F_z (F depends on y − ξ and z + η).
        for (int q = 0; q < nq; ++q)
          sum += -r.cx[q] * out[q].dF_dy + r.cy[q] * out[q].dF_dz - r.cz[q] * out[q].F;
        for (int q = 0; q < nl && !lid_apart; ++q) {
          const TransientGreenValue& o = out[nq + q];
          sum += r.cl[q] * (o.dF_deta() + lid_beta_ * o.dF_dt + lid_alpha_ * o.F);
        }
        for (int s = 0; s < 2; ++s)
          sum += r.wl_phi[s] * out[nqa + s].dF_dt + r.wl_phit[s] * out[nqa + s].F;
        acc += ls.w * sum;
      }
      if (lid_apart)
        for (const LagSample& ls : lid_lag_rules_[static_cast<std::size_t>(k)]) {
          sourcePoints(st, k, ls.s, py, pz, dy.data(), ds.data());
          green_.evaluateBatch(dy.data() + nq, ds.data() + nq, ls.s, nl, out.data() + nq);
          double sum = 0.0;
          for (int q = 0; q < nl; ++q) {
            const TransientGreenValue& o = out[nq + q];
            sum += r.cl[q] * (o.dF_deta() + lid_beta_ * o.dF_dt + lid_alpha_ * o.F);
          }
          acc += ls.w * sum;
        }
      rhs(i) += uniform + window * (acc - uniform);
    }
  }
  if (config_.uniform_tail) {
    // Lags beyond K: the uniform −4/t part of F on the net flux (as in the mean mode).
    rhs.array() += 4.0 * tail_.value();
  }
}

void ExactOuterFlow::recordWaterline(Step* step, const Eigen::VectorXd& b) const {
  Step& st = *step;
  for (int s = 0; s < 2; ++s) {
    st.rec.wl_value[s] = st.map.waterlineWeight(s, 0) * phi_(st.map.waterlineIndex(s, 0)) +
                         st.map.waterlineWeight(s, 1) * phi_(st.map.waterlineIndex(s, 1));
    const double dphi =
        st.ddt(st.rec.wl_value[s], [&](int lag) { return record(lag).wl_value[s]; });
    // ∇φ at Q± on the end panel: (∂φ/∂s) t + b n, s along the contour's travel direction.
    const int e = st.map.endPanel(s);
    const Eigen::Vector2d t(-st.panels.normal_E(1, e), st.panels.normal_E(0, e));
    const double phi_s = st.map.waterlineSlope(s, phi_);
    const double b_wl = st.map.waterlineNormal(s, b, st.beta);
    const Eigen::Vector2d grad = phi_s * t + b_wl * st.panels.normal_E.col(e);
    const double phit = dphi - st.v_wl[s] * grad.x();
    st.rec.wl_phi[s] = kWaterlineSign[s] * st.v_wl[s] * st.rec.wl_value[s] / st.g;
    st.rec.wl_phit[s] = kWaterlineSign[s] * st.v_wl[s] * phit / st.g;
  }
}

ExactOuterForce ExactOuterFlow::pressureLoads(Step* step, const Eigen::VectorXd& b) {
  Step& st = *step;
  const double rho = config_.density_kg_m3;
  Eigen::VectorXd p(u_), pq(u_);
  for (int i = 0; i < u_; ++i) {
    const Eigen::Vector2d ci = st.el.point_E.col(i);
    int panel = i;
    const double phi_s = st.map.collocationSlope(i, phi_, ci, &panel);
    const Eigen::Vector2d t(-st.panels.normal_E(1, panel), st.panels.normal_E(0, panel));
    const Eigen::Vector2d grad = phi_s * t + b(i) * st.el.normal_E.col(i);
    const Eigen::Vector2d vc = st.ddt(
        Eigen::Vector2d(ci), [&](int lag) -> Eigen::Vector2d { return record(lag).points.col(i); });
    const double dphi = st.ddt(st.rec.phi(i), [&](int lag) { return record(lag).phi(i); });
    phi_t_(i) = dphi - vc.dot(grad);
    pq(i) = -0.5 * rho * grad.squaredNorm();
    p(i) = -rho * phi_t_(i) + pq(i);
  }
  // ∫ p n_k dS = weighted_modesᵀ (p per panel, or p's B-spline coefficients B⁻¹ p).
  p = st.map.coefficients(p);
  pq = st.map.coefficients(pq);
  ExactOuterForce force;
  force.total = st.el.weighted_modes.transpose() * p;
  force.quadratic = st.el.weighted_modes.transpose() * pq;
  return force;
}

ExactOuterForce ExactOuterFlow::advance(const ExactSurface& surface, const Eigen::VectorXd& b) {
  const OuterPanels& panels = surface.panels;
  const OuterHullElements& el = surface.elements;
  const BsplineHullBasis* basis = surface.basis.get();
  if (panels.size() != n_ || el.size() != u_ || b.size() != u_ || surface.lid.size() != m_ ||
      (basis != nullptr) != (config_.hull_elements == HullElements::kQuadraticBspline))
    throw std::invalid_argument("ExactOuterFlow::advance: " + std::to_string(panels.size()) +
                                " panels, " + std::to_string(el.size()) + " unknowns and " +
                                std::to_string(b.size()) + " normal values for a flow of " +
                                std::to_string(n_) + " panels and " + std::to_string(u_) +
                                " unknowns (a surface from surfaceAt() is needed)");
  Step st(surface, gx_, u_);
  const int ng = st.ng = config_.space_gauss_points;
  const int nq = st.nq = n_ * ng;    // hull Gauss points
  const int nl = st.nl = m_ * ng;    // lid Gauss points (after them)
  const int nqa = st.nqa = nq + nl;  // then the two waterline points
  const int nz = st.nz = u_ + m_;    // unknowns (x, x') and field points (collocation, interior)
  const OuterPanels& lid = surface.lid;
  st.g = green_.gravity();
  st.dt = config_.time_step_s;
  const int past = std::min(steps_, static_cast<int>(ring_.size()));
  // Backward differences along the stored steps (order ≤ 4, limited by the history).
  st.c = backwardDifference(std::min(past, 4));

  // The new record's geometry: Gauss points of every panel, then Q+ and Q−, with their weights
  // and normals (the unknowns each carries are the element map's).
  Record& rec = st.rec;
  rec.qy.resize(nqa + 2);
  rec.qz.resize(nqa + 2);
  st.qw.resize(nq);
  st.qny.resize(nq);
  st.qnz.resize(nq);
  for (int j = 0; j < n_; ++j) {
    const Eigen::Vector2d a = panels.start_E.col(j), d = panels.end_E.col(j) - a;
    for (int m = 0; m < ng; ++m) {
      const int q = j * ng + m;
      const Eigen::Vector2d x = a + 0.5 * (1.0 + gx_[m]) * d;
      rec.qy[q] = x.x();
      rec.qz[q] = std::min(0.0, x.y());
      st.qw[q] = 0.5 * panels.length_m(j) * gw_[m];
      st.qny[q] = panels.normal_E(0, j);
      st.qnz[q] = panels.normal_E(1, j);
    }
  }
  st.lw.resize(nl);
  for (int j = 0; j < m_; ++j)
    for (int m = 0; m < ng; ++m) {
      const int q = j * ng + m;
      const Eigen::Vector2d x =
          lid.start_E.col(j) + 0.5 * (1.0 + gx_[m]) * (lid.end_E.col(j) - lid.start_E.col(j));
      rec.qy[nq + q] = x.x();
      rec.qz[nq + q] = 0.0;
      st.lw[q] = 0.5 * lid.length_m(j) * gw_[m];
    }
  st.field.resize(2, nz);
  st.field << el.point_E, surface.interior;
  rec.waterline[0] = panels.start_E.col(0);
  rec.waterline[1] = panels.end_E.col(n_ - 1);
  for (int s = 0; s < 2; ++s) {
    rec.qy[nqa + s] = rec.waterline[s].x();
    rec.qz[nqa + s] = 0.0;
  }
  rec.points = el.point_E;
  for (int s = 0; s < 2; ++s) {
    st.v_wl[s] =
        st.ddt(rec.waterline[s].x(), [&](int lag) { return record(lag).waterline[s].x(); });
    if (!options_.waterline_term) st.v_wl[s] = 0.0;
  }

  // Instantaneous part on S(t+Δt): πI − D0 − W^D_0 and S0 + W^S_0 (B-splines: πB − D0 on the
  // coefficients, the sources on b's coefficients β = B⁻¹ b), the lag-0 waterline term
  // (implicit in φ(Q±) and φ_τ(Q±)).
  // With the lid (docs §5.4): rows of the interior points (c = 0) and columns of the lid
  // panels (its Rankine part is the dipole's alone, G0 ≡ 0 on z = 0).
  Eigen::MatrixXd lhs, src;
  {
    Eigen::MatrixXd hh_lhs, hh_src, ih_lhs, ih_src;
    st.map.rankine(surface.interior, m_ > 0, &hh_lhs, &hh_src, &ih_lhs, &ih_src);
    st.beta = st.map.coefficients(b);
    extendedRankine(hh_lhs, hh_src, el.point_E, ih_lhs, ih_src, lid, surface.interior, &lhs, &src);
  }
  // φ_τ(Q±) at t+Δt, linear in the unknowns: Σ rate_terms x + rate_const, from the backward
  // difference of φ(Q±) minus V± ∂φ/∂y there, ∇φ = (∂φ/∂s) t + b n on the end panel.
  for (int s = 0; s < 2; ++s) {
    const int e = st.map.endPanel(s);
    const double tx = -panels.normal_E(1, e), nx = panels.normal_E(0, e);
    for (int m = 0; m < 2; ++m)
      st.rate_terms[s].emplace_back(st.map.waterlineIndex(s, m),
                                    st.c[0] / st.dt * st.map.waterlineWeight(s, m));
    double old = 0.0;
    for (std::size_t m = 1; m < st.c.size(); ++m)
      old += st.c[m] * record(static_cast<int>(m)).wl_value[s];
    st.map.waterlineSlopeTerms(s, st.v_wl[s], tx, &st.rate_terms[s]);
    st.rate_const[s] = old / st.dt - st.v_wl[s] * st.map.waterlineNormal(s, b, st.beta) * nx;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nz);
  addLagZero(st, &lhs, &src, &rhs);
  addMemory(st, &rhs);
  rhs.noalias() -= src * st.beta;
  const Eigen::VectorXd z = lhs.partialPivLu().solve(rhs);
  phi_ = z.head(u_);
  lid_ = z.tail(m_);
  rec.phi = st.map.values(phi_);

  recordWaterline(&st, b);
  const ExactOuterForce force = pressureLoads(&st, b);

  // Kernel data of the new step.
  rec.cx.resize(nq);
  rec.cy.resize(nq);
  rec.cz.resize(nq);
  for (int q = 0; q < nq; ++q) {
    const double phi_q = st.map.atGauss(phi_, q), b_q = st.map.atGauss(st.beta, q);
    rec.cx[q] = st.qw[q] * st.qny[q] * phi_q;
    rec.cy[q] = st.qw[q] * st.qnz[q] * phi_q;
    rec.cz[q] = st.qw[q] * b_q;
  }
  rec.cl.resize(nl);
  for (int q = 0; q < nl; ++q) rec.cl[q] = st.lw[q] * lid_(q / ng);
  // Net flux ∫ b dS (the elements' flux weights) and the lid layer's α F part, as the mean
  // stepper.
  rec.flux = el.flux_weights.dot(b) - lid_alpha_ * lid.length_m.dot(lid_);
  if (config_.uniform_tail) tail_.push(rec.flux);
  const int r = static_cast<int>(ring_.size());
  head_ = (head_ + r - 1) % r;
  ring_[static_cast<std::size_t>(head_)] = std::move(rec);
  ++steps_;
  return force;
}

}  // namespace svs
