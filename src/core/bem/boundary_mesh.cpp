#include "sloshing_vessel_sim/core/bem/boundary_mesh.hpp"

#include <algorithm>
#include <stdexcept>

namespace svs {

BoundaryMesh::BoundaryMesh(const std::vector<BoundarySegmentSpec>& segments,
                           const BsplineCurveConfig& curve_config) {
  curve_config.validate();
  if (segments.empty()) {
    throw std::invalid_argument("BoundaryMesh: number of segments = 0, need at least 1");
  }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (segments[s].num_nodes < 2) {
      throw std::invalid_argument("BoundaryMesh: segments[" + std::to_string(s) + "] ('" +
                                  segments[s].name +
                                  "').num_nodes = " + std::to_string(segments[s].num_nodes) +
                                  " is outside the allowed range [2, inf)");
    }
    num_nodes_.push_back(segments[s].num_nodes);
    curves_.emplace_back(curve_config);
    set_.push_back(false);
  }
}

void BoundaryMesh::setSegmentNodes(int segment, const Eigen::Ref<const Eigen::Matrix2Xd>& nodes) {
  if (segment < 0 || segment >= numSegments()) {
    throw std::invalid_argument(
        "BoundaryMesh::setSegmentNodes: segment = " + std::to_string(segment) + " is outside [0, " +
        std::to_string(numSegments() - 1) + "]");
  }
  if (nodes.cols() != num_nodes_[segment]) {
    throw std::invalid_argument("BoundaryMesh::setSegmentNodes: segment " +
                                std::to_string(segment) + " got " + std::to_string(nodes.cols()) +
                                " nodes, its topology has " + std::to_string(num_nodes_[segment]));
  }
  curves_[segment].interpolate(nodes);
  set_[segment] = true;
}

bool BoundaryMesh::allSegmentsSet() const {
  return std::all_of(set_.begin(), set_.end(), [](bool b) { return b; });
}

double BoundaryMesh::closureGap() const {
  double gap = 0.0;
  const int ns = numSegments();
  for (int s = 0; s < ns; ++s) {
    const auto& a = curves_[s].nodes();
    const auto& b = curves_[(s + 1) % ns].nodes();
    gap = std::max(gap, (a.col(a.cols() - 1) - b.col(0)).norm());
  }
  return gap;
}

double BoundaryMesh::signedNodePolygonArea() const {
  // Shoelace formula over the unique boundary points.
  double twice_area = 0.0;
  for (const auto& c : curves_) {
    const auto& x = c.nodes();
    for (int k = 0; k + 1 < x.cols(); ++k) {
      twice_area += x(0, k) * x(1, k + 1) - x(0, k + 1) * x(1, k);
    }
  }
  return 0.5 * twice_area;
}

double BoundaryMesh::lengthScale() const {
  Eigen::Vector2d lo = curves_[0].nodes().col(0);
  Eigen::Vector2d hi = lo;
  for (const auto& c : curves_) {
    lo = lo.cwiseMin(c.nodes().rowwise().minCoeff());
    hi = hi.cwiseMax(c.nodes().rowwise().maxCoeff());
  }
  return (hi - lo).norm();
}

}  // namespace svs
