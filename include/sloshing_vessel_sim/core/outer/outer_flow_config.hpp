// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The outer flow's settings (`outer_flow.*`, docs/outer_flow.md): the bare solver's
/// OuterFlowConfig, the coupled vessel's HullHydrodynamicsConfig and the defaults and limits
/// the scenario loader applies. A light header: the scenario includes it, not the solver.
#pragma once

#include <optional>
#include <string>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/core/common/constants.hpp"
#include "sloshing_vessel_sim/core/hull/hull_section.hpp"

namespace svs {

/// How the irregular frequencies of the Green's-identity equation on S_0 are treated
/// (docs/outer_flow.md §5.3, §5.4).
enum class IrregularFrequencyRemoval {
  kNone,  ///< `none`: equation on S_0 only; the interior eigenfrequencies ring undamped (§5.3)
  /// `extended_lid`: extended integral equation. Extra unknowns x' (a layer with the kernel
  /// (∂/∂η + β∂/∂t + α) G) on lid panels on z = 0 inside the waterplane, and as many extra
  /// collocation points strictly inside the body where the extended representation must
  /// vanish. Square system, uniquely solvable at every real frequency (and for Re s ≥ 0);
  /// the exact solution has x' = 0 (§5.4).
  kExtendedLid,
};

/// Floating-point storage of the memory sum (OuterFlowConfig::memory_precision).
enum class MemoryPrecision { kDouble, kSingle };

/// Representation of φ on the hull (OuterFlowConfig::hull_elements).
enum class HullElements {
  kConstant,          ///< `constant`: one value per panel, collocation at the midpoints
  kQuadraticBspline,  ///< `quadratic_bspline`: bspline_hull_rankine.hpp, per smooth segment
};

/// How the memory ends at T_mem (docs/outer_flow.md §4.1).
enum class MemoryWindow {
  kNone,    ///< `none`: the lag weights cut off after lag K (not passive: short memories grow)
  kBohman,  ///< `bohman`: the part beyond the uniform tail tapered by the Bohman window
};

/// Numerical and physical parameters of the outer (sea-side) flow (`outer_flow.*`).
struct OuterFlowConfig {
  double time_step_s = 0.05;        ///< Δt [s], (0, 10]; the model's kernels are for this Δt
  double memory_length_s = 20.0;    ///< T_mem [s], [Δt, 1e5]: lags k Δt ≤ T_mem kept exactly
  double max_panel_length_m = 0.1;  ///< contour segments split into panels ≤ this [m], (0, 1e3]
  /// Blend of uniform (0) and cosine (1) node spacing on each contour segment, [0, 1]:
  /// clusters panels towards corners and the waterline.
  double panel_clustering = 0.5;
  /// The mean wetted contour's largest turning across one panel [rad], [0, 0.3]; 0 = no limit.
  /// A resampled curved outline (bilge arcs, offsets) gets extra nodes on its curved parts
  /// (WettedMeshOptions::max_turn_rad); a polygon of corners (a sharp box) is unaffected.
  double max_panel_turn_rad = 0.0;
  int space_gauss_points = 4;  ///< Gauss–Legendre points per panel for F, [1, 16]
  /// Threads that build the memory kernels (each lag on its own: the same kernels on any
  /// number), ≤ 0 one per core. Not a scenario key: a vessel takes `coupling.threads`.
  int setup_threads = 1;
  /// Gauss points per half hat-interval in the lag integral for lags ≤ fine_kernel_time_s,
  /// [1, 8]; beyond, the hat-weighted integral from samples at the lag and its neighbours
  /// with the hat's second moment, Δt [K_k + (K_{k+1} − 2K_k + K_{k−1})/12] (docs §5.5).
  int time_gauss_points = 3;
  /// The same for the extended lid's columns, at every lag, [1, 8]. Their kernel from sources on
  /// z = 0 chirps ever faster with the lag; with 3 points long memories grew at coarse steps
  /// (the 46 m section at Δt 0.25–0.3 √(B_wp/g) from T_mem 70 √(B_wp/g)); 4 were enough at 100,
  /// 5 at 150 (docs/stability_matrix.md). The vessel default is 6 (vesselOuterFlowDefaults).
  int lid_time_gauss_points = 3;
  double fine_kernel_time_s = 2.0;  ///< [s], [0, 1e5]
  /// Carry the spatially uniform −4/t part of F beyond T_mem exactly (one scalar per past
  /// step; docs/outer_flow.md §4). Without it heave loses the slowly decaying net-source
  /// memory (the 1/t tail of F).
  bool uniform_tail = true;
  /// The end of the memory: kBohman multiplies lag k's weights, less their uniform −4/t part
  /// (which the tail carries on), by the Bohman window w(k/(K+1)), a positive-definite window
  /// (Fourier transform ≥ 0): the damping the kept memory represents is the untruncated one
  /// smoothed by a non-negative kernel, so the truncation adds no negative damping. Its bias is
  /// −(π²/2)(t/T_mem)² on the kernel at lag t (docs/outer_flow.md §4.1).
  MemoryWindow memory_window = MemoryWindow::kNone;
  /// Irregular-frequency treatment (`none` | `extended_lid`), docs/outer_flow.md §5.4.
  IrregularFrequencyRemoval irregular_frequency_removal = IrregularFrequencyRemoval::kNone;
  /// kExtendedLid: the lid covers the middle `lid_fraction` of the waterplane breadth B_w,
  /// (0, 1], and keeps at least the longest hull panel h_max from the hull. Wider lids damp
  /// more interior modes faster but move a, b more (docs §5.4 table).
  double lid_fraction = 0.5;
  /// kExtendedLid: number M of lid panels (uniform) and of interior points; 0 = automatic,
  /// ⌊lid width / (1.5 h_max)⌋, at least 2. Otherwise [2, 1000]; lid panels shorter than
  /// h_max are rejected (the extended step is then unstable, §5.4).
  int lid_panels = 0;
  /// kExtendedLid: depth of the interior points (one under each lid panel midpoint) as a
  /// multiple of the lid panel length, [0.25, 10]. Deeper points see the interior modes
  /// through the lid's smoothing e^{−kd} and condition the system worse.
  double lid_point_depth_factor = 0.5;
  /// kExtendedLid: the lid layer's kernel is (∂/∂η + β ∂/∂t + α) G with gα = −ω₀²,
  /// gβ = −2ω₀ and ω₀ = lid_frequency_factor · √(gπ/B_w) (B_w the waterplane breadth),
  /// (0, 100]. On z = 0, G_η = −G_tt/g, so the lid acts through (s + ω₀)²/g · G (Laplace
  /// variable s): never zero for Re s ≥ 0, and a pure dipole at high frequency. A pure
  /// dipole lid (s²/g · G) would be blind to slow lid motion and its step unstable near
  /// ω = 0; a constant α alone has the growing root s = √(gα) (docs §5.4).
  double lid_frequency_factor = 1.0;
  /// Storage of the lag weights W_k, k ≥ 1, and of the histories they multiply in the memory
  /// sum, the bandwidth-bound part of a step (docs §7): kDouble, or kSingle (half the memory
  /// traffic; each term rounded to ~6e-8 relative, the sum accumulated in single precision).
  /// The lag-0 step matrices, the factorisation and the uniform tail stay double.
  MemoryPrecision memory_precision = MemoryPrecision::kDouble;
  /// kQuadraticBspline: φ_S,t as quadratic B-splines on the panels (n spans → n + 2 unknowns per
  /// segment between corners), collocation at Greville points, exact span integrals of the
  /// Rankine part, the memory kernels weighted by the basis at the Gauss points (docs §9b).
  /// Converges at ≈ h^2.6 with panel_clustering 1 (≈ h^1.5 at 0.5, the corner singularity).
  HullElements hull_elements = HullElements::kConstant;
  double density_kg_m3 = 1025.0;           ///< ρ [kg/m³], [1, 20000]
  double gravity_m_s2 = kStandardGravity;  ///< g [m/s²], [0.1, 100]

  /// Appends one message per bad field, keyed `prefix`.<scenario key> (the field's name
  /// without its unit: `prefix.memory_length`, `prefix.density`, `prefix.time_step`, ...).
  void validate(const std::string& prefix, ConfigErrors& errors) const;
  /// The same but for time_step_s and gravity_m_s2, which a scenario sets from (and validates
  /// as) `simulation.time_step` and `gravity`; memory_length ≥ Δt is checked for a valid Δt.
  void validateSettings(const std::string& prefix, ConfigErrors& errors) const;
};

/// Outer-flow settings for a coupled vessel: OuterFlowConfig with the defaults the project's
/// measurements chose (the figures and the history are in the documents cited):
/// - the irregular frequencies removed by the extended lid (they ring undamped otherwise,
///   inside the wave band at ship scale; docs/outer_flow.md §5.4);
/// - the lag integral against the hat by Gauss over the whole memory (fine_kernel_time_s 1e5):
///   with sampled weights the lid's system grew at coarse steps on small panels (§10);
/// - the memory ended by the Bohman window (passive at any length, §4.1) and summed in single
///   precision (half the memory traffic, forces within ~1e-6 of the peak, §7);
/// - 5 Gauss points per panel in space and 6 per half hat for the lid's columns, with which
///   every memory and step the schema allows decays (docs/stability_matrix.md).
/// The hull elements are left to the scenario loader (defaultHullElements()).
inline OuterFlowConfig vesselOuterFlowDefaults() {
  OuterFlowConfig c;
  c.irregular_frequency_removal = IrregularFrequencyRemoval::kExtendedLid;
  c.fine_kernel_time_s = 1e5;
  c.memory_window = MemoryWindow::kBohman;
  c.memory_precision = MemoryPrecision::kSingle;
  c.space_gauss_points = 5;
  c.lid_time_gauss_points = 6;
  return c;
}

/// Where the instantaneous part of the scattered + radiated flow is solved.
enum class InstantaneousSurface {
  kMean,       ///< `mean`: on S_0 (precomputed; the default)
  kBodyExact,  ///< `body_exact`: on the wetted surface at the pose, assembled per stage
};

/// `outer_flow.memory`.
enum class OuterMemoryMode { kMeanPosition, kExact };

struct HullHydrodynamicsConfig {
  HullConfig hull;
  /// kExact: ExactOuterFlow as a lagged correction to the mean mode (with either lid setting
  /// and either hull_elements).
  OuterMemoryMode memory_mode = OuterMemoryMode::kMeanPosition;
  /// `outer_flow.instantaneous_surface`.
  InstantaneousSurface instantaneous_surface = InstantaneousSurface::kMean;
  /// Outer flow numerics and sea-water properties; density_kg_m3 and gravity_m_s2 are also
  /// used for the hydrostatic and Froude–Krylov pressures.
  OuterFlowConfig outer = vesselOuterFlowDefaults();
  /// Gauss points per Froude–Krylov sub-panel [-], [1, 16]; 4 integrate e^{kz}cos(ky) over a
  /// sub-panel of k L <= 0.8 to ~1e-8 (the automatic sub-panel is 1/32 of the contour).
  int froude_krylov_gauss_points = 4;
  /// `outer_flow.slow_position_period`: T_c [s] of the slow position ξ(t) that S_0, its memory
  /// and the diffraction data follow (SlowPosition, docs/outer_flow.md §11), [0, 1e5]; 0 keeps
  /// them at the start position; unset: 40 √(B_wp/g) (B_wp the upright waterplane breadth).
  std::optional<double> slow_position_period_s;
  /// `outer_flow.second_order_loads`: add the second-order (mean drift and sum-frequency) loads
  /// of the scattered + radiated flow that the linear f_S on S_0 leaves out (secondOrderLoad(),
  /// docs/outer_flow.md §12). Off by default: in violent motion (roll of 20° and more on the
  /// default barge) the expansion about S_0 breaks down and the run diverges (measured, §12).
  /// true needs `mean_position` memory, constant hull elements and a slow position that moves
  /// (slow_position_period ≠ 0), otherwise it is a ConfigError.
  bool second_order_loads = false;
  /// Every field, keyed as OuterFlowConfig::validate (and `body.hull.*` for the hull), with the
  /// second_order_loads combinations refused.
  void validate(const std::string& prefix, ConfigErrors& errors) const;
  /// The same with outer.validateSettings(): what the scenario loader checks.
  void validateSettings(const std::string& prefix, ConfigErrors& errors) const;
};

/// The default `outer_flow.max_panel_length` of a hull: its upright wetted contour over 40. With
/// the default elements (defaultHullElements) and turning limit (kDefaultMaxPanelTurnRad) that
/// gives every added mass, damping and excitation coefficient within 0.8 % of the peak of a
/// converged run on the 0.3 m and 3 m boxes and the 46 m LNG section (docs/outer_flow.md §10).
constexpr int kDefaultHullPanels = 40;

/// The default `outer_flow.max_panel_turn` of a scenario [rad]: at most 0.175 rad (10°) of a
/// curved outline per panel, so that no panel joint turns past the B-splines' 20° corner rule
/// and a bilge stays inside one smooth segment (docs/outer_flow.md §10).
constexpr double kDefaultMaxPanelTurnRad = 0.175;

/// The default `outer_flow.hull_elements` of a scenario (docs/outer_flow.md §10): quadratic
/// B-splines, where 40 cosine-clustered spans give every a, b and |F| within 0.8 % of the peak
/// of a converged run on the three hulls measured and 40 constant panels miss roll by up to
/// 4.7 % on sharp boxes (the corner singularity) and 1.7 % on the LNG section; constant panels
/// when the second-order loads are on (they use panel values of φ_S).
inline HullElements defaultHullElements(bool second_order_loads) {
  return second_order_loads ? HullElements::kConstant : HullElements::kQuadraticBspline;
}

/// The default `outer_flow.panel_clustering` for the elements: 1 (cosine) for the B-splines,
/// which converge at ≈ h^2.6 with it and ≈ h^1.5 at 0.5 (§9b); 0.5 for constant panels.
inline double defaultPanelClustering(HullElements elements) {
  return elements == HullElements::kQuadraticBspline ? 1.0 : 0.5;
}

/// The longest time step a scenario with the outer flow may take, in units of √(B_wp/g): 0.3.
/// Up to it every windowed memory of 10–200 √(B_wp/g) measured decayed, with and without the
/// lid, on three hull sizes; beyond it the lid's own step grows on the 46 m section
/// (docs/stability_matrix.md). `simulation.time_step` is refused beyond it.
constexpr double kMaxOuterTimeStepScale = 0.3;

/// The longest `outer_flow.memory_length` of a scenario, in units of √(B_wp/g): 200, the longest
/// memory the stability matrix measured (every windowed one decayed up to it within the step
/// limit; docs/stability_matrix.md). The window's bias there is ≈ 0.1 % of a, b (it falls as
/// T_mem⁻², 0.81 % at the default 70; docs/outer_flow.md §4.1), so longer memories buy nothing.
constexpr double kMaxMemoryLengthScale = 200.0;

/// The default `outer_flow.memory_length` of a hull, in units of √(B_wp/g) (B_wp its upright
/// waterplane breadth): 70, where the window's bias on every a, b and |F| is within 0.81 % of the
/// peak of an untruncated run (it falls as T_mem⁻²; docs/outer_flow.md §4.1).
constexpr double kDefaultMemoryLengthScale = 70.0;

}  // namespace svs
