// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The body, its tanks and the outer flow advanced together (docs/method.md §7): one RK4 step
/// integrates the body state (q, v) and every tank's free surface; at every stage the body
/// acceleration is found either by ISITIMFB (iterate: guess a, solve each tank's Φ_t problem and
/// the outer flow's φ_t problem with it, integrate the pressures, solve the equations of motion
/// for a new a, Aitken-relax, repeat to a tolerance) or by mode decomposition (the loads are
/// affine in a: one 3×3 solve).
/// Loads that do not depend on the acceleration (moorings, damping, hydrostatics, waves,
/// control) are added as functions of time, pose and velocity.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/body/rigid_body.hpp"
#include "sloshing_vessel_sim/core/common/parallel_for.hpp"
#include "sloshing_vessel_sim/core/common/step_recovery.hpp"
#include "sloshing_vessel_sim/core/coupling/accelerated_load.hpp"
#include "sloshing_vessel_sim/core/coupling/coupling_config.hpp"
#include "sloshing_vessel_sim/core/tank/tank_fallback.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {

/// A stage whose ISITIMFB iteration did not converge (reported, never silently accepted).
class CouplingError : public NonRecoverableStepError {
 public:
  using NonRecoverableStepError::NonRecoverableStepError;
};

/// ISITIMFB / cross-check statistics since the start (or the last reset).
struct CouplingStatistics {
  long stages = 0;
  long iterations = 0;                    ///< ISITIMFB iterations summed over stages
  int max_iterations = 0;                 ///< most iterations in one stage
  double max_residual = 0;                ///< largest final relative residual
  double max_cross_check_difference = 0;  ///< max |a_isitimfb − a_md| / (|a| + g)
  double meanIterations() const { return stages ? static_cast<double>(iterations) / stages : 0; }
};

/// A load on the body that does not depend on its acceleration: (F_y, F_z, M_o), earth axes,
/// moment about the body origin, from time [s] and pose/velocity (motion.a is zero).
using BodyLoad = std::function<Eigen::Vector3d(double t_s, const PlanarMotion& motion)>;

class CoupledSimulation {
 public:
  /// @throws ConfigError on invalid body, tank or coupling parameters.
  CoupledSimulation(const RigidBodyConfig& body, const std::vector<TankConfig>& tanks,
                    double gravity_m_s2, const CouplingConfig& coupling);

  /// Adds a named acceleration-independent load (reported separately by loadBreakdown()).
  void addLoad(const std::string& name, BodyLoad load);
  /// Adds a named acceleration-dependent flow (the outer flow); not owned, must outlive this.
  /// Its state is reset with setState().
  void addAcceleratedLoad(const std::string& name, AcceleratedLoad* flow);
  /// Body pose and velocity; the tanks restart calm (liquid at rest relative to the tank).
  void setState(const Eigen::Vector3d& q, const Eigen::Vector3d& v, double t_s);

  /// One RK4 step of dt [s]. A step whose tank BEM fails, or whose liquid load at the accepted
  /// body accelerations exceeds m·min(g + |a_T| + |α̈| R, 2g) (docs/tank_flow.md §Reduced
  /// model), is redone after recovery (as in PrescribedTankSimulation); if that fails too, the
  /// tank continues on its reduced model (TankFallback, which also decides the return to the
  /// BEM) and the step is redone, unless the tank's `fallback` is `stop`. So no tank stops the
  /// run by default; a non-converged ISITIMFB stage (CouplingError) and failures elsewhere
  /// throw.
  void step(double dt_s);
  /// True while tank k runs on its reduced model; its fallback (model, state, diagnostics).
  bool onReducedModel(int k) const { return fallback_[static_cast<std::size_t>(k)].active(); }
  const TankFallback& fallback(int k) const { return fallback_[static_cast<std::size_t>(k)]; }

  double time() const { return t_; }
  const Eigen::Vector3d& pose() const { return q_; }      ///< (y_o, z_o, α)
  const Eigen::Vector3d& velocity() const { return v_; }  ///< (ẏ_o, ż_o, α̇)
  /// Acceleration found at the last stage evaluated.
  const Eigen::Vector3d& acceleration() const { return a_; }
  int numTanks() const { return static_cast<int>(tanks_.size()); }
  TankFlow& tank(int k) { return tanks_[static_cast<std::size_t>(k)]; }
  const TankFlow& tank(int k) const { return tanks_[static_cast<std::size_t>(k)]; }
  const TankState& tankState(int k) const { return tank_states_[static_cast<std::size_t>(k)]; }
  const CouplingStatistics& statistics() const { return stats_; }
  /// Threads a stage runs on (coupling.threads resolved).
  int threads() const { return runner_->threads(); }

  /// Body, tank and statistics state (the accelerated loads keep their own: HullHydrodynamics
  /// has its checkpoint). Restoring it and stepping again reproduces the same results.
  struct Checkpoint {
    Eigen::Vector3d q, v, a;
    double t = 0;
    double time_base = 0, dt_base = 0;  ///< time = time_base + steps_since_base · dt_base
    long steps_since_base = 0;
    long steps = 0;
    CouplingStatistics stats;
    std::vector<TankState> tank_states;
    std::vector<TankFlow::Checkpoint> tanks;
    std::vector<TankFallback> fallback;
  };
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);

  /// Every load on the body at the current state (one stage, which the next step's first stage
  /// reuses): each named load, each tank ("tank.<name>"), and the weight. It changes nothing
  /// the run depends on: a run is the same with or without it.
  std::vector<std::pair<std::string, Eigen::Vector3d>> loadBreakdown();

 private:
  struct Derivative {
    Eigen::Vector3d dq, dv;
    std::vector<TankStateRate> tanks;
    std::vector<ReducedTankModel::State> reduced;
  };
  using ReducedStates = std::vector<ReducedTankModel::State>;
  // Evaluates every tank at (q, v, states; reduced tanks at their x), solves for a; fills d
  // (tank rates, v, a).
  void evaluate(double t, const Eigen::Vector3d& q, const Eigen::Vector3d& v,
                const std::vector<TankState>& states, const ReducedStates& reduced_x,
                Derivative* d, std::vector<Eigen::Vector3d>* tank_loads = nullptr);
  ReducedStates reducedStates() const;
  PlanarMotion motion() const;  // pose, velocity and the last stage's acceleration
  Eigen::Vector3d solveModeDecomposition(const PlanarMotion& m, const Eigen::Vector3d& rhs,
                                         std::vector<AffineLoad>* affine);
  Eigen::Vector3d solveIsitimfb(double t, const PlanarMotion& m, const Eigen::Vector3d& rhs,
                                const Eigen::Vector3d& guess);
  void tryStep(double dt);

  RigidBody body_;
  double g_;
  CouplingConfig coupling_;
  std::vector<TankFlow> tanks_;
  std::vector<std::pair<std::string, BodyLoad>> loads_;
  std::vector<std::pair<std::string, AcceleratedLoad*>> flows_;
  Eigen::Vector3d q_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero();
  std::vector<TankState> tank_states_;
  std::vector<TankFallback> fallback_;
  int failed_tank_ = -1;  // the tank whose BEM failed in the last attempt, −1 if none
  std::vector<AffineLoad> reduced_affine_;  // the reduced tanks' loads at the current stage
  double t_ = 0.0;
  double time_base_ = 0.0, dt_base_ = 0.0;  // t_ after a step = time_base_ + n · dt_base_
  long steps_since_base_ = 0;
  long steps_ = 0;
  CouplingStatistics stats_;
  Derivative k_[4];
  std::unique_ptr<TaskRunner> runner_;  // the stage's items: each tank, then the sea
};

}  // namespace svs
