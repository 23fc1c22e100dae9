// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The body-exact wetted surface: the hull outline at its instantaneous pose cut by the
/// LINEAR free surface z_E = 0 (docs/method.md §4), and its resampling into boundary-element nodes
/// (docs/hydrostatics.md §2).
///
/// Orientation (the same as BoundaryMesh, docs/bem.md): a wetted piece is listed with the
/// FLUID ON THE LEFT, i.e. counter-clockwise around the outer fluid domain, which is clockwise
/// around the hull (the reverse of the hull outline's order). With the tangent t = dp/ds, the
/// normal n = (t_z, −t_y) points OUT of the fluid, INTO the hull. For the upright box the piece
/// starts at the +y waterline point (B/2, 0), runs down the +y side, along the bottom towards
/// −y, up the −y side and ends at (−B/2, 0).
///
/// Points at z_E = 0 exactly count as dry, so a vertex on the waterline becomes a waterline
/// point (crossing). Waterline points have z_E = 0 exactly.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/hull/hull_section.hpp"

namespace svs {

enum class WettedStatus {
  kTwoCrossings,       ///< the normal case: one wetted piece between two waterline points
  kDry,                ///< no part of the hull is below z = 0: nothing wetted
  kSubmerged,          ///< the whole outline is below z = 0: one closed wetted loop
  kMultipleCrossings,  ///< 4, 6, ... waterline points: several wetted pieces (loads are fine,
                       ///< a single BEM contour is not supported in this version)
};
const char* wettedStatusName(WettedStatus status);

/// The wetted part of the hull at one pose (earth frame E).
struct WettedSurface {
  WettedStatus status = WettedStatus::kDry;
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();  ///< q = (y_o [m], z_o [m], α [rad]) used
  /// Wetted pieces, each 2 × m_j points p_E [m] in fluid-on-the-left order. For open pieces
  /// the first and last points are waterline points (z_E = 0). For kSubmerged there is one
  /// closed piece (its last point joins its first; not repeated).
  std::vector<Eigen::Matrix2Xd> pieces_E;
  int num_crossings = 0;  ///< number of waterline points found (2 × open pieces)
  std::string message;    ///< why the status is not kTwoCrossings (empty otherwise)

  bool ok() const { return status == WettedStatus::kTwoCrossings; }
  bool closed() const { return status == WettedStatus::kSubmerged; }
  /// The single wetted contour. @throws std::logic_error (with `message`) unless ok().
  const Eigen::Matrix2Xd& contour_E() const;
  /// First waterline point (where the fluid-on-the-left walk leaves the free surface and goes
  /// down the hull) and the last one. @throws std::logic_error unless ok().
  Eigen::Vector2d firstWaterlinePoint_E() const;
  Eigen::Vector2d lastWaterlinePoint_E() const;
  /// Earth position of the body origin o [m].
  Eigen::Vector2d origin_E() const { return pose.head<2>(); }
};

/// Earth-frame points p_E = (y_o, z_o) + R(α) r_B of the outline at pose q.
Eigen::Matrix2Xd outlineAtPose_E(const HullSection& hull, const Eigen::Vector3d& q);

/// Cuts the hull at pose q = (y_o, z_o, α) by z_E = 0. Never throws; inspect `status`.
/// Pieces shorter than 1e-12 × hull.lengthScale() (a vertex grazing the waterline) are dropped.
WettedSurface computeWettedSurface(const HullSection& hull, const Eigen::Vector3d& q);

/// Displaced section (the region inside the hull and below z_E = 0), from the wetted pieces
/// alone (the waterline closing segments add nothing to these contour integrals).
struct DisplacedSection {
  double area_m2 = 0.0;                                  ///< ∇ per unit length [m²]
  Eigen::Vector2d centroid_E = Eigen::Vector2d::Zero();  ///< centre of buoyancy [m] (0 if dry)
};
DisplacedSection displacedSection(const WettedSurface& wetted);

enum class NodeClustering {
  kUniform,  ///< equal arc-length spacing on each edge between corners
  kCosine,   ///< s = L (1 − cos(π k/m))/2 on each edge: clustered towards both of its ends,
             ///< i.e. towards the waterline points and the corners
};

struct WettedMeshOptions {
  int num_nodes = 41;  ///< N nodes including both waterline points [-], >= corners + 2
  NodeClustering clustering = NodeClustering::kCosine;
  /// An interior contour vertex is a corner (kept as a node) if the tangent turns there by
  /// more than this [rad]. The default 0.35 rad (20°) keeps box corners and deck-edge corners
  /// but not the vertices of finely sampled bilge arcs.
  double corner_angle_rad = 0.35;
  /// Largest turning of the contour across one interval [rad]; 0 = no limit. Curved parts
  /// (bilge arcs) get the extra nodes this needs, graded with the turning rate; straight edges
  /// keep their node count, so the mesh then has num_nodes or more nodes.
  double max_turn_rad = 0.0;
};

struct WettedMesh {
  Eigen::Matrix2Xd nodes_E;       ///< 2 × N nodes [m], fluid on the left, first/last on z = 0
  std::vector<int> corner_nodes;  ///< indices of the kept corners, plus 0 and N−1, ascending
};

/// Resamples the single wetted contour into N nodes: corners are nodes, the nodes between two
/// consecutive corners (or a corner and a waterline point) are spread by arc length along the
/// polygon, their number proportional to the edge length (at least one interval per edge);
/// with options.max_turn_rad, curved edges get more (WettedMeshOptions::max_turn_rad).
/// @throws std::invalid_argument if !wetted.ok() (with wetted.message) or N < corners + 2.
WettedMesh resampleWettedContour(const WettedSurface& wetted, const WettedMeshOptions& options);

}  // namespace svs
