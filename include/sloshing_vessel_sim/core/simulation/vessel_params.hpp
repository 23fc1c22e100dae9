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
#include "sloshing_vessel_sim/core/simulation/pump_schedule.hpp"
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
