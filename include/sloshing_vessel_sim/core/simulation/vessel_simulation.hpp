// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The whole simulation of one scenario behind one stable API (issue 5), for the ROS node and
/// the offline runner: it owns the incident sea, the body with its tanks (CoupledSimulation)
/// or the prescribed motion (one PrescribedTankSimulation per tank), and the outer flow
/// (HullHydrodynamics), and steps them by the scenario's time step.
///
/// Inputs between steps: setSeaState() (cross-fade from now), setControlWrench(),
/// setBallastFlow(). Outputs: pose, velocity, tank states and free surfaces, the named loads.
/// checkpoint()/restore() save and return to a complete state (in memory), reset() returns to
/// the scenario's start. Invalid input throws and leaves the simulation as it was.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/coupling/coupled_simulation.hpp"
#include "sloshing_vessel_sim/core/coupling/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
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
  bool freeMotion() const { return coupled_ != nullptr; }

  /// One step of scenario().time_step_s.
  void step();
  double time() const;
  Eigen::Vector3d pose() const;      ///< (y_o [m], z_o [m], α [rad])
  Eigen::Vector3d velocity() const;  ///< (ẏ_o, ż_o, α̇)

  /// Cross-fades the incident sea to `sea` from time(). @throws ConfigError (nothing changes).
  void setSeaState(const SeaStateConfig& sea);
  const IncidentWaveField& waves() const { return waves_; }
  /// External control wrench (F_y [N/m], F_z [N/m], M_x [N m/m]) from the next stage on.
  /// @throws std::invalid_argument if a component is not finite or |·| > 1e12.
  void setControlWrench(const Eigen::Vector3d& wrench);
  const Eigen::Vector3d& controlWrench() const { return wrench_; }
  /// Ballast pump flow into tank k [m²/s per unit length] from the next step on; returns the
  /// flow applied (0 at an overfill/empty limit of the tank's current state, counted in its
  /// events; TankFlow::setInflow(q, state)).
  /// @throws std::out_of_range for a bad k, std::invalid_argument for a non-finite flow.
  double setBallastFlow(int k, double flow_m2_s);

  int numTanks() const { return static_cast<int>(scenario_.vessel.tanks.size()); }
  const TankConfig& tankConfig(int k) const;
  /// Free-surface markers (tank frame, 2 × n [m]) and Φ of tank k.
  const TankState& tankState(int k) const;
  TankFlow& tank(int k);
  /// Diagnostics of tank k at the current state.
  TankDiagnostics tankDiagnostics(int k);

  /// Every named load at the current state (one extra stage): free motion: each added load
  /// (mooring, roll_damping, control, hydrostatic, froude_krylov), tank.<name>,
  /// radiation_diffraction, weight; prescribed motion: tank.<name>.
  std::vector<std::pair<std::string, Eigen::Vector3d>> loads();
  /// Diagnostics of tank k from the stage loads() just evaluated (no extra solve).
  TankDiagnostics tankDiagnosticsAfterLoads(int k);

  const CoupledSimulation* coupled() const { return coupled_.get(); }
  const HullHydrodynamics* hull() const { return sea_.get(); }
  /// The growth test of the outer flow run at construction (outer_flow.stability_check; its
  /// ratio is 0 and duration 0 when it was not run).
  const OuterMemoryStability& outerStability() const { return stability_; }

  /// A complete in-memory state: restoring it and stepping again gives the same results.
  struct Checkpoint;
  std::shared_ptr<const Checkpoint> checkpoint() const;
  /// @throws std::invalid_argument for a checkpoint of another simulation (nothing changes).
  void restore(const Checkpoint& c);
  /// Back to the scenario's start (t = 0, initial offsets, calm liquid, the scenario's sea and
  /// control wrench): restores the checkpoint taken at construction (no kernel rebuild).
  void reset();

 private:
  void build();  // constructor body: sea, body, tanks, outer flow and their loads
  void checkOuterStability();

  ScenarioConfig scenario_;
  IncidentWaveField waves_;
  Eigen::Vector3d wrench_ = Eigen::Vector3d::Zero();
  PrescribedMotion motion_;
  std::vector<std::unique_ptr<PrescribedTankSimulation>> prescribed_;
  std::unique_ptr<HullHydrodynamics> sea_;  // before coupled_: outlives it
  std::unique_ptr<CoupledSimulation> coupled_;
  long steps_ = 0;
  OuterMemoryStability stability_;
  std::shared_ptr<const Checkpoint> initial_;
};

}  // namespace svs
