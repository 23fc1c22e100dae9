// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Frequency-domain coefficients of a hull section measured on its own time-domain outer flow
/// (docs/outer_flow.md §5): added mass a_jk(ω) and damping b_jk(ω) from forced harmonic runs
/// of each mode, and the wave excitation F_j(ω) (linear Froude–Krylov + diffraction) from a
/// run of the fixed section in regular waves. They are what a naval architect tabulates, and
/// the ingredients of the linear frequency-domain response that the coupled time-domain runs
/// are checked against (tests, scripts/validate).
///
/// Conventions: modes and loads (sway y, heave z, roll α about the body origin o, the calm
/// waterline centre), earth axes; a motion x_k = Re(X_k e^{iωt}) gives the load
/// f_j = Re(Z_jk X_k e^{iωt}), Z_jk = ω² a_jk − iω b_jk. The excitation is the complex
/// amplitude per metre of wave amplitude for the incident wave of the sea-state module with
/// zero phase, crest at y = 0 at t = 0 (`waves.direction` +1 travels towards +y).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "sloshing_vessel_sim/core/outer/exact_outer_flow.hpp"
#include "sloshing_vessel_sim/core/outer/hull_hydrodynamics.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

namespace svs {

/// Forced-run protocol: x = X r(t/T_r) sin ωt with the C² ramp r(u) = u − sin(2πu)/2π over
/// `ramp_periods`, `total_periods` in all, a harmonic fit (with a quadratic drift) over the
/// last `fit_periods` (the memory of the ramp has died out by then at the default 14).
struct ForcedRunOptions {
  int ramp_periods = 3;   ///< [1, 100]
  int total_periods = 14; ///< > ramp_periods + fit_periods
  int fit_periods = 2;    ///< [1, 100]
};

/// Column `mode` of Z(ω) (all three load components) by a forced run of an independent
/// stepper on `model`. @throws std::invalid_argument for a bad mode, ω or options.
Eigen::Vector3cd radiationImpedance(const std::shared_ptr<const OuterFlowModel>& model, int mode,
                                    double omega_rad_s, const ForcedRunOptions& options = {});

/// A forced run of the `exact` memory mode (ExactOuterFlow on panelsAtPose() of the hull).
struct ExactForcedRun {
  /// First harmonic of the load over that of the motion, column `mode` of Z(ω) at this
  /// amplitude (→ radiationImpedance() as the amplitude → 0).
  Eigen::Vector3cd impedance = Eigen::Vector3cd::Zero();
  /// Mean load over the fit periods (second order in the amplitude) [N/m, N/m, N m/m].
  Eigen::Vector3d mean_load = Eigen::Vector3d::Zero();
  double seconds_per_step = 0.0;  ///< wall clock of ExactOuterFlow::advance (information)
  int steps = 0;
};

/// Forced harmonic motion of `mode` with amplitude X [m or rad] (the protocol of
/// radiationImpedance()) in the `exact` memory mode: the wetted surface and its memory follow
/// the body (with kExtendedLid, the lid moves with it). `model` is the section's mean-position
/// model (of `hull`; its config, mean surface and lid; its memory kernels are not used), so the
/// callers that compare with radiationImpedance() share it.
/// @throws std::invalid_argument for a bad mode, ω, amplitude or options, or a pose whose wetted
///         surface changes topology (panelsAtPose()).
ExactForcedRun exactRadiationImpedance(const HullSection& hull, const OuterFlowModel& model,
                                       int mode, double omega_rad_s, double amplitude,
                                       const ForcedRunOptions& options = {},
                                       const ExactOuterFlowOptions& exact = {});

/// Excitation per unit wave amplitude (FK on the upright wetted surface + diffraction on the
/// mean panels) from a run of the fixed section in a regular wave of period 2π/ω ramped in over
/// two periods; `model` is reused (not rebuilt). `direction` is +1 or −1.
Eigen::Vector3cd waveExcitation(const HullHydrodynamicsConfig& config,
                                const std::shared_ptr<const OuterFlowModel>& model,
                                double omega_rad_s, int direction = 1,
                                const ForcedRunOptions& options = {});

struct HydrodynamicCoefficients {
  double omega_rad_s = 0.0;
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();  ///< a_jk [kg/m, kg, kg m/m, kg m²/m]
  Eigen::Matrix3d damping = Eigen::Matrix3d::Zero();     ///< b_jk, per unit length
  Eigen::Vector3cd excitation = Eigen::Vector3cd::Zero();  ///< F_j per metre of wave amplitude
};

/// a, b (three forced runs) and F (one fixed-body run) at ω.
HydrodynamicCoefficients hydrodynamicCoefficients(
    const HullHydrodynamicsConfig& config, const std::shared_ptr<const OuterFlowModel>& model,
    double omega_rad_s, int direction = 1, const ForcedRunOptions& options = {});

}  // namespace svs
