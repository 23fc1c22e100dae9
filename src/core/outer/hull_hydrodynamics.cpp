// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>
#include <utility>

#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/hull/wetted_surface.hpp"

namespace svs {
namespace {

// n·(g_y, g_z) per point for unit normals (2 × N) and a vector field's components.
Eigen::VectorXd normalComponent(const Eigen::Matrix2Xd& normals, const Eigen::VectorXd& gy,
                                const Eigen::VectorXd& gz) {
  return normals.row(0).transpose().cwiseProduct(gy) + normals.row(1).transpose().cwiseProduct(gz);
}

const HullHydrodynamicsConfig& validated(const HullHydrodynamicsConfig& c) {
  ConfigErrors e;
  c.validate("outer_flow", e);
  e.throwIfAny();
  return c;
}

}  // namespace

namespace {
WettedSurface uprightWettedSurface(const HullSection& hull) {
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d::Zero());
  if (!w.ok())
    throw ConfigError({"body.hull: the upright section must cut the calm waterline exactly "
                       "twice (" + std::string(wettedStatusName(w.status)) + ": " + w.message +
                       ")"});
  return w;
}

double polylineLength(const Eigen::Matrix2Xd& c) {
  double length = 0.0;
  for (Eigen::Index i = 0; i + 1 < c.cols(); ++i) length += (c.col(i + 1) - c.col(i)).norm();
  return length;
}
}  // namespace

double uprightWettedLength(const HullSection& hull) {
  return polylineLength(uprightWettedSurface(hull).contour_E());
}

std::vector<Eigen::Vector2d> meanContour(const HullSection& hull, const OuterFlowConfig& cfg) {
  const WettedSurface w = uprightWettedSurface(hull);
  Eigen::Matrix2Xd c = w.contour_E();
  // A finely sampled outline (bilge arcs, offsets) would give one panel per outline chord:
  // resample it to the panel length, keeping the corners (clustered towards them and the
  // waterline). An outline of corners only is split by makeOuterPanels as it is.
  WettedMeshOptions opt;
  const double length = polylineLength(c);
  opt.num_nodes = std::max(3, static_cast<int>(std::ceil(length / cfg.max_panel_length_m)) + 1);
  opt.clustering = cfg.panel_clustering > 0.0 ? NodeClustering::kCosine : NodeClustering::kUniform;
  opt.max_turn_rad = cfg.max_panel_turn_rad;
  WettedMesh mesh;
  try {
    mesh = resampleWettedContour(w, opt);
  } catch (const std::invalid_argument&) {
    opt.num_nodes = static_cast<int>(c.cols()) + 2;  // more corners than the panel budget
    mesh = resampleWettedContour(w, opt);
  }
  if (static_cast<Eigen::Index>(mesh.corner_nodes.size()) < c.cols()) c = mesh.nodes_E;
  std::vector<Eigen::Vector2d> out;
  for (Eigen::Index i = 0; i < c.cols(); ++i) out.emplace_back(c.col(i));
  out.front().y() = 0.0;  // waterline points exactly on z = 0
  out.back().y() = 0.0;
  return out;
}

namespace {

// The hull outline walked clockwise (fluid on the left, the wetted contour's direction) as a
// closed polyline with cumulative arclength.
struct OutlineWalk {
  std::vector<Eigen::Vector2d> p;  // body frame, p[n] == p[0]
  std::vector<double> s;           // arclength at p[k]
  double length = 0.0;
  explicit OutlineWalk(const HullSection& hull) {
    const Eigen::Matrix2Xd& o = hull.outline_B();
    const Eigen::Index n = o.cols();
    for (Eigen::Index k = 0; k <= n; ++k) p.emplace_back(o.col((n - k) % n));
    s.assign(p.size(), 0.0);
    for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + (p[k] - p[k - 1]).norm();
    length = s.back();
  }
  // Arclength of the point of the outline nearest to x.
  double project(const Eigen::Vector2d& x) const {
    double best = 1e300, at = 0.0;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const Eigen::Vector2d d = p[k + 1] - p[k];
      const double l2 = d.squaredNorm();
      if (l2 == 0.0) continue;
      const double u = std::clamp((x - p[k]).dot(d) / l2, 0.0, 1.0);
      const double dist = (p[k] + u * d - x).squaredNorm();
      if (dist < best) best = dist, at = s[k] + u * std::sqrt(l2);
    }
    return at;
  }
  Eigen::Vector2d point(double sigma) const {
    sigma = std::fmod(std::fmod(sigma, length) + length, length);
    const auto it = std::upper_bound(s.begin(), s.end(), sigma);
    const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin() - 1, 0)), p.size() - 2);
    const double seg = s[k + 1] - s[k];
    return seg > 0.0 ? Eigen::Vector2d(p[k] + (sigma - s[k]) / seg * (p[k + 1] - p[k])) : p[k];
  }
  // Arclengths of the corners (turning > 20°).
  std::vector<double> corners() const {
    std::vector<double> c;
    const std::size_t n = p.size() - 1;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d a = p[k] - p[(k + n - 1) % n], b = p[k + 1] - p[k];
      if (a.norm() == 0.0 || b.norm() == 0.0) continue;
      const double turn = std::atan2(std::abs(cross2(a, b)), a.dot(b));
      if (turn > 20.0 * kPi / 180.0) c.push_back(s[k]);
    }
    return c;
  }
};

// σ unwrapped to the representative in [ref − L/2, ref + L/2).
double unwrapNear(double sigma, double ref, double length) {
  return sigma + length * std::round((ref - sigma) / length);
}

}  // namespace

OuterPanels panelsAtPose(const HullSection& hull, const OuterPanels& mean,
                         const Eigen::Vector3d& q) {
  const OutlineWalk walk(hull);
  const double L = walk.length;
  const int np = mean.size();
  // Mean nodes (q = 0: earth = body frame) as increasing arclengths from the first waterline.
  std::vector<double> sigma(static_cast<std::size_t>(np) + 1);
  for (int j = 0; j <= np; ++j) {
    const Eigen::Vector2d x = j < np ? mean.start_E.col(j) : mean.end_E.col(np - 1);
    sigma[static_cast<std::size_t>(j)] = walk.project(x);
    if (j > 0) sigma[j] = unwrapNear(sigma[j], sigma[j - 1], L);
  }
  const WettedSurface w = computeWettedSurface(hull, q);
  if (!w.ok())
    throw std::invalid_argument("panelsAtPose: the wetted surface at pose (" + formatValue(q[0]) +
                                ", " + formatValue(q[1]) + ", " + formatValue(q[2]) +
                                ") is not one piece cutting z = 0 twice: " + w.message);
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  auto toBody = [&](const Eigen::Vector2d& x) {
    const Eigen::Vector2d d = x - q.head<2>();
    return Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const double first =
      unwrapNear(walk.project(toBody(w.firstWaterlinePoint_E())), sigma.front(), L);
  const double last =
      unwrapNear(walk.project(toBody(w.lastWaterlinePoint_E())), sigma.back(), L);
  // Knots: the waterline points and the corners strictly inside both the mean and the posed
  // wetted arcs; a corner inside only one of them is a topology change.
  std::vector<double> knots{sigma.front()}, moved{first};
  for (double corner : walk.corners()) {
    const double k = unwrapNear(corner, 0.5 * (sigma.front() + sigma.back()), L);
    const bool in_mean = k > sigma.front() && k < sigma.back();
    const bool in_pose = k > first && k < last;
    if (in_mean != in_pose)
      throw std::invalid_argument("panelsAtPose: a hull corner enters or leaves the wetted "
                                  "surface at pose (" + formatValue(q[0]) + ", " +
                                  formatValue(q[1]) + ", " + formatValue(q[2]) + ")");
    if (in_mean) knots.push_back(k), moved.push_back(k);
  }
  knots.push_back(sigma.back());
  moved.push_back(last);
  std::vector<std::size_t> order(knots.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin() + 1, order.end() - 1,
            [&](std::size_t a, std::size_t b) { return knots[a] < knots[b]; });
  std::vector<double> kn, mv;
  for (std::size_t i : order) kn.push_back(knots[i]), mv.push_back(moved[i]);
  std::vector<Eigen::Vector2d> nodes_E;
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  for (double sg : sigma) {
    std::size_t k = 0;
    while (k + 2 < kn.size() && sg > kn[k + 1]) ++k;
    const double u = (sg - kn[k]) / (kn[k + 1] - kn[k]);
    nodes_E.push_back(r * walk.point(mv[k] + u * (mv[k + 1] - mv[k])) + q.head<2>());
  }
  nodes_E.front().y() = 0.0;  // the waterline points exactly on z = 0
  nodes_E.back().y() = 0.0;
  return panelsFromNodes(nodes_E, q.head<2>());
}

HullHydrodynamics::HullHydrodynamics(const HullHydrodynamicsConfig& config,
                                     const IncidentWaveField* waves)
    : HullHydrodynamics(config, waves, nullptr) {}

HullHydrodynamics::HullHydrodynamics(const HullHydrodynamicsConfig& config,
                                     const IncidentWaveField* waves,
                                     std::shared_ptr<const OuterFlowModel> model)
    : config_(validated(config)),
      hull_(config_.hull),
      upright_(uprightHydrostatics(hull_)),
      waves_(waves),
      model_(model ? std::move(model)
                   : std::make_shared<OuterFlowModel>(config_.outer,
                                                      meanContour(hull_, config_.outer))),
      stepper_(model_),
      slow_(config_.slow_position_period_s
                ? *config_.slow_position_period_s
                : 40.0 * upright_.froudeTime(config_.outer.gravity_m_s2)) {
  const OuterFlowConfig& mc = model_->config();
  if (mc.time_step_s != config_.outer.time_step_s ||
      mc.memory_length_s != config_.outer.memory_length_s ||
      mc.density_kg_m3 != config_.outer.density_kg_m3)
    throw std::invalid_argument(
        "HullHydrodynamics: the shared outer-flow model was built for another configuration "
        "(time step " + formatValue(mc.time_step_s) + " s, memory " +
        formatValue(mc.memory_length_s) + " s)");
  pressure_options_.density_kg_m3 = config_.outer.density_kg_m3;
  pressure_options_.gravity_m_s2 = config_.outer.gravity_m_s2;
  pressure_options_.gauss_points = config_.froude_krylov_gauss_points;
  const OuterHullElements& p = model_->elements();
  centre_y_ = p.point_E.row(0).transpose();
  centre_z_ = p.point_E.row(1).transpose();
  d_.setZero(p.size());
  second_order_on_ = config_.second_order_loads && model_->panels().size() >= 3;
  carried_on_ =
      second_order_on_ && config_.instantaneous_surface == InstantaneousSurface::kMean;
  if (second_order_on_) {
    const OuterPanels& panels = model_->panels();
    const int n = panels.size();
    phi_s_.setZero(n);
    arc_.resize(n);
    for (int i = 0; i < n; ++i)
      arc_(i) = (i == 0 ? 0.0 : arc_(i - 1) + 0.5 * panels.length_m(i - 1)) +
                0.5 * panels.length_m(i);
    arc_length_ = panels.length_m.sum();
  }
  if (config_.memory_mode == OuterMemoryMode::kExact) {
    exact_.emplace(*model_);
    shadow_.emplace(model_);
  }
}

const HullPressureLoads& HullHydrodynamics::pressureLoads(double t, const Eigen::Vector3d& q) {
  if (t != cached_pressure_t_ || q != cached_pressure_q_) {
    cached_pressure_ = hullPressureLoads(hull_, q, waves_, t, pressure_options_);
    cached_pressure_t_ = t;
    cached_pressure_q_ = q;
  }
  return cached_pressure_;
}

const Eigen::VectorXd& HullHydrodynamics::diffractionData(double t) {
  if (waves_ == nullptr) {
    d_.setZero();
    return d_;
  }
  const double xi = slowAt(t);
  if (t != cached_d_t_ || xi != cached_d_xi_) {
    // ∂φ_S,t/∂n = a·n_k − ∂φ_I,t/∂n on S_0 at the slow position, n out of the fluid.
    shifted_y_ = centre_y_.array() + xi;
    waves_->kinematics(shifted_y_, centre_z_, t, &kin_);
    const OuterHullElements& p = model_->elements();
    d_ = -normalComponent(p.normal_E, kin_.phi_yt, kin_.phi_zt);
    cached_d_t_ = t;
    cached_d_xi_ = xi;
  }
  return d_;
}

void HullHydrodynamics::startSlowPosition(const PlanarMotion& m) {
  if (!slow_.started()) slow_.start(t_start_, m.q[0], m.v[0]);
}

double HullHydrodynamics::fraction(double t) const {
  const double dt = model_->config().time_step_s;
  const double theta = (t - t_start_) / dt;
  if (theta < -1e-9 || theta > 1.0 + 1e-9)
    throw std::logic_error("outer flow evaluated at t = " + formatValue(t) +
                           " s outside the step [" + formatValue(t_start_) + ", " +
                           formatValue(t_start_ + dt) + "] s");
  return std::min(1.0, std::max(0.0, theta));
}

void HullHydrodynamics::beginStep(double t0, double dt) {
  const double model_dt = model_->config().time_step_s;
  if (std::abs(dt - model_dt) > 1e-9 * model_dt)
    throw std::invalid_argument("outer flow: the coupled step " + formatValue(dt) +
                                " s differs from the outer-flow time step " +
                                formatValue(model_dt) + " s (its memory kernels are for that step)");
  if (std::abs(t0 - stepper_.time() - t_origin_) > 1e-6 * model_dt)
    throw std::logic_error("outer flow: step begins at t = " + formatValue(t0) +
                           " s but its memory is at t = " +
                           formatValue(stepper_.time() + t_origin_) + " s");
  t_start_ = t0;
}

const OuterStepSystem* HullHydrodynamics::systemAt(const Eigen::Vector3d& q) {
  if (config_.instantaneous_surface != InstantaneousSurface::kBodyExact) return nullptr;
  if (q != cached_pose_q_) {
    cached_pose_q_ = q;
    cached_pose_d_t_ = -1e300;
    try {
      posed_ = panelsAtPose(hull_, model_->panels(), q);
      posed_system_ = model_->posedStepSystem(posed_, q.head<2>());
      posed_y_ = posed_system_.points_E.row(0).transpose();
      posed_z_ = posed_system_.points_E.row(1).transpose().cwiseMin(0.0);
      cached_pose_ok_ = true;
    } catch (const std::invalid_argument&) {
      cached_pose_ok_ = false;  // topology change: the mean surface for this pose
      ++fallbacks_;
    }
  }
  return cached_pose_ok_ ? &posed_system_ : nullptr;
}

const Eigen::VectorXd* HullHydrodynamics::normalData(double t, const OuterStepSystem* system) {
  if (waves_ == nullptr) return nullptr;
  if (system == nullptr) return &diffractionData(t);
  if (t != cached_pose_d_t_) {
    waves_->kinematics(posed_y_, posed_z_, t, &kin_);
    posed_d_ = -normalComponent(posed_system_.normals_E, kin_.phi_yt, kin_.phi_zt);
    cached_pose_d_t_ = t;
  }
  return &posed_d_;
}

Eigen::Vector3d HullHydrodynamics::loadAt(double t, const PlanarMotion& m) {
  const double theta = fraction(t);
  startSlowPosition(m);
  const OuterStepSystem* system = systemAt(m.q);
  const Eigen::VectorXd* d = normalData(t, system);
  Eigen::Vector3d f =
      stepper_.stageForce(theta, m.a, d, system) + exact_correction_ + second_order_;
  if (carried_on_) {
    // The carried group at this acceleration: x = x₀ + R a, ∂x/∂n = N a + d.
    const StagePanelValues sp = stepper_.stagePanels(theta, d, nullptr);
    Eigen::VectorXd xn = model_->elements().modes * m.a;
    if (d != nullptr) xn += *d;
    f += carriedLoad(sp.phi_t + sp.accel_response * m.a, xn, m.q, slowAt(t));
  }
  return f;
}

AffineLoad HullHydrodynamics::affineLoad(double t, const PlanarMotion& m) {
  const double theta = fraction(t);
  startSlowPosition(m);
  const OuterStepSystem* system = systemAt(m.q);
  const OuterForceSplit s = stepper_.stageSplit(theta, normalData(t, system), system);
  AffineLoad l;
  l.f0 = s.memory_force + exact_correction_ + second_order_;
  l.df_da = -s.added_mass;
  if (carried_on_) {
    const AffineLoad c = carriedAffine(t, m);
    l.f0 += c.f0;
    l.df_da += c.df_da;
  }
  return l;
}

void HullHydrodynamics::endStep(double t1, const PlanarMotion& m) {
  startSlowPosition(m);
  const OuterStepSystem* system = systemAt(m.q);
  const Eigen::VectorXd x_before = second_order_on_ ? stepper_.phiT() : Eigen::VectorXd();
  stepper_.advance(m.a, normalData(t1, system), system);
  const double xi = slow_.at(t1);  // what the step's data used
  if (second_order_on_) {
    phi_s_ += 0.5 * model_->config().time_step_s * (x_before + stepper_.phiT());
    second_order_ = computeSecondOrderLoad(t1, m, xi);
    second_order_report_ = second_order_;
    if (carried_on_)
      second_order_report_ += carriedLoad(stepper_.phiT(), stepper_.normalPhiT(), m.q, xi);
  }
  if (exact_) {
    // The body-exact flow at the completed step: ∂φ_S/∂n = V·n − ∂φ_I/∂n on S(t1); and the
    // same on S_0 by the shadow stepper.
    OuterPanels posed;
    try {
      posed = panelsAtPose(hull_, model_->panels(), m.q);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("outer_flow.memory exact: at t = " + formatValue(t1) +
                               " s the wetted surface cannot follow the body (" + e.what() +
                               "); the exact memory needs one wetted piece with fixed corners");
    }
    const ExactSurface surface = exact_->surfaceAt(posed, m.q);
    const OuterHullElements& at = surface.elements;
    const OuterHullElements& mean = model_->elements();
    Eigen::VectorXd b = at.modes * m.v;
    Eigen::VectorXd b0 = Eigen::VectorXd::Zero(mean.size());
    if (waves_ != nullptr) {
      const Eigen::VectorXd y = at.point_E.row(0).transpose();
      const Eigen::VectorXd z = at.point_E.row(1).transpose().cwiseMin(0.0);
      waves_->kinematics(y, z, t1, &kin_);
      b -= normalComponent(at.normal_E, kin_.phi_y, kin_.phi_z);
      shifted_y_ = centre_y_.array() + xi;  // as the mean stepper's data
      waves_->kinematics(shifted_y_, centre_z_, t1, &kin_);
      b0 = -normalComponent(mean.normal_E, kin_.phi_y, kin_.phi_z);
    }
    const Eigen::Vector3d f_exact = exact_->advance(surface, b).total;
    shadow_->advance(m.v, &b0);  // fed with velocities: φ_S on S_0
    shadow_phi_.insert(shadow_phi_.begin(), shadow_->phiT());
    if (shadow_phi_.size() > 5) shadow_phi_.pop_back();
    // φ_t by the exact flow's backward difference (its order: the steps before this one).
    const std::vector<double> c =
        backwardDifference(std::min(static_cast<int>(shadow_phi_.size()) - 1, 4));
    Eigen::VectorXd phi_t = Eigen::VectorXd::Zero(mean.size());
    for (std::size_t k = 0; k < c.size() && k < shadow_phi_.size(); ++k)
      phi_t += c[k] * shadow_phi_[k];
    phi_t /= model_->config().time_step_s;
    const Eigen::Vector3d f_shadow =
        -config_.outer.density_kg_m3 * (mean.weighted_modes.transpose() * phi_t);
    exact_correction_ = f_exact - f_shadow;
  }
  slow_.advance(t1, m.q[0], m.v[0]);
  t_start_ = t1;
}

namespace {

// The quadratic through (s_a, f_a), (s_b, f_b), (s_c, f_c) (distinct s): its slope and value
// at s.
double quadraticSlope(double s, double sa, double fa, double sb, double fb, double sc,
                      double fc) {
  return fa * ((s - sb) + (s - sc)) / ((sa - sb) * (sa - sc)) +
         fb * ((s - sa) + (s - sc)) / ((sb - sa) * (sb - sc)) +
         fc * ((s - sa) + (s - sb)) / ((sc - sa) * (sc - sb));
}
double quadraticValue(double s, double sa, double fa, double sb, double fb, double sc,
                      double fc) {
  return fa * (s - sb) * (s - sc) / ((sa - sb) * (sa - sc)) +
         fb * (s - sa) * (s - sc) / ((sb - sa) * (sb - sc)) +
         fc * (s - sa) * (s - sb) / ((sc - sa) * (sc - sb));
}

}  // namespace

double HullHydrodynamics::arcSlope(const Eigen::VectorXd& f, int i) const {
  // ∂/∂s along S_0 (travel direction) from the panel values: the quadratic through the
  // collocation point and its neighbours (one-sided at the waterline panels), in arclength.
  // It differences across the corners of a sharp section as well: keeping to one face is
  // worse there (measured, docs/outer_flow.md §12).
  const int n = static_cast<int>(arc_.size());
  const int c = std::min(std::max(i, 1), n - 2);
  return quadraticSlope(arc_(i), arc_(c - 1), f(c - 1), arc_(c), f(c), arc_(c + 1), f(c + 1));
}

double HullHydrodynamics::waterlineValue(const Eigen::VectorXd& f, int end) const {
  const int n = static_cast<int>(arc_.size());
  const int c = end == 0 ? 1 : n - 2;
  return quadraticValue(end == 0 ? 0.0 : arc_length_, arc_(c - 1), f(c - 1), arc_(c), f(c),
                        arc_(c + 1), f(c + 1));
}

Eigen::Vector3d HullHydrodynamics::computeSecondOrderLoad(double t1, const PlanarMotion& m,
                                                          double xi) {
  const OuterPanels& P = model_->panels();
  const int n = P.size();
  const double rho = config_.outer.density_kg_m3, g = config_.outer.gravity_m_s2;
  const Eigen::VectorXd& x = stepper_.phiT();  // φ_S,t
  // Incident velocity on S_0 at ξ and φ_I,t at the two waterline points.
  Eigen::VectorXd uy = Eigen::VectorXd::Zero(n), uz = Eigen::VectorXd::Zero(n);
  Eigen::Vector2d wl_phit_i = Eigen::Vector2d::Zero();
  const Eigen::Vector2d wl_y(P.start_E(0, 0), P.end_E(0, n - 1));
  if (waves_ != nullptr) {
    shifted_y_ = centre_y_.array() + xi;
    waves_->kinematics(shifted_y_, centre_z_, t1, &kin_);
    uy = kin_.phi_y;
    uz = kin_.phi_z;
    const Eigen::VectorXd wy = wl_y.array() + xi, wz = Eigen::VectorXd::Zero(2);
    waves_->kinematics(wy, wz, t1, &wl_kin_);
    wl_phit_i = wl_kin_.phi_t;
  }
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d nn = P.normal_E.col(i), tt(-nn.y(), nn.x());
    const Eigen::Vector3d nk = P.modes.row(i).transpose();
    // ∇φ_S: tangential from φ_S, normal from the body condition ∂φ_S/∂n = V·n − ∂φ_I/∂n.
    const double un = nk.dot(m.v) - (uy(i) * nn.x() + uz(i) * nn.y());
    const Eigen::Vector2d gs = arcSlope(phi_s_, i) * tt + un * nn;
    const Eigen::Vector2d gi(uy(i), uz(i));
    f += -rho * (gi.dot(gs) + 0.5 * gs.squaredNorm()) * P.length_m(i) * nk;
  }
  // The band between z = 0 and the surface at the waterline points, p = ρ g (ζ − z).
  for (int e = 0; e < 2; ++e) {
    const Eigen::Vector2d nn = P.normal_E.col(e == 0 ? 0 : n - 1);
    const Eigen::Vector3d nk(nn.x(), nn.y(), wl_y(e) * nn.y());
    const double stretch = 1.0 / std::max(std::abs(nn.x()), 0.1);  // ds per unit height
    const double zeta = -(wl_phit_i(e) + waterlineValue(x, e)) / g;
    f += 0.5 * rho * g * zeta * zeta * stretch * nk;
  }
  return f;
}

Eigen::Vector3d HullHydrodynamics::carriedLoad(const Eigen::VectorXd& x, const Eigen::VectorXd& xn,
                                               const Eigen::Vector3d& q, double xi) const {
  // S_0 carried to the pose: −ρ X·∇φ_S,t with X = (y − ξ − θ z, z + θ y) for the S_0 point
  // (y, z) (body axes at rest), the normals rotated by θ, and the strip by which the carried
  // S_0's top point (at X_z = z + θ y) overshoots z = 0. Linear in (x, xn).
  const OuterPanels& P = model_->panels();
  const int n = P.size();
  const double rho = config_.outer.density_kg_m3, th = q[2];
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  Eigen::Vector2d f_lin = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d nn = P.normal_E.col(i), tt(-nn.y(), nn.x());
    const Eigen::Vector2d X(q[0] - xi - th * centre_z_(i), q[1] + th * centre_y_(i));
    f += -rho * X.dot(arcSlope(x, i) * tt + xn(i) * nn) * P.length_m(i) *
         P.modes.row(i).transpose();
    f_lin += -rho * x(i) * P.length_m(i) * nn;
  }
  f.head<2>() += th * Eigen::Vector2d(-f_lin.y(), f_lin.x());
  const Eigen::Vector2d wl_y(P.start_E(0, 0), P.end_E(0, n - 1));
  for (int e = 0; e < 2; ++e) {
    const Eigen::Vector2d nn = P.normal_E.col(e == 0 ? 0 : n - 1);
    const Eigen::Vector3d nk(nn.x(), nn.y(), wl_y(e) * nn.y());
    const double stretch = 1.0 / std::max(std::abs(nn.x()), 0.1);
    f += rho * waterlineValue(x, e) * (q[1] + th * wl_y(e)) * stretch * nk;
  }
  return f;
}

AffineLoad HullHydrodynamics::carriedAffine(double t, const PlanarMotion& m) {
  AffineLoad l;
  l.f0.setZero();
  l.df_da.setZero();
  if (!carried_on_) return l;
  const Eigen::VectorXd* d = normalData(t, nullptr);
  const StagePanelValues sp = stepper_.stagePanels(fraction(t), d, nullptr);
  const Eigen::VectorXd d0 = d != nullptr ? *d : Eigen::VectorXd::Zero(sp.phi_t.size());
  const double xi = slowAt(t);
  l.f0 = carriedLoad(sp.phi_t, d0, m.q, xi);
  const Eigen::MatrixX3d& modes = model_->elements().modes;
  for (int k = 0; k < 3; ++k)
    l.df_da.col(k) = carriedLoad(sp.accel_response.col(k), modes.col(k), m.q, xi);
  return l;
}

void HullHydrodynamics::restore(const Checkpoint& c) {
  if (c.model != model_)
    throw std::invalid_argument("outer-flow checkpoint of a different model");
  stepper_ = c.stepper;
  t_origin_ = c.t_origin;
  t_start_ = c.t_start;
  exact_ = c.exact;
  shadow_ = c.shadow;
  shadow_phi_ = c.shadow_phi;
  exact_correction_ = c.exact_correction;
  slow_ = c.slow;
  phi_s_ = c.phi_s;
  second_order_ = c.second_order;
  second_order_report_ = c.second_order_report;
  cached_pressure_t_ = cached_d_t_ = cached_pose_d_t_ = -1e300;
}

void HullHydrodynamics::reset(double t) {
  stepper_.reset();
  if (exact_) exact_->reset();
  if (shadow_) shadow_->reset();
  shadow_phi_.clear();
  exact_correction_.setZero();
  slow_.clear();
  if (second_order_on_) phi_s_.setZero();
  second_order_.setZero();
  second_order_report_.setZero();
  t_origin_ = t;
  t_start_ = t;
  cached_pressure_t_ = cached_d_t_ = cached_pose_d_t_ = -1e300;
  fallbacks_ = 0;
}

}  // namespace svs
