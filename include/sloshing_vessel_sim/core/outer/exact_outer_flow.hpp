// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Time-domain radiation of a 2-D section in deep water, `exact` memory mode (docs/method.md §4;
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
/// Discretisation: the caller's OuterPanels at each step (same count and order, e.g.
/// panelsAtPose()) with the elements of OuterFlowConfig::hull_elements: constant panels, or the
/// quadratic B-splines of bspline_hull_rankine.hpp rebuilt on each step's panels (the unknowns
/// are their coefficients, the body data are given at their collocation points). The lag rule
/// of lagSamples() with the geometry of each past step held over its hat; φ and V± at the
/// waterline: the end coefficient of the spline, or extrapolated from the two end panels, and
/// differenced in time. Pressure p = −ρ(φ_t + ½|∇φ|²) at the collocation points, φ_t at the
/// fixed earth point from φ at the (moving) collocation point by backward differences
/// (order ≤ 4) minus V_c·∇φ (V_c the point's velocity), ∇φ = (∂φ/∂s) t + b n with ∂φ/∂s the
/// spline's slope or the panel values' central difference; the loads ∫ p n_k dS from p at the
/// collocation points (B-splines: p's interpolant, as the mean mode's φ_t).
///
/// Use: forced-motion runs (exactRadiationImpedance(), `vessel_sim hydro --amplitudes`) and the
/// coupled stepping through HullHydrodynamics (`outer_flow.memory: exact`, a lagged correction
/// to the mean mode, docs/outer_flow.md §8.5). The normal data b may include the incident wave
/// (−∂φ_I/∂n). With IrregularFrequencyRemoval::kExtendedLid the model's lid and interior points
/// move with the body (docs/outer_flow.md §8.2). Cost per step O(N² n_g × samples of the K
/// lags) kernel evaluations (no precomputed matrices): an offline mode.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <memory>
#include <vector>

#include "sloshing_vessel_sim/core/bem/transient_green_function.hpp"
#include "sloshing_vessel_sim/core/outer/bspline_hull_rankine.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

namespace svs {

/// Weights c_m of the backward difference dy/dt ≈ (1/Δt) Σ_m c_m y_{n−m} of order p ∈ [0, 4]
/// (the derivative of the interpolating polynomial at the newest point; p = 0 gives {0}), the
/// φ_t rule of ExactOuterFlow.
std::vector<double> backwardDifference(int order);

struct ExactOuterFlowOptions {
  /// The waterline term of (O.12); off only to measure its effect (it is second order in the
  /// motion amplitude).
  bool waterline_term = true;
  /// The past surface at each time sample of a lag's hat interpolated linearly between the
  /// neighbouring steps (off: the step's own surface over its whole hat).
  bool interpolate_geometry = true;
};

/// Loads at the newest step, about the body origin the panels' modes were built for.
struct ExactOuterForce {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();      ///< −ρ ∫ (φ_t + ½|∇φ|²) n_k dS
  Eigen::Vector3d quadratic = Eigen::Vector3d::Zero();  ///< its −ρ ∫ ½|∇φ|² n_k dS part
};

/// One step's wetted surface: its panels, the elements on them (where the body data go) and,
/// with B-spline elements, their basis.
struct ExactSurface {
  OuterPanels panels;
  OuterHullElements elements;
  std::shared_ptr<const BsplineHullBasis> basis;  ///< nullptr with constant elements
  /// kExtendedLid: the model's lid and interior points carried horizontally with the body
  /// (the lid on z = 0, the interior points at their depth); empty with kNone.
  OuterPanels lid;
  Eigen::Matrix2Xd interior;
};

class ExactOuterFlow {
 public:
  /// @param model the mean-position model of the section: its config, its wetted surface at
  ///        rest (every step's surface has its panel count and unknowns) and its lid (used at
  ///        each pose with kExtendedLid); its memory kernels are not used
  /// @throws ConfigError for fewer than 2 panels.
  explicit ExactOuterFlow(const OuterFlowModel& model, const ExactOuterFlowOptions& options = {});

  const OuterFlowConfig& config() const { return config_; }
  int memorySteps() const { return memory_steps_; }
  int steps() const { return steps_; }
  double time() const { return steps_ * config_.time_step_s; }

  int panelCount() const { return n_; }
  int unknownCount() const { return u_; }

  /// The surface on `panels` (N panels in the order of the mean ones, from the +y waterline
  /// point round to the −y one), modes about the body origin `origin_E` at the pose.
  ExactSurface surfaceAt(const OuterPanels& panels,
                         const Eigen::Vector3d& pose = Eigen::Vector3d::Zero()) const;

  /// Advances to t + Δt on `surface` (the wetted surface at t + Δt, from surfaceAt()) with the
  /// normal data b = ∂φ_S/∂n at its elements' points at t + Δt (elements.modes · V for
  /// radiation). Returns the loads at t + Δt.
  /// @throws std::invalid_argument for a panel count, unknown count or b size other than the
  ///         mean surface's.
  ExactOuterForce advance(const ExactSurface& surface, const Eigen::VectorXd& normal_data);

  /// The unknowns of the newest step, as OuterFlowStepper::phiT() of a stepper fed with
  /// velocities: φ_S per panel, or the B-spline coefficients.
  const Eigen::VectorXd& phi() const { return phi_; }
  /// φ_S,t at the newest collocation points.
  const Eigen::VectorXd& phiT() const { return phi_t_; }
  /// kExtendedLid: the lid layer's strengths x' of the newest step (0 for the exact solution,
  /// as OuterFlowStepper::lidDipoleT()); empty with kNone.
  const Eigen::VectorXd& lidStrengths() const { return lid_; }

  /// Back to rest at t = 0.
  void reset();

 private:
  /// One stored step: source quadrature points (hull Gauss points, lid Gauss points, then the
  /// two waterline points) and the data multiplying the kernels there.
  struct Record {
    std::vector<double> qy, qz;   ///< nq + nl + 2 points [m]
    std::vector<double> cx, cy, cz;  ///< w n_y φ, w n_z φ (dipole), w b (source), per point
    std::vector<double> cl;          ///< w x' per lid Gauss point
    double flux = 0.0;               ///< the net flux Q of the uniform tail (lid's α part included)
    double wl_phi[2] = {0.0, 0.0};   ///< σ V φ / g at the waterline points
    double wl_phit[2] = {0.0, 0.0};  ///< σ V φ_τ / g
    Eigen::Matrix2Xd points;         ///< collocation points [m]
    Eigen::Vector2d waterline[2];    ///< Q+, Q−
    Eigen::VectorXd phi;             ///< φ at the collocation points
    double wl_value[2] = {0.0, 0.0};  ///< φ extrapolated to Q±
  };
  const Record& record(int lag) const;  ///< lag ≥ 1: the step n + 1 − lag (needs lag ≤ steps_)
  struct Step;  ///< one step's surface, quadrature and element map (exact_outer_flow.cpp)
  /// The source points of lag k's data at sample time s seen from (py, pz), into dy, ds.
  void sourcePoints(const Step& st, int k, double s, double py, double pz, double* dy,
                    double* ds) const;
  /// The instantaneous (lag-0) part of the transient kernel and the waterline term.
  void addLagZero(const Step& st, Eigen::MatrixXd* lhs, Eigen::MatrixXd* src,
                  Eigen::VectorXd* rhs) const;
  /// The memory over the past surfaces, lags 1 … min(K, steps).
  void addMemory(const Step& st, Eigen::VectorXd* rhs) const;
  /// φ, φ_τ at the waterline points of the solved step, for the history.
  void recordWaterline(Step* st, const Eigen::VectorXd& b) const;
  /// The pressure at the collocation points of S(t+Δt) and its loads (fills phi_t_).
  ExactOuterForce pressureLoads(Step* st, const Eigen::VectorXd& b);

  OuterFlowConfig config_;
  ExactOuterFlowOptions options_;
  TransientGreenFunction green_;
  OuterPanels mean_lid_;
  Eigen::Matrix2Xd mean_interior_;
  double lid_alpha_ = 0.0, lid_beta_ = 0.0;
  int n_ = 0;  ///< panels
  int u_ = 0;  ///< hull unknowns
  int m_ = 0;  ///< lid panels
  int memory_steps_ = 0;
  int steps_ = 0;
  int head_ = 0;  ///< ring slot of the newest step
  std::vector<double> gx_, gw_;                     ///< space Gauss rule on [−1, 1]
  std::vector<std::vector<LagSample>> lag_rules_;  ///< k = 0 … K
  std::vector<std::vector<LagSample>> lid_lag_rules_;  ///< the lid's: the product rule
  std::vector<Record> ring_;                        ///< K + 1 slots (enough for BDF4)
  UniformTailSum tail_;                             ///< Σ L b per step (uniform tail)
  Eigen::VectorXd phi_, phi_t_, lid_;
};

}  // namespace svs
