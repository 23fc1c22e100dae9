// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The sea's loads on the hull for the coupler (docs/method.md §4, docs/coupled_vessel.md):
///
///   f_sea = f_hydrostatic(q) + f_FK(q, t) + f_S(t, a),
///
/// - hydrostatic and Froude–Krylov (linear −ρ φ_I,t and quadratic −½ρ|∇φ_I|²) pressures
///   integrated over the **body-exact** wetted surface at the instantaneous pose
///   (hullPressureLoads);
/// - the scattered + radiated part f_S = −ρ ∫ φ_S,t n_k dS (with `second_order_loads`, plus its
///   second-order part, secondOrderLoad()) from the time-domain outer flow in
///   `mean_position` memory mode (OuterFlowStepper on the mean wetted contour S_0), with the
///   body condition ∂φ_S,t/∂n = Σ a_k n_k − ∂φ_I,t/∂n on S_0 (radiation + diffraction); S_0
///   sits at the slow sway ξ(t) (SlowPosition, docs/outer_flow.md §11), where the incident wave
///   is sampled for the diffraction data.
///
/// With InstantaneousSurface::kBodyExact the instantaneous (lag-0, Rankine) part of f_S is
/// solved on the body-exact wetted surface at the stage pose instead (panelsAtPose(), the
/// lid translated with the sway; OuterFlowModel::posedStepSystem()), with the body condition
/// and the diffraction data at the posed panels and the pressure integrated there; the memory
/// stays that of S_0, carried panel by panel (docs/method.md §4: "the instantaneous part …
/// body-exact"; docs/outer_flow.md §9).
///
/// With OuterMemoryMode::kExact (`outer_flow.memory: exact`, an offline mode) an ExactOuterFlow
/// (body-exact S(t), memory over the past surfaces, docs/outer_flow.md §8) is advanced after each
/// completed step with the step's final pose and velocity, and its difference from the
/// mean-mode load at that instant is added to f_S during the next step: the acceleration-linear
/// part stays the mean (stable) one, the body-exact correction is lagged by one step
/// (docs/outer_flow.md §8.5). The mean-mode load in that difference is computed the way the
/// exact one is, from φ_S on S_0 (a second mean stepper fed with velocities, identical to the
/// exact flow on a fixed surface) with the same backward difference for φ_t: so Δf_n vanishes to
/// rounding at small motion, and the differencing's high-frequency gain cancels instead of
/// feeding back through the lag (with f_mean from the φ_t stepper it does, and the run diverges).
///
/// f_S is affine in the body acceleration a, so it is an AcceleratedLoad: ISITIMFB solves the
/// outer φ_t problem at every trial acceleration, mode decomposition uses f_mem − A_step a.
/// The memory advances once per coupled step, whose Δt must be the outer model's time step.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "sloshing_vessel_sim/core/coupling/accelerated_load.hpp"
#include "sloshing_vessel_sim/core/hull/hull_section.hpp"
#include "sloshing_vessel_sim/core/hull/hydrostatics.hpp"
#include "sloshing_vessel_sim/core/outer/exact_outer_flow.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow_config.hpp"
#include "sloshing_vessel_sim/core/outer/slow_position.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

namespace svs {

/// The calm upright wetted contour of `hull` resampled for the outer-flow panels (nodes from
/// the +y waterline point round to the −y one, ends exactly on z = 0): what the
/// OuterFlowModel of a HullHydrodynamics is built on.
/// @throws ConfigError if the upright section does not cut z = 0 exactly twice.
std::vector<Eigen::Vector2d> meanContour(const HullSection& hull, const OuterFlowConfig& config);

/// Length of the calm upright wetted contour of `hull` [m] (B + 2T for a box).
/// @throws ConfigError as meanContour.
double uprightWettedLength(const HullSection& hull);

/// The mean panels carried to the body-exact wetted surface at pose q (a building block of the
/// body-exact instantaneous part and the `exact` memory mode, docs/outer_flow.md §8, §9): the same
/// number of panels in the same order, each node moved along the hull outline. Arclength σ
/// along the outline is mapped piecewise linearly with knots at the waterline points (which
/// move to the instantaneous waterline) and at the outline's corners (turning > 20°, which stay
/// put), so panels never straddle a corner and the ends lie on z = 0. Modes are about the body
/// origin o at q, normals out of the fluid. `mean` must be the panels of
/// meanContour-type resampling of this hull at q = 0 (nodes on the outline).
/// @throws std::invalid_argument if the wetted surface at q is not one piece cutting z = 0
///         twice, or a corner enters or leaves the wetted part (topology change).
OuterPanels panelsAtPose(const HullSection& hull, const OuterPanels& mean,
                         const Eigen::Vector3d& q);

class HullHydrodynamics : public AcceleratedLoad {
 public:
  /// `waves` (not owned, may be null = calm) must outlive this object; sea-state changes made
  /// to it are seen at once. @throws ConfigError for an invalid config or a hull whose upright
  /// section does not cut z = 0 exactly twice.
  HullHydrodynamics(const HullHydrodynamicsConfig& config, const IncidentWaveField* waves);
  /// The same on an existing outer-flow model (its kernels are not rebuilt), which must have
  /// been built for this config (e.g. another HullHydrodynamics' sharedOuterModel()).
  /// @throws std::invalid_argument if its time step or memory length differ from config.outer.
  HullHydrodynamics(const HullHydrodynamicsConfig& config, const IncidentWaveField* waves,
                    std::shared_ptr<const OuterFlowModel> model);

  const HullSection& hull() const { return hull_; }
  const OuterFlowModel& outerModel() const { return *model_; }
  /// The model shared (e.g. with an independent OuterFlowStepper for forced-motion runs).
  std::shared_ptr<const OuterFlowModel> sharedOuterModel() const { return model_; }
  const UprightHydrostatics& upright() const { return upright_; }
  /// The mean-position stepper (φ_S,t and its normal data on S_0 at the last completed step).
  const OuterFlowStepper& stepper() const { return stepper_; }
  /// Mass of the displaced water at rest, ρ ∇ [kg/m].
  double displacedMass() const { return config_.outer.density_kg_m3 * upright_.displaced_area_m2; }

  /// Hydrostatic and Froude–Krylov loads at (t, q) on the body-exact wetted surface (cached:
  /// repeated calls at the same t and q cost nothing). Valid for any pose: dry, fully
  /// submerged and several wetted pieces (deck-edge immersion) are integrated as they are.
  const HullPressureLoads& pressureLoads(double t_s, const Eigen::Vector3d& q);

  // AcceleratedLoad: the scattered + radiated load f_S.
  void beginStep(double t0_s, double dt_s) override;
  Eigen::Vector3d loadAt(double t_s, const PlanarMotion& m) override;
  AffineLoad affineLoad(double t_s, const PlanarMotion& m) override;
  void endStep(double t1_s, const PlanarMotion& m) override;
  void reset(double t_s) override;

  /// The outer flow's memory (history ring, tail, step times), for checkpoints.
  struct Checkpoint {
    std::shared_ptr<const OuterFlowModel> model;  ///< whose memory this is
    OuterFlowStepper stepper;
    double t_origin = 0, t_start = 0;
    std::optional<ExactOuterFlow> exact;  ///< kExact only
    std::optional<OuterFlowStepper> shadow;
    std::vector<Eigen::VectorXd> shadow_phi;
    Eigen::Vector3d exact_correction = Eigen::Vector3d::Zero();
    SlowPosition slow;
    Eigen::VectorXd phi_s;  ///< φ_S on S_0 (second-order loads)
    Eigen::Vector3d second_order = Eigen::Vector3d::Zero();
    Eigen::Vector3d second_order_report = Eigen::Vector3d::Zero();
  };
  Checkpoint checkpoint() const {
    return {model_, stepper_,          t_origin_, t_start_,      exact_,
            shadow_, shadow_phi_,      exact_correction_, slow_, phi_s_,
            second_order_, second_order_report_};
  }
  /// kExact: the correction Δf_n = f_exact − f_mean added during the current step.
  const Eigen::Vector3d& exactCorrection() const { return exact_correction_; }
  void restore(const Checkpoint& c);

  /// −∂²φ_I/∂n∂t on the mean panels at t (the diffraction data), [m/s²], with S_0 at the slow
  /// position ξ(t) (at y = 0 before the first step has started it).
  const Eigen::VectorXd& diffractionData(double t_s);

  /// The second-order load of the scattered + radiated flow at the last completed step (zero
  /// when secondOrderLoadsOn() is false) [N/m, N/m, N m/m], about the body origin: with
  /// p_S = −ρ φ_S,t and φ = φ_I + φ_S on S_0 at ξ,
  ///   −ρ ∫_{S0} (∇φ_I·∇φ_S + ½|∇φ_S|²) n dS                      (velocity-squared, cross)
  ///   + Σ_wl ½ρg ζ² n/|n_y|,  ζ = −(φ_I,t + φ_S,t)/g              (the band up to the surface)
  ///   + ∫_{S0} (X·∇p_S) n dS + θ ẑ×F_S − Σ_wl p_S X_z n/|n_y|    (S_0 carried to the pose)
  /// (X the displacement of an S_0 point by the pose relative to ξ). The first two groups are
  /// evaluated once per completed step and added during the next one (lagged by that step: the
  /// mean is unchanged, the sum-frequency part shifts by 2ωΔt). The carried group is linear in
  /// φ_S,t and so affine in the body acceleration: it is part of the stage's affine load, solved
  /// with the acceleration (lagged or not, it makes violent runs diverge, which is why the
  /// option is off by default: docs/outer_flow.md §12); it is left out with the body-exact
  /// instantaneous surface, whose pressure is already on the posed panels. Hydrostatics and
  /// Froude–Krylov need none: they are exact at the pose.
  const Eigen::Vector3d& secondOrderLoad() const { return second_order_report_; }
  bool secondOrderLoadsOn() const { return second_order_on_; }

  /// The slow position ξ(t) S_0 follows (docs/outer_flow.md §11) and its filter period T_c [s].
  const SlowPosition& slowPosition() const { return slow_; }

  /// kBodyExact: stages at which the wetted surface could not be carried to the pose (a corner
  /// entering or leaving it, several pieces) and the mean surface was used instead; 0 with
  /// kMean.
  long bodyExactFallbacks() const { return fallbacks_; }

 private:
  double fraction(double t_s) const;
  /// kBodyExact: the step system at q (cached), or nullptr for S_0 (kMean, or a fallback).
  const OuterStepSystem* systemAt(const Eigen::Vector3d& q);
  /// The diffraction data at t for `system`'s surface (the mean one for nullptr).
  const Eigen::VectorXd* normalData(double t_s, const OuterStepSystem* system);

  HullHydrodynamicsConfig config_;
  HullSection hull_;
  UprightHydrostatics upright_;
  const IncidentWaveField* waves_;
  PressureIntegrationOptions pressure_options_;
  std::shared_ptr<const OuterFlowModel> model_;
  OuterFlowStepper stepper_;
  double t_origin_ = 0.0;  ///< time of the last reset (the outer flow's rest state)
  double t_start_ = 0.0;   ///< start of the step in progress (or the time of the last endStep)
  // Caches.
  double cached_pressure_t_ = -1e300;
  Eigen::Vector3d cached_pressure_q_ = Eigen::Vector3d::Constant(1e300);
  HullPressureLoads cached_pressure_;
  double cached_d_t_ = -1e300, cached_d_xi_ = -1e300;
  Eigen::VectorXd d_;
  SlowPosition slow_;
  /// Starts slow_ at the first pose a step shows (after construction or a reset).
  void startSlowPosition(const PlanarMotion& m);
  /// ξ at t (0 before the first step has started it).
  double slowAt(double t_s) const { return slow_.started() ? slow_.at(t_s) : 0.0; }
  Eigen::VectorXd centre_y_, centre_z_;
  Eigen::VectorXd shifted_y_;  ///< centre_y_ + ξ
  WaveKinematics kin_;
  // kBodyExact caches: the posed panels and step system at cached_pose_q_, the diffraction
  // data on them at cached_pose_d_t_.
  Eigen::Vector3d cached_pose_q_ = Eigen::Vector3d::Constant(1e300);
  bool cached_pose_ok_ = false;
  OuterPanels posed_;
  OuterStepSystem posed_system_;
  double cached_pose_d_t_ = -1e300;
  Eigen::VectorXd posed_d_, posed_y_, posed_z_;
  long fallbacks_ = 0;
  std::optional<ExactOuterFlow> exact_;  ///< kExact
  /// kExact: the mean stepper fed with velocities (φ_S on S_0) and its last φ, newest first.
  std::optional<OuterFlowStepper> shadow_;
  std::vector<Eigen::VectorXd> shadow_phi_;
  Eigen::Vector3d exact_correction_ = Eigen::Vector3d::Zero();
  // Second-order loads: on/off, φ_S on S_0 (trapezoidal integral of φ_S,t), the load of the
  // last completed step, the arclength of the collocation points along S_0 from the +y
  // waterline and the contour's length.
  bool second_order_on_ = false, carried_on_ = false;
  Eigen::VectorXd phi_s_;
  Eigen::Vector3d second_order_ = Eigen::Vector3d::Zero();         ///< the lagged groups
  Eigen::Vector3d second_order_report_ = Eigen::Vector3d::Zero();  ///< all, at the step's end
  Eigen::VectorXd arc_;
  double arc_length_ = 0.0;
  WaveKinematics wl_kin_;
  /// The lagged groups (velocity squared, band) at the completed step t1 (pose m, S_0 at ξ).
  Eigen::Vector3d computeSecondOrderLoad(double t1, const PlanarMotion& m, double xi);
  /// The carried group for hull values x = φ_S,t and xn = ∂φ_S,t/∂n at pose q (linear in them).
  Eigen::Vector3d carriedLoad(const Eigen::VectorXd& x, const Eigen::VectorXd& xn,
                              const Eigen::Vector3d& q, double xi) const;
  /// The carried group at a stage as f0 + df_da · a.
  AffineLoad carriedAffine(double t, const PlanarMotion& m);
  double arcSlope(const Eigen::VectorXd& f, int i) const;   ///< ∂f/∂s at collocation point i
  double waterlineValue(const Eigen::VectorXd& f, int end) const;  ///< f at waterline end
};

}  // namespace svs
