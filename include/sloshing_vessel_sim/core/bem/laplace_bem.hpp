// 2-D Laplace boundary element method with B-spline higher-order panels (docs/bem.md).
//
// Boundary integral equation (docs/bem.md eq. 1), n out of the fluid, G = -(1/2pi) ln r:
//   c(x) Phi(x) + PV int_S Phi(y) dG/dn_y dS_y = int_S q(y) G(x, y) dS_y,   q = dPhi/dn,
// collocated at every boundary point, with Phi and q expanded on each segment in the cardinal
// functions of the segment's B-spline (the basis of the geometry). In nodal form
//   H Phi = G q,   H: numPhi x numPhi (free term included), G: numPhi x numQ.
//
// Stages (deal.II step-34 style), with a constant Model and a preallocated Data (Pinocchio
// style); the geometry lives in a BoundaryMesh that is refitted in place:
//   LaplaceBemModel model(config, segments);     // once per tank topology
//   BoundaryMesh mesh = makeBoundaryMesh(model); // once
//   LaplaceBemData data(model);                  // once: all matrices allocated here
//   every RK stage:
//     mesh.setSegmentNodes(s, nodes_s) for all s;  // no allocation for same node counts
//     assembleInfluenceMatrices(model, mesh, &data);
//     factoriseSystem(model, &data);
//     solveBoundaryValues(model, &data, phi, q);     // Phi problem
//     solveBoundaryValues(model, &data, phit, qt);   // Phi_t problem: same LU, new data
// `phi` (numPhi) and `q` (numQ) carry the known values on entry and receive the unknowns; use
// model.phiIndex(s, k) and model.qIndex(s, k) to address node k of segment s.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "sloshing_vessel_sim/core/bem/boundary_mesh.hpp"
#include "sloshing_vessel_sim/core/geometry/bspline_curve.hpp"

namespace svs {

/// Equation used at a Dirichlet-Neumann corner, where the unknown is q on the Dirichlet side
/// (docs/bem.md §5).
enum class MixedCornerEquation {
  /// Collocate the boundary integral equation at the corner point.
  kCollocation,
  /// Corner compatibility (Grilli & Svendsen 1990): grad Phi at the corner from the Neumann side,
  /// grad Phi = (dPhi/ds)_wall t_wall + q_wall n_wall, so q_D = grad Phi . n_D, with dPhi/ds
  /// from the wall's B-spline of Phi.
  kCompatibility,
};

struct LaplaceBemConfig {
  /// Panel basis. order 4 = cubic B-spline panels (default); order 2 = linear straight elements,
  /// the low-order baseline of the same framework.
  BsplineCurveConfig curve;
  /// Equation at Dirichlet-Neumann corners. Collocation is the default: measured more accurate
  /// for cubic panels at practical resolutions (docs/bem.md §7); compatibility converges at a
  /// clean order 3 (cubic) but with a ~15x larger constant, and at order 1 for linear panels.
  MixedCornerEquation mixed_corner = MixedCornerEquation::kCollocation;
  /// [-] Gauss-Legendre points per knot span (regular and near-singular panels). Range [2, 32].
  int gauss_points = 8;
  /// [-] Gauss-log points on each side of a collocation point inside a panel. Range [2, 32].
  int log_gauss_points = 8;
  /// [-] A (sub)panel of length L at distance d from the collocation point is bisected while
  /// d < near_singular_ratio * L. Range [0.25, 20].
  double near_singular_ratio = 2.0;
  /// [-] Maximum bisection depth for near-singular panels. Range [0, 30].
  int max_subdivision_depth = 12;
  /// [-] Distance-adaptive Gauss order on regular panels (docs/bem.md §10): a nearly straight
  /// span (normal turning < 0.1 rad) of length L whose centre is at distance d from the
  /// collocation point gets the fewest points n in [max(2, gauss_points - 6), gauss_points]
  /// whose error bound 4 * 16^-n * (d/L)^-(2n-p) (p = degree; measured on straight panels,
  /// absolute, in units of the panel's own G and H scale) is below this tolerance. The default
  /// keeps the quadrature error below that of the near panels with gauss_points points.
  /// 0 = always gauss_points (the behaviour before). Range [0, 1e-6].
  double far_field_tolerance = 1e-13;
  /// [-] Allowed gap between consecutive segments, relative to the mesh length scale.
  /// Range (0, 1e-2].
  double closure_tolerance = 1e-9;
  /// Compute the relative residual |A x - b| / |b| in every solve (O(N^2), no allocation).
  bool compute_residual = true;
  /// Estimate the reciprocal condition number in factoriseSystem (allocates a few vectors).
  bool estimate_condition_number = false;

  /// @throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
  std::string print() const;
};

/// Constant part: configuration and topology (segments, node counts, boundary conditions),
/// and the resulting unknown numbering. One unknown and one collocation equation per distinct
/// boundary point p (docs/bem.md §5):
///   interior node of a Neumann segment, or Neumann-Neumann corner: Phi_p unknown;
///   interior node of a Dirichlet segment: q unknown;
///   Dirichlet-Neumann corner: Phi_p known (Dirichlet side), q of the Dirichlet side unknown,
///   q of the Neumann side known.
/// Dirichlet-Dirichlet corners are rejected (not needed for the tank; docs/bem.md §5), and so
/// is a one-segment loop with a single knot span.
class LaplaceBemModel {
 public:
  enum class UnknownKind { kPhi, kQ };

  /// @throws std::invalid_argument on an invalid config, a segment with < 2 nodes, or a
  ///         Dirichlet-Dirichlet corner.
  LaplaceBemModel(const LaplaceBemConfig& config, std::vector<BoundarySegmentSpec> segments);

  const LaplaceBemConfig& config() const { return config_; }
  const std::vector<BoundarySegmentSpec>& segments() const { return segments_; }
  int numSegments() const { return static_cast<int>(segments_.size()); }
  int numNodes(int s) const { return segments_[s].num_nodes; }
  int numPhi() const { return num_phi_; }  ///< distinct boundary points = equations = unknowns
  int numQ() const { return num_q_; }      ///< sum of segment node counts (corners twice)
  int phiIndex(int s, int k) const {       ///< point of node k of segment s
    return k == numNodes(s) - 1 ? phi_offset_[(s + 1) % numSegments()] : phi_offset_[s] + k;
  }
  int qIndex(int s, int k) const { return q_offset_[s] + k; }
  int qOffset(int s) const { return q_offset_[s]; }
  bool phiKnown(int p) const { return phi_known_[p]; }
  bool qKnown(int i) const { return q_known_[i]; }
  UnknownKind unknownKind(int p) const { return unknown_kind_[p]; }
  int unknownQSlot(int p) const { return unknown_q_slot_[p]; }  ///< -1 unless kind is kQ
  int maxNodesPerSegment() const { return max_nodes_; }

  /// A Dirichlet-Neumann corner: point, Neumann segment and its node at the corner.
  struct MixedCorner {
    int point = 0;
    int dirichlet_segment = 0;
    int dirichlet_node = 0;
    int neumann_segment = 0;
    int neumann_node = 0;
  };
  const std::vector<MixedCorner>& mixedCorners() const { return mixed_corners_; }
  /// Effective B-spline order on segment s (lowered when it has fewer nodes than the order).
  int segmentOrder(int s) const;
  int numSpans(int s) const { return numNodes(s) - segmentOrder(s) + 1; }

 private:
  LaplaceBemConfig config_;
  std::vector<BoundarySegmentSpec> segments_;
  int num_phi_ = 0;
  int num_q_ = 0;
  int max_nodes_ = 0;
  std::vector<int> phi_offset_;
  std::vector<int> q_offset_;
  std::vector<bool> phi_known_;
  std::vector<bool> q_known_;
  std::vector<UnknownKind> unknown_kind_;
  std::vector<int> unknown_q_slot_;
  std::vector<MixedCorner> mixed_corners_;
};

/// Mesh with the model's segment node counts and curve configuration.
BoundaryMesh makeBoundaryMesh(const LaplaceBemModel& model);

/// One assembling thread's work space: a collocation row in coefficient space, and the Gauss
/// blocks of the spans filled on first use (they depend on the span alone, so every thread's copy
/// is the same).
struct BemRowScratch {
  Eigen::VectorXd row_g, row_h;  ///< row accumulators (numQ each)
  /// Per span and Gauss level (n points): structure-of-arrays blocks (y, z, n_y, n_z, w, then
  /// the basis values point-major); level_valid marks the filled ones.
  std::vector<double> level_cache;
  std::vector<unsigned char> level_valid;
  /// Per span: Gauss blocks of the near-singular bisection pieces of depth 1..3 (shared by all
  /// collocation points).
  std::vector<double> piece_cache;
  std::vector<unsigned char> piece_valid;
};

/// Scratch and results: everything the hot path touches, allocated once by the constructor.
struct LaplaceBemData {
  explicit LaplaceBemData(const LaplaceBemModel& model);

  Eigen::MatrixXd H;  ///< numPhi x numPhi, nodal, free term included (rows sum to zero)
  Eigen::MatrixXd G;  ///< numPhi x numQ, nodal
  Eigen::MatrixXd A;  ///< system matrix: column p = H(:,p) or -G(:,q slot of p)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  /// Free term c(x_p) = -PV int dG/dn dS from direct quadrature, before the rigid-mode diagonal
  /// replaces it; a diagnostic (must be interior angle / 2 pi, docs/bem.md §4.4).
  Eigen::VectorXd free_term;

  // Assembly scratch.
  // Former transposed coefficient-space matrices, product buffer and AoS Gauss-point cache: no
  // longer used by the assembly (left empty, kept for source compatibility; docs/bem.md §10).
  Eigen::MatrixXd h_coef_t;
  Eigen::MatrixXd g_coef_t;
  Eigen::MatrixXd product;
  Eigen::Matrix<double, 5, Eigen::Dynamic> panel_points;
  Eigen::Matrix<double, kMaxBsplineOrder, Eigen::Dynamic> panel_basis;
  /// Coefficient-space double-layer matrix (numPhi x numQ); the single-layer one is integrated
  /// directly into G and mapped to nodal values in place.
  Eigen::MatrixXd h_coef;
  /// Per span: (length, y_begin, z_begin, y_end, z_end, y_centre, z_centre, radius, turning)
  /// with radius the bounding-circle radius about the centre and turning the largest
  /// |n_0 x n_q| over its Gauss points (0 on a straight span).
  Eigen::Matrix<double, 9, Eigen::Dynamic> span_info;
  std::vector<int> span_offset;  ///< first span of each segment
  std::vector<int> span_segment;  ///< segment of each span
  /// Per span: power-form coefficients in tau in [-1, 1] (u = centre + half tau) of the k basis
  /// functions (k*k) and of the curve (2k), so a point costs a few Horner steps.
  Eigen::MatrixXd span_poly;
  std::vector<int> level_offset;  ///< per span and Gauss level n: the block's offset
  int level_total = 0;            ///< doubles of all the Gauss blocks of one row scratch
  int min_level_points = 0;
  int piece_max_order = 0;
  /// The row work space of each thread that assembles rows (BemRowScratch); [0] is the calling
  /// thread's (allocated by the constructor), more on the first parallel assembly.
  std::vector<BemRowScratch> row_scratch;
  /// Rows assembled on the threads of the task arena the assembly runs in (set by the owner;
  /// false: serial). Either way the matrices are the same to the last bit: every row is
  /// computed alone from the same span data.
  bool parallel_rows = false;
  /// The collocation rows as (segment s, node k): every node but each segment's last.
  std::vector<std::array<int, 2>> row_nodes;
  /// Per collocation row: (singular, near-singular, deepest bisection) of the whole row, and of
  /// its own segment's part (the reusable self block), summed after the rows.
  std::vector<std::array<int, 3>> row_counts, self_row_counts;
  /// Per segment: nodes of the previous assembly; if bitwise unchanged (segment_cached), the
  /// segment's span data and its self-influence block (its rows x its coefficients, coefficient
  /// space, self_g / self_h, with the report counts self_report) are reused.
  std::vector<Eigen::Matrix2Xd> cached_nodes;
  std::vector<unsigned char> segment_cached;
  std::vector<Eigen::MatrixXd> self_g, self_h;
  std::vector<std::array<int, 3>> self_report;
  /// Per segment and n: (smallest d/L at which n points meet far_field_tolerance)^2, inf if never.
  std::vector<double> level_threshold;

  /// Per mixed corner (kCompatibility): q_D = a dPhi/ds_wall + b q_wall, a = n_D . t_wall,
  /// b = n_D . n_wall (geometry of the current assembly).
  std::vector<double> corner_a, corner_b;
  /// Row c: d/ds at the corner node of the wall's interpolant, per wall node (nodal weights).
  Eigen::MatrixXd corner_ds;

  // Solve scratch.
  Eigen::VectorXd rhs, x, residual, phi_work, q_work;

  bool assembled = false;
  bool factorised = false;
};

struct BemAssemblyReport {
  int singular_panels = 0;       ///< panel halves integrated with the Gauss-log rule
  int near_singular_panels = 0;  ///< panels that needed adaptive bisection
  int max_depth_reached = 0;     ///< deepest bisection level used
  double closure_gap_m = 0.0;    ///< largest gap between consecutive segments [m]
  double signed_area_m2 = 0.0;   ///< node-polygon area, > 0 (counter-clockwise) [m^2]
};

struct BemFactorisationReport {
  bool ok = false;
  double pivot_ratio = 0.0;  ///< min |U_ii| / max |U_ii|: cheap singularity indicator
  double rcond = -1.0;       ///< reciprocal condition estimate, -1 if not requested
  const char* message = "";
};

struct BemSolveReport {
  bool ok = false;
  double relative_residual = -1.0;  ///< |A x - b| / |b|, -1 if not computed
  const char* message = "";
};

/// Integrates the influence matrices for the current geometry (docs/bem.md §4) and builds the
/// system matrix. Reuses all storage of `data`.
/// @throws std::invalid_argument if the mesh does not match the model, a segment is unset, the
///         boundary is not closed or is clockwise.
BemAssemblyReport assembleInfluenceMatrices(const LaplaceBemModel& model, const BoundaryMesh& mesh,
                                            LaplaceBemData* data);

/// LU factorisation (partial pivoting) of the assembled system; reused by every solve.
BemFactorisationReport factoriseSystem(const LaplaceBemModel& model, LaplaceBemData* data);

/// Solves for the unknown boundary values with the current factorisation. On entry `phi`
/// (numPhi) holds Phi at the points where it is known and `q` (numQ) holds dPhi/dn where it is
/// known; other entries are ignored and overwritten with the solution. Allocates nothing.
BemSolveReport solveBoundaryValues(const LaplaceBemModel& model, LaplaceBemData* data,
                                   Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> q);

}  // namespace svs
