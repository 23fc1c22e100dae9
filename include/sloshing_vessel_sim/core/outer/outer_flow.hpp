// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Time-domain radiation / diffraction of a 2-D section in deep water, `mean_position` memory
/// mode (docs/method.md §4; derivation, signs and measured results in docs/outer_flow.md).
///
/// Only the mean wetted contour S_0 is discretised. With the transient Green function
/// G = δ(t−τ)[ln r − ln r₁] + H(t−τ) F (transient_green_function.hpp) and normals n pointing
/// OUT OF THE FLUID (into the body, notation.md), Green's theorem in space-time gives for P on
/// S_0 (docs/outer_flow.md §2, eq. (O.3)):
///
///   π x(P,t) − ∫_{S0} [x ∂G0/∂n_Q − G0 b] dS_Q = ∫₀ᵗ dτ ∫_{S0} [x ∂F/∂n_Q − F b](τ) dS_Q,
///
/// G0 = ln r − ln r₁, for any pair (x, b) = (φ_S, ∂φ_S/∂n) starting from rest. Because the
/// problem is linear and time-invariant, the same equation holds for (x, b) = (φ_S,t, ∂φ_S,t/∂n)
/// with the SAME kernels; the stepper solves that one, so the pressure p = −ρ φ_S,t needs no
/// numerical time differentiation and the force splits exactly as
///
///   f(t_{n+1}) = f_mem − A_step · a(t_{n+1}),                                  (O.10)
///
/// f_mem from the history (and the prescribed incident-wave data), A_step the discrete
/// instantaneous (≈ infinite-frequency) added mass. The coupler's "f = f0 + A·a" is
/// f0 = f_mem, A = −A_step.
///
/// Generalised modes k = (sway, heave, roll) about the body origin (= earth origin at rest):
/// n_k = (n_y, n_z, y n_z − z n_y), velocity V·n = Σ ẋ_k n_k, force f_k = ∫ p n_k dS
/// (the force ON the body: n out of the fluid points into the body).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/bem/transient_green_function.hpp"
#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/outer/outer_flow_config.hpp"

namespace svs {

struct BsplineHullBasis;  // bspline_hull_rankine.hpp

/// Straight panels on the mean wetted contour, earth frame. The contour runs from one
/// waterline point to the other with the fluid on the LEFT of the travel direction (y right,
/// z up); for a box B × T the nodes are
/// (B/2, 0) → (B/2, −T) → (−B/2, −T) → (−B/2, 0) (clockwise seen with y right, z up), and the
/// out-of-fluid normal is n = (t_z, −t_y) for the unit tangent t.
/// The panel representation is kept in this one struct (geometry → quadrature → assembly) so
/// a B-spline panel set can later provide the same quantities.
struct OuterPanels {
  Eigen::Matrix2Xd start_E;   ///< panel start points [m]
  Eigen::Matrix2Xd end_E;     ///< panel end points [m]
  Eigen::Matrix2Xd centre_E;  ///< collocation points (panel midpoints) [m]
  Eigen::Matrix2Xd normal_E;  ///< unit normals out of the fluid (into the body)
  Eigen::VectorXd length_m;   ///< panel lengths [m]
  /// Generalised normals n_k at the centres, one row per panel: (n_y, n_z, y n_z − z n_y).
  Eigen::MatrixX3d modes;
  int size() const { return static_cast<int>(length_m.size()); }
};

/// Builds panels from the mean wetted contour (earth frame, see OuterPanels for orientation).
/// @throws ConfigError if the contour has < 2 nodes, its ends are not at z = 0 (|z| ≤ 1e-9 m),
///         a node is above z = 0, a segment is degenerate, or the orientation is reversed.
OuterPanels makeOuterPanels(const std::vector<Eigen::Vector2d>& contour_E,
                            const OuterFlowConfig& config);

/// Panels between consecutive `nodes_E` (N + 1 nodes, fluid-on-the-left order), modes about
/// `origin_E` (the body origin o in the earth frame). makeOuterPanels() ends here.
OuterPanels panelsFromNodes(const std::vector<Eigen::Vector2d>& nodes_E,
                            const Eigen::Vector2d& origin_E);

/// The Rankine matrices of a panel set: lhs = πI − D0, source = S0, D0_ij = ∫_j ∂G0/∂n_Q,
/// S0_ij = ∫_j G0, G0 = ln r − ln r₁ (the φ = 0 on z = 0 problem), collocation at the panel
/// midpoints, exact panel integrals.
void rankineMatrices(const OuterPanels& panels, Eigen::MatrixXd* lhs, Eigen::MatrixXd* source);

/// Rankine rows of field points (2 × P, off the panels) against constant panels:
/// lhs(i, j) = −∫_j ∂G0/∂n_Q, src(i, j) = ∫_j G0, G0 = ln r − ln r₁ (P × N each).
void rankineRows(const OuterPanels& panels, const Eigen::Matrix2Xd& field, Eigen::MatrixXd* lhs,
                 Eigen::MatrixXd* src);

/// The Rankine matrices of the extended system (docs §5.4, (O.11)): rows = hull collocation
/// points `hull_points` (c = π, the given hull block hh) and `interior` points (c = 0, the given
/// interior-hull block ih), columns (hull unknowns, `lid` panels) for r_lhs and hull unknowns
/// for r_src. On the lid (η = 0) G0 = ln r − ln r₁ ≡ 0, so the lid's α G part has no Rankine
/// term. kNone (lid and interior points empty): the plain system hh.
void extendedRankine(const Eigen::MatrixXd& hh_lhs, const Eigen::MatrixXd& hh_src,
                     const Eigen::Matrix2Xd& hull_points, const Eigen::MatrixXd& ih_lhs,
                     const Eigen::MatrixXd& ih_src, const OuterPanels& lid,
                     const Eigen::Matrix2Xd& interior, Eigen::MatrixXd* r_lhs,
                     Eigen::MatrixXd* r_src);

/// One time sample of the lag-k weight ∫ hat_k(s) K(s) ds ≈ Σ w K(s) of a memory kernel K.
struct LagSample {
  double s = 0.0;  ///< lag time [s]
  double w = 0.0;  ///< weight [s]
};
/// The time rule of lag k (OuterFlowModel::dipoleKernel): for k Δt ≤ fine_kernel_time_s (and
/// k = 0, whose hat is the half [0, Δt]), or at every lag with `product`, time_gauss_points
/// (or `gauss_points` if > 0) Gauss points per half hat times the hat; beyond, the three samples
/// Δt [K_k + (K_{k+1} − 2K_k + K_{k−1})/12]. The lid's columns always use the product rule
/// (docs/outer_flow.md §10: sampled, they made the extended system grow at coarse time steps).
std::vector<LagSample> lagSamples(const OuterFlowConfig& config, int k, bool product = false,
                                  int gauss_points = 0);

/// ∫_{k−1}^{k+1} hat(u − k)/u du = (k+1) ln((k+1)/k) − (k−1) ln(k/(k−1)) (2 ln 2 at k = 1): the lag-k
/// weight of the spatially uniform −4/t part of F beyond T_mem (times −4 × the net flux).
double uniformTailWeight(int k);

/// The factor of lag k (1 ≤ k ≤ K) on the memory's lag weights less their uniform part:
/// 1 for kNone, the Bohman window (1 − x) cos πx + sin(πx)/π at x = k/(K + 1) for kBohman.
double memoryWindowWeight(MemoryWindow window, int k, int memory_steps);

/// The uniform tail c_n = Σ_{m=1}^{n−K} w(n+1−m) Q_m (w = uniformTailWeight, n fluxes
/// pushed) in O(J) per step and O(K + J) memory, where the direct sum costs O(n) and keeps every
/// flux: a long run would slow down quadratically (a soak run: 20× real time at the start,
/// 1.5× after 23 000 s). For lags k > K, w(k) = ∫₀^∞ e^{−sk} (2 sinh(s/2)/s)² ds (1/t as a
/// Laplace integral, against the hat) is summed by the trapezoid rule in ln s: J exponentials
/// e^{−s_j k}, each a one-term recursion (docs/outer_flow.md §Uniform tail). Relative error
/// below 1e-10 for every lag K < k ≤ 10⁸ steps.
class UniformTailSum {
 public:
  UniformTailSum() = default;
  explicit UniformTailSum(int memory_steps);
  /// Back to no flux.
  void clear();
  /// Appends the next step's net flux Q.
  void push(double q);
  /// c for the fluxes pushed so far.
  double value() const;
  int terms() const { return static_cast<int>(s_.size()); }
  /// The exponential sum's w(k) for a lag k > K (steps) [-]: what value() weights Q by.
  double weight(double k) const;

 private:
  int k_ = 0;
  std::vector<double> s_, a_, decay_, entry_;  // s_j; a_j; e^{−s_j}; e^{−s_j (K+1)}
  std::vector<double> sums_;                   // S_j = Σ_{m ≤ n−K} e^{−s_j (n+1−m)} Q_m
  std::vector<double> pending_;                // the last K fluxes, not yet in the sums (ring)
  std::size_t head_ = 0, count_ = 0;
};

/// Infinite-frequency added mass A∞ = −ρ Nᵀ W (πI − D0)⁻¹ S0 N of a panel set (the Rankine
/// problem φ = 0 on z = 0, constant panels, collocation at the midpoints), about the point
/// the panels' modes were built for [kg/m, kg, kg m²/m]. OuterFlowModel's plain A∞ is this
/// for its mean panels; used for panels of the body-exact instantaneous surface.
Eigen::Matrix3d rankineAddedMass(const OuterPanels& panels, double density_kg_m3);

/// Far-field (Kochin) amplitude of a time-harmonic φ_t on constant panels (docs/outer_flow.md
/// §5): with x̂, b̂ the complex amplitudes of φ_t and ∂φ_t/∂n at the panels (n out of the fluid)
/// and K = ω²/g,
///   H± = ∫ [x̂ ∂E±/∂n − E± b̂] dS,  E± = e^{Kz ± iKy}  (4 Gauss points per panel),
/// so that φ̂_t → i H± e^{Kz ∓ iKy} as y → ±∞: the outgoing wave towards side ±1 has amplitude
/// |H±|/g. @throws std::invalid_argument if the sizes differ from the panels' or side is not ±1.
std::complex<double> kochinAmplitude(const OuterPanels& panels, const Eigen::VectorXcd& x_hat,
                                     const Eigen::VectorXcd& b_hat, double K, int side);

/// Rankine integrals over one straight panel [a, b] with unit normal n (out of the fluid):
/// source = ∫ ln|P−Q| dS_Q, dipole = ∫ ∂ln|P−Q|/∂n_Q dS_Q (= 0 for P on the panel itself,
/// the principal value). Exact formulas (docs/outer_flow.md §3).
struct RankinePanelIntegrals {
  double source = 0.0;
  double dipole = 0.0;
};
RankinePanelIntegrals integrateRankinePanel(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b, const Eigen::Vector2d& n,
                                            bool p_on_panel);

/// The unknowns of the hull problem (one per constant panel, or the B-spline functions): where
/// the boundary equation and the body condition are collocated, and how the unknowns give the
/// force and the net flux.
struct OuterHullElements {
  Eigen::Matrix2Xd point_E;   ///< collocation points [m]
  Eigen::Matrix2Xd normal_E;  ///< unit normals there (out of the fluid)
  Eigen::MatrixX3d modes;     ///< n_k at the collocation points: b = modes · a
  /// ∫ (unknown's shape) n_k dS: f = −ρ weighted_modesᵀ x (constant: L_j n_k)
  Eigen::MatrixX3d weighted_modes;
  /// ∫ b dS = flux_weightsᵀ b for b at the collocation points (constant: L_j)
  Eigen::VectorXd flux_weights;
  int size() const { return static_cast<int>(flux_weights.size()); }
};

/// The elements of a panel set: its constant panels (basis nullptr) or the B-splines of
/// `basis` (built on `panels`), with the panels' own flux weights.
OuterHullElements hullElements(const OuterPanels& panels, const BsplineHullBasis* basis);

/// The implicit (lag-0) step of the φ_S,t problem on one instantaneous surface: the mean
/// surface S_0 (OuterFlowModel::meanStepSystem()) or the body-exact surface at a pose
/// (OuterFlowModel::posedStepSystem()), with the lag-0 memory weights of S_0.
struct OuterStepSystem {
  Eigen::Matrix2Xd points_E;   ///< collocation points of the surface (body data go there)
  Eigen::Matrix2Xd normals_E;  ///< unit normals there (out of the fluid)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;  ///< of πI − D0 − W^D_0 ((N+M)² with the lid)
  Eigen::MatrixXd source;                   ///< S0 + W^S_0, (N+M) × N
  Eigen::MatrixXd pressure_to_force;        ///< 3 × (N+M): ρ [Nᵀ W, 0] (step matrix)⁻¹
  Eigen::MatrixX3d modes;                   ///< N × 3: generalised normals of the surface
  Eigen::MatrixX3d weighted_modes;          ///< N × 3: W N (panel length × n_k)
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();  ///< A_step
  /// N × 3: ∂x/∂a, the hull unknowns' response to the body acceleration within the step
  /// (x = x₀ + accel_response · a).
  Eigen::MatrixX3d accel_response;
};

/// φ_S,t on the hull at a stage as an affine function of the body acceleration:
/// x(a) = phi_t + accel_response · a (OuterFlowStepper::stagePanels).
struct StagePanelValues {
  Eigen::VectorXd phi_t;
  Eigen::MatrixX3d accel_response;
};

/// Constant part of the mean-position problem: panels, Rankine matrices, factorisation and the
/// precomputed convolution (memory) kernels. Immutable after construction; share it between
/// steppers with a shared_ptr.
class OuterFlowModel {
 public:
  /// @throws ConfigError for an invalid config or contour (all errors listed at once).
  OuterFlowModel(const OuterFlowConfig& config, const std::vector<Eigen::Vector2d>& contour_E);

  const OuterFlowConfig& config() const { return config_; }
  /// The geometric panels of S_0 (the knot spans with B-splines).
  const OuterPanels& panels() const { return panels_; }
  int panelCount() const { return panels_.size(); }
  /// The unknowns on the hull (= the panels with constant elements). Body data (modes ·
  /// a, diffraction data) are given at elements().point_E with elements().normal_E.
  const OuterHullElements& elements() const { return elements_; }
  int unknownCount() const { return elements_.size(); }
  /// Number K of lags kept exactly (K Δt ≤ T_mem).
  int memorySteps() const { return memory_steps_; }

  /// Rankine (impulsive) matrices: lhs = πI − D0, source = S0 with D0_ij = ∫_j ∂G0/∂n_Q,
  /// S0_ij = ∫_j G0, G0 = ln r − ln r₁ (the φ = 0 on z = 0 problem). B-spline elements: lhs =
  /// πB − D0 on the coefficients, source = S0 B⁻¹ on b's values at the collocation points.
  const Eigen::MatrixXd& rankineLhs() const { return rankine_lhs_; }
  const Eigen::MatrixXd& rankineSource() const { return rankine_source_; }
  /// Infinite-frequency added mass from the Rankine-only problem, A∞ = −ρ Nᵀ W (πI−D0)⁻¹ S0 N
  /// [kg/m, kg, kg m²/m]; positive definite. With kExtendedLid, from the Rankine part of the
  /// extended system (the exact solution has x' = 0, so it differs from the plain one only by
  /// discretisation error), so that stepAddedMass() → A∞ as Δt → 0 in either mode.
  const Eigen::Matrix3d& infiniteFrequencyAddedMass() const { return added_mass_inf_; }
  /// The discrete instantaneous added mass used by the stepper (A∞ plus the lag-0 memory
  /// weights, → A∞ as Δt → 0).
  const Eigen::Matrix3d& stepAddedMass() const { return mean_system_.added_mass; }

  /// The step system on S_0 (what the stepper uses by default).
  const OuterStepSystem& meanStepSystem() const { return mean_system_; }
  /// The step system on the body-exact wetted surface (the body-exact instantaneous part of
  /// the mean mode, docs/outer_flow.md §9): the Rankine matrices of `posed` (the mean panels
  /// carried to the surface at the pose, same count and order, e.g. panelsAtPose(); modes about
  /// the body origin `origin_E` at the pose), with the lid panels and interior points
  /// translated by origin_E.x() along y (the sway), and the lag-0 memory weights of S_0 (with
  /// B-spline elements: the basis on the posed panels, the same segments). At the rest pose it
  /// is meanStepSystem() to rounding. Cost ~(N+M)(N+M) panel integrals and one LU.
  /// @throws std::invalid_argument if `posed` has another panel count.
  OuterStepSystem posedStepSystem(const OuterPanels& posed, const Eigen::Vector2d& origin_E) const;

  /// Lag-k weights (k = 0 … K) of the memory terms: W^D_k = ∫ hat_k ∫_j ∂F/∂n_Q,
  /// W^S_k = ∫ hat_k ∫_j F, [N × N] blocks (hull collocation points × hull panels, in both
  /// modes).
  Eigen::Ref<const Eigen::MatrixXd> dipoleKernel(int k) const;
  /// The whole lag-k dipole block of the step system, (N+M) × (N+M) (rows: collocation and
  /// interior points; columns: hull unknowns and lid panels); dipoleKernel(k) with kNone.
  Eigen::Ref<const Eigen::MatrixXd> systemDipoleKernel(int k) const;
  Eigen::Ref<const Eigen::MatrixXd> sourceKernel(int k) const;

  IrregularFrequencyRemoval irregularFrequencyRemoval() const {
    return config_.irregular_frequency_removal;
  }
  /// kExtendedLid: the lid panels on z = 0 (normals +z; `modes` unused) and the interior
  /// collocation points [m], 2 × M (both empty with kNone).
  const OuterPanels& lidPanels() const { return lid_; }
  /// kExtendedLid: α [1/m] and β [s/m] of the lid layer's kernel (∂/∂η + β ∂/∂t + α) F.
  double lidAlpha() const { return lid_alpha_; }
  double lidBeta() const { return lid_beta_; }
  const Eigen::Matrix2Xd& interiorPoints() const { return interior_points_; }
  /// Size of the step system: N + M (N with kNone; N the unknownCount()).
  int systemSize() const { return elements_.size() + lid_.size(); }

  /// Wall-clock seconds spent building the kernels (information).
  double setupSeconds() const { return setup_seconds_; }

 private:
  friend class OuterFlowStepper;
  void buildElements();
  /// Memory kernels, Rankine matrices, the mean step system and A∞.
  void assemble();
  void placeLid(const std::vector<Eigen::Vector2d>& contour_E);
  /// config_.memory_window on the assembled lag weights (OuterFlowConfig::memory_window).
  void applyMemoryWindow();
  /// Memory kernels for field points `p` (2 × P) against the hull panels (dipole and source)
  /// and the lid panels (dipole only), lag blocks of P × (N+M) and P × N.
  void memoryKernels(const Eigen::Matrix2Xd& p, Eigen::MatrixXd* dipole,
                     Eigen::MatrixXd* source) const;
  struct KernelQuadrature;  ///< the kernels' source points and columns (outer_flow.cpp)
  KernelQuadrature kernelQuadrature() const;
  /// Adds the lag samples' kernels of panels j0 … j1 − 1 at the field points (offsets dy, ds,
  /// P × quadrature points) into the column blocks dk (P × (N+M)) and sk (P × N).
  void accumulateKernels(const KernelQuadrature& kq, const std::vector<double>& dy,
                         const std::vector<double>& ds, int np,
                         const std::vector<LagSample>& samples, double* dk, double* sk, int j0,
                         int j1, std::vector<TransientGreenValue>* out) const;
  bool extended() const { return lid_.size() > 0; }

  OuterFlowConfig config_;
  OuterPanels panels_;
  OuterHullElements elements_;
  /// kQuadraticBspline: the basis on panels_ (B_m at the collocation points, the first basis
  /// function of each panel); empty with constant elements.
  std::shared_ptr<const BsplineHullBasis> bspline_;
  TransientGreenFunction green_;
  int memory_steps_ = 0;
  Eigen::MatrixXd rankine_lhs_, rankine_source_;
  /// [W^D_0 | W^D_1 | … | W^D_K], N × N(K+1). kExtendedLid: (N+M) × (N+M)(K+1), rows
  /// (collocation points, interior points), columns per lag (hull panels, lid panels).
  Eigen::MatrixXd dipole_kernels_;
  Eigen::MatrixXd source_kernels_;  ///< [W^S_0 | … | W^S_K], N × N(K+1); (N+M) rows with lid
  /// kSingle: [W^D_1 | … | W^D_K] and [W^S_1 | … | W^S_K] in single precision (empty otherwise).
  Eigen::MatrixXf dipole_memory_f_, source_memory_f_;
  /// The step system on S_0 (lag-0 matrix πI − D0 − W^D_0; kExtendedLid: the extended one).
  OuterStepSystem mean_system_;
  /// The step system for Rankine matrices r_lhs ((N+M)²) and r_src ((N+M) × N) of a surface
  /// with generalised normals `modes` and panel lengths `lengths`.
  OuterStepSystem stepSystem(const Eigen::MatrixXd& r_lhs, const Eigen::MatrixXd& r_src,
                             const OuterHullElements& elements) const;
  /// The Rankine hull block (lhs, source on b's values) and the interior-point rows of
  /// `hull`: constant panels (basis nullptr) or the B-splines `basis` on it; `elements` filled
  /// for `hull`.
  void hullRankine(const OuterPanels& hull, const BsplineHullBasis* basis,
                   const Eigen::Matrix2Xd& interior, Eigen::MatrixXd* hh_lhs,
                   Eigen::MatrixXd* hh_src, Eigen::MatrixXd* ih_lhs, Eigen::MatrixXd* ih_src,
                   OuterHullElements* elements) const;
  OuterPanels lid_;                    ///< kExtendedLid only
  double lid_alpha_ = 0.0;  ///< α [1/m] of the lid kernel (∂/∂η + β∂/∂t + α) G
  double lid_beta_ = 0.0;   ///< β [s/m]
  Eigen::Matrix2Xd interior_points_;  ///< kExtendedLid only
  Eigen::Matrix3d added_mass_inf_ = Eigen::Matrix3d::Zero();
  double setup_seconds_ = 0.0;
};

/// Force at the next step split as f = memory_force − added_mass · a (O.10).
struct OuterForceSplit {
  Eigen::Vector3d memory_force = Eigen::Vector3d::Zero();  ///< f_mem [N/m, N/m, N m/m]
  Eigen::Matrix3d added_mass = Eigen::Matrix3d::Zero();    ///< A_step
};

/// Time stepper of the mean-position problem for (φ_S,t, ∂φ_S,t/∂n), starting from rest at
/// t = 0. One step: predict() (cheap, optional) → advance(a). The history (2K slots) is
/// preallocated; per step only size-N temporaries and one scalar push (uniform tail). Cost
/// 2 N² K multiply-adds per step. Fed with velocities instead of accelerations, the same
/// stepper returns φ_S (the equation is the same, docs/outer_flow.md §2).
/// With IrregularFrequencyRemoval::kNone the irregular frequencies of S_0 ring undamped
/// (docs §5.3); kExtendedLid removes them (§5.4): the state then also carries the M lid
/// unknowns, and a step costs (N+M)(2N+M)K multiply-adds (docs §5.4).
class OuterFlowStepper {
 public:
  explicit OuterFlowStepper(std::shared_ptr<const OuterFlowModel> model);

  /// Time of the last completed step [s] (0 before the first advance()).
  double time() const { return steps_ * model_->config_.time_step_s; }
  int steps() const { return steps_; }

  /// Force split at t + Δt for prescribed extra normal data d (per panel) of ∂φ_S,t/∂n at
  /// t + Δt, e.g. d = −∂²φ_I/∂n∂t for diffraction (nullptr = radiation only).
  /// `system` (all four calls): the instantaneous surface of this step or stage (nullptr = S_0;
  /// OuterFlowModel::posedStepSystem() for the body-exact instantaneous part). The memory
  /// stays that of S_0, carried panel by panel.
  OuterForceSplit predict(const Eigen::VectorXd* extra_normal = nullptr,
                          const OuterStepSystem* system = nullptr) const;

  /// Advances to t + Δt with body acceleration a = (ÿ, z̈, α̈) at t + Δt; ∂φ_S,t/∂n = N a + d.
  /// Returns the hydrodynamic force/moment f = −ρ ∫ φ_S,t n_k dS on S_0 about the origin.
  Eigen::Vector3d advance(const Eigen::Vector3d& accel,
                          const Eigen::VectorXd* extra_normal = nullptr,
                          const OuterStepSystem* system = nullptr);

  /// Within the coming step (time() + θΔt, θ ∈ [0, 1]) for a coupler that evaluates loads at
  /// Runge–Kutta stages: the memory right-hand side is interpolated linearly between its values
  /// at time() and time() + Δt (O(Δt²), the order of the memory quadrature); the instantaneous
  /// part is exact. stageForce() solves the φ_S,t problem for a trial acceleration a (one
  /// back-substitution with the stored factorisation, then the pressure integral) — the
  /// ISITIMFB route; stageSplit() gives the same load as f_mem(θ) − A_step a (mode
  /// decomposition). Neither changes the state; advance() completes the step.
  Eigen::Vector3d stageForce(double theta, const Eigen::Vector3d& accel,
                             const Eigen::VectorXd* extra_normal = nullptr,
                             const OuterStepSystem* system = nullptr);
  OuterForceSplit stageSplit(double theta, const Eigen::VectorXd* extra_normal = nullptr,
                             const OuterStepSystem* system = nullptr) const;
  /// The hull unknowns at the stage as x₀ + R a (one back-substitution; same interpolation of
  /// the memory as stageForce()), for loads that need φ_S,t on the panels implicitly in a.
  StagePanelValues stagePanels(double theta, const Eigen::VectorXd* extra_normal = nullptr,
                               const OuterStepSystem* system = nullptr) const;

  /// φ_S,t and ∂φ_S,t/∂n at time() [m²/s², m/s²]: the panel values (constant elements) or
  /// the B-spline coefficients and the values at the collocation points (kQuadraticBspline).
  const Eigen::VectorXd& phiT() const { return x_now_; }
  const Eigen::VectorXd& normalPhiT() const { return b_now_; }
  /// kExtendedLid: the lid dipole strengths x' at time() (0 for the exact solution; their size
  /// relative to phiT() measures the discretisation error). Empty with kNone.
  Eigen::Ref<const Eigen::VectorXd> lidDipoleT() const {
    return z_now_.tail(z_now_.size() - x_now_.size());
  }

  /// Back to rest at t = 0.
  void reset();

 private:
  // The memory of the coming step, summed on first use after advance() (the product with the
  // kernels is most of a step's cost; deferred, a coupler's stage overlaps it with the tanks).
  const Eigen::VectorXd& memoryRhs() const;
  void updateMemoryRhs() const;
  const OuterStepSystem& sys(const OuterStepSystem* s) const {
    return s != nullptr ? *s : model_->mean_system_;
  }

  std::shared_ptr<const OuterFlowModel> model_;
  int steps_ = 0;
  int head_ = 0;            ///< ring position of the newest history slot
  Eigen::VectorXd x_hist_;  ///< doubled ring of z = (x, x'), 2K slots of N (+M)
  Eigen::VectorXd b_hist_;  ///< doubled ring of b
  Eigen::VectorXf x_hist_f_, b_hist_f_;  ///< kSingle: the same rings in single precision
  mutable Eigen::VectorXf memory_f_;     ///< kSingle: work space of the memory sum
  /// Q_m = Σ_j L_j b_{m,j} − α Σ_lid L_j x'_{m,j} per step, summed into the uniform tail
  UniformTailSum tail_;
  mutable Eigen::VectorXd memory_rhs_;  ///< Σ_{k≥1} (W^D_k z_{n+1−k} − W^S_k b_{n+1−k}) + tail
  mutable bool memory_stale_ = false;  ///< memory_rhs_ not yet summed for this step
  Eigen::VectorXd memory_now_;  ///< the memory right-hand side the step to time() used
  Eigen::VectorXd stage_rhs_, stage_x_, stage_b_;  ///< stageForce() work space
  Eigen::VectorXd x_now_, b_now_, rhs_;
  Eigen::VectorXd z_now_;  ///< (x, x') at time(), N + M
};

/// Growth test of the discrete outer flow on its own (docs/outer_flow.md §10): the free
/// response to a unit acceleration in sway, heave and roll in the first step (zero after) over
/// `duration_s`. A truncated memory can make the recurrence unstable (measured on the default
/// barge with the lid: T_mem = 3, 5, 7.5 s grow, 10–20 s decay), and that instability is the
/// model's, before any coupling. ratio = max over the modes of (largest |f_k| in the last fifth
/// of the record) / (largest |f_k| between 20 % and 40 % of it): a stable model decays (ratio
/// < 1, the slowest interior mode has a ~40 s time constant); a ratio > 1 means the response
/// grows.
struct OuterMemoryStability {
  double ratio = 0.0;
  int mode = 0;  ///< the mode with the largest ratio (0 sway, 1 heave, 2 roll)
  double duration_s = 0.0;
  double seconds = 0.0;  ///< wall-clock cost of the test
  bool grows() const { return !(ratio <= 1.0); }
};
/// @throws std::invalid_argument for a duration shorter than 10 time steps.
OuterMemoryStability outerMemoryStability(std::shared_ptr<const OuterFlowModel> model,
                                          double duration_s);

}  // namespace svs
