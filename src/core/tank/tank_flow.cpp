// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// TankFlow's public interface: initial states, diagnostics, stability limits, regridding,
// constraint repair, recovery, checkpoints and energy accounts (the BEM stage itself is in
// tank_flow_stage.cpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"
#include "tank_flow_impl.hpp"

namespace svs {

namespace {
// Area under the free-surface polygon, ∫ z dy by the trapezoid rule over the markers [m²].
double areaUnder(const Eigen::Matrix2Xd& x) {
  double a = 0;
  for (int i = 1; i < x.cols(); ++i) a += 0.5 * (x(1, i) + x(1, i - 1)) * (x(0, i) - x(0, i - 1));
  return a;
}
}  // namespace

TankFlow::TankFlow(const TankConfig& config, double gravity_m_s2)
    : impl_(std::make_unique<TankFlowImpl>(config, gravity_m_s2)) {}
TankFlow::TankFlow(TankFlow&&) noexcept = default;
TankFlow& TankFlow::operator=(TankFlow&&) noexcept = default;
TankFlow::~TankFlow() = default;

const TankConfig& TankFlow::config() const { return impl_->cfg; }
int TankFlow::numMarkers() const { return impl_->n_fs; }
double TankFlow::dissipationMu() const { return impl_->mu; }
double TankFlow::gravity() const { return impl_->g; }
const TankEvents& TankFlow::events() const { return impl_->events; }
const std::vector<TankModelSwitch>& TankFlow::modelSwitches() const { return impl_->switches; }
void TankFlow::recordModelSwitch(const TankModelSwitch& s) {
  impl_->switches.push_back(s);
  ++impl_->events.model_switches;
  if (impl_->events.first_event_time_s < 0) impl_->events.first_event_time_s = s.time_s;
}
void TankFlow::accountReducedModel(double dt, double impact_energy) {
  impl_->events.reduced_model_time_s += dt;
  impl_->events.impact_energy_J_m += impact_energy;
}
const Eigen::VectorXd& TankFlow::wallPressure() const { return impl_->pressure; }
const Eigen::Matrix2Xd& TankFlow::wallNodes() const { return impl_->x_wall; }

void TankFlow::evaluate(const TankState& state, const TankFrame& frame, TankStateRate* rate) {
  impl_->evaluate(state, frame, rate);
}
AffineLoad TankFlow::loads(const TankFrame& frame) { return impl_->loads(frame); }

double TankFlow::setInflow(double q_m2_s, double dt) {
  const double depth = impl_->liquidVolume() / impl_->cfg.breadth_m;
  return applyInflow(q_m2_s, depth, depth, dt);
}

double TankFlow::setInflow(double q_m2_s, const TankState& state, double dt) {
  const double depth = impl_->liquidVolume() / impl_->cfg.breadth_m;
  const Eigen::Index n = state.markers.cols();
  const double za = state.markers(1, 0), zb = state.markers(1, n - 1);
  return applyInflow(q_m2_s, std::min({depth, za, zb}), std::max({depth, za, zb}), dt);
}

double TankFlow::applyInflow(double q_m2_s, double lowest, double highest, double dt) {
  // Overfill / empty limits: no inflow if the liquid (calm-equivalent depth, and with a state
  // its contact points), raised by the step's volume over the breadth, would end within 2 % of
  // the wall height of the top (or bottom) of the vertical side walls.
  TankFlowImpl& m = *impl_;
  const double lo = m.cfg.sideWallBottom(), hi = m.cfg.sideWallTop();
  const double margin = 0.02 * (hi - lo);
  double q = q_m2_s;
  const double rise = std::isfinite(q) ? q * std::max(dt, 0.0) / m.cfg.breadth_m : 0.0;
  if ((q > 0 && highest + rise >= hi - margin) || (q < 0 && lowest + rise <= lo + margin)) {
    if (!m.ballast_limited) ++m.events.ballast_limit;
    m.ballast_limited = true;
    q = 0.0;
  } else {
    m.ballast_limited = false;
  }
  m.inflow_m2_s = q;
  m.inflow_dt_s = std::max(dt, 0.0);
  return q;
}

void TankFlow::accountInflow(double dt_s) { impl_->pumped_volume_m2 += impl_->inflow_m2_s * dt_s; }
double TankFlow::pumpedVolume() const { return impl_->pumped_volume_m2; }
double TankFlow::liquidVolume() const {
  return impl_->liquidVolume();
}
Eigen::Vector3d TankFlow::loadsAt(const TankFrame& frame) { return impl_->loadsAt(frame); }
void TankFlow::commitAcceleration(const TankFrame& frame, const Eigen::Vector3d& a) {
  impl_->commitAcceleration(frame, a);
}

double TankFlowImpl::shortestWavenumber(const TankState& s) const {
  const double even = cfg.breadth_m / (n_fs - 1);
  double ds = even;
  for (Eigen::Index i = 1; i < s.markers.cols(); ++i)
    ds = std::min(ds, (s.markers.col(i) - s.markers.col(i - 1)).norm());
  return kPi / std::max(ds, 0.25 * even);
}

double TankFlow::stableTimeStep(const TankState& s, double gravity_scale) const {
  const TankFlowImpl& m = *impl_;
  const double k = m.shortestWavenumber(s);
  const double depth = std::max(m.cfg.fill_depth_m, kPi / k);
  const double omega = std::sqrt(std::max(gravity_scale, 0.1) * m.g * k * std::tanh(k * depth));
  double limit = 0.9 * 2.0 * std::sqrt(2.0) / omega;
  // The breaking absorber adds the real rate −ν k to the shortest wave: ω Δt ≤ 0.9·2√2 together
  // with ν k Δt ≤ 2.5 keeps both roots inside RK4's region (docs/tank_flow.md §Breaking absorber).
  Eigen::VectorXd nu;
  if (m.absorberFor(s, &nu)) limit = std::min(limit, 2.5 / (nu.maxCoeff() * k));
  return limit;
}

double TankFlow::stableTimeStep() const { return stableTimeStep(calmState()); }

int TankFlow::stabilitySubsteps(double dt, const TankState& s, double gravity_scale) {
  const double limit = stableTimeStep(s, gravity_scale);
  const int n = static_cast<int>(std::min(1024.0, std::ceil(dt / limit * (1.0 - 1e-12))));
  if (n > 1) ++impl_->events.stability_substeps;
  return std::max(1, n);
}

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
  const double rho = m.cfg.liquid_density_kg_m3;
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
        d.momentum_B += rho * jw * fphi.value(u) * nrm;                        // ρ∮Φ n
        d.potential_energy_J_m += rho * m.g * jw * 0.5 * z * z * frame.up().dot(nrm);
      }
    }
  }
  // Against the reference plus what the pump delivered (ballast), so the error stays the
  // discretisation's own.
  const double expected = m.liquidVolume();
  d.volume_error = expected > 0 ? d.volume_m2 / expected - 1.0 : 0.0;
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

void TankFlow::setParallelAssembly(bool on) { impl_->data.parallel_rows = on; }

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
  impl_->pumped_volume_m2 = 0.0;
  impl_->reference_fs_area = areaUnder(s.markers);
}

namespace {
// Even arc-length redistribution along the marker polyline (linear in x and Φ): no overshoot,
// the fallback for repaired or badly spaced states.
void regridPolyline(TankState* s) {
  const int n = static_cast<int>(s->markers.cols());
  std::vector<double> arc(static_cast<std::size_t>(n), 0.0);
  for (int i = 1; i < n; ++i)
    arc[static_cast<std::size_t>(i)] =
        arc[static_cast<std::size_t>(i - 1)] + (s->markers.col(i) - s->markers.col(i - 1)).norm();
  const double total = arc.back();
  if (!(total > 0)) return;
  Eigen::Matrix2Xd x = s->markers;
  Eigen::VectorXd p = s->phi;
  int j = 1;
  for (int i = 1; i < n - 1; ++i) {
    const double target = total * i / (n - 1);
    while (j < n - 1 && arc[static_cast<std::size_t>(j)] < target) ++j;
    const double a0 = arc[static_cast<std::size_t>(j - 1)], a1 = arc[static_cast<std::size_t>(j)];
    const double u = a1 > a0 ? (target - a0) / (a1 - a0) : 0.0;
    x.col(i) = (1 - u) * s->markers.col(j - 1) + u * s->markers.col(j);
    p[i] = (1 - u) * s->phi[j - 1] + u * s->phi[j];
  }
  s->markers = x;
  s->phi = p;
}

// True if the markers lie inside the tank box and strictly increase in y.
bool wellFormed(const TankState& s, const TankConfig& c) {
  const double half = 0.5 * c.breadth_m;
  for (int i = 0; i < s.markers.cols(); ++i) {
    const double y = s.markers(0, i), z = s.markers(1, i);
    if (!std::isfinite(y) || !std::isfinite(z) || !std::isfinite(s.phi[i])) return false;
    if (y < -half || y > half || z < 0.0 || z > c.height_m) return false;
    if (i > 0 && !(y > s.markers(0, i - 1))) return false;
  }
  return true;
}
}  // namespace

void TankFlow::regrid(TankState* s) const {
  const TankState before = *s;
  try {
    regridSpline(s);
  } catch (const std::exception&) {
    *s = before;
  }
  // A spline through a folded or clustered surface can overshoot: fall back to the polyline.
  if (!wellFormed(*s, impl_->cfg)) {
    *s = before;
    regridPolyline(s);
  }
}

void TankFlow::regridSpline(TankState* s) const {
  const int n = impl_->n_fs;
  // Fit through the distinct markers only: a repaired state may hold (near-)coincident ones.
  const double tiny = 1e-9 * impl_->cfg.breadth_m;
  Eigen::Matrix2Xd pts(2, n);
  Eigen::VectorXd vals(n);
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (m > 0 && (s->markers.col(i) - pts.col(m - 1)).norm() <= tiny) {
      if (i == n - 1) pts.col(m - 1) = s->markers.col(i), vals[m - 1] = s->phi[i];
      continue;
    }
    pts.col(m) = s->markers.col(i);
    vals[m++] = s->phi[i];
  }
  BsplineCurve curve(impl_->mesh.curve(impl_->seg.free_surface).config());
  curve.interpolate(pts.leftCols(m));
  ScalarBspline f;
  f.fit(curve, vals.head(m));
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
  // Clipping margins: a contact stays 0.1 % of the tank height below the top of its wall; an
  // interior marker pushed through a wall goes back to 30 % of a nominal spacing inside it
  // (the regrid below restores even spacing).
  const double margin = 1e-3 * m.cfg.height_m;
  const double inset = 0.3 * m.cfg.breadth_m / (n - 1);
  const int before = ev.total();
  // A step that threw markers far outside the tank (or to non-finite values) has diverged:
  // that is not repairable here; the caller redoes the step after recover().
  for (int i = 0; i < n; ++i) {
    const double y = s->markers(0, i), z = s->markers(1, i);
    if (!std::isfinite(y) || !std::isfinite(z) || !std::isfinite(s->phi[i]) ||
        std::abs(y) > 1.5 * half || z < -0.5 * m.cfg.height_m || z > 1.5 * m.cfg.height_m)
      throw std::runtime_error("tank '" + m.cfg.name +
                               "': free surface diverged at t = " + std::to_string(t) + " s");
  }
  std::vector<bool> clipped(static_cast<std::size_t>(n), false);
  // Contact points stay on the vertical side walls (drift to round-off only).
  s->markers(0, 0) = -half;
  s->markers(0, n - 1) = half;
  for (int i : {0, n - 1}) {
    if (s->markers(1, i) > top - margin) {
      s->markers(1, i) = top - margin;
      clipped[static_cast<std::size_t>(i)] = true;
      ++ev.roof_contact;
    } else if (s->markers(1, i) < bottom + margin) {
      s->markers(1, i) = bottom + margin;
      clipped[static_cast<std::size_t>(i)] = true;
      ++ev.wall_crossing;
    }
  }
  for (int i = 1; i < n - 1; ++i) {
    double& y = s->markers(0, i);
    if (y <= -half + inset || y >= half - inset) {
      if (y <= -half || y >= half) ++ev.wall_crossing;
      y = std::clamp(y, -half + inset, half - inset);
    }
    if (s->markers(1, i) > m.cfg.height_m - margin) {
      s->markers(1, i) = m.cfg.height_m - margin;
      clipped[static_cast<std::size_t>(i)] = true;
      ++ev.roof_contact;
    }
  }
  // Overturning (markers out of order in y): potential flow cannot continue through it. Smooth
  // locally (three passes of a 1-2-1 average of y, z and Φ around the fold), which keeps the
  // run alive; the event is counted and reported.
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
  const bool repaired = ev.total() > before;
  // Around a clipped marker (roof or wall impact) the surface folds into the corner within a
  // few steps; two local 1-2-1 passes on z and Φ over ±4 markers keep it single-valued.
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::Matrix2Xd x = s->markers;
    const Eigen::VectorXd p = s->phi;
    for (int i = 0; i < n; ++i) {
      if (!clipped[static_cast<std::size_t>(i)]) continue;
      for (int j = std::max(1, i - 4); j <= std::min(n - 2, i + 4); ++j) {
        s->markers(1, j) = 0.25 * x(1, j - 1) + 0.5 * x(1, j) + 0.25 * x(1, j + 1);
        s->phi[j] = 0.25 * p[j - 1] + 0.5 * p[j] + 0.25 * p[j + 1];
      }
      // The contact itself follows its neighbour's Φ trend (one-sided 1-2-1 without the wall).
      if (i == 0 || i == n - 1) {
        const int j = i == 0 ? 1 : n - 2;
        s->phi[i] = 0.5 * (p[i] + p[j]);
      }
    }
  }
  if (repaired) {
    // Keep the volume: spread the clipped area as a uniform rise of the markers that were not
    // clipped, then even out the spacing.
    int free_markers = 0;
    for (int i = 0; i < n; ++i) free_markers += clipped[static_cast<std::size_t>(i)] ? 0 : 1;
    if (free_markers > 0) {
      const double dz = (m.reference_fs_area + m.pumped_volume_m2 - areaUnder(s->markers)) /
                        (2.0 * half) * n / free_markers;
      for (int i = 0; i < n; ++i)
        if (!clipped[static_cast<std::size_t>(i)]) s->markers(1, i) += dz;
    }
    regridPolyline(s);  // no spline overshoot right after a repair
    if (ev.first_event_time_s < 0) ev.first_event_time_s = t;
  }
  return repaired;
}

TankFlow::AttemptState TankFlow::attemptState() const {
  return {impl_->p_d, impl_->absorber_nu, impl_->absorbed_energy_J_m, impl_->wall_work_J_m};
}

void TankFlow::restoreAttemptState(const AttemptState& a) {
  TankFlowImpl& m = *impl_;
  if (a.wall_dynamic_pressure.size() != m.p_d.size() || a.absorber_nu.size() != m.n_fs)
    throw std::invalid_argument("tank attempt state of a different tank mesh");
  m.p_d = a.wall_dynamic_pressure;
  m.absorber_nu = a.absorber_nu;
  m.absorbed_energy_J_m = a.absorbed_energy_J_m;
  m.wall_work_J_m = a.wall_work_J_m;
}

void TankFlow::resetWallDynamicPressure() { impl_->p_d.setZero(); }

TankFlow::Checkpoint TankFlow::checkpoint() const {
  const TankFlowImpl& m = *impl_;
  Checkpoint c;
  c.events = m.events;
  c.switches = m.switches;
  c.initial_volume = m.initial_volume;
  c.pumped_volume_m2 = m.pumped_volume_m2;
  c.inflow_m2_s = m.inflow_m2_s;
  c.reference_fs_area = m.reference_fs_area;
  c.ballast_limited = m.ballast_limited;
  c.attempt = attemptState();
  return c;
}

void TankFlow::restore(const Checkpoint& c) {
  TankFlowImpl& m = *impl_;
  restoreAttemptState(c.attempt);
  m.events = c.events;
  m.switches = c.switches;
  m.initial_volume = c.initial_volume;
  m.pumped_volume_m2 = c.pumped_volume_m2;
  m.inflow_m2_s = c.inflow_m2_s;
  m.reference_fs_area = c.reference_fs_area;
  m.ballast_limited = c.ballast_limited;
  m.evaluated = false;
  m.last_valid = false;
}

double TankFlow::absorbedEnergy() const { return impl_->absorbed_energy_J_m; }
double TankFlow::wallWork() const { return impl_->wall_work_J_m; }
double TankFlow::wallPower() const { return impl_->wall_power_W_m; }
void TankFlow::accountStageEnergies(double dt, const TankStateRate& k1, const TankStateRate& k2,
                                    const TankStateRate& k3, const TankStateRate& k4) {
  impl_->absorbed_energy_J_m +=
      dt / 6.0 * (k1.absorbed_power + 2 * k2.absorbed_power + 2 * k3.absorbed_power +
                  k4.absorbed_power);
  impl_->wall_work_J_m +=
      dt / 6.0 * (k1.wall_power + 2 * k2.wall_power + 2 * k3.wall_power + k4.wall_power);
}

bool TankFlowImpl::absorberFor(const TankState& s, Eigen::VectorXd* nu_out) const {
  // Under-resolved breaking (docs/tank_flow.md §Breaking absorber): the turning angle θ_i of the
  // marker polyline at marker i. A resolved wave of slope ka with M markers per wavelength turns
  // by about 2π ka / M per marker (0.1 rad at ka = 0.3, M = 20); a crest sharpening into a
  // break, a bore or a wall jet turns by more within a marker or two. The severity
  // (θ − θ_c)/θ_c, clamped to [0, 1], acts on the marker and, tapered, on two neighbours each
  // side (the contact points included: a wall jet is damped at its root).
  const int n = n_fs;
  Eigen::VectorXd& nu = *nu_out;
  nu.setZero(n);
  const double c_b = cfg.numerics.breaking_absorber, theta_c = cfg.numerics.breaking_angle;
  if (!(c_b > 0.0) || s.markers.cols() != n) return false;
  const double nu_b = c_b * std::sqrt(g * cfg.breadth_m / (n - 1) / kPi);
  const double taper[3] = {1.0, 0.6, 0.2};
  bool any = false;
  for (int i = 1; i < n - 1; ++i) {
    const Eigen::Vector2d a = s.markers.col(i) - s.markers.col(i - 1),
                          b = s.markers.col(i + 1) - s.markers.col(i);
    const double theta = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    const double severity = std::clamp((theta - theta_c) / theta_c, 0.0, 1.0);
    if (!(severity > 0.0)) continue;
    any = true;
    for (int j = std::max(0, i - 2); j <= std::min(n - 1, i + 2); ++j)
      nu[j] = std::max(nu[j], nu_b * severity * taper[std::abs(j - i)]);
  }
  return any;
}

int TankFlow::setBreakingAbsorber(const TankState& s, double t, double dt) {
  TankFlowImpl& m = *impl_;
  if (!m.absorberFor(s, &m.absorber_nu)) return 0;
  // Within the stability limit whatever the driver's sub-steps (stableTimeStep includes the
  // absorber of the step's first state; a later sub-step may flag more).
  if (dt > 0.0) {
    const double cap = 2.5 / (m.shortestWavenumber(s) * dt);
    m.absorber_nu = m.absorber_nu.cwiseMin(cap);
  }
  ++m.events.breaking_absorber;
  if (m.events.first_event_time_s < 0) m.events.first_event_time_s = t;
  return static_cast<int>((m.absorber_nu.array() > 0.0).count());
}

void TankFlow::recover(TankState* s, double t, bool dissipate) {
  const int n = impl_->n_fs;
  if (dissipate) {
    // Last resort, a crude breaking model: halve the free-surface deviation from its mean
    // level and Φ's deviation from its mean (energy removed, volume kept); counted.
    const double zm = s->markers.row(1).mean(), pm = s->phi.mean();
    s->markers.row(1).array() = zm + 0.5 * (s->markers.row(1).array() - zm);
    s->phi.array() = pm + 0.5 * (s->phi.array() - pm);
    ++impl_->events.breaking_dissipation;
  }
  const Eigen::Matrix2Xd x = s->markers;
  const Eigen::VectorXd p = s->phi;
  for (int i = 1; i < n - 1; ++i) {
    s->markers.col(i) = 0.25 * x.col(i - 1) + 0.5 * x.col(i) + 0.25 * x.col(i + 1);
    s->phi[i] = 0.25 * p[i - 1] + 0.5 * p[i] + 0.25 * p[i + 1];
  }
  s->markers.row(1).array() +=
      (impl_->reference_fs_area + impl_->pumped_volume_m2 - areaUnder(s->markers)) /
      impl_->cfg.breadth_m;
  ++impl_->events.recoveries;
  if (impl_->events.first_event_time_s < 0) impl_->events.first_event_time_s = t;
  enforceConstraints(s, t);
  regridPolyline(s);
}

}  // namespace svs
