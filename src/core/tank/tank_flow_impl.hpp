// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
// Private: the data behind TankFlow (Pinocchio-style Model/Data: the BEM model is the constant
// topology, everything else is preallocated scratch reused every stage).
#pragma once

#include <vector>

#include "sloshing_vessel_sim/core/bem/laplace_bem.hpp"
#include "sloshing_vessel_sim/core/tank/tank_flow.hpp"

namespace svs {

/// Segment indices of the liquid boundary, counter-clockwise: bottom, lower chamfer +y,
/// wall +y (up to the contact), free surface (+y → −y), wall −y (down), lower chamfer −y.
struct TankSegments {
  int bottom = -1, chamfer_pos = -1, wall_pos = -1, free_surface = -1, wall_neg = -1,
      chamfer_neg = -1;
  std::vector<int> walls;  ///< every Neumann segment, in boundary order
};

/// μ giving the target first-mode damping ratio `config.damping_ratio` for a non-rectangular
/// tank: a free decay of the first mode (5 periods) with the trial μ0, whose measured ζ scales μ
/// (ζ is linear in μ to first order). Defined in damping_calibration.cpp.
double calibratePorousCoefficient(const TankConfig& config, double gravity_m_s2, double mu0);

struct TankFlowImpl {
  TankFlowImpl(const TankConfig& config, double gravity_m_s2);

  static std::vector<BoundarySegmentSpec> buildSegments(const TankConfig& c, TankSegments* ids);
  void setLine(int segment, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void layout(const TankState& state);
  bool sanitiseFreeSurface();
  void wallWeights(const TankFrame& frame);
  void evaluate(const TankState& state, const TankFrame& frame, TankStateRate* rate);
  /// True if the last evaluate() had exactly these inputs and its results are still in place.
  bool sameAsLastEvaluate(const TankState& state, const TankFrame& frame) const;
  void checkStageEnergy(const TankFrame& frame) const;  // throws: TankFlow::evaluate
  void checkStageVolume() const;                        // throws: TankFlow::evaluate
  /// π / (smallest marker spacing, at least a quarter of the even one): the shortest wave.
  double shortestWavenumber(const TankState& state) const;
  /// The breaking absorber's ν per marker for `state` (TankFlow::setBreakingAbsorber); false
  /// if it acts nowhere. Defined in tank_flow.cpp.
  bool absorberFor(const TankState& state, Eigen::VectorXd* nu) const;
  /// The liquid area the tank holds: the reference volume plus the pumped one [m²].
  double liquidVolume() const { return initial_volume + pumped_volume_m2; }
  AffineLoad loads(const TankFrame& frame);
  Eigen::Vector3d loadsAt(const TankFrame& frame);
  void commitAcceleration(const TankFrame& frame, const Eigen::Vector3d& a);
  void freeSurfacePhiT(const TankFrame& frame, Eigen::VectorXd* phit_out) const;
  void wallPressureFromPhiT(const TankFrame& frame, const Eigen::VectorXd& phit_in,
                            Eigen::VectorXd* p_out) const;
  Eigen::Vector3d integrateWallPressure(const TankFrame& frame,
                                        const Eigen::VectorXd& p_nodes) const;
  void storePressure(const TankFrame& frame, const Eigen::VectorXd& p_nodes);

  TankConfig cfg;
  double g;
  double mu = 0.0;
  double z_ref = 0.0;  ///< earth height of the calm free surface at rest [m] (Bernoulli gauge)
  int n_fs = 0;
  TankSegments seg;
  LaplaceBemModel model;
  BoundaryMesh mesh;
  LaplaceBemData data;

  // Φ problem (numPhi, numQ) and Φ_t problems (body-acceleration-free part, three modes).
  Eigen::VectorXd phi, q, phit, qt;
  Eigen::VectorXd phit_mode[3], qt_mode[3];
  // Free surface, left to right: ∇Φ at the markers.
  Eigen::Matrix2Xd grad_fs;
  Eigen::Matrix2Xd fs_nodes;  ///< free-surface nodes in BEM order (+y → −y)
  // Per wall node (indexed like q): position, normal, ∇Φ, quadrature weights, pressures.
  Eigen::Matrix2Xd x_wall, n_wall, grad_wall;
  Eigen::VectorXd w_area, w_fy, w_fz, w_mx;
  Eigen::VectorXd p_d, q_d, pressure;
  Eigen::VectorXd p0_wall, pm_wall[3], p_work;  ///< mode-decomposition pressures per wall node
  // Scratch.
  Eigen::VectorXd dphids, nodal;
  Eigen::MatrixXd coef;
  Eigen::Matrix2Xd line_nodes;

  // Breaking absorber: ν per marker (left to right) for the current step, the absorber's
  // Φ rate −ν φ_n per marker of the last evaluate(), and the energy it removed.
  Eigen::VectorXd absorber_nu, absorber_phit;
  double absorbed_energy_J_m = 0.0;
  // Energy account: the work of the walls on the liquid in accepted steps, and the power of the
  // wall pressure last stored (storePressure).
  double wall_work_J_m = 0.0, wall_power_W_m = 0.0;

  TankEvents events;
  std::vector<TankModelSwitch> switches;
  double initial_volume = 0.0;
  double pumped_volume_m2 = 0.0;  ///< ∫ Q dt since the reference volume was set [m²]
  double inflow_m2_s = 0.0;       ///< ballast pump flow into the tank, per unit length [m²/s]
  double inflow_dt_s = 0.0;       ///< the step the flow was set for (its stages hold up to Q·dt)
  double bottom_length_m = 0.0;
  bool ballast_limited = false;
  double reference_fs_area = 0.0;  ///< ∫ z dy under the reference state's markers [m²]
  bool evaluated = false;

  // The last evaluate()'s inputs and rates. A stage at the same state (the next step's first
  // stage after an output row's, CoupledSimulation::loadBreakdown) returns them instead of
  // solving again: everything evaluate() writes (mesh, BEM data, Φ, q, gradients, weights) is
  // written by it alone, so it is still in place while last_valid holds; layout() and
  // TankFlow::restore() clear it. The inputs: the state, the frame's pose and velocity, the
  // lagged wall pressure p_d, the absorber, the pump flow and the liquid volume.
  struct EvaluateInputs {
    Eigen::Matrix2Xd markers;
    Eigen::VectorXd phi, p_d, absorber_nu;
    TankFrame frame{PlanarMotion(), Eigen::Vector2d::Zero()};
    double inflow_m2_s = 0.0, inflow_dt_s = 0.0, liquid_volume = 0.0;
  };
  EvaluateInputs last_inputs;
  TankStateRate last_rate;
  bool last_clipped = false;  ///< the last evaluate() clipped its stage geometry (an event)
  bool last_valid = false;
};

}  // namespace svs
