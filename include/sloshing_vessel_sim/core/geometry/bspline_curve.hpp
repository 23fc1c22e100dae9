// Open planar B-spline curve interpolating a list of nodes, and a scalar field on it expressed in
// the same basis (the "higher-order panel" of the tank BEM, docs/bem.md §2).
//
// Notation: a point of the section plane is (y, z) (docs/method.md §2); u is the curve parameter.
// Basis and derivative recurrences follow Piegl & Tiller, "The NURBS Book", 2nd ed. (1997),
// algorithms A2.1 (span search) and A2.3 (basis functions and derivatives).
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace svs {

/// Largest supported B-spline order (order = degree + 1). Fixed so basis evaluation can use
/// stack arrays and never allocate.
constexpr int kMaxBsplineOrder = 8;

/// How the node parameters u_i are chosen (Piegl & Tiller §9.2.1, eqs. 9.4-9.6).
enum class CurveParameterisation {
  kChordLength,  ///< u_{i+1} - u_i = |x_{i+1} - x_i|: u is close to arc length [m].
  kCentripetal,  ///< u_{i+1} - u_i = |x_{i+1} - x_i|^{1/2}: safer for very uneven spacing.
};

struct BsplineCurveConfig {
  /// [-] B-spline order k = degree + 1. 2 = polyline with hat functions (linear straight
  /// elements), 4 = cubic (default). Range [2, kMaxBsplineOrder].
  int order = 4;
  CurveParameterisation parameterisation = CurveParameterisation::kChordLength;

  /// @throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
  std::string print() const;
};

/// The `count` basis functions that are non-zero on one knot span, and their derivatives with
/// respect to u: d[k][j] = d^k B_{first + j} / du^k, k = 0..2.
struct BsplineBasisValues {
  int first = 0;
  int count = 0;
  std::array<std::array<double, kMaxBsplineOrder>, 3> d{};
};

/// Open B-spline curve x(u) = sum_j P_j B_j(u) through nodes x_0..x_{n-1} at u_0..u_{n-1}.
///
/// End conditions: "not-a-knot" in the generalised form of de Boor (A Practical Guide to
/// Splines, 2001, ch. XIII): clamped ends (knot multiplicity = order) and, for odd degree p,
/// interior knots at the node parameters u_{(p+1)/2} .. u_{n-1-(p+1)/2}; for even degree at
/// midpoints of consecutive node parameters. For the cubic this is the classical not-a-knot
/// spline (no knot at u_1 and u_{n-2}), which reproduces cubics exactly and needs no derivative
/// data at the ends. With fewer nodes than the order the order is lowered to n (2 nodes = line).
///
/// Orientation: the outward normal is the unit tangent turned clockwise by 90 degrees,
/// n = (t_z, -t_y). A closed boundary traversed counter-clockwise (fluid on the left) thus has
/// n pointing OUT of the fluid, the convention of docs/method.md §3.
///
/// interpolate() reuses all storage when called again with the same number of nodes, so refitting
/// a moving free surface allocates nothing; called again with bitwise identical nodes it returns
/// at once (the fit is a pure function of the nodes).
class BsplineCurve {
 public:
  explicit BsplineCurve(const BsplineCurveConfig& config = BsplineCurveConfig());

  /// Fits the curve through the columns of `nodes` (2 x n, n >= 2).
  /// @throws std::invalid_argument if n < 2, a node is not finite or two consecutive nodes
  ///         coincide.
  void interpolate(const Eigen::Ref<const Eigen::Matrix2Xd>& nodes);

  const BsplineCurveConfig& config() const { return config_; }
  int numNodes() const { return static_cast<int>(nodes_.cols()); }
  int order() const { return order_; }  ///< effective order (lowered for few nodes)
  int degree() const { return order_ - 1; }
  int numSpans() const { return numNodes() - degree(); }
  double spanBegin(int span) const { return knots_(degree() + span); }
  double spanEnd(int span) const { return knots_(degree() + span + 1); }
  double parameterBegin() const { return knots_(degree()); }
  double parameterEnd() const { return knots_(numNodes()); }
  /// Span index e (0..numSpans()-1) with spanBegin(e) <= u < spanEnd(e); the last span is closed.
  int findSpan(double u) const;

  const Eigen::Matrix2Xd& nodes() const { return nodes_; }
  const Eigen::VectorXd& nodeParameters() const { return node_params_; }
  const Eigen::VectorXd& knots() const { return knots_; }
  const Eigen::Matrix2Xd& controlPoints() const { return control_points_; }
  /// C (n x n) with coefficients c = C v for nodal values v: the inverse of the collocation matrix
  /// A_ij = B_j(u_i). Column j of C holds the coefficients of the cardinal function L_j.
  const Eigen::MatrixXd& cardinalMatrix() const { return cardinal_; }
  /// D (n x n): (D v)_i = d/ds of the interpolant of v at node i (s = arc length). Used for the
  /// tangential derivative of Phi at the nodes (MEL free-surface update).
  const Eigen::MatrixXd& nodeArcDerivativeMatrix() const { return node_ds_; }
  /// Overwrites `block` (any number of rows, numNodes() columns) with block * C, computed with the
  /// banded LU of the collocation matrix (C = A^-1) in O(n * bandwidth) per row instead of the
  /// O(n^2) of a product with the dense C. Equal to block * cardinalMatrix() up to round-off.
  /// Allocates nothing; column operations on contiguous columns (vectorised).
  void multiplyByCardinal(Eigen::Ref<Eigen::MatrixXd> block) const;
  /// Counts the fits actually computed (refits with bitwise identical nodes are skipped).
  long fitCount() const { return fit_count_; }

  /// Basis functions non-zero on `span`, evaluated at u, derivatives up to `num_derivatives` (<=2).
  void basisInSpan(int span, double u, int num_derivatives, BsplineBasisValues* out) const;

  Eigen::Vector2d point(double u) const;
  Eigen::Vector2d derivative(double u) const;        ///< dx/du
  Eigen::Vector2d secondDerivative(double u) const;  ///< d2x/du2
  Eigen::Vector2d unitTangent(double u) const;
  Eigen::Vector2d outwardNormal(double u) const;  ///< (t_z, -t_y), see class comment
  double curvature(double u) const;               ///< signed, > 0 when turning left [1/m]
  /// Arc length between parameters u0 <= u1 (Gauss-Legendre, 10 points per knot span) [m].
  double arcLength(double u0, double u1) const;
  double totalArcLength() const { return arcLength(parameterBegin(), parameterEnd()); }

 private:
  void evaluate(double u, int num_derivatives, Eigen::Vector2d out[3]) const;
  void buildKnots();
  void factoriseCollocation();

  BsplineCurveConfig config_;
  int order_ = 0;
  Eigen::Matrix2Xd nodes_;
  Eigen::VectorXd node_params_;
  Eigen::VectorXd knots_;
  Eigen::MatrixXd collocation_;  // LU factors in place (no pivoting, see .cpp)
  Eigen::MatrixXd cardinal_;
  Eigen::MatrixXd node_ds_;
  Eigen::Matrix2Xd control_points_;
  int band_lower_ = 0;  // bandwidths of the collocation matrix
  int band_upper_ = 0;
  bool fitted_ = false;  // the members above hold a complete fit of nodes_
  long fit_count_ = 0;
};

/// Scalar field f(u) = sum_j c_j B_j(u) on a BsplineCurve, interpolating nodal values. This is how
/// Phi and dPhi/dn are represented on a boundary segment (same basis as the geometry).
/// Holds a pointer to the curve: the curve must outlive it, and fit() must be called again
/// after the curve is re-interpolated.
class ScalarBspline {
 public:
  ScalarBspline() = default;
  /// @throws std::invalid_argument if values.size() != curve.numNodes().
  void fit(const BsplineCurve& curve, const Eigen::Ref<const Eigen::VectorXd>& values);
  double value(double u) const;
  double derivative(double u) const;            ///< df/du
  double tangentialDerivative(double u) const;  ///< df/ds = (df/du) / |dx/du|
  const Eigen::VectorXd& coefficients() const { return coefficients_; }

 private:
  const BsplineCurve* curve_ = nullptr;
  Eigen::VectorXd coefficients_;
};

}  // namespace svs
