// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// The reduced (linear modal, equivalent mechanical) tank model: docs/tank_flow.md §Reduced model.
#include "sloshing_vessel_sim/core/tank/reduced_tank_model.hpp"

#include <algorithm>
#include <cmath>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"
#include "sloshing_vessel_sim/core/tank/tank_frame.hpp"

namespace svs {

namespace {

Eigen::Matrix3d poseTransform(double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
  t.topLeftCorner<2, 2>() << c, -s, s, c;
  return t;
}

// Moment about o of an earth-axes force f at the earth-axes point r (relative to o).
double momentOf(const Eigen::Vector2d& r, const Eigen::Vector2d& f) {
  return r.x() * f.y() - r.y() * f.x();
}
}  // namespace

ReducedTankModel::ReducedTankModel(TankFlow* flow, double volume_m2)
    : cfg_(flow->config()),
      g_(flow->gravity()),
      rho_(flow->config().liquid_density_kg_m3),
      l_(flow->config().breadth_m) {
  // The equivalent rectangle has the tank's free-surface level (the lower chamfers' area added
  // back), the liquid its real mass and centroid.
  const double wc = cfg_.lower_chamfer.width_m, hc = cfg_.lower_chamfer.height_m;
  const double volume = std::max(volume_m2, 1e-6 * l_ * cfg_.height_m);
  h_ = (volume + wc * hc) / l_;
  m_l_ = rho_ * volume;
  zbar_ = (0.5 * l_ * h_ * h_ - wc * hc * hc / 3.0) / volume;
  // One BEM stage of the calm equivalent liquid at zero pose: its frozen-surface inertia.
  const TankState calm = flow->initialState(
      [this](double) { return h_ - cfg_.fill_depth_m; }, [](double) { return 0.0; });
  const PlanarMotion rest;
  const TankFrame frame(rest, cfg_.position_B);
  TankStateRate r;
  flow->evaluate(calm, frame, &r);
  d_body_ = flow->loads(frame).df_da;
  const double mu = flow->dissipationMu();
  for (int i = 0; i < kModes; ++i) {
    const int n = 2 * i + 1;
    const double k = n * kPi / l_, t = std::tanh(k * h_);
    k_[i] = k;
    omega_[i] = std::sqrt(g_ * k * t);
    m_[i] = 8.0 * rho_ * t / (l_ * k * k * k);
    z_[i] = h_ - 2.0 / k * std::tanh(0.5 * k * h_);
    p_[i] = 4.0 * t / (k * l_);
    zeta_[i] = mu > 0 ? std::min(0.5, porousWallDampingRatio(n, l_, h_, mu, g_)) : 0.0;
  }
}

ReducedTankModel::State ReducedTankModel::project(const TankState& s,
                                                  const PlanarMotion& m) const {
  const TankFrame frame(m, cfg_.position_B);
  const Eigen::Vector2d u0 = frame.velocity(Eigen::Vector2d::Zero());
  State x = State::Zero();
  const Eigen::Index n = s.markers.cols();
  for (int i = 0; i < kModes; ++i) {
    double beta = 0, phi_n = 0;
    for (Eigen::Index j = 1; j < n; ++j) {
      const double dy = s.markers(0, j) - s.markers(0, j - 1);
      for (const Eigen::Index e : {j - 1, j}) {
        const double c = std::cos(k_[i] * (s.markers(0, e) + 0.5 * l_));
        const double eta = s.markers(1, e) - h_;
        const double phi_rel = s.phi[e] - u0.dot(s.markers.col(e));
        beta += 0.5 * dy * eta * c;
        phi_n += 0.5 * dy * phi_rel * c;
      }
    }
    beta *= 2.0 / l_;
    phi_n *= 2.0 / l_;
    const double beta_dot = phi_n * k_[i] * std::tanh(k_[i] * h_);
    x[i] = -beta / p_[i];
    x[kModes + i] = -beta_dot / p_[i];
  }
  return x;
}

namespace {
// β_n of the markers' elevation above h (trapezoid over the markers, in their order).
double modalElevation(const TankState& s, double k, double l, double h) {
  double beta = 0;
  for (Eigen::Index j = 1; j < s.markers.cols(); ++j) {
    const double dy = s.markers(0, j) - s.markers(0, j - 1);
    for (const Eigen::Index e : {j - 1, j})
      beta += 0.5 * dy * (s.markers(1, e) - h) * std::cos(k * (s.markers(0, e) + 0.5 * l));
  }
  return 2.0 / l * beta;
}
}  // namespace

ReducedTankModel::State ReducedTankModel::project(const TankState& now, const TankState& before,
                                                  double dt) const {
  State x = State::Zero();
  for (int i = 0; i < kModes; ++i) {
    const double b1 = modalElevation(now, k_[i], l_, h_), b0 = modalElevation(before, k_[i], l_, h_);
    x[i] = -b1 / p_[i];
    x[kModes + i] = dt > 0 ? -(b1 - b0) / dt / p_[i] : 0.0;
  }
  return x;
}

double ReducedTankModel::elevation(const State& x, double y) const {
  double eta = 0;
  for (int i = 0; i < kModes; ++i) eta += -p_[i] * x[i] * std::cos(k_[i] * (y + 0.5 * l_));
  return eta;
}

TankState ReducedTankModel::surface(const State& x, const PlanarMotion& m, int n) const {
  const TankFrame frame(m, cfg_.position_B);
  const Eigen::Vector2d u0 = frame.velocity(Eigen::Vector2d::Zero());
  TankState s;
  s.markers.resize(2, n);
  s.phi.resize(n);
  for (int j = 0; j < n; ++j) {
    const double y = -0.5 * l_ + l_ * j / (n - 1);
    const double z = h_ + elevation(x, y);
    double phi = u0.dot(Eigen::Vector2d(y, z));
    for (int i = 0; i < kModes; ++i) {
      const double beta_dot = -p_[i] * x[kModes + i];
      // At the mean level, as linear theory has it: continued up to the displaced surface,
      // cosh(k z)/sinh(k h) grows as e^{k η} and a short mode's Φ with it (×900 for n = 15 at
      // η = 0.25 m in the default tank).
      phi += beta_dot * 1.0 / (k_[i] * std::tanh(k_[i] * h_)) * std::cos(k_[i] * (y + 0.5 * l_));
    }
    s.markers.col(j) = Eigen::Vector2d(y, z);
    s.phi[j] = phi;
  }
  return s;
}

AffineLoad ReducedTankModel::loads(const State& x, const PlanarMotion& m) const {
  const double alpha = m.q[2], rate = m.v[2];
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const auto toEarth = [ca, sa](const Eigen::Vector2d& b) {
    return Eigen::Vector2d(ca * b.x() - sa * b.y(), sa * b.x() + ca * b.y());
  };
  const Eigen::Vector2d e_t(ca, sa);
  AffineLoad out;
  const Eigen::Matrix3d t = poseTransform(alpha);
  out.df_da = t * d_body_ * t.transpose();
  // The whole liquid's weight at its centroid, and its centripetal reaction.
  double shift = 0;
  for (int i = 0; i < kModes; ++i) shift += m_[i] * x[i];
  const Eigen::Vector2d r_g = toEarth(cfg_.position_B + Eigen::Vector2d(shift / m_l_, zbar_));
  const Eigen::Vector2d weight(0.0, -m_l_ * g_);
  const Eigen::Vector2d centripetal = m_l_ * rate * rate * r_g;
  out.f0.head<2>() = weight + centripetal;
  out.f0.z() = momentOf(r_g, weight);
  // Spring, damper and rail-gravity force of each mode's mass, at the mass.
  for (int i = 0; i < kModes; ++i) {
    const double s_n = m_[i] * (omega_[i] * omega_[i] * x[i] +
                                2.0 * zeta_[i] * omega_[i] * x[kModes + i] + g_ * sa);
    const Eigen::Vector2d f = s_n * e_t;
    const Eigen::Vector2d r = toEarth(cfg_.position_B + Eigen::Vector2d(x[i], z_[i]));
    out.f0.head<2>() += f;
    out.f0.z() += momentOf(r, f);
  }
  return out;
}

ReducedTankModel::State ReducedTankModel::rate(const State& x, const PlanarMotion& m) const {
  const double alpha = m.q[2], rate = m.v[2];
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  State d;
  for (int i = 0; i < kModes; ++i) {
    const Eigen::Vector2d r = cfg_.position_B + Eigen::Vector2d(0.0, z_[i]);  // body axes
    // e_T · (a_P − g): the tank-y component of the apparent acceleration at (0, z_n).
    const double forcing = ca * m.a[0] + sa * (m.a[1] + g_) - r.y() * m.a[2] - rate * rate * r.x();
    d[i] = x[kModes + i];
    d[kModes + i] = -2.0 * zeta_[i] * omega_[i] * x[kModes + i] - omega_[i] * omega_[i] * x[i] -
                    forcing;
  }
  return d;
}

double ReducedTankModel::energy(const State& x) const {
  double e = 0;
  for (int i = 0; i < kModes; ++i)
    e += 0.5 * m_[i] * (x[kModes + i] * x[kModes + i] + omega_[i] * omega_[i] * x[i] * x[i]);
  return e;
}

TankDiagnostics ReducedTankModel::diagnostics(const State& x, double expected) const {
  TankDiagnostics d;
  d.volume_m2 = m_l_ / rho_;
  d.volume_error = expected > 0 ? d.volume_m2 / expected - 1.0 : 0.0;
  for (int i = 0; i < kModes; ++i)
    d.kinetic_energy_J_m += 0.5 * m_[i] * x[kModes + i] * x[kModes + i];
  d.potential_energy_J_m = energy(x) - d.kinetic_energy_J_m;
  d.eta_wall_neg_m = elevation(x, -0.5 * l_) + h_ - cfg_.fill_depth_m;
  d.eta_wall_pos_m = elevation(x, 0.5 * l_) + h_ - cfg_.fill_depth_m;
  for (int j = 0; j <= 64; ++j) {
    const double y = -0.5 * l_ + l_ * j / 64.0;
    double slope = 0;
    for (int i = 0; i < kModes; ++i)
      slope += p_[i] * x[i] * k_[i] * std::sin(k_[i] * (y + 0.5 * l_));
    d.max_slope = std::max(d.max_slope, std::abs(slope));
  }
  return d;
}

namespace {
double wallElevation(const Eigen::Matrix<double, ReducedTankModel::kModes, 1>& p,
                     const ReducedTankModel::State& x) {
  double eta = 0;  // η(−l/2) = Σ β_n = −η(+l/2) (odd modes)
  for (int i = 0; i < ReducedTankModel::kModes; ++i) eta += -p[i] * x[i];
  return eta;
}
}  // namespace

double ReducedTankModel::wallRatio(const State& x) const {
  const double clearance = std::min(cfg_.sideWallTop() - h_, h_ - cfg_.sideWallBottom());
  return clearance > 0 ? std::abs(wallElevation(p_, x)) / clearance : 1e300;
}

double ReducedTankModel::limitAmplitude(State* x) const {
  const double clearance = 0.9 * std::min(cfg_.sideWallTop() - h_, h_ - cfg_.sideWallBottom());
  const double e_max = standingWaveEnergy(std::max(clearance, 0.0), l_, rho_, g_);
  const double ratio = wallRatio(*x), e0 = energy(*x);
  double s = 1.0;
  if (ratio > 0.9) s = 0.9 / ratio;
  if (e0 * s * s > e_max) s = std::sqrt(e_max / e0);
  if (!(s < 1.0)) return 0.0;
  *x *= s;
  return e0 - energy(*x);
}

}  // namespace svs
