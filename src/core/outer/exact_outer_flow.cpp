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

ExactOuterForce ExactOuterFlow::advance(const ExactSurface& surface,
                                        const Eigen::VectorXd& b) {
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
  const int ng = config_.space_gauss_points;
  const int nq = n_ * ng;          // hull Gauss points
  const int nl = m_ * ng;          // lid Gauss points (after them)
  const int nqa = nq + nl;         // then the two waterline points
  const int nz = u_ + m_;          // unknowns (x, x') and field points (collocation, interior)
  const OuterPanels& lid = surface.lid;
  const double g = green_.gravity(), dt = config_.time_step_s;
  const int K = memory_steps_;
  const int past = std::min(steps_, static_cast<int>(ring_.size()));
  // Backward differences along the stored steps (order ≤ 4, limited by the history).
  const std::vector<double> c = backwardDifference(std::min(past, 4));
  auto ddt = [&](auto newest, auto older) {  // older(lag) for lag ≥ 1
    using T = decltype(newest);
    T d = newest * c[0];
    for (std::size_t m = 1; m < c.size(); ++m) d += c[m] * older(static_cast<int>(m));
    return T(d / dt);
  };

  // The new record's geometry: Gauss points of every panel, then Q+ and Q−; the unknowns
  // each Gauss point carries (its panel, or the three B-splines on it) and their weights.
  const int per = basis != nullptr ? 3 : 1;
  Record rec;
  rec.qy.resize(nqa + 2);
  rec.qz.resize(nqa + 2);
  std::vector<double> qw(nq), qny(nq), qnz(nq), wt(static_cast<std::size_t>(nq) * per, 1.0);
  std::vector<int> col(static_cast<std::size_t>(nq) * per);
  for (int j = 0; j < n_; ++j) {
    const Eigen::Vector2d a = panels.start_E.col(j), d = panels.end_E.col(j) - a;
    for (int m = 0; m < ng; ++m) {
      const int q = j * ng + m;
      const double u = 0.5 * (1.0 + gx_[m]);
      const Eigen::Vector2d x = a + u * d;
      rec.qy[q] = x.x();
      rec.qz[q] = std::min(0.0, x.y());
      qw[q] = 0.5 * panels.length_m(j) * gw_[m];
      qny[q] = panels.normal_E(0, j);
      qnz[q] = panels.normal_E(1, j);
      const std::size_t o = static_cast<std::size_t>(q) * per;
      if (basis == nullptr) {
        col[o] = j;
        continue;
      }
      const auto v = basis->basisOnPanel(panels, j, u);
      for (int r = 0; r < 3; ++r) {
        col[o + r] = basis->panel_first_basis[static_cast<std::size_t>(j)] + r;
        wt[o + r] = v[static_cast<std::size_t>(r)];
      }
    }
  }
  std::vector<double> lw(nl);
  for (int j = 0; j < m_; ++j)
    for (int m = 0; m < ng; ++m) {
      const int q = j * ng + m;
      const Eigen::Vector2d x = lid.start_E.col(j) + 0.5 * (1.0 + gx_[m]) *
                                                         (lid.end_E.col(j) - lid.start_E.col(j));
      rec.qy[nq + q] = x.x();
      rec.qz[nq + q] = 0.0;
      lw[q] = 0.5 * lid.length_m(j) * gw_[m];
    }
  // Field points: the collocation points, then the interior points.
  Eigen::Matrix2Xd field(2, nz);
  field << el.point_E, surface.interior;
  auto atGauss = [&](const Eigen::VectorXd& x, int q) {
    double v = 0.0;
    for (int r = 0; r < per; ++r) {
      const std::size_t o = static_cast<std::size_t>(q) * per + r;
      v += wt[o] * x(col[o]);
    }
    return v;
  };
  rec.waterline[0] = panels.start_E.col(0);
  rec.waterline[1] = panels.end_E.col(n_ - 1);
  for (int s = 0; s < 2; ++s) {
    rec.qy[nqa + s] = rec.waterline[s].x();
    rec.qz[nqa + s] = 0.0;
  }
  rec.points = el.point_E;

  // Waterline velocities V± and φ(Q±) = Σ wl_w x(wl_idx) from the unknowns: the spline's end
  // coefficient, or (1 + a) φ_e − a φ_e' from the two end panels (e = 0, 1 at Q+; N−1, N−2 at
  // Q−).
  const double sigma[2] = {1.0, -1.0};
  const int end_panel[2] = {0, n_ - 1};
  double v_wl[2], spacing[2] = {1.0, 1.0};
  int wl_idx[2][2];
  double wl_w[2][2];
  for (int s = 0; s < 2; ++s) {
    v_wl[s] = ddt(rec.waterline[s].x(), [&](int lag) { return record(lag).waterline[s].x(); });
    if (!options_.waterline_term) v_wl[s] = 0.0;
    if (basis != nullptr) {
      wl_idx[s][0] = wl_idx[s][1] = s == 0 ? 0 : u_ - 1;
      wl_w[s][0] = 1.0;
      wl_w[s][1] = 0.0;
      continue;
    }
    const int e = end_panel[s], f = s == 0 ? 1 : n_ - 2;
    const Eigen::Vector2d ce = panels.centre_E.col(e);
    spacing[s] = (panels.centre_E.col(f) - ce).norm();
    const double a = (rec.waterline[s] - ce).norm() / spacing[s];
    wl_idx[s][0] = e;
    wl_idx[s][1] = f;
    wl_w[s][0] = 1.0 + a;
    wl_w[s][1] = -a;
  }

  // Instantaneous part on S(t+Δt): πI − D0 − W^D_0 and S0 + W^S_0 (B-splines: πB − D0 on the
  // coefficients, the sources on b's coefficients β = B⁻¹ b), the lag-0 waterline term
  // (implicit in φ(Q±) and φ_τ(Q±)).
  // With the lid (docs §5.4): rows of the interior points (c = 0) and columns of the lid
  // panels (its Rankine part is the dipole's alone, G0 ≡ 0 on z = 0).
  Eigen::MatrixXd lhs, src;
  Eigen::VectorXd beta = b;
  Eigen::PartialPivLU<Eigen::MatrixXd> values_lu;
  {
    Eigen::MatrixXd hh_lhs, hh_src, ih_lhs, ih_src;
    if (basis == nullptr) {
      rankineMatrices(panels, &hh_lhs, &hh_src);
      if (m_ > 0) rankineRows(panels, surface.interior, &ih_lhs, &ih_src);
    } else {
      hh_lhs = basis->lhs;
      hh_src = basis->source;
      values_lu.compute(basis->values);
      beta = values_lu.solve(b);
      if (m_ > 0) {
        bsplineRankineRows(panels, *basis, surface.interior, &ih_src, &ih_lhs);
        ih_lhs = -ih_lhs;
      }
    }
    extendedRankine(hh_lhs, hh_src, el.point_E, ih_lhs, ih_src, lid, surface.interior, &lhs,
                    &src);
  }
  // φ_τ(Q±) at t+Δt, linear in the unknowns: Σ rate_terms x + rate_const, from the backward
  // difference of φ(Q±) minus V± ∂φ/∂y there, ∇φ = (∂φ/∂s) t + b n on the end panel.
  std::vector<std::pair<int, double>> rate_terms[2];
  double rate_const[2];
  for (int s = 0; s < 2; ++s) {
    const int e = end_panel[s];
    const double tx = -panels.normal_E(1, e), nx = panels.normal_E(0, e);
    for (int m = 0; m < 2; ++m) rate_terms[s].emplace_back(wl_idx[s][m], c[0] / dt * wl_w[s][m]);
    double old = 0.0;
    for (std::size_t m = 1; m < c.size(); ++m)
      old += c[m] * record(static_cast<int>(m)).wl_value[s];
    double b_wl;
    if (basis != nullptr) {
      const auto d = basis->slopeOnPanel(panels, e, s == 0 ? 0.0 : 1.0);
      for (int r = 0; r < 3; ++r)
        rate_terms[s].emplace_back(basis->panel_first_basis[static_cast<std::size_t>(e)] + r,
                                   -v_wl[s] * tx * d[static_cast<std::size_t>(r)]);
      b_wl = beta(wl_idx[s][0]);
    } else {
      const int f = wl_idx[s][1];
      const double sg = (s == 0 ? 1.0 : -1.0) / spacing[s];  // ∂φ/∂s = sg (φ_f − φ_e)
      rate_terms[s].emplace_back(f, -v_wl[s] * tx * sg);
      rate_terms[s].emplace_back(e, v_wl[s] * tx * sg);
      b_wl = b(e);
    }
    rate_const[s] = old / dt - v_wl[s] * b_wl * nx;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nz);
  std::vector<double> dy(nqa + 2), ds(nqa + 2);
  std::vector<TransientGreenValue> out(nqa + 2);
  // Source points of lag k's data at the sample time s: the geometry of step n+1−k, or (with
  // interpolate_geometry) the surface at τ = t − s, linear between the neighbouring steps.
  const int stored = std::min(steps_, static_cast<int>(ring_.size()));
  auto sourcePoints = [&](int k, double s, double py, double pz) {
    const Record& a = k == 0 ? rec : record(k);
    const double f = s / dt - k;  // in [−1, 1]
    const Record* nb = nullptr;
    if (options_.interpolate_geometry) {
      if (f < 0.0 && k >= 1) nb = k == 1 ? &rec : &record(k - 1);
      if (f > 0.0 && k + 1 <= stored) nb = &record(k + 1);
    }
    if (nb == nullptr) {
      for (int q = 0; q < nqa + 2; ++q) {
        dy[q] = py - a.qy[q];
        ds[q] = pz + a.qz[q];
      }
      return;
    }
    const double u = std::abs(f);
    for (int q = 0; q < nqa + 2; ++q) {
      dy[q] = py - (a.qy[q] + u * (nb->qy[q] - a.qy[q]));
      ds[q] = pz + (a.qz[q] + u * (nb->qz[q] - a.qz[q]));
    }
  };
  for (int i = 0; i < nz; ++i) {
    const double py = field(0, i), pz = field(1, i);
    double wl_f[2] = {0.0, 0.0}, wl_ft[2] = {0.0, 0.0};
    for (const LagSample& ls : lag_rules_[0]) {
      sourcePoints(0, ls.s, py, pz);
      green_.evaluateBatch(dy.data(), ds.data(), ls.s, nqa + 2, out.data());
      for (int q = 0; q < nq; ++q) {
        const double sd = ls.w * qw[q] * (qny[q] * out[q].dF_dxi() + qnz[q] * out[q].dF_deta());
        const double ss = ls.w * qw[q] * out[q].F;
        for (int r = 0; r < per; ++r) {
          const std::size_t o = static_cast<std::size_t>(q) * per + r;
          lhs(i, col[o]) -= wt[o] * sd;
          src(i, col[o]) += wt[o] * ss;
        }
      }
      // The lid layer: kernel (∂/∂η + β ∂/∂t + α) F.
      for (int q = 0; q < nl; ++q) {
        const TransientGreenValue& o = out[nq + q];
        lhs(i, u_ + q / ng) -=
            ls.w * lw[q] * (o.dF_deta() + lid_beta_ * o.dF_dt + lid_alpha_ * o.F);
      }
      for (int s = 0; s < 2; ++s) {
        wl_f[s] += ls.w * out[nqa + s].F;
        wl_ft[s] += ls.w * out[nqa + s].dF_dt;
      }
    }
    for (int s = 0; s < 2; ++s) {
      const double k = sigma[s] * v_wl[s] / g;
      for (int m = 0; m < 2; ++m) lhs(i, wl_idx[s][m]) -= k * wl_ft[s] * wl_w[s][m];
      for (const auto& [j, w] : rate_terms[s]) lhs(i, j) -= k * wl_f[s] * w;
      rhs(i) += k * wl_f[s] * rate_const[s];
    }
  }

  // Memory over the past surfaces, lags 1 … min(K, steps).
  const int lags = std::min(K, steps_);
  for (int k = 1; k <= lags; ++k) {
    const Record& r = record(k);
    // memory_window: the lag's sum less its uniform −4/t part (4 h_k Q, which the tail carries
    // on beyond K) times the window, as OuterFlowModel::applyMemoryWindow().
    const double window = memoryWindowWeight(config_.memory_window, k, K);
    const double uniform = config_.uniform_tail ? 4.0 * uniformTailWeight(k) * r.flux : 0.0;
    for (int i = 0; i < nz; ++i) {
      const double py = field(0, i), pz = field(1, i);
      double acc = 0.0;
      // The lid's columns take the product rule at every lag (lagSamples(…, true)); where the
      // hull's rule is the sampled one, they are summed apart.
      const bool lid_apart = nl > 0 && lag_rules_[static_cast<std::size_t>(k)].size() !=
                                           lid_lag_rules_[static_cast<std::size_t>(k)].size();
      for (const LagSample& ls : lag_rules_[static_cast<std::size_t>(k)]) {
        sourcePoints(k, ls.s, py, pz);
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
          sourcePoints(k, ls.s, py, pz);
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
  rhs.noalias() -= src * beta;
  const Eigen::VectorXd z = lhs.partialPivLu().solve(rhs);
  phi_ = z.head(u_);
  lid_ = z.tail(m_);
  rec.phi = basis != nullptr ? Eigen::VectorXd(basis->values * phi_) : phi_;

  // ∂φ/∂s along the travel direction at fraction u of panel j: the spline's slope.
  auto splineSlope = [&](int j, double u) {
    const auto d = basis->slopeOnPanel(panels, j, u);
    double v = 0.0;
    for (int r = 0; r < 3; ++r)
      v += d[static_cast<std::size_t>(r)] * phi_(basis->panel_first_basis[static_cast<std::size_t>(j)] + r);
    return v;
  };

  // φ, φ_τ at the waterline points for the history.
  for (int s = 0; s < 2; ++s) {
    rec.wl_value[s] = wl_w[s][0] * phi_(wl_idx[s][0]) + wl_w[s][1] * phi_(wl_idx[s][1]);
    const double dphi = ddt(rec.wl_value[s], [&](int lag) { return record(lag).wl_value[s]; });
    // ∇φ at Q± on the end panel: (∂φ/∂s) t + b n, s along the contour's travel direction.
    const int e = end_panel[s];
    const Eigen::Vector2d t(-panels.normal_E(1, e), panels.normal_E(0, e));
    double phi_s, b_wl;
    if (basis != nullptr) {
      phi_s = splineSlope(e, s == 0 ? 0.0 : 1.0);
      b_wl = beta(wl_idx[s][0]);  // the end coefficient is the end value
    } else {
      const int f = wl_idx[s][1];
      phi_s = (s == 0 ? phi_(f) - phi_(e) : phi_(e) - phi_(f)) / spacing[s];
      b_wl = b(e);
    }
    const Eigen::Vector2d grad = phi_s * t + b_wl * panels.normal_E.col(e);
    const double phit = dphi - v_wl[s] * grad.x();
    rec.wl_phi[s] = sigma[s] * v_wl[s] * rec.wl_value[s] / g;
    rec.wl_phit[s] = sigma[s] * v_wl[s] * phit / g;
  }

  // Pressure at the collocation points of S(t+Δt) and the loads.
  const double rho = config_.density_kg_m3;
  Eigen::VectorXd p(u_), pq(u_);
  for (int i = 0; i < u_; ++i) {
    const Eigen::Vector2d ci = el.point_E.col(i);
    double phi_s;
    int panel = i;
    if (basis != nullptr) {
      panel = basis->collocation_panel[static_cast<std::size_t>(i)];
      phi_s = splineSlope(panel, basis->collocation_u[static_cast<std::size_t>(i)]);
    } else {
      const int im = std::max(0, i - 1), ip = std::min(n_ - 1, i + 1);
      const double span =
          (panels.centre_E.col(ip) - ci).norm() + (ci - panels.centre_E.col(im)).norm();
      phi_s = (phi_(ip) - phi_(im)) / span;
    }
    const Eigen::Vector2d t(-panels.normal_E(1, panel), panels.normal_E(0, panel));
    const Eigen::Vector2d grad = phi_s * t + b(i) * el.normal_E.col(i);
    const Eigen::Vector2d vc = ddt(Eigen::Vector2d(ci), [&](int lag) -> Eigen::Vector2d {
      return record(lag).points.col(i);
    });
    const double dphi = ddt(rec.phi(i), [&](int lag) { return record(lag).phi(i); });
    phi_t_(i) = dphi - vc.dot(grad);
    pq(i) = -0.5 * rho * grad.squaredNorm();
    p(i) = -rho * phi_t_(i) + pq(i);
  }
  // ∫ p n_k dS = weighted_modesᵀ (p per panel, or p's B-spline coefficients B⁻¹ p).
  if (basis != nullptr) {
    p = values_lu.solve(p);
    pq = values_lu.solve(pq);
  }
  ExactOuterForce force;
  force.total = el.weighted_modes.transpose() * p;
  force.quadratic = el.weighted_modes.transpose() * pq;

  // Kernel data of the new step.
  rec.cx.resize(nq);
  rec.cy.resize(nq);
  rec.cz.resize(nq);
  for (int q = 0; q < nq; ++q) {
    const double phi_q = atGauss(phi_, q), b_q = atGauss(beta, q);
    rec.cx[q] = qw[q] * qny[q] * phi_q;
    rec.cy[q] = qw[q] * qnz[q] * phi_q;
    rec.cz[q] = qw[q] * b_q;
  }
  rec.cl.resize(nl);
  for (int q = 0; q < nl; ++q) rec.cl[q] = lw[q] * lid_(q / ng);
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
