// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// `exact` memory mode of the outer flow: body-exact S(t), memory over the past surfaces
// (docs/outer_flow.md §8).
#include "sloshing_vessel_sim/core/flows/exact_outer_flow.hpp"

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

ExactOuterFlow::ExactOuterFlow(const OuterFlowConfig& config, const OuterPanels& mean_panels,
                               const ExactOuterFlowOptions& options)
    : config_(config),
      options_(options),
      green_(std::isfinite(config.gravity_mps2) && config.gravity_mps2 > 0
                 ? config.gravity_mps2
                 : TransientGreenFunction::kStandardGravity),
      n_(mean_panels.size()) {
  ConfigErrors e;
  config_.validate("outer_flow", e);
  if (config_.irregular_frequency_removal != IrregularFrequencyRemoval::kNone)
    e.add("outer_flow.irregular_frequency_removal",
          "memory_mode exact supports 'none' only (the lid at the instantaneous pose is not "
          "built, docs/outer_flow.md §10)");
  if (n_ < 2) e.add("outer_flow", "exact mode needs at least 2 hull panels, got " +
                                      std::to_string(n_));
  e.throwIfAny();
  u_ = surfaceAt(mean_panels).elements.size();
  memory_steps_ = std::max(
      1, static_cast<int>(std::floor(config_.memory_length_s / config_.time_step_s + 1e-9)));
  gaussLegendreSymmetric(config_.space_gauss_points, &gx_, &gw_);
  for (int k = 0; k <= memory_steps_; ++k) lag_rules_.push_back(lagSamples(config_, k));
  reset();
}

ExactSurface ExactOuterFlow::surfaceAt(const OuterPanels& panels,
                                       const Eigen::Vector2d& origin_E) const {
  ExactSurface s;
  s.panels = panels;
  if (config_.hull_elements == HullElements::kQuadraticBspline)
    s.basis = std::make_shared<const BsplineHullBasis>(bsplineHullBasis(panels, origin_E));
  s.elements = hullElements(panels, s.basis.get());
  return s;
}

void ExactOuterFlow::reset() {
  steps_ = 0;
  head_ = 0;
  ring_.assign(static_cast<std::size_t>(std::max(memory_steps_, 4)), Record{});
  net_flux_.clear();
  phi_.setZero(u_);
  phi_t_.setZero(u_);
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
  if (panels.size() != n_ || el.size() != u_ || b.size() != u_ ||
      (basis != nullptr) != (config_.hull_elements == HullElements::kQuadraticBspline))
    throw std::invalid_argument("ExactOuterFlow::advance: " + std::to_string(panels.size()) +
                                " panels, " + std::to_string(el.size()) + " unknowns and " +
                                std::to_string(b.size()) + " normal values for a flow of " +
                                std::to_string(n_) + " panels and " + std::to_string(u_) +
                                " unknowns (a surface from surfaceAt() is needed)");
  const int ng = config_.space_gauss_points;
  const int nq = n_ * ng;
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
  rec.qy.resize(nq + 2);
  rec.qz.resize(nq + 2);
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
    rec.qy[nq + s] = rec.waterline[s].x();
    rec.qz[nq + s] = 0.0;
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
  Eigen::MatrixXd lhs, src;
  Eigen::VectorXd beta = b;
  Eigen::PartialPivLU<Eigen::MatrixXd> values_lu;
  if (basis == nullptr) {
    rankineMatrices(panels, &lhs, &src);
  } else {
    lhs = basis->lhs;
    src = basis->source;
    values_lu.compute(basis->values);
    beta = values_lu.solve(b);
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
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(u_);
  std::vector<double> dy(nq + 2), ds(nq + 2);
  std::vector<TransientGreenValue> out(nq + 2);
  for (int i = 0; i < u_; ++i) {
    const double py = el.point_E(0, i), pz = el.point_E(1, i);
    for (int q = 0; q < nq + 2; ++q) {
      dy[q] = py - rec.qy[q];
      ds[q] = pz + rec.qz[q];
    }
    double wl_f[2] = {0.0, 0.0}, wl_ft[2] = {0.0, 0.0};
    for (const LagSample& ls : lag_rules_[0]) {
      green_.evaluateBatch(dy.data(), ds.data(), ls.s, nq + 2, out.data());
      for (int q = 0; q < nq; ++q) {
        const double sd = ls.w * qw[q] * (qny[q] * out[q].dF_dxi() + qnz[q] * out[q].dF_deta());
        const double ss = ls.w * qw[q] * out[q].F;
        for (int r = 0; r < per; ++r) {
          const std::size_t o = static_cast<std::size_t>(q) * per + r;
          lhs(i, col[o]) -= wt[o] * sd;
          src(i, col[o]) += wt[o] * ss;
        }
      }
      for (int s = 0; s < 2; ++s) {
        wl_f[s] += ls.w * out[nq + s].F;
        wl_ft[s] += ls.w * out[nq + s].dF_dt;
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
    for (int i = 0; i < u_; ++i) {
      const double py = el.point_E(0, i), pz = el.point_E(1, i);
      for (int q = 0; q < nq + 2; ++q) {
        dy[q] = py - r.qy[q];
        ds[q] = pz + r.qz[q];
      }
      double acc = 0.0;
      for (const LagSample& ls : lag_rules_[static_cast<std::size_t>(k)]) {
        green_.evaluateBatch(dy.data(), ds.data(), ls.s, nq + 2, out.data());
        double sum = 0.0;
        // ∂F/∂n_Q = −n_y F_y + n_z F_z (F depends on y − ξ and z + η).
        for (int q = 0; q < nq; ++q)
          sum += -r.cx[q] * out[q].dF_dy + r.cy[q] * out[q].dF_dz - r.cz[q] * out[q].F;
        for (int s = 0; s < 2; ++s)
          sum += r.wl_phi[s] * out[nq + s].dF_dt + r.wl_phit[s] * out[nq + s].F;
        acc += ls.w * sum;
      }
      rhs(i) += acc;
    }
  }
  if (config_.uniform_tail) {
    // Lags beyond K: the uniform −4/t part of F on the net flux (as in the mean mode).
    double tail = 0.0;
    const int last = steps_ - K;
    for (int m = 1; m <= last; ++m) tail += uniformTailWeight(steps_ + 1 - m) * net_flux_[m - 1];
    rhs.array() += 4.0 * tail;
  }
  rhs.noalias() -= src * beta;
  phi_ = lhs.partialPivLu().solve(rhs);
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
  const double rho = config_.density_kgpm3;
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
  double flux = 0.0;
  for (int q = 0; q < nq; ++q) {
    const double phi_q = atGauss(phi_, q), b_q = atGauss(beta, q);
    rec.cx[q] = qw[q] * qny[q] * phi_q;
    rec.cy[q] = qw[q] * qnz[q] * phi_q;
    rec.cz[q] = qw[q] * b_q;
    flux += qw[q] * b_q;
  }
  if (config_.uniform_tail) net_flux_.push_back(flux);
  const int r = static_cast<int>(ring_.size());
  head_ = (head_ + r - 1) % r;
  ring_[static_cast<std::size_t>(head_)] = std::move(rec);
  ++steps_;
  return force;
}

}  // namespace svs
