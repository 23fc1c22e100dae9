// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// TankFlow: initial states, diagnostics, regridding, constraint repair, and the prescribed-
// motion RK4 driver.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/flows/tank_flow.hpp"
#include "tank_flow_impl.hpp"

namespace svs {

TankFlow::TankFlow(const TankConfig& config, double gravity)
    : impl_(std::make_unique<TankFlowImpl>(config, gravity)) {}
TankFlow::TankFlow(TankFlow&&) noexcept = default;
TankFlow& TankFlow::operator=(TankFlow&&) noexcept = default;
TankFlow::~TankFlow() = default;

const TankConfig& TankFlow::config() const { return impl_->cfg; }
int TankFlow::numMarkers() const { return impl_->n_fs; }
double TankFlow::dissipationMu() const { return impl_->mu; }
const TankEvents& TankFlow::events() const { return impl_->events; }
const Eigen::VectorXd& TankFlow::wallPressure() const { return impl_->pressure; }
const Eigen::Matrix2Xd& TankFlow::wallNodes() const { return impl_->x_wall; }

void TankFlow::evaluate(const TankState& state, const TankFrame& frame, TankStateRate* rate) {
  impl_->evaluate(state, frame, rate);
}
TankLoads TankFlow::loads(const TankFrame& frame) { return impl_->loads(frame); }

TankState TankFlow::initialState(const std::function<double(double)>& eta,
                                 const std::function<double(double)>& phi) const {
  const int n = impl_->n_fs;
  const double half = 0.5 * impl_->cfg.breadth_m, h = impl_->cfg.fill_depth_m;
  TankState s;
  s.markers.resize(2, n);
  s.phi.resize(n);
  for (int i = 0; i < n; ++i) {
    const double y = -half + impl_->cfg.breadth_m * i / (n - 1);
    s.markers.col(i) = Eigen::Vector2d(y, h + eta(y));
    s.phi[i] = phi(y);
  }
  return s;
}

TankState TankFlow::calmState() const {
  return initialState([](double) { return 0.0; }, [](double) { return 0.0; });
}

double TankFlow::elevationAt(const TankState& s, double y) const {
  const int n = impl_->n_fs;
  const double h = impl_->cfg.fill_depth_m;
  if (y <= s.markers(0, 0)) return s.markers(1, 0) - h;
  for (int i = 1; i < n; ++i) {
    if (y <= s.markers(0, i)) {
      const double u = (y - s.markers(0, i - 1)) / (s.markers(0, i) - s.markers(0, i - 1));
      return (1 - u) * s.markers(1, i - 1) + u * s.markers(1, i) - h;
    }
  }
  return s.markers(1, n - 1) - h;
}

TankDiagnostics TankFlow::diagnostics(const TankState& s, const TankFrame& frame) const {
  const TankFlowImpl& m = *impl_;
  TankDiagnostics d;
  const QuadratureRule& gl = gaussLegendre(6);
  const double rho = m.cfg.liquid_density;
  ScalarBspline fphi, fq;
  Eigen::VectorXd vphi, vq;
  for (int sg = 0; sg < m.model.numSegments(); ++sg) {
    const BsplineCurve& c = m.mesh.curve(sg);
    const int n = c.numNodes();
    vphi.resize(n);
    vq.resize(n);
    for (int k = 0; k < n; ++k) {
      vphi[k] = m.phi[m.model.phiIndex(sg, k)];
      vq[k] = m.q[m.model.qIndex(sg, k)];
    }
    fphi.fit(c, vphi);
    fq.fit(c, vq);
    for (int e = 0; e < c.numSpans(); ++e) {
      const double u0 = c.spanBegin(e), u1 = c.spanEnd(e);
      for (int g = 0; g < gl.size(); ++g) {
        const double u = u0 + (u1 - u0) * gl.nodes[g];
        const double jw = gl.weights[g] * (u1 - u0) * c.derivative(u).norm();
        const Eigen::Vector2d x = c.point(u), nrm = c.outwardNormal(u);
        const double z = frame.earthHeight(x);
        d.volume_m2 += jw * x.x() * nrm.x();                                   // ∮ y n_y dS
        d.kinetic_energy_J_m += 0.5 * rho * jw * fphi.value(u) * fq.value(u);  // ½ρ∮Φ Φ_n
        d.potential_energy_J_m += rho * m.g * jw * 0.5 * z * z * frame.up().dot(nrm);
      }
    }
  }
  d.volume_error = m.initial_volume > 0 ? d.volume_m2 / m.initial_volume - 1.0 : 0.0;
  const int n = m.n_fs;
  d.eta_wall_neg_m = s.markers(1, 0) - m.cfg.fill_depth_m;
  d.eta_wall_pos_m = s.markers(1, n - 1) - m.cfg.fill_depth_m;
  double smin = 1e300, smax = 0;
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d dx = s.markers.col(i) - s.markers.col(i - 1);
    smin = std::min(smin, dx.norm());
    smax = std::max(smax, dx.norm());
    if (std::abs(dx.x()) > 0) d.max_slope = std::max(d.max_slope, std::abs(dx.y() / dx.x()));
  }
  d.spacing_ratio = smax / smin;
  return d;
}

void TankFlow::setReferenceVolume(const TankState& s) {
  impl_->layout(s);
  const QuadratureRule& gl = gaussLegendre(6);
  double v = 0;
  for (int sg = 0; sg < impl_->model.numSegments(); ++sg) {
    const BsplineCurve& c = impl_->mesh.curve(sg);
    for (int e = 0; e < c.numSpans(); ++e) {
      const double u0 = c.spanBegin(e), u1 = c.spanEnd(e);
      for (int g = 0; g < gl.size(); ++g) {
        const double u = u0 + (u1 - u0) * gl.nodes[g];
        v += gl.weights[g] * (u1 - u0) * c.derivative(u).norm() * c.point(u).x() *
             c.outwardNormal(u).x();
      }
    }
  }
  impl_->initial_volume = v;
}

void TankFlow::regrid(TankState* s) const {
  const int n = impl_->n_fs;
  BsplineCurve curve(impl_->mesh.curve(impl_->seg.free_surface).config());
  curve.interpolate(s->markers);
  ScalarBspline f;
  f.fit(curve, s->phi);
  const double total = curve.totalArcLength();
  const double u_begin = curve.parameterBegin(), u_end = curve.parameterEnd();
  Eigen::Matrix2Xd x(2, n);
  Eigen::VectorXd p(n);
  x.col(0) = s->markers.col(0);
  p[0] = s->phi[0];
  x.col(n - 1) = s->markers.col(n - 1);
  p[n - 1] = s->phi[n - 1];
  double u = u_begin;
  for (int i = 1; i < n - 1; ++i) {
    const double target = total * i / (n - 1);
    // Newton on arcLength(u_begin, u) = target, from the previous solution.
    u = std::max(u, u_begin + (u_end - u_begin) * target / total);
    for (int it = 0; it < 20; ++it) {
      const double err = curve.arcLength(u_begin, u) - target;
      u -= err / curve.derivative(u).norm();
      u = std::clamp(u, u_begin, u_end);
      if (std::abs(err) < 1e-13 * total) break;
    }
    x.col(i) = curve.point(u);
    p[i] = f.value(u);
  }
  s->markers = x;
  s->phi = p;
}

bool TankFlow::enforceConstraints(TankState* s, double t) {
  TankFlowImpl& m = *impl_;
  TankEvents& ev = m.events;
  const int n = m.n_fs;
  const double half = 0.5 * m.cfg.breadth_m;
  const double top = m.cfg.sideWallTop(), bottom = m.cfg.sideWallBottom();
  const double eps = 1e-6 * m.cfg.height_m;
  const int before = ev.total();
  // Contact points stay on the vertical side walls.
  s->markers(0, 0) = -half;
  s->markers(0, n - 1) = half;
  for (int i : {0, n - 1}) {
    if (s->markers(1, i) > top - eps) {
      s->markers(1, i) = top - eps;
      ++ev.roof_contact;
    } else if (s->markers(1, i) < bottom + eps) {
      s->markers(1, i) = bottom + eps;
      ++ev.wall_crossing;
    }
  }
  for (int i = 1; i < n - 1; ++i) {
    double& y = s->markers(0, i);
    if (y <= -half || y >= half) {
      y = std::clamp(y, -half + eps, half - eps);
      ++ev.wall_crossing;
    }
    if (s->markers(1, i) > m.cfg.height_m - eps) {
      s->markers(1, i) = m.cfg.height_m - eps;
      ++ev.roof_contact;
    }
  }
  // Overturning (markers out of order in y): potential flow cannot continue through it. Smooth
  // locally (three passes of a 3-point average of y, z and Φ around the fold), which keeps
  // the run alive; the event is counted and reported.
  for (int i = 1; i < n; ++i) {
    if (s->markers(0, i) <= s->markers(0, i - 1)) {
      ++ev.overturning;
      const int lo = std::max(1, i - 4), hi = std::min(n - 2, i + 3);
      for (int pass = 0; pass < 3; ++pass)
        for (int j = lo; j <= hi; ++j) {
          s->markers.col(j) =
              0.25 * s->markers.col(j - 1) + 0.5 * s->markers.col(j) + 0.25 * s->markers.col(j + 1);
          s->phi[j] = 0.25 * s->phi[j - 1] + 0.5 * s->phi[j] + 0.25 * s->phi[j + 1];
        }
      break;
    }
  }
  // Steep crest: slope beyond 60° (|dz/dy| > √3); counted once per step, left alone.
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector2d dx = s->markers.col(i) - s->markers.col(i - 1);
    if (std::abs(dx.y()) > std::sqrt(3.0) * std::abs(dx.x())) {
      ++ev.steep_crest;
      break;
    }
  }
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(s->markers(0, i)) || !std::isfinite(s->markers(1, i)) ||
        !std::isfinite(s->phi[i]))
      throw std::runtime_error("tank '" + m.cfg.name +
                               "': non-finite free surface at t = " + std::to_string(t) + " s");
  if (ev.total() > before && ev.first_event_time_s < 0) ev.first_event_time_s = t;
  return ev.total() > before;
}

// ---------------------------------------------------------------------------------------------
// Prescribed-motion driver
// ---------------------------------------------------------------------------------------------

PrescribedTankSimulation::PrescribedTankSimulation(const TankConfig& config, double gravity,
                                                   const PrescribedMotion& motion)
    : flow_(config, gravity), motion_(motion) {
  setState(flow_.calmState(), 0.0);
}

void PrescribedTankSimulation::setState(const TankState& state, double t) {
  state_ = state;
  t_ = t;
  steps_ = 0;
  flow_.setReferenceVolume(state_);
}

TankFrame PrescribedTankSimulation::frameAt(double t) const {
  return TankFrame(motion_.at(t), flow_.config().position_B);
}

void PrescribedTankSimulation::step(double dt) {
  const bool porous = flow_.dissipationMu() > 0.0;
  const double c[4] = {0.0, 0.5, 0.5, 1.0};
  for (int k = 0; k < 4; ++k) {
    const TankState* s = &state_;
    if (k > 0) {
      stage_.markers = state_.markers + c[k] * dt * k_[k - 1].markers;
      stage_.phi = state_.phi + c[k] * dt * k_[k - 1].phi;
      s = &stage_;
    }
    const TankFrame frame = frameAt(t_ + c[k] * dt);
    flow_.evaluate(*s, frame, &k_[k]);
    if (porous) flow_.loads(frame);  // wall p_d for the next stage's leakage
  }
  state_.markers +=
      dt / 6.0 * (k_[0].markers + 2 * k_[1].markers + 2 * k_[2].markers + k_[3].markers);
  state_.phi += dt / 6.0 * (k_[0].phi + 2 * k_[1].phi + 2 * k_[2].phi + k_[3].phi);
  t_ += dt;
  ++steps_;
  flow_.enforceConstraints(&state_, t_);
  if (steps_ % flow_.config().numerics.regrid_interval == 0) flow_.regrid(&state_);
}

TankLoads PrescribedTankSimulation::loads() {
  const TankFrame frame = frameAt(t_);
  TankStateRate r;
  flow_.evaluate(state_, frame, &r);
  return flow_.loads(frame);
}

TankDiagnostics PrescribedTankSimulation::diagnostics() {
  const TankFrame frame = frameAt(t_);
  TankStateRate r;
  flow_.evaluate(state_, frame, &r);
  return flow_.diagnostics(state_, frame);
}

}  // namespace svs
