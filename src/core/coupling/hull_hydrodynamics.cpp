// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/core/coupling/hull_hydrodynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>
#include <utility>

#include "sloshing_vessel_sim/core/hull/wetted_surface.hpp"

namespace svs {
namespace {

const HullHydrodynamicsConfig& validated(const HullHydrodynamicsConfig& c) {
  ConfigErrors e;
  c.validate("outer_flow", e);
  e.throwIfAny();
  return c;
}

std::vector<Eigen::Vector2d> meanContour(const HullSection& hull, const OuterFlowConfig& cfg) {
  const WettedSurface w = computeWettedSurface(hull, Eigen::Vector3d::Zero());
  if (!w.ok())
    throw ConfigError({"body.hull: the upright section must cut the calm waterline exactly "
                       "twice (" + std::string(wettedStatusName(w.status)) + ": " + w.message +
                       ")"});
  Eigen::Matrix2Xd c = w.contour_E();
  // A finely sampled outline (bilge arcs, offsets) would give one panel per outline chord:
  // resample it to the panel length, keeping the corners (clustered towards them and the
  // waterline). An outline of corners only is split by makeOuterPanels as it is.
  WettedMeshOptions opt;
  double length = 0.0;
  for (Eigen::Index i = 0; i + 1 < c.cols(); ++i) length += (c.col(i + 1) - c.col(i)).norm();
  opt.num_nodes = std::max(3, static_cast<int>(std::ceil(length / cfg.max_panel_length_m)) + 1);
  opt.clustering = cfg.panel_clustering > 0.0 ? NodeClustering::kCosine : NodeClustering::kUniform;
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

}  // namespace

void HullHydrodynamicsConfig::validate(const std::string& p, ConfigErrors& e) const {
  hull.validate("body.hull", e);
  outer.validate(p, e);
  e.requireIntInRange(p + ".froude_krylov_gauss_points", froude_krylov_gauss_points, 1, 16);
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
      stepper_(model_) {
  const OuterFlowConfig& mc = model_->config();
  if (mc.time_step_s != config_.outer.time_step_s ||
      mc.memory_length_s != config_.outer.memory_length_s ||
      mc.density_kgpm3 != config_.outer.density_kgpm3)
    throw std::invalid_argument(
        "HullHydrodynamics: the shared outer-flow model was built for another configuration "
        "(time step " + formatValue(mc.time_step_s) + " s, memory " +
        formatValue(mc.memory_length_s) + " s)");
  pressure_options_.density_kg_m3 = config_.outer.density_kgpm3;
  pressure_options_.gravity_m_s2 = config_.outer.gravity_mps2;
  pressure_options_.gauss_points = config_.froude_krylov_gauss_points;
  const OuterPanels& p = model_->panels();
  centre_y_ = p.centre_E.row(0).transpose();
  centre_z_ = p.centre_E.row(1).transpose();
  d_.setZero(p.size());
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
  if (t != cached_d_t_) {
    // ∂φ_S,t/∂n = a·n_k − ∂φ_I,t/∂n on S_0, n out of the fluid.
    waves_->kinematics(centre_y_, centre_z_, t, &kin_);
    const OuterPanels& p = model_->panels();
    d_ = -(p.normal_E.row(0).transpose().cwiseProduct(kin_.phi_yt) +
           p.normal_E.row(1).transpose().cwiseProduct(kin_.phi_zt));
    cached_d_t_ = t;
  }
  return d_;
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

Eigen::Vector3d HullHydrodynamics::loadAt(double t, const PlanarMotion& m) {
  const double theta = fraction(t);
  const Eigen::VectorXd& d = diffractionData(t);
  return stepper_.stageForce(theta, m.a, waves_ ? &d : nullptr);
}

TankLoads HullHydrodynamics::affineLoad(double t, const PlanarMotion&) {
  const double theta = fraction(t);
  const Eigen::VectorXd& d = diffractionData(t);
  const OuterForceSplit s = stepper_.stageSplit(theta, waves_ ? &d : nullptr);
  TankLoads l;
  l.f0 = s.memory_force;
  l.df_da = -s.added_mass;
  return l;
}

void HullHydrodynamics::endStep(double t1, const PlanarMotion& m) {
  const Eigen::VectorXd& d = diffractionData(t1);
  stepper_.advance(m.a, waves_ ? &d : nullptr);
  t_start_ = t1;
}

void HullHydrodynamics::restore(const Checkpoint& c) {
  if (c.model != model_)
    throw std::invalid_argument("outer-flow checkpoint of a different model");
  stepper_ = c.stepper;
  t_origin_ = c.t_origin;
  t_start_ = c.t_start;
  cached_pressure_t_ = cached_d_t_ = -1e300;
}

void HullHydrodynamics::reset(double t) {
  stepper_.reset();
  t_origin_ = t;
  t_start_ = t;
  cached_pressure_t_ = cached_d_t_ = -1e300;
}

}  // namespace svs
