// Closed 2-D boundary made of smooth B-spline segments that meet at corners (docs/bem.md §3).
//
// Segments are listed counter-clockwise (fluid on the left), so the curve normal (t_z, -t_y)
// points OUT of the fluid. The last node of segment s is the same point as the first node of
// segment s+1 (cyclically): that point is a corner, a double node with one Phi and two dPhi/dn.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sloshing_vessel_sim/core/geometry/bspline_curve.hpp"

namespace svs {

enum class BoundaryCondition {
  kDirichlet,  ///< Phi given (e.g. tank free surface)
  kNeumann,    ///< dPhi/dn given (walls, bottom)
};

struct BoundarySegmentSpec {
  int num_nodes = 0;  ///< [-] nodes including both end (corner) nodes; >= 2
  BoundaryCondition condition = BoundaryCondition::kNeumann;
  std::string name;  ///< for messages only ("bottom", "free surface", ...)
};

/// Geometry stage: one BsplineCurve per segment. The node count of each segment is fixed at
/// construction; setSegmentNodes() refits in place and allocates nothing.
class BoundaryMesh {
 public:
  /// @throws std::invalid_argument if there is no segment or a segment has fewer than 2 nodes.
  BoundaryMesh(const std::vector<BoundarySegmentSpec>& segments,
               const BsplineCurveConfig& curve_config);

  int numSegments() const { return static_cast<int>(curves_.size()); }
  int numNodes(int segment) const { return num_nodes_[segment]; }
  const std::vector<int>& nodesPerSegment() const { return num_nodes_; }

  /// Sets the nodes (2 x numNodes(segment), columns in counter-clockwise boundary order).
  /// @throws std::invalid_argument on a wrong node count or a bad node set.
  void setSegmentNodes(int segment, const Eigen::Ref<const Eigen::Matrix2Xd>& nodes);

  const BsplineCurve& curve(int segment) const { return curves_[segment]; }
  bool allSegmentsSet() const;

  /// Largest distance between the end of a segment and the start of the next one [m].
  double closureGap() const;
  /// Signed area enclosed by the node polygon [m^2]; > 0 for counter-clockwise order.
  double signedNodePolygonArea() const;
  /// Diagonal of the bounding box of all nodes [m]; a length scale for tolerances.
  double lengthScale() const;

 private:
  std::vector<int> num_nodes_;
  std::vector<BsplineCurve> curves_;
  std::vector<bool> set_;
};

}  // namespace svs
