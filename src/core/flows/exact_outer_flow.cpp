// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// `exact` memory mode of the outer flow: body-exact S(t), memory over the past surfaces
// (docs/outer_flow.md §8).
#include "sloshing_vessel_sim/core/flows/exact_outer_flow.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

ExactOuterFlow::ExactOuterFlow(const OuterFlowConfig& config, int panel_count,
                               const ExactOuterFlowOptions& options)
    : config_(config),
      options_(options),
      green_(std::isfinite(config.gravity_mps2) && config.gravity_mps2 > 0
                 ? config.gravity_mps2
                 : TransientGreenFunction::kStandardGravity),
      n_(panel_count) {
  ConfigErrors e;
  config_.validate("outer_flow", e);
  if (config_.irregular_frequency_removal != IrregularFrequencyRemoval::kNone)
    e.add("outer_flow.irregular_frequency_removal",
          "memory_mode exact supports 'none' only (the lid at the instantaneous pose is not "
          "built, docs/outer_flow.md §10)");
  if (panel_count < 2) e.add("outer_flow", "exact mode needs at least 2 hull panels, got " +
                                               std::to_string(panel_count));
  e.throwIfAny();
  memory_steps_ = std::max(
      1, static_cast<int>(std::floor(config_.memory_length_s / config_.time_step_s + 1e-9)));
  gaussLegendreSymmetric(config_.space_gauss_points, &gx_, &gw_);
  for (int k = 0; k <= memory_steps_; ++k) lag_rules_.push_back(lagSamples(config_, k));
  reset();
}

void ExactOuterFlow::reset() {
  steps_ = 0;
  head_ = 0;
  ring_.assign(static_cast<std::size_t>(std::max(memory_steps_, 4)), Record{});
  net_flux_.clear();
  phi_.setZero(n_);
  phi_t_.setZero(n_);
  wl_phit_last_[0] = wl_phit_last_[1] = 0.0;
}

const ExactOuterFlow::Record& ExactOuterFlow::record(int lag) const {
  const int r = static_cast<int>(ring_.size());
  return ring_[static_cast<std::size_t>((head_ + lag - 1) % r)];
}

ExactOuterForce ExactOuterFlow::advance(const OuterPanels& panels,
                                        const Eigen::VectorXd& b) {
  if (panels.size() != n_ || b.size() != n_)
    throw std::invalid_argument("ExactOuterFlow::advance: " + std::to_string(panels.size()) +
                                " panels and " + std::to_string(b.size()) +
                                " normal values for a flow of " + std::to_string(n_) +
                                " panels");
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

  // The new record's geometry: Gauss points of every panel, then Q+ and Q−.
  Record rec;
  rec.qy.resize(nq + 2);
  rec.qz.resize(nq + 2);
  std::vector<double> qw(nq), qny(nq), qnz(nq);
  for (int j = 0; j < n_; ++j) {
    const Eigen::Vector2d a = panels.start_E.col(j), d = panels.end_E.col(j) - a;
    for (int m = 0; m < ng; ++m) {
      const int q = j * ng + m;
      const Eigen::Vector2d x = a + 0.5 * (1.0 + gx_[m]) * d;
      rec.qy[q] = x.x();
      rec.qz[q] = std::min(0.0, x.y());
      qw[q] = 0.5 * panels.length_m(j) * gw_[m];
      qny[q] = panels.normal_E(0, j);
      qnz[q] = panels.normal_E(1, j);
    }
  }
  rec.waterline[0] = panels.start_E.col(0);
  rec.waterline[1] = panels.end_E.col(n_ - 1);
  for (int s = 0; s < 2; ++s) {
    rec.qy[nq + s] = rec.waterline[s].x();
    rec.qz[nq + s] = 0.0;
  }
  rec.centre = panels.centre_E;

  // Waterline velocities V± and the extrapolation φ(Q±) = (1 + a) φ_e − a φ_e' from the two
  // end panels (e = 0, 1 at Q+; N−1, N−2 at Q−).
  const int end_panel[2] = {0, n_ - 1}, next_panel[2] = {1, n_ - 2};
  const double sigma[2] = {1.0, -1.0};
  double v_wl[2], extrap[2], spacing[2];
  for (int s = 0; s < 2; ++s) {
    v_wl[s] = ddt(rec.waterline[s].x(), [&](int lag) { return record(lag).waterline[s].x(); });
    const Eigen::Vector2d ce = panels.centre_E.col(end_panel[s]);
    spacing[s] = (panels.centre_E.col(next_panel[s]) - ce).norm();
    extrap[s] = (rec.waterline[s] - ce).norm() / spacing[s];
    if (!options_.waterline_term) v_wl[s] = 0.0;
  }

  // Instantaneous part on S(t+Δt): πI − D0 − W^D_0 and S0 + W^S_0, the lag-0 waterline term
  // (implicit in φ(Q±)) and the explicit φ_τ part of it.
  Eigen::MatrixXd lhs, src;
  rankineMatrices(panels, &lhs, &src);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_);
  std::vector<double> dy(nq + 2), ds(nq + 2);
  std::vector<TransientGreenValue> out(nq + 2);
  for (int i = 0; i < n_; ++i) {
    const double py = panels.centre_E(0, i), pz = panels.centre_E(1, i);
    for (int q = 0; q < nq + 2; ++q) {
      dy[q] = py - rec.qy[q];
      ds[q] = pz + rec.qz[q];
    }
    double wl_f[2] = {0.0, 0.0}, wl_ft[2] = {0.0, 0.0};
    for (const LagSample& ls : lag_rules_[0]) {
      green_.evaluateBatch(dy.data(), ds.data(), ls.s, nq + 2, out.data());
      for (int j = 0; j < n_; ++j) {
        double sd = 0.0, ss = 0.0;
        for (int m = 0; m < ng; ++m) {
          const int q = j * ng + m;
          sd += qw[q] * (qny[q] * out[q].dF_dxi() + qnz[q] * out[q].dF_deta());
          ss += qw[q] * out[q].F;
        }
        lhs(i, j) -= ls.w * sd;
        src(i, j) += ls.w * ss;
      }
      for (int s = 0; s < 2; ++s) {
        wl_f[s] += ls.w * out[nq + s].F;
        wl_ft[s] += ls.w * out[nq + s].dF_dt;
      }
    }
    for (int s = 0; s < 2; ++s) {
      const double k = sigma[s] * v_wl[s] / g;
      lhs(i, end_panel[s]) -= k * wl_ft[s] * (1.0 + extrap[s]);
      lhs(i, next_panel[s]) += k * wl_ft[s] * extrap[s];
      rhs(i) += k * wl_f[s] * wl_phit_last_[s];
    }
  }

  // Memory over the past surfaces, lags 1 … min(K, steps).
  const int lags = std::min(K, steps_);
  for (int k = 1; k <= lags; ++k) {
    const Record& r = record(k);
    for (int i = 0; i < n_; ++i) {
      const double py = panels.centre_E(0, i), pz = panels.centre_E(1, i);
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
  rhs.noalias() -= src * b;
  phi_ = lhs.partialPivLu().solve(rhs);

  // φ, φ_τ at the waterline points for the history.
  rec.phi = phi_;
  for (int s = 0; s < 2; ++s) {
    const int e = end_panel[s], f = next_panel[s];
    rec.wl_value[s] = (1.0 + extrap[s]) * phi_(e) - extrap[s] * phi_(f);
    const double dphi = ddt(rec.wl_value[s], [&](int lag) { return record(lag).wl_value[s]; });
    // ∇φ at Q± from the end panel: (∂φ/∂s) t + b n, s along the contour's travel direction.
    const Eigen::Vector2d t(-panels.normal_E(1, e), panels.normal_E(0, e));
    const double phi_s = (s == 0 ? phi_(f) - phi_(e) : phi_(e) - phi_(f)) / spacing[s];
    const Eigen::Vector2d grad = phi_s * t + b(e) * panels.normal_E.col(e);
    const double phit = dphi - v_wl[s] * grad.x();
    wl_phit_last_[s] = phit;
    rec.wl_phi[s] = sigma[s] * v_wl[s] * rec.wl_value[s] / g;
    rec.wl_phit[s] = sigma[s] * v_wl[s] * phit / g;
  }

  // Pressure and loads on S(t+Δt).
  ExactOuterForce force;
  const double rho = config_.density_kgpm3;
  for (int j = 0; j < n_; ++j) {
    const Eigen::Vector2d cj = panels.centre_E.col(j);
    const int jm = std::max(0, j - 1), jp = std::min(n_ - 1, j + 1);
    const double span =
        (panels.centre_E.col(jp) - cj).norm() + (cj - panels.centre_E.col(jm)).norm();
    const double phi_s = (phi_(jp) - phi_(jm)) / span;
    const Eigen::Vector2d t(-panels.normal_E(1, j), panels.normal_E(0, j));
    const Eigen::Vector2d grad = phi_s * t + b(j) * panels.normal_E.col(j);
    const Eigen::Vector2d vc = ddt(Eigen::Vector2d(cj), [&](int lag) -> Eigen::Vector2d {
      return record(lag).centre.col(j);
    });
    const double dphi = ddt(phi_(j), [&](int lag) { return record(lag).phi(j); });
    phi_t_(j) = dphi - vc.dot(grad);
    const double pq = -0.5 * rho * grad.squaredNorm();
    const double p = -rho * phi_t_(j) + pq;
    force.total += p * panels.length_m(j) * panels.modes.row(j).transpose();
    force.quadratic += pq * panels.length_m(j) * panels.modes.row(j).transpose();
  }

  // Kernel data of the new step.
  rec.cx.resize(nq);
  rec.cy.resize(nq);
  rec.cz.resize(nq);
  for (int q = 0; q < nq; ++q) {
    const int j = q / ng;
    rec.cx[q] = qw[q] * qny[q] * phi_(j);
    rec.cy[q] = qw[q] * qnz[q] * phi_(j);
    rec.cz[q] = qw[q] * b(j);
  }
  if (config_.uniform_tail) net_flux_.push_back(panels.length_m.dot(b));
  const int r = static_cast<int>(ring_.size());
  head_ = (head_ + r - 1) % r;
  ring_[static_cast<std::size_t>(head_)] = std::move(rec);
  ++steps_;
  return force;
}

}  // namespace svs
