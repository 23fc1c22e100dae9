// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Scenario sections for the vessel: body, moorings, control, coupling, tanks (keys in
/// docs/configuration.md). Read through ParamSource.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/body/planar_motion.hpp"
#include "sloshing_vessel_sim/core/body/rigid_body.hpp"
#include "sloshing_vessel_sim/core/common/param_source.hpp"
#include "sloshing_vessel_sim/core/coupling/coupling_config.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow_config.hpp"
#include "sloshing_vessel_sim/core/tank/tank_config.hpp"

namespace svs {

enum class BodyMotionMode { kFree, kPrescribed };

struct BodyScenario {
  BodyMotionMode motion = BodyMotionMode::kPrescribed;  ///< `body.motion`
  PrescribedMotionConfig prescribed;                    ///< `body.prescribed.*`
  Eigen::Vector3d initial = Eigen::Vector3d::Zero();    ///< `body.initial.{sway,heave,roll}`
  RigidBodyConfig rigid;                ///< `body.mass`, `body.cog`, `body.roll_inertia`
  double roll_linear_damping = 0.0;     ///< `body.damping.roll_linear` [N·m·s/m], [0, 1e12]
  double roll_quadratic_damping = 0.0;  ///< `body.damping.roll_quadratic` [N·m·s²/m], [0, 1e12]
};

/// Linear springs and dampers at the body origin (`mooring.*`), each [0, 1e12].
struct MooringConfig {
  double sway_stiffness = 0, sway_damping = 0;    ///< [N/m/m], [N·s/m/m]
  double heave_stiffness = 0, heave_damping = 0;  ///< [N/m/m], [N·s/m/m]
  double roll_stiffness = 0, roll_damping = 0;    ///< [N·m/rad/m], [N·m·s/rad/m]
  /// The load (F_y, F_z, M_o) for a pose and velocity.
  Eigen::Vector3d load(const Eigen::Vector3d& q, const Eigen::Vector3d& v) const;
};

/// A pump's on/off schedule: `flow` switched on at `start` and off at `stop`, each switch a
/// half-cosine ramp of length `ramp` beginning at that instant, so the flow's time derivative
/// stays bounded (≤ π·|flow|/(2·ramp)) for the BEM:
///   Q(t) = flow·(R(t − start) − R(t − stop)),  R(τ) = 0 (τ < 0), (1 − cos(πτ/ramp))/2
///   (0 ≤ τ ≤ ramp), 1 (τ > ramp).
/// Full flow runs from start + ramp to stop, the ramp-down ends at stop + ramp, and the volume
/// delivered is exactly flow·(stop − start).
struct PumpSchedule {
  double flow_m2_s = 0.0;  ///< [m²/s per unit length]; > 0 fills (ballast), ≥ 0 (transfer)
  double start_s = 0.0;    ///< [s], [0, 1e6]
  double stop_s = 0.0;     ///< [s], (start, 1e6]
  double ramp_s = 1.0;     ///< [s], (0, 1e4]
  /// Q(t) [m²/s].
  double at(double t_s) const;
  /// (1/(t1 − t0)) ∫ Q dt over [t0, t1] (exact): the constant flow to apply in a step, so that
  /// the steps' volumes add up to volume() exactly. Q(t0) if t1 ≤ t0.
  double meanOver(double t0_s, double t1_s) const;
  /// ∫ Q dt over all time: flow·(stop − start) [m²].
  double volume() const { return flow_m2_s * (stop_s - start_s); }
  /// Time after which Q is 0: stop + ramp [s].
  double end() const { return stop_s + ramp_s; }
};

/// `control.ballast[]`: a pump between the sea and one tank (through its bottom).
struct BallastPump {
  std::string tank;     ///< `tank`: a `tanks[].name`
  int tank_index = -1;  ///< index into VesselScenario::tanks
  PumpSchedule schedule;
};

/// `control.transfer[]`: the same flow leaves tank `from` and enters tank `to`.
struct BallastTransfer {
  std::string from, to;
  int from_index = -1, to_index = -1;
  PumpSchedule schedule;  ///< flow ≥ 0, from → to
};

struct VesselScenario {
  BodyScenario body;
  MooringConfig mooring;
  Eigen::Vector3d constant_wrench = Eigen::Vector3d::Zero();  ///< `control.constant_wrench`
  CouplingConfig coupling;
  bool outer_flow_enabled = false;  ///< `outer_flow.enabled`
  /// `body.hull` and `outer_flow.*` (`outer_flow.memory` is sea.memory_mode; time step and
  /// gravity from the scenario).
  HullHydrodynamicsConfig sea;
  /// `outer_flow.stability_check`: VesselSimulation refuses an outer flow whose own free
  /// response grows (outerMemoryStability(), docs/outer_flow.md §10).
  bool outer_stability_check = true;
  std::vector<TankConfig> tanks;           ///< `tanks[]`
  std::vector<BallastPump> ballast;        ///< `control.ballast[]`
  std::vector<BallastTransfer> transfers;  ///< `control.transfer[]`
};

/// Reads the vessel sections; every problem is appended to `errors`. The scenario's gravity and
/// time step (validated by the scenario) are the outer flow's.
VesselScenario loadVesselScenario(ParamSource& params, double gravity_m_s2, double time_step_s,
                                  ConfigErrors& errors);

}  // namespace svs
