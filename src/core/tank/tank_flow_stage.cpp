// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// TankFlow's BEM stage, TankFlowImpl: geometry → assembly → factorisation → Φ solve → rates,
// and the Φ_t problems for the loads. Equations (T·) are those of docs/tank_flow.md.
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "sloshing_vessel_sim/core/bem/quadrature.hpp"
#include "sloshing_vessel_sim/core/tank/linear_sloshing.hpp"
#include "tank_flow_impl.hpp"

namespace svs {

namespace {

// Outward normal of a curve at node k: the curve normal (t_z, −t_y).
Eigen::Vector2d nodeNormal(const BsplineCurve& c, int k) {
  return c.outwardNormal(c.nodeParameters()[k]);
}

int nodesFor(double length, double spacing, int minimum) {
  return std::max(minimum, static_cast<int>(std::lround(length / spacing)) + 1);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Construction: topology and node counts
// ---------------------------------------------------------------------------------------------

std::vector<BoundarySegmentSpec> TankFlowImpl::buildSegments(const TankConfig& c,
                                                             TankSegments* ids) {
  const TankNumerics& num = c.numerics;
  const double l = c.breadth_m;
  const double ds = l / (num.free_surface_nodes - 1) * num.wall_spacing_factor;
  const ChamferConfig& ch = c.lower_chamfer;
  std::vector<BoundarySegmentSpec> segs;
  const auto add = [&segs](int n, BoundaryCondition bc, const char* name) {
    segs.push_back({n, bc, name});
    return static_cast<int>(segs.size()) - 1;
  };
  const int wall_nodes = nodesFor(c.fill_depth_m - c.sideWallBottom(), ds, num.min_wall_nodes);
  const double chamfer_len = std::hypot(ch.width_m, ch.height_m);
  ids->bottom = add(nodesFor(l - 2 * ch.width_m, ds, num.min_wall_nodes),
                    BoundaryCondition::kNeumann, "bottom");
  ids->chamfer_pos = ch.present() ? add(nodesFor(chamfer_len, ds, 3), BoundaryCondition::kNeumann,
                                        "lower chamfer +y")
                                  : -1;
  ids->wall_pos = add(wall_nodes, BoundaryCondition::kNeumann, "wall +y");
  ids->free_surface = add(num.free_surface_nodes, BoundaryCondition::kDirichlet, "free surface");
  ids->wall_neg = add(wall_nodes, BoundaryCondition::kNeumann, "wall -y");
  ids->chamfer_neg = ch.present() ? add(nodesFor(chamfer_len, ds, 3), BoundaryCondition::kNeumann,
                                        "lower chamfer -y")
                                  : -1;
  ids->walls.clear();
  for (int s = 0; s < static_cast<int>(segs.size()); ++s)
    if (s != ids->free_surface) ids->walls.push_back(s);
  return segs;
}

static LaplaceBemConfig bemConfigFor(const TankConfig& c) {
  LaplaceBemConfig b;
  b.curve.order = c.numerics.bspline_order;
  b.compute_residual = false;  // hot path: the residual costs O(N²) per solve
  return b;
}

static const TankConfig& validated(const TankConfig& c, double g) {
  ConfigErrors e;
  c.validate("tank", e);
  e.requireInRange("gravity", g, 1.0, 30.0, "m/s^2");
  e.throwIfAny();
  return c;
}

TankFlowImpl::TankFlowImpl(const TankConfig& c, double gravity_m_s2)
    : cfg(validated(c, gravity_m_s2)),
      g(gravity_m_s2),
      model(bemConfigFor(cfg), buildSegments(cfg, &seg)),
      mesh(makeBoundaryMesh(model)),
      data(model) {
  n_fs = cfg.numerics.free_surface_nodes;
  // Bernoulli constant: heights are measured from the calm free surface at rest, so Φ has no
  // secular drift −g Z t (the pressure is unchanged: p = 0 on the free surface either way).
  z_ref = cfg.position_B.y() + cfg.fill_depth_m;
  bottom_length_m = cfg.breadth_m - 2.0 * cfg.lower_chamfer.width_m;
  const int np = model.numPhi(), nq = model.numQ();
  phi.setZero(np);
  q.setZero(nq);
  phit.setZero(np);
  qt.setZero(nq);
  for (int k = 0; k < 3; ++k) {
    phit_mode[k].setZero(np);
    qt_mode[k].setZero(nq);
  }
  grad_fs.setZero(2, n_fs);
  grad_wall.setZero(2, nq);
  x_wall.setZero(2, nq);
  n_wall.setZero(2, nq);
  w_area.setZero(nq);
  w_fy.setZero(nq);
  w_fz.setZero(nq);
  w_mx.setZero(nq);
  p_d.setZero(nq);
  q_d.setZero(nq);
  pressure.setZero(nq);
  p0_wall.setZero(nq);
  p_work.setZero(nq);
  for (int m = 0; m < 3; ++m) pm_wall[m].setZero(nq);
  const int nmax = model.maxNodesPerSegment();
  dphids.setZero(nmax);
  nodal.setZero(nmax);
  coef.setZero(4, nmax);
  line_nodes.setZero(2, nmax);
  fs_nodes.setZero(2, n_fs);
  absorber_nu.setZero(n_fs);
  absorber_phit.setZero(n_fs);
  switch (cfg.dissipation) {
    case DissipationMode::kNone:
      mu = 0.0;
      break;
    case DissipationMode::kMu:
      mu = cfg.mu_s_m;
      break;
    case DissipationMode::kDampingRatio:
      mu = porousWallCoefficientForDampingRatio(cfg.damping_ratio, cfg.breadth_m, cfg.fill_depth_m,
                                                g);
      // The formula is exact for a rectangle only: calibrate a chamfered tank by free decay.
      if ((cfg.lower_chamfer.present() || cfg.upper_chamfer.present()) && cfg.damping_ratio > 0)
        mu = calibratePorousCoefficient(cfg, g, mu);
      break;
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry stage
// ---------------------------------------------------------------------------------------------

void TankFlowImpl::setLine(int s, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int n = model.numNodes(s);
  auto nodes = line_nodes.leftCols(n);  // preallocated for the largest segment
  for (int k = 0; k < n; ++k) nodes.col(k) = a + (b - a) * (static_cast<double>(k) / (n - 1));
  mesh.setSegmentNodes(s, nodes);
}

void TankFlowImpl::layout(const TankState& st) {
  last_valid = false;  // the mesh is no longer the last evaluate()'s
  const double l = cfg.breadth_m, half = 0.5 * l;
  const ChamferConfig& ch = cfg.lower_chamfer;
  const double zb = cfg.sideWallBottom();
  const Eigen::Vector2d bl(-half + ch.width_m, 0.0), br(half - ch.width_m, 0.0);
  const Eigen::Vector2d wr(half, zb), wl(-half, zb);
  for (int k = 0; k < n_fs; ++k) fs_nodes.col(k) = st.markers.col(n_fs - 1 - k);
  fs_nodes.col(0).x() = half;  // contact points exactly on the walls
  fs_nodes.col(n_fs - 1).x() = -half;
  last_clipped = sanitiseFreeSurface();
  if (last_clipped) ++events.stage_clip;
  const Eigen::Vector2d cr = fs_nodes.col(0), cl = fs_nodes.col(n_fs - 1);
  setLine(seg.bottom, bl, br);
  if (seg.chamfer_pos >= 0) setLine(seg.chamfer_pos, br, wr);
  setLine(seg.wall_pos, wr, cr);
  mesh.setSegmentNodes(seg.free_surface, fs_nodes);
  setLine(seg.wall_neg, cl, wl);
  if (seg.chamfer_neg >= 0) setLine(seg.chamfer_neg, wl, bl);
}

bool TankFlowImpl::sanitiseFreeSurface() {
  // An RK stage may carry markers slightly outside the tank or out of order in violent flow
  // (beyond potential flow; the step's constraint repair counts and fixes the state). The
  // boundary given to the BEM must stay a simple closed curve, so the stage geometry — not
  // the state — is clipped into the tank: inside the walls, below the roof, above the
  // bottom, and strictly decreasing in y (BEM order runs from +y to −y).
  const double half = 0.5 * cfg.breadth_m;
  const double inset = 0.3 * cfg.breadth_m / (n_fs - 1), min_gap = 1e-3 * inset;
  const double margin = 1e-3 * cfg.height_m;
  const double z_lo = cfg.sideWallBottom() + margin, z_hi = cfg.height_m - margin;
  bool clipped = false;
  for (int k = 0; k < n_fs; ++k) {
    double& y = fs_nodes(0, k);
    double& z = fs_nodes(1, k);
    const double z_top = (k == 0 || k == n_fs - 1) ? cfg.sideWallTop() - margin : z_hi;
    if (k > 0 && k < n_fs - 1) {
      // Room is always left for the remaining nodes: y_k >= −l/2 + (n−1−k)·min_gap.
      const double y_max = std::min(half - inset, fs_nodes(0, k - 1) - min_gap);
      const double y_min = std::min(-half + inset, y_max);
      const double y_floor = -half + (n_fs - 1 - k) * min_gap;
      if (y > y_max || y < y_min) {
        y = std::max(std::clamp(y, y_min, y_max), y_floor);
        clipped = true;
      }
    }
    if (z > z_top || z < z_lo) {
      z = std::clamp(z, z_lo, z_top);
      clipped = true;
    }
  }
  return clipped;
}

void TankFlowImpl::wallWeights(const TankFrame& frame) {
  // Per wall node i: ∫ L_i ds, ∫ L_i n_y ds, ∫ L_i n_z ds, ∫ L_i (r_B × n) ds, with L_i the
  // cardinal functions of the segment's B-spline (the same representation the BEM uses).
  const QuadratureRule& gl = gaussLegendre(6);
  BsplineBasisValues b;
  for (int s : seg.walls) {
    const BsplineCurve& c = mesh.curve(s);
    const int n = c.numNodes(), off = model.qOffset(s);
    coef.setZero();
    for (int e = 0; e < c.numSpans(); ++e) {
      const double u0 = c.spanBegin(e), u1 = c.spanEnd(e);
      for (int gp = 0; gp < gl.size(); ++gp) {
        const double u = u0 + (u1 - u0) * gl.nodes[gp];
        c.basisInSpan(e, u, 0, &b);
        const Eigen::Vector2d x = c.point(u), nrm = c.outwardNormal(u);
        const double jw = gl.weights[gp] * (u1 - u0) * c.derivative(u).norm();
        const Eigen::Vector2d rb = frame.bodyPoint(x);
        const double f[4] = {1.0, nrm.x(), nrm.y(), rb.x() * nrm.y() - rb.y() * nrm.x()};
        for (int j = 0; j < b.count; ++j)
          for (int r = 0; r < 4; ++r) coef(r, b.first + j) += jw * f[r] * b.d[0][j];
      }
    }
    // Node weights = Cᵀ (coefficient weights).
    const Eigen::MatrixXd& C = c.cardinalMatrix();
    for (int i = 0; i < n; ++i) {
      w_area[off + i] = coef.row(0).head(n).dot(C.col(i));
      w_fy[off + i] = coef.row(1).head(n).dot(C.col(i));
      w_fz[off + i] = coef.row(2).head(n).dot(C.col(i));
      w_mx[off + i] = coef.row(3).head(n).dot(C.col(i));
      x_wall.col(off + i) = c.nodes().col(i);
      n_wall.col(off + i) = nodeNormal(c, i);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Φ problem and rates (T5)–(T7)
// ---------------------------------------------------------------------------------------------

bool TankFlowImpl::sameAsLastEvaluate(const TankState& st, const TankFrame& frame) const {
  const EvaluateInputs& l = last_inputs;
  return last_valid && l.markers == st.markers && l.phi == st.phi && l.p_d == p_d &&
         l.absorber_nu == absorber_nu && l.frame.samePoseAndVelocity(frame) &&
         l.inflow_m2_s == inflow_m2_s && l.inflow_dt_s == inflow_dt_s &&
         l.liquid_volume == liquidVolume();
}

void TankFlowImpl::evaluate(const TankState& st, const TankFrame& frame, TankStateRate* rate) {
  if (sameAsLastEvaluate(st, frame)) {
    *rate = last_rate;  // same inputs, same (deterministic) results, which are still in place
    if (last_clipped) ++events.stage_clip;
    evaluated = true;
    return;
  }
  layout(st);
  assembleInfluenceMatrices(model, mesh, &data);
  const BemFactorisationReport fr = factoriseSystem(model, &data);
  if (!fr.ok) throw std::runtime_error(std::string("tank BEM factorisation failed: ") + fr.message);
  wallWeights(frame);

  // Porous-wall leakage q_d = (μ/ρ)(p_d − p̄_d) from the last stage's p_d (lagged one stage,
  // docs/tank_flow.md §Dissipation); the mean uses this geometry's weights, so ∫ q_d dS = 0.
  // A failed attempt may have left a non-finite p_d behind (its last stage's pressure): the
  // redone step starts without leakage for one stage rather than fail on it again.
  if (mu > 0.0 && !p_d.allFinite()) p_d.setZero();
  if (mu > 0.0) {
    double area = 0.0, mean = 0.0;
    for (int s : seg.walls)
      for (int k = 0; k < model.numNodes(s); ++k) {
        const int i = model.qIndex(s, k);
        area += w_area[i];
        mean += w_area[i] * p_d[i];
      }
    mean /= area;
    for (int s : seg.walls)
      for (int k = 0; k < model.numNodes(s); ++k) {
        const int i = model.qIndex(s, k);
        q_d[i] = mu / cfg.liquid_density_kg_m3 * (p_d[i] - mean);
      }
  }

  for (int k = 0; k < n_fs; ++k) phi[model.phiIndex(seg.free_surface, k)] = st.phi[n_fs - 1 - k];
  for (int s : seg.walls)
    for (int k = 0; k < model.numNodes(s); ++k) {
      const int i = model.qIndex(s, k);
      q[i] = frame.velocity(x_wall.col(i)).dot(n_wall.col(i)) + q_d[i];  // (T5)
      // Ballast pump: a uniform inflow through the bottom, ∫ q dS = −Q over the bottom.
      if (s == seg.bottom && inflow_m2_s != 0.0) q[i] -= inflow_m2_s / bottom_length_m;
    }
  const BemSolveReport sr = solveBoundaryValues(model, &data, phi, q);
  if (!sr.ok) throw std::runtime_error(std::string("tank BEM solve failed: ") + sr.message);

  // Free-surface gradient ∇Φ = Φ_s t + Φ_n n at the nodes (BEM order: +y wall → −y wall).
  const BsplineCurve& fc = mesh.curve(seg.free_surface);
  for (int k = 0; k < n_fs; ++k) nodal[k] = phi[model.phiIndex(seg.free_surface, k)];
  dphids.head(n_fs).noalias() = fc.nodeArcDerivativeMatrix() * nodal.head(n_fs);
  rate->markers.resize(2, n_fs);
  rate->phi.resize(n_fs);
  rate->absorbed_power = 0.0;
  for (int k = 0; k < n_fs; ++k) {
    const double u = fc.nodeParameters()[k];
    const Eigen::Vector2d t = fc.unitTangent(u), nrm(t.y(), -t.x());
    const Eigen::Vector2d grad = dphids[k] * t + q[model.qIndex(seg.free_surface, k)] * nrm;
    const int i = n_fs - 1 - k;
    const Eigen::Vector2d x = fs_nodes.col(k), ve = frame.velocity(x);
    Eigen::Vector2d w = grad - ve;             // (T6)
    if (i == 0 || i == n_fs - 1) w.x() = 0.0;  // contact points slide on the walls
    // Impact on the roof / top of a side wall (beyond potential flow): a marker at the
    // ceiling cannot move further up, nor an interior one at a wall further into it (an
    // inelastic, local clip of the Lagrangian velocity; the state repair counts the contact).
    const bool contact = i == 0 || i == n_fs - 1;
    const double ceiling = contact ? cfg.sideWallTop() : cfg.height_m;
    if (x.y() >= ceiling - 2e-3 * cfg.height_m && w.y() > 0.0) w.y() = 0.0;
    if (!contact && std::abs(x.x()) >= 0.5 * cfg.breadth_m - 0.3 * cfg.breadth_m / (n_fs - 1) &&
        w.x() * x.x() > 0.0)
      w.x() = 0.0;
    rate->markers.col(i) = w;
    // Breaking absorber: the surface pressure p_a = ρ ν φ_n enters (T7) as −p_a/ρ and removes
    // ρ ν φ_n² per unit surface (lumped node weights: half the adjacent node spacings).
    const double phin = q[model.qIndex(seg.free_surface, k)];
    absorber_phit[i] = -absorber_nu[i] * phin;
    if (absorber_nu[i] > 0.0) {
      const double ds = 0.5 * ((k > 0 ? (fs_nodes.col(k) - fs_nodes.col(k - 1)).norm() : 0.0) +
                               (k + 1 < n_fs ? (fs_nodes.col(k + 1) - fs_nodes.col(k)).norm() : 0.0));
      rate->absorbed_power += cfg.liquid_density_kg_m3 * absorber_nu[i] * phin * phin * ds;
    }
    rate->phi[i] = ve.dot(grad) - 0.5 * grad.squaredNorm() - g * (frame.earthHeight(x) - z_ref) +
                   absorber_phit[i] + w.dot(grad);  // (T7)
    grad_fs.col(i) = grad;
  }

  // Wall gradients (for the pressure): tangential derivative of the wall Φ + the normal flux.
  for (int s : seg.walls) {
    const BsplineCurve& c = mesh.curve(s);
    const int n = c.numNodes();
    for (int k = 0; k < n; ++k) nodal[k] = phi[model.phiIndex(s, k)];
    dphids.head(n).noalias() = c.nodeArcDerivativeMatrix() * nodal.head(n);
    for (int k = 0; k < n; ++k) {
      const int i = model.qIndex(s, k);
      const Eigen::Vector2d t = c.unitTangent(c.nodeParameters()[k]);
      grad_wall.col(i) = dphids[k] * t + q[i] * n_wall.col(i);
    }
  }
  checkStageEnergy(frame);
  checkStageVolume();
  evaluated = true;
  last_inputs.markers = st.markers;
  last_inputs.phi = st.phi;
  last_inputs.p_d = p_d;
  last_inputs.absorber_nu = absorber_nu;
  last_inputs.frame = frame;
  last_inputs.inflow_m2_s = inflow_m2_s;
  last_inputs.inflow_dt_s = inflow_dt_s;
  last_inputs.liquid_volume = liquidVolume();
  last_rate = *rate;
  last_valid = true;
}

void TankFlowImpl::checkStageEnergy(const TankFrame& frame) const {
  // A stage can solve and still be unphysical (a diverging step accepted with 10⁴–10⁶ J/m and
  // 10⁶ N/m on the hull): its kinetic energy relative to the tank, ½ρ∮ΦΦ_n − ½m|V_e|²
  // (node trapezoid, O(N), ample for a factor-2 test), must stay below 2 m g H, twice what the
  // liquid gains falling the whole tank height. Beyond it the stage fails like a BEM failure.
  double ke = 0.0;
  for (int s = 0; s < model.numSegments(); ++s) {
    const Eigen::Matrix2Xd& x = mesh.curve(s).nodes();
    for (int k = 0; k + 1 < model.numNodes(s); ++k) {
      const double ds = (x.col(k + 1) - x.col(k)).norm();
      ke += 0.25 * ds *
            (phi[model.phiIndex(s, k)] * q[model.qIndex(s, k)] +
             phi[model.phiIndex(s, k + 1)] * q[model.qIndex(s, k + 1)]);
    }
  }
  const double mass = cfg.liquid_density_kg_m3 * liquidVolume();
  const double relative = cfg.liquid_density_kg_m3 * ke -
                          0.5 * mass * frame.velocity(Eigen::Vector2d::Zero()).squaredNorm();
  const double limit = 2.0 * mass * g * cfg.height_m;
  if (!(relative <= limit) && initial_volume > 0.0) {
    std::ostringstream msg;
    msg << std::setprecision(4) << "tank '" << cfg.name
        << "': the liquid's kinetic energy relative to the tank, " << relative
        << " J/m, is above twice its weight times the tank height (" << limit
        << " J/m): not a physical solution";
    throw std::runtime_error(msg.str());
  }
}

void TankFlowImpl::checkStageVolume() const {
  // The kinematic condition keeps the volume to the discretisation's error (below 1e-3 of the
  // liquid in every run that needs no repair, docs/robustness.md); a stage that solves on a
  // folding surface can still enclose a few per cent more or less liquid (3.8 % one stage before
  // a failure in the issue-13 fill runs), and its pressure then loads the hull with liquid that
  // is not there. The area of the node polygon (exact for the straight walls, within ~1e-3 of
  // the B-spline area for the steepest resolved wave) against initial + pumped, which a stage of
  // a pumped step may exceed by what the pump delivers within the step (up to Q·dt).
  const double expected = liquidVolume();
  if (!(expected > 0.0)) return;
  double twice_area = 0.0;
  for (int s = 0; s < model.numSegments(); ++s) {
    const Eigen::Matrix2Xd& x = mesh.curve(s).nodes();
    for (int k = 0; k + 1 < x.cols(); ++k)
      twice_area += x(0, k) * x(1, k + 1) - x(0, k + 1) * x(1, k);
  }
  const double in_step = inflow_m2_s * inflow_dt_s;
  const double area = 0.5 * std::abs(twice_area);
  const double nearest = std::clamp(area, expected + std::min(0.0, in_step),
                                    expected + std::max(0.0, in_step));
  const double error = (area - nearest) / expected;
  if (std::abs(error) <= cfg.numerics.volume_tolerance) return;
  std::ostringstream msg;
  msg << std::setprecision(4) << "tank '" << cfg.name << "': the stage's liquid volume, "
      << area << " m^2/m, is " << 100.0 * error << " % off the liquid's " << nearest
      << " m^2/m (numerics.volume_tolerance "
      << 100.0 * cfg.numerics.volume_tolerance << " %): not a physical solution";
  throw std::runtime_error(msg.str());
}

void TankFlow::checkLiquidLoad(const TankFrame& frame, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& f) const {
  // A stage can pass the kinetic-energy and volume checks and still hand the body an
  // unphysical load: in violent runs (docs/robustness.md) a step whose stages stayed below 2 m g H
  // gave the hull 14 rad/s, and a forced tank recovered past its volume check gave 2.4e6 N/m
  // (interFoam's largest, slams included: 6592). The bound g + |a_T| + |α̈| R (R the farthest
  // tank corner from the body origin): the violent forced cases of docs/openfoam_comparison.md
  // peak at 0.62 of it in interFoam and 0.2-0.3 in the BEM's smooth flow (one roof-clip spike at
  // 0.92 in the 4 cm case); the garbage states carried 3 to 30 times it.
  const TankConfig& c = impl_->cfg;
  const double g = impl_->g, m = c.liquid_density_kg_m3 * liquidVolume();
  const double radius = c.position_B.norm() + std::hypot(0.5 * c.breadth_m, c.height_m);
  const double acc =
      g + frame.acceleration(Eigen::Vector2d::Zero()).norm() + std::abs(a[2]) * radius;
  const double force = std::hypot(f[0], f[1] + m * g), force_limit = m * std::min(acc, 2.0 * g);
  const double moment_limit = force_limit * radius;
  if (force <= force_limit && std::abs(f[2]) <= moment_limit) return;
  std::ostringstream msg;
  msg << std::setprecision(4) << "tank '" << c.name << "': the liquid's load beyond its weight, "
      << force << " N/m and " << std::abs(f[2]) << " N m/m, is above its mass times g + the "
      << "tank's acceleration (" << force_limit << " N/m, " << moment_limit
      << " N m/m): not a physical solution";
  throw std::runtime_error(msg.str());
}

// ---------------------------------------------------------------------------------------------
// Φ_t problems and loads (T4), (T8)
// ---------------------------------------------------------------------------------------------

void TankFlowImpl::freeSurfacePhiT(const TankFrame& frame, Eigen::VectorXd* phit_out) const {
  // Dirichlet data of every Φ_t problem, from p = p_a (the breaking absorber's pressure, 0
  // elsewhere) in (T4); independent of the body accelerations.
  for (int k = 0; k < n_fs; ++k) {
    const int i = n_fs - 1 - k;
    const Eigen::Vector2d x = fs_nodes.col(k), grad = grad_fs.col(i);
    (*phit_out)[model.phiIndex(seg.free_surface, k)] =
        frame.velocity(x).dot(grad) - 0.5 * grad.squaredNorm() -
        g * (frame.earthHeight(x) - z_ref) + absorber_phit[i];
  }
}

void TankFlowImpl::wallPressureFromPhiT(const TankFrame& frame, const Eigen::VectorXd& phit_in,
                                        Eigen::VectorXd* p_out) const {
  const double rho = cfg.liquid_density_kg_m3;
  for (int s : seg.walls)
    for (int k = 0; k < model.numNodes(s); ++k) {
      const int i = model.qIndex(s, k);
      const Eigen::Vector2d x = x_wall.col(i), grad = grad_wall.col(i);
      (*p_out)[i] = -rho * (phit_in[model.phiIndex(s, k)] - frame.velocity(x).dot(grad) +
                            0.5 * grad.squaredNorm() + g * (frame.earthHeight(x) - z_ref));  // (T4)
    }
}

Eigen::Vector3d TankFlowImpl::integrateWallPressure(const TankFrame& frame,
                                                    const Eigen::VectorXd& p_nodes) const {
  // (T8) in body axes, then the force to earth axes (the moment about o is frame-free).
  Eigen::Vector3d fb = Eigen::Vector3d::Zero();
  for (int s : seg.walls)
    for (int k = 0; k < model.numNodes(s); ++k) {
      const int i = model.qIndex(s, k);
      fb += p_nodes[i] * Eigen::Vector3d(w_fy[i], w_fz[i], w_mx[i]);
    }
  const Eigen::Vector2d fe = frame.toEarth(fb.head<2>());
  return Eigen::Vector3d(fe.x(), fe.y(), fb.z());
}

void TankFlowImpl::storePressure(const TankFrame& frame, const Eigen::VectorXd& p_nodes) {
  const double rho = cfg.liquid_density_kg_m3;
  // The power of the walls on the liquid (docs/tank_flow.md §Energy budget), with the nodes'
  // area weights: the pressure's work −∫ p ∂Φ/∂n dS (n out of the liquid) and, where liquid
  // crosses the wall (porous leakage q_d, pump inflow: ∂Φ/∂n − V_e·n), the energy it carries,
  // −ρ∫ (½|∇Φ|² + g Z)(∂Φ/∂n − V_e·n) dS.
  wall_power_W_m = 0.0;
  for (int s : seg.walls)
    for (int k = 0; k < model.numNodes(s); ++k) {
      const int i = model.qIndex(s, k);
      const Eigen::Vector2d x = x_wall.col(i);
      pressure[i] = p_nodes[i];
      const double crossing = q[i] - frame.velocity(x).dot(n_wall.col(i));
      wall_power_W_m -=
          (p_nodes[i] * q[i] +
           rho * (0.5 * grad_wall.col(i).squaredNorm() + g * frame.earthHeight(x)) * crossing) *
          w_area[i];
      // Hydrodynamic part, for the next stage's porous leakage.
      p_d[i] = p_nodes[i] + rho * g * (frame.earthHeight(x_wall.col(i)) - z_ref);
    }
}

AffineLoad TankFlowImpl::loads(const TankFrame& frame) {
  if (!evaluated) throw std::logic_error("TankFlow::loads called before evaluate");
  // Mode decomposition: Φ_t = Φ_t⁽⁰⁾ + Σ a_m Φ_t⁽ᵐ⁾. Φ_t⁽⁰⁾: Dirichlet from p = 0, Neumann from
  // (T2) at zero body acceleration; Φ_t⁽ᵐ⁾: zero Dirichlet, Neumann ∂(dV_e/dt)/∂a_m · n. The
  // rate of the porous leakage, ∂q_d/∂t, is neglected (docs/tank_flow.md §Dissipation).
  freeSurfacePhiT(frame, &phit);
  for (int m = 0; m < 3; ++m)
    for (int k = 0; k < n_fs; ++k) phit_mode[m][model.phiIndex(seg.free_surface, k)] = 0.0;
  const Eigen::Vector2d a_vel = frame.accelerationAtZeroBodyAcceleration();
  for (int s : seg.walls)
    for (int k = 0; k < model.numNodes(s); ++k) {
      const int i = model.qIndex(s, k);
      qt[i] = a_vel.dot(n_wall.col(i));
      for (int m = 0; m < 3; ++m)
        qt_mode[m][i] = frame.accelerationMode(m, x_wall.col(i)).dot(n_wall.col(i));
    }
  solveBoundaryValues(model, &data, phit, qt);
  for (int m = 0; m < 3; ++m) solveBoundaryValues(model, &data, phit_mode[m], qt_mode[m]);

  AffineLoad out;
  wallPressureFromPhiT(frame, phit, &p0_wall);
  out.f0 = integrateWallPressure(frame, p0_wall);
  for (int m = 0; m < 3; ++m) {
    for (int s : seg.walls)
      for (int k = 0; k < model.numNodes(s); ++k)
        pm_wall[m][model.qIndex(s, k)] =
            -cfg.liquid_density_kg_m3 * phit_mode[m][model.phiIndex(s, k)];
    out.df_da.col(m) = integrateWallPressure(frame, pm_wall[m]);
  }
  commitAcceleration(frame, frame.bodyAccelerations());
  return out;
}

void TankFlowImpl::commitAcceleration(const TankFrame& frame, const Eigen::Vector3d& a) {
  p_work = p0_wall + a[0] * pm_wall[0] + a[1] * pm_wall[1] + a[2] * pm_wall[2];
  storePressure(frame, p_work);
}

Eigen::Vector3d TankFlowImpl::loadsAt(const TankFrame& frame) {
  if (!evaluated) throw std::logic_error("TankFlow::loadsAt called before evaluate");
  // One Φ_t problem with the full wall acceleration (T2) at the frame's body accelerations:
  // the ISITIMFB iteration's solve.
  freeSurfacePhiT(frame, &phit);
  for (int s : seg.walls)
    for (int k = 0; k < model.numNodes(s); ++k) {
      const int i = model.qIndex(s, k);
      qt[i] = frame.acceleration(x_wall.col(i)).dot(n_wall.col(i));
    }
  solveBoundaryValues(model, &data, phit, qt);
  wallPressureFromPhiT(frame, phit, &p_work);
  storePressure(frame, p_work);
  return integrateWallPressure(frame, p_work);
}

}  // namespace svs
