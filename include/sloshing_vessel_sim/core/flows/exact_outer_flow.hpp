// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Time-domain radiation of a 2-D section in deep water, `exact` memory mode (method.md §4;
/// derivation and measurements in docs/outer_flow.md §8): the body-exact wetted surface S(t)
/// at every step and the memory integral over the PAST wetted surfaces S(τ), with the
/// waterline term of the moving intersection with z = 0.
///
/// Green's theorem in space-time for φ_S and the transient Green function
/// G = δ(t−τ)[ln r − ln r₁] + H(t−τ) F (normals n out of the fluid, notation.md) gives for P on
/// S(t) (docs/outer_flow.md §8.1, eq. (O.12)):
///
///   π φ(P,t) − ∫_{S(t)} [φ ∂G0/∂n_Q − G0 b] dS_Q
///     = ∫₀ᵗ dτ ∫_{S(τ)} [φ ∂F/∂n_Q − F b](P, Q, t−τ) dS_Q
///       + (1/g) ∫₀ᵗ dτ Σ_± σ± V± [φ F_s + F φ_τ](P, Q±(τ), t−τ),
///
/// b = ∂φ_S/∂n, Q± the waterline points (σ+ = +1 for the one on the +y side, σ− = −1), V±
/// their horizontal velocities, F_s = ∂F/∂s the derivative in the elapsed time and φ_τ the
/// time derivative of φ at the fixed free-surface point Q±. On a fixed surface (V± = 0) this is
/// the `mean_position` equation for φ_S (outer_flow.hpp), with the same lag weights: the
/// stepper below then reproduces OuterFlowStepper fed with velocities to rounding.
///
/// Discretisation: constant panels (the caller's OuterPanels at each step, same count and
/// order, e.g. panelsAtPose()), the lag rule of lagSamples() with the geometry of each past
/// step held over its hat, φ and V± at the waterline extrapolated / differenced from the
/// panel values. Pressure p = −ρ(φ_t + ½|∇φ|²) at the panel midpoints, φ_t at the fixed earth
/// point from φ along the panel index by backward differences (order ≤ 4) minus V_c·∇φ (V_c
/// the velocity of the midpoint), ∇φ = (∂φ/∂s) t + b n.
///
/// Use: forced-motion runs (exactRadiationImpedance(), `vessel_sim hydro --amplitudes`) and the
/// coupled stepping through HullHydrodynamics (`outer_flow.memory: exact`, a lagged correction
/// to the mean mode, docs/outer_flow.md §8.5). The normal data b may include the incident wave
/// (−∂φ_I/∂n). IrregularFrequencyRemoval::kNone only. Cost per step O(N² n_g × samples of the K
/// lags) kernel evaluations (no precomputed matrices): an offline mode.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

#include "sloshing_vessel_sim/core/bem/transient_green_function.hpp"
#include "sloshing_vessel_sim/core/flows/outer_flow.hpp"

namespace svs {

/// Weights c_m of the backward difference dy/dt ≈ (1/Δt) Σ_m c_m y_{n−m} of order p ∈ [0, 4]
/// (the derivative of the interpolating polynomial at the newest point; p = 0 gives {0}), the
/// φ_t rule of ExactOuterFlow.
std::vector<double> backwardDifference(int order);

struct ExactOuterFlowOptions {
  /// The waterline term of (O.12); off only to measure its effect (it is second order in the
  /// motion amplitude).
  bool waterline_term = true;
};

/// Loads at the newest step, about the body origin the panels' modes were built for.
struct ExactOuterForce {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();      ///< −ρ ∫ (φ_t + ½|∇φ|²) n_k dS
  Eigen::Vector3d quadratic = Eigen::Vector3d::Zero();  ///< its −ρ ∫ ½|∇φ|² n_k dS part
};

class ExactOuterFlow {
 public:
  /// @param panel_count N, the number of panels passed to every advance() (>= 2)
  /// @throws ConfigError for an invalid config, kExtendedLid, or N < 2.
  ExactOuterFlow(const OuterFlowConfig& config, int panel_count,
                 const ExactOuterFlowOptions& options = {});

  const OuterFlowConfig& config() const { return config_; }
  int memorySteps() const { return memory_steps_; }
  int steps() const { return steps_; }
  double time() const { return steps_ * config_.time_step_s; }

  /// Advances to t + Δt on `panels` (the wetted surface at t + Δt: N panels in the order of
  /// the previous steps, from the +y waterline point round to the −y one) with the normal data
  /// b = ∂φ_S/∂n per panel at t + Δt (V_B·n for radiation). Returns the loads at t + Δt.
  /// @throws std::invalid_argument for a panel count or b size other than N.
  ExactOuterForce advance(const OuterPanels& panels, const Eigen::VectorXd& normal_data);

  /// φ_S and φ_t on the newest panels.
  const Eigen::VectorXd& phi() const { return phi_; }
  const Eigen::VectorXd& phiT() const { return phi_t_; }

  /// Back to rest at t = 0.
  void reset();

 private:
  /// One stored step: source quadrature points (hull Gauss points, then the two waterline
  /// points), their weights and normals, and the data multiplying the kernels.
  struct Record {
    std::vector<double> qy, qz;   ///< nq + 2 points [m]
    std::vector<double> cx, cy, cz;  ///< w n_y φ, w n_z φ (dipole), w b (source), per point
    double wl_phi[2] = {0.0, 0.0};   ///< σ V φ / g at the waterline points
    double wl_phit[2] = {0.0, 0.0};  ///< σ V φ_τ / g
    Eigen::Matrix2Xd centre;         ///< panel midpoints [m]
    Eigen::Vector2d waterline[2];    ///< Q+, Q−
    Eigen::VectorXd phi;             ///< φ per panel
    double wl_value[2] = {0.0, 0.0};  ///< φ extrapolated to Q±
  };
  const Record& record(int lag) const;  ///< lag ≥ 1: the step n + 1 − lag (needs lag ≤ steps_)

  OuterFlowConfig config_;
  ExactOuterFlowOptions options_;
  TransientGreenFunction green_;
  int n_ = 0;
  int memory_steps_ = 0;
  int steps_ = 0;
  int head_ = 0;  ///< ring slot of the newest step
  std::vector<double> gx_, gw_;                     ///< space Gauss rule on [−1, 1]
  std::vector<std::vector<LagSample>> lag_rules_;  ///< k = 0 … K
  std::vector<Record> ring_;                        ///< K + 1 slots (enough for BDF4)
  std::vector<double> net_flux_;                    ///< Σ L b per step (uniform tail)
  Eigen::VectorXd phi_, phi_t_;
  double wl_phit_last_[2] = {0.0, 0.0};
};

}  // namespace svs
