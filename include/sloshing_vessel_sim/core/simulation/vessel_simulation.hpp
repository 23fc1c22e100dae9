// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The whole simulation of one scenario behind one stable API, for the ROS node and
/// the offline runner: it owns the incident sea, the body with its tanks (CoupledSimulation)
/// or the prescribed motion (one PrescribedTankSimulation per tank), and the outer flow
/// (HullHydrodynamics), and steps them by the scenario's time step.
///
/// Inputs between steps: setSeaState() (cross-fade from now), setControlWrench(),
/// setBodyControlWrench(), commandPump() / releasePump(). The scenario's ballast schedules
/// (`control.ballast`, `control.transfer`) run inside step() (BallastControl). Outputs: pose,
/// velocity, tank states and free surfaces, the named loads, the pumps' flows and events.
/// checkpoint()/restore() save and return to a complete state (in memory), reset() returns to
/// the scenario's start. Invalid input throws and leaves the simulation as it was.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/coupling/coupled_simulation.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/simulation/ballast_control.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/tank/prescribed_tank_simulation.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"

namespace svs {

class VesselSimulation {
 public:
  /// @throws ConfigError if the scenario cannot be built (it is expected to be validated by
  ///         loadScenarioConfig already).
  /// @throws ConfigError naming outer_flow.memory_length if the outer flow's own free response
  ///         grows (outer_flow.stability_check, on by default).
  explicit VesselSimulation(const ScenarioConfig& scenario);
  ~VesselSimulation();
  VesselSimulation(const VesselSimulation&) = delete;
  VesselSimulation& operator=(const VesselSimulation&) = delete;

  const ScenarioConfig& scenario() const { return scenario_; }
  /// What the user should know before running, one sentence each: a tank whose explicit
  /// stability limit (TankFlow::stableTimeStep) is below simulation.time_step is advanced in
  /// sub-steps, slower than it need be; the sentence names the limit and the two ways out.
  std::vector<std::string> warnings() const;
  bool freeMotion() const { return coupled_ != nullptr; }

  /// One step of scenario().time_step_s. Before it the ballast control sets the tanks'
  /// inflows for the step [t, t + dt] (schedules and held commands, tank limits; see
  /// BallastControl); a step that throws delivers no pump volume.
  void step();
  double time() const;
  Eigen::Vector3d pose() const;      ///< (y_o [m], z_o [m], α [rad])
  Eigen::Vector3d velocity() const;  ///< (ẏ_o, ż_o, α̇)
  /// (ÿ_o, z̈_o, α̈) at the current state: free motion, the coupled solution of the last stage
  /// (zero before the first step); prescribed motion, the prescribed acceleration.
  Eigen::Vector3d acceleration() const;

  /// Cross-fades the incident sea to `sea` from time(). @throws ConfigError (nothing changes).
  void setSeaState(const SeaStateConfig& sea);
  const IncidentWaveField& waves() const { return waves_; }
  /// External control wrench (F_y [N/m], F_z [N/m], M_x [N m/m]) from the next stage on.
  /// @throws std::invalid_argument if a component is not finite or |·| > 1e12.
  void setControlWrench(const Eigen::Vector3d& wrench);
  const Eigen::Vector3d& controlWrench() const { return wrench_; }
  /// A second control wrench in body axes (F_y^B, F_z^B [N/m], M_x [N m/m]), turned into earth
  /// axes by each stage's roll and added to controlWrench() (a fin or thruster fixed to the
  /// hull); zero at the start and after reset(). @throws std::invalid_argument as above.
  void setBodyControlWrench(const Eigen::Vector3d& wrench);
  const Eigen::Vector3d& bodyControlWrench() const { return body_wrench_; }
  /// Holds flow [m²/s per unit length] (+ fills, − empties) for tank k's own pump, between the
  /// sea and the tank through its bottom, from the next step on, until the next command,
  /// releasePump(k), reset(), or restore() of a checkpoint taken without it. While it is held,
  /// every schedule touching tank k is suspended (a `control.ballast` on k and a
  /// `control.transfer` with k at either end, so a transfer never runs at one end only). The
  /// tank limits still apply: refused, the applied flow is 0 and a BallastLimitEvent with pump
  /// "command (tank 'NAME')" is recorded; the command's pump stays stopped (no new event for
  /// another value refused, after a release too) until a command runs again (a resumed event).
  /// @throws std::out_of_range for a bad k, std::invalid_argument for a flow that is not
  ///         finite or outside ±maxPumpFlow(k) (nothing changes).
  void commandPump(int k, double flow_m2_s);
  /// Tank k's pump-flow range [m²/s per m]: TankConfig::maxPumpFlow (0.1 l √(g H)).
  /// @throws std::out_of_range for a bad k.
  double maxPumpFlow(int k) const;
  /// Releases tank k's command: from the next step on its schedules run again (and without
  /// any its inflow is 0). @throws std::out_of_range for a bad k.
  void releasePump(int k);
  /// The net flow applied to tank k in the last step [m²/s per unit length] (+ into the tank;
  /// all pumps, after the limits): 0 before the first step. @throws std::out_of_range.
  double appliedPumpFlow(int k) const;
  /// Every pump's stop and resumption at a tank limit since the start (reset() clears them;
  /// restore() returns to the checkpoint's list).
  const std::vector<BallastLimitEvent>& ballastEvents() const { return ballast_.events(); }
  /// The pumps (schedules and per-tank commands): flows, delivered volumes, stops.
  const BallastControl& ballast() const { return ballast_; }

  int numTanks() const { return static_cast<int>(scenario_.vessel.tanks.size()); }
  const TankConfig& tankConfig(int k) const;
  /// Free-surface markers (tank frame, 2 × n [m]) and Φ of tank k.
  const TankState& tankState(int k) const;
  TankFlow& tank(int k);
  /// True while tank k runs on its reduced model (docs/tank_flow.md §Reduced model).
  bool onReducedModel(int k) const;
  /// Diagnostics of tank k at the current state.
  TankDiagnostics tankDiagnostics(int k);

  /// Every named load at the current state (one extra stage): free motion: each added load
  /// (mooring, roll_damping, control, hydrostatic, froude_krylov), tank.<name>,
  /// radiation_diffraction, weight; prescribed motion: tank.<name>.
  std::vector<std::pair<std::string, Eigen::Vector3d>> loads();
  /// Diagnostics of tank k from the stage loads() just evaluated (no extra solve).
  TankDiagnostics tankDiagnosticsAfterLoads(int k);

  const CoupledSimulation* coupled() const { return coupled_.get(); }
  /// The sea's loads on the hull (the outer flow); null without `outer_flow.enabled`.
  const HullHydrodynamics* hydrodynamics() const { return sea_.get(); }
  /// The growth test of the outer flow run at construction (outer_flow.stability_check; its
  /// ratio is 0 and duration 0 when it was not run).
  const OuterMemoryStability& outerStability() const { return stability_; }

  /// A complete in-memory state: restoring it and stepping again gives the same results. It
  /// includes the ballast control (pump accounts, limit states, held commands, events) and
  /// the tanks' inflows.
  struct Checkpoint;
  std::shared_ptr<const Checkpoint> checkpoint() const;
  /// @throws std::invalid_argument for a checkpoint of another simulation (nothing changes).
  void restore(const Checkpoint& c);
  /// Back to the scenario's start (t = 0, initial offsets, calm liquid, the scenario's sea and
  /// control wrench, no pump command, no ballast event): restores the checkpoint taken at
  /// construction (no kernel rebuild).
  void reset();

 private:
  void build();  // constructor body: sea, body, tanks, outer flow and their loads
  double setInflow(int k, double flow_m2_s);  // tank k's pump, recorded in inflow_
  void checkOuterStability();

  ScenarioConfig scenario_;
  IncidentWaveField waves_;
  Eigen::Vector3d wrench_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_wrench_ = Eigen::Vector3d::Zero();
  PrescribedMotion motion_;
  std::vector<std::unique_ptr<PrescribedTankSimulation>> prescribed_;
  std::unique_ptr<HullHydrodynamics> sea_;  // before coupled_: outlives it
  std::unique_ptr<CoupledSimulation> coupled_;
  long steps_ = 0;
  BallastControl ballast_;
  std::vector<double> inflow_;   // each tank's inflow as last set [m²/s per m]
  std::vector<double> applied_;  // each tank's inflow in the last step [m²/s per m]
  OuterMemoryStability stability_;
  std::shared_ptr<const Checkpoint> initial_;
};

}  // namespace svs
