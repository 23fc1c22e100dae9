// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// Higher-order (quadratic B-spline) representation of φ on the hull for the Rankine
/// (instantaneous, φ = 0 on z = 0) problem of the outer flow, used by OuterFlowModel with
/// OuterFlowConfig::hull_elements = kQuadraticBspline (docs/outer_flow.md §9b).
///
/// The wetted contour of an OuterPanels set (its straight panels are the knot spans) is split
/// into smooth segments at the corners (turning > 20°) and at the waterline ends. On each
/// segment φ = Σ_m c_m B_m(σ), B_m the clamped quadratic B-splines on the panel nodes
/// (n spans → n + 2 functions; φ is C¹ inside a segment and discontinuous at corners, like the
/// constant panels). Collocation at the Greville points, except the two at the segment ends
/// (a corner or the waterline, where the boundary equation's coefficient is not π and F has no
/// limit on z = 0), which move a quarter span inwards. The panel integrals of G0 B_m and
/// ∂G0/∂n B_m are exact: on a straight span B_m is a quadratic in the arclength, and the moments
/// ∫ x^k ln r dx, ∫ x^k ∂(ln r)/∂n dx, k ≤ 2, have closed forms (docs/outer_flow.md §9b).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "sloshing_vessel_sim/core/outer/outer_flow.hpp"

namespace svs {

/// ∫_{x1}^{x2} x^k ln r dx and ∫_{x1}^{x2} x^k ∂(ln r)/∂n_Q dx, k = 0, 1, 2, over a straight
/// panel, x along it from the foot of the perpendicular from the field point, v the field
/// point's signed distance along the panel normal n (as integrateRankinePanel: ∂(ln r)/∂n_Q =
/// −v/r²), r² = x² + v². Closed forms; v = 0 (the point on the panel's line) is the principal
/// value (dipole 0).
struct RankineSpanMoments {
  std::array<double, 3> source{}, dipole{};
};
RankineSpanMoments rankineSpanMoments(double x1, double x2, double v);

/// The B-spline discretisation of one panel set.
struct BsplineHullBasis {
  int unknowns = 0;               ///< basis functions (= collocation points)
  Eigen::Matrix2Xd collocation;   ///< collocation points [m]
  Eigen::Matrix2Xd normal;        ///< unit normals there (out of the fluid)
  Eigen::MatrixX3d modes;         ///< generalised normals n_k at the collocation points
  /// The panel each collocation point lies on and its fraction u ∈ [0, 1] along it.
  std::vector<int> collocation_panel;
  std::vector<double> collocation_u;
  Eigen::MatrixXd values;         ///< B_m(P_i), unknowns²
  Eigen::MatrixX3d weighted_modes;  ///< ∫ B_m n_k dS, unknowns × 3
  Eigen::MatrixXd lhs;            ///< π B − D0, D0_im = ∫ ∂G0/∂n_Q B_m dS
  Eigen::MatrixXd source;         ///< S0_im = ∫ G0 B_m dS
  /// Per panel: its first non-zero basis function (the panel carries that one and the next
  /// two), its segment and its span index in the segment; the clamped knots per segment.
  std::vector<int> panel_first_basis, panel_segment, panel_span;
  std::vector<std::vector<double>> segment_knots;
  /// The three non-zero basis functions on panel j at the fraction u ∈ [0, 1] along it.
  std::array<double, 3> basisOnPanel(const OuterPanels& panels, int j, double u) const;
  /// Their derivatives dB/ds along the panel's travel direction (start → end) [1/m].
  std::array<double, 3> slopeOnPanel(const OuterPanels& panels, int j, double u) const;
};

/// The hull unknowns each Gauss point of a panel set feeds, with their weights: point
/// q = j·ng + g of panel j (g over the nodes gx of a rule on [−1, 1]) feeds `per` unknowns,
/// col[q·per + r] with weight wt[q·per + r]: its own panel with weight 1 (constant elements),
/// or the three B-splines on the panel with their values at the point.
struct GaussPointColumns {
  int per = 1;
  std::vector<int> col;
  std::vector<double> wt;
};
/// `basis` null: constant elements.
GaussPointColumns gaussPointColumns(const OuterPanels& panels, const BsplineHullBasis* basis,
                                    const std::vector<double>& gx);

/// @param origin_E the body origin the modes are taken about (as for OuterPanels::modes)
/// @throws std::invalid_argument for fewer than 1 panel.
BsplineHullBasis bsplineHullBasis(const OuterPanels& panels,
                                  const Eigen::Vector2d& origin_E = Eigen::Vector2d::Zero());

/// Rows of the Rankine integrals for arbitrary field points (2 × P, not on z = 0):
/// source(i, m) = ∫ G0(P_i, Q) B_m dS_Q, dipole(i, m) = ∫ ∂G0/∂n_Q B_m dS_Q (principal value
/// for a point on a panel), G0 = ln r − ln r₁.
void bsplineRankineRows(const OuterPanels& panels, const BsplineHullBasis& basis,
                        const Eigen::Matrix2Xd& field, Eigen::MatrixXd* source,
                        Eigen::MatrixXd* dipole);

/// Infinite-frequency added mass A∞ = −ρ Mᵀ (πB − D0)⁻¹ S0 B⁻¹ N of the quadratic B-spline
/// discretisation (compare rankineAddedMass() of the constant panels on the same panel set).
Eigen::Matrix3d bsplineRankineAddedMass(const OuterPanels& panels, double density_kg_m3,
                                        int* unknowns = nullptr);

}  // namespace svs
