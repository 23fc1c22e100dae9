// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Fully nonlinear potential-flow sloshing in a moving tank (docs/method.md §3, §5;
/// docs/tank_flow.md for every equation referenced as (T·)).
///
/// Each call to evaluate() is one boundary-element stage: the liquid boundary is rebuilt from
/// the free-surface markers (free surface, side walls up to the contact points, bottom,
/// chamfers), assembled and factorised once, and the Φ problem solved; the marker and Φ rates
/// follow (T6), (T7). loads() then solves the Φ_t problem with the same factorisation for the
/// body-acceleration-free part and for the three unit accelerations (mode decomposition), and
/// integrates the wall pressure (T4) into a liquid force and moment that are affine in the body
/// accelerations — the form the ISITIMFB coupler needs.
///
/// The free-surface markers are stored left to right (tank-frame y increasing); marker 0 is the
/// contact point on the −y wall, marker N−1 the one on the +y wall.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/bem/laplace_bem.hpp"
#include "sloshing_vessel_sim/core/body/affine_load.hpp"
#include "sloshing_vessel_sim/core/tank/tank_config.hpp"
#include "sloshing_vessel_sim/core/tank/tank_frame.hpp"

namespace svs {

struct TankFlowImpl;  // private data (src/core/tank/tank_flow_impl.hpp)

/// Free-surface state: marker positions (tank frame, 2 × N) and Φ at the markers.
struct TankState {
  Eigen::Matrix2Xd markers;
  Eigen::VectorXd phi;
};

/// Rates of the free-surface state (same layout), and the stage's energy rates, which a driver
/// integrates with the same weights as the state (the energy budget, docs/tank_flow.md).
struct TankStateRate {
  Eigen::Matrix2Xd markers;
  Eigen::VectorXd phi;
  double absorbed_power = 0;  ///< rate of energy removal by the breaking absorber, ≥ 0 [W/m]
  /// Power of the wall pressure on the liquid, −∫_walls p ∂Φ/∂n dS [W/m], at the stage's
  /// accepted body accelerations: set by the driver from TankFlow::wallPower() after the loads.
  double wall_power = 0;
};

/// Monitored every step (docs/method.md §3).
struct TankDiagnostics {
  double volume_m2 = 0;             ///< liquid area of the section [m²], i.e. volume per metre
  double volume_error = 0;          ///< volume / (reference + pumped) − 1 [-]
  double kinetic_energy_J_m = 0;    ///< ½ρ∮Φ ∂Φ/∂n dS [J/m]
  double potential_energy_J_m = 0;  ///< ρ g ∫ Z dA [J/m]
  /// Liquid momentum ρ∮Φ n dS, tank components [kg/s per m]. The liquid force on the tank is
  /// −d/dt(momentum) + weight (in an inertial frame): an identity the tests use.
  Eigen::Vector2d momentum_B = Eigen::Vector2d::Zero();
  double eta_wall_neg_m = 0;  ///< elevation above the calm level at the −y wall [m]
  double eta_wall_pos_m = 0;  ///< at the +y wall [m]
  double spacing_ratio = 1;   ///< max / min marker spacing [-]
  double max_slope = 0;       ///< max |dz/dy| of the free surface [-]
};

/// Events the potential-flow model cannot represent: detected, counted, handled locally.
struct TankEvents {
  int roof_contact = 0;            ///< a contact point reached the top of a vertical side wall
  int wall_crossing = 0;           ///< a marker left the tank and was put back on the wall
  int steep_crest = 0;             ///< free-surface slope beyond the steepness limit
  int overturning = 0;             ///< markers out of order in y (the crest overturns): smoothed
  int stage_clip = 0;              ///< an RK stage's boundary had to be clipped into the tank
  int recoveries = 0;              ///< a step failed (BEM geometry) and was redone after smoothing
  int breaking_dissipation = 0;    ///< recoveries that also removed energy (breaking model)
  int ballast_limit = 0;           ///< a pump flow was refused: the tank is full or empty
  /// (Sub-)steps with the breaking absorber acting on some markers (a breaking crest or wall
  /// jet the markers cannot resolve).
  int breaking_absorber = 0;
  double first_event_time_s = -1;  ///< time of the first event of any kind, −1 if none
  /// Steps split into sub-steps because they exceeded stableTimeStep() (numerics, not an
  /// event of the flow: not in total()).
  long stability_substeps = 0;
  /// Switches to the reduced model (ReducedTankModel) after the BEM could not continue, and
  /// back; time spent on it; energy its impacts (and the switches' projection) removed [J/m].
  int model_switches = 0;
  double reduced_model_time_s = 0;
  double impact_energy_J_m = 0;
  int total() const {
    return roof_contact + wall_crossing + steep_crest + overturning + stage_clip + recoveries +
           ballast_limit + breaking_absorber + model_switches;
  }
};

/// A change of a tank between its BEM and its reduced model, with its time and reason.
struct TankModelSwitch {
  double time_s = 0;
  bool to_reduced = true;  ///< true: BEM → reduced; false: back to the BEM
  std::string reason;
};

class TankFlow {
 public:
  /// @throws ConfigError on an invalid config.
  TankFlow(const TankConfig& config, double gravity_m_s2);
  TankFlow(const TankFlow&) = delete;
  TankFlow& operator=(const TankFlow&) = delete;
  TankFlow(TankFlow&&) noexcept;
  TankFlow& operator=(TankFlow&&) noexcept;
  ~TankFlow();

  const TankConfig& config() const;
  int numMarkers() const;
  double dissipationMu() const;  ///< μ actually used [s/m]
  double gravity() const;        ///< g [m/s²]

  /// The explicit stability limit of the classical RK4 step for this free surface [s]: the
  /// highest wave the markers carry, k = π/Δs with Δs the smallest marker spacing (not below a
  /// quarter of the even spacing l/(N−1)), oscillates at ω = sqrt(g' k tanh(k h)); RK4 is
  /// stable on the imaginary axis for ω dt ≤ 2√2, and the limit keeps 10 % below that
  /// (docs/tank_flow.md §Time step). g' = gravity_scale · g is the apparent gravity. Where the
  /// breaking absorber acts at `state`, also ν k dt ≤ 2.5 (§Breaking absorber).
  double stableTimeStep(const TankState& state, double gravity_scale = 1.0) const;
  /// The same for the calm, evenly spaced surface.
  double stableTimeStep() const;
  /// Sub-steps needed to advance dt [s] within stableTimeStep(state, gravity_scale); counts a
  /// split step in TankEvents::stability_substeps.
  int stabilitySubsteps(double dt_s, const TankState& state, double gravity_scale = 1.0);

  /// Calm liquid at rest (markers evenly spaced on z = h, Φ = 0).
  TankState calmState() const;
  /// Free surface z = h + η(y) at rest relative to the tank with Φ(y) given at the markers.
  TankState initialState(const std::function<double(double)>& eta,
                         const std::function<double(double)>& phi) const;

  /// One BEM stage at `state` with the tank frame `frame` (its accelerations are not used).
  /// Fills `rate`. @throws std::runtime_error (with the time) if the BEM fails, or if its
  /// solution is unphysical: the liquid's kinetic energy relative to the tank above 2 m g H
  /// (no sloshing holds that much), or its volume off initial + pumped by more than
  /// `numerics.volume_tolerance` (docs/tank_flow.md §Physical-state checks).
  void evaluate(const TankState& state, const TankFrame& frame, TankStateRate* rate);

  /// Liquid loads for the last evaluate() (same state and frame): the Φ_t problems with the
  /// same factorisation. Also stores the wall pressure at `frame`'s accelerations (used for
  /// the next stage's porous-wall leakage and for output).
  AffineLoad loads(const TankFrame& frame);

  /// The coupler's choice of body accelerations for the last loads(): stores the wall
  /// pressure at `a` (porous leakage of the next stage, output).
  void commitAcceleration(const TankFrame& frame, const Eigen::Vector3d& a);

  /// The liquid-load check of a stage (docs/tank_flow.md §Physical-state checks): the load `f`
  /// (y, z, x-moment about the body origin, earth frame) of the last evaluate() at the body
  /// accelerations `a` (ÿ, z̈, α̈) of `frame`, beyond the liquid's weight, must stay within its
  /// mass times the largest acceleration a tank point has with gravity (at most 2 g), the
  /// moment within that times the farthest tank corner's distance R from the body origin.
  /// @throws std::runtime_error naming the tank and both values otherwise.
  void checkLiquidLoad(const TankFrame& frame, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& f) const;

  /// ISITIMFB's solve: the liquid load for the body accelerations of `frame` from ONE Φ_t
  /// problem (same factorisation as the last evaluate()); also stores the wall pressure.
  Eigen::Vector3d loadsAt(const TankFrame& frame);

  /// Wall pressure [Pa] at the wall nodes of the last loads() call, with their tank-frame
  /// positions (2 × n), in boundary order.
  const Eigen::VectorXd& wallPressure() const;
  const Eigen::Matrix2Xd& wallNodes() const;

  /// Diagnostics of `state` (uses the last evaluate() at that state for the energy).
  TankDiagnostics diagnostics(const TankState& state, const TankFrame& frame) const;

  /// Ballast pump: volumetric flow Q into the tank per unit length [m²/s] (< 0 pumps out),
  /// entering uniformly through the bottom as Neumann inflow, from the next stage on, for a
  /// step of dt [s]. Refused (set to 0, counted in TankEvents::ballast_limit) when the
  /// calm-equivalent depth, raised by the step's volume Q·dt over the breadth, would come
  /// within 2 % of the side-wall top (filling) or bottom (emptying). Returns the flow applied.
  double setInflow(double q_m2_s, double dt_s = 0.0);
  /// The same, and refused also when the liquid at a wall of `state`, raised by the same
  /// Q·dt/l, would come that close: the lower contact point to the side-wall bottom
  /// (emptying) or the higher to its top (filling). A heeled or sloshing tank dries at one wall
  /// long before its calm-equivalent depth reaches the limit, and a dry bottom is beyond this
  /// model. So no flow, however large, can carry the liquid past a limit within the step.
  double setInflow(double q_m2_s, const TankState& state, double dt_s = 0.0);
  /// Adds Q·dt to the pumped volume after a step of dt [s] (exact for Q constant in the step).
  void accountInflow(double dt_s);
  /// Volume delivered by the pump since the reference volume was set [m²].
  double pumpedVolume() const;
  /// The liquid area the tank holds: the reference volume plus the pumped one [m²].
  double liquidVolume() const;

  /// Sets the reference for TankDiagnostics::volume_error to the volume of `state`.
  void setReferenceVolume(const TankState& state);
  /// Assembles the BEM rows on the threads of the task arena it runs in (a TaskRunner's). The
  /// results are the same to the last bit either way.
  void setParallelAssembly(bool on);

  /// Redistributes markers evenly in arc length along the free-surface spline, Φ with it.
  void regrid(TankState* state) const;

  /// Sets the breaking absorber for the (sub-)step starting from `state` (docs/tank_flow.md
  /// §Breaking absorber): markers where the surface turns by more than
  /// `numerics.breaking_angle` between its segments, and their neighbours, get a surface
  /// pressure ρ ν φ_n in the following stages. Counts TankEvents::breaking_absorber at time t [s]
  /// when any marker is flagged. ν is capped so that a (sub-)step of dt [s] stays stable
  /// (0: no cap). Returns the number of markers the absorber acts on.
  int setBreakingAbsorber(const TankState& state, double t_s, double dt_s);
  /// The energy account of the accepted steps (docs/tank_flow.md §Energy budget): the energy
  /// the absorber removed and the work the walls did on the liquid [J/m]. A driver adds each
  /// step's ∫ absorbed_power dt and ∫ wall_power dt with the RK4 weights of its stages.
  double absorbedEnergy() const;
  double wallWork() const;
  void accountStageEnergies(double dt_s, const TankStateRate& k1, const TankStateRate& k2,
                            const TankStateRate& k3, const TankStateRate& k4);
  /// −∫_walls p ∂Φ/∂n dS [W/m] for the wall pressure last stored (loads(), commitAcceleration(),
  /// loadsAt()): the power of the walls on the liquid.
  double wallPower() const;

  /// Checks and repairs `state` after a step (walls, roof, order, steepness), counting events
  /// at time t [s]. Returns true if anything was repaired.
  bool enforceConstraints(TankState* state, double t_s);
  const TankEvents& events() const;
  /// Records a model switch (counted in TankEvents::model_switches) and the reduced model's
  /// time and impact energy (the drivers own the reduced model; the log lives here).
  void recordModelSwitch(const TankModelSwitch& s);
  void accountReducedModel(double dt_s, double impact_energy_J_m);
  const std::vector<TankModelSwitch>& modelSwitches() const;

  /// Last resort after a failed step: smooths the whole free surface (one 1-2-1 pass on z and
  /// Φ, volume kept), regrids, and counts a recovery at time t [s]. With `dissipate` it first
  /// halves the surface's and Φ's deviations from their means (a crude breaking model that
  /// removes energy; counted in TankEvents::breaking_dissipation).
  void recover(TankState* state, double t_s, bool dissipate = false);

  /// Free-surface elevation above the calm level at tank-frame y (interpolated) [m].
  double elevationAt(const TankState& state, double y_m) const;

  /// The flow's own state besides TankState (events, reference volume, ballast pump and its
  /// account, and the wall dynamic pressure that the porous-wall leakage of the next stage
  /// uses), for checkpoints. After restore() call evaluate() before loads().
  /// What a step attempt changes besides TankState and the events: the wall dynamic pressure the
  /// next stage's porous leakage uses, the absorber and its energy account. A driver puts it
  /// back before it redoes a failed step, so the attempt starts as the first one did.
  struct AttemptState {
    Eigen::VectorXd wall_dynamic_pressure;  ///< p_d at the wall nodes of the last loads() [Pa]
    Eigen::VectorXd absorber_nu;            ///< absorber ν per marker [m/s]
    double absorbed_energy_J_m = 0;
    double wall_work_J_m = 0;
  };
  AttemptState attemptState() const;
  void restoreAttemptState(const AttemptState& a);
  /// Zero wall dynamic pressure (no porous leakage in the next stage): for a surface without
  /// a history, e.g. one the reduced model hands back (CoupledSimulation).
  void resetWallDynamicPressure();
  struct Checkpoint {
    TankEvents events;
    std::vector<TankModelSwitch> switches;
    double initial_volume = 0, pumped_volume_m2 = 0, inflow_m2_s = 0, reference_fs_area = 0;
    bool ballast_limited = false;
    AttemptState attempt;
  };
  Checkpoint checkpoint() const;
  void restore(const Checkpoint& c);

 private:
  double applyInflow(double q_m2_s, double lowest_m, double highest_m, double dt_s);
  void regridSpline(TankState* state) const;
  std::unique_ptr<TankFlowImpl> impl_;
};

}  // namespace svs
