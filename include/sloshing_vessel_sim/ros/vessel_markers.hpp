// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// rviz markers of the section (core state -> visualization_msgs; no physics): the hull
/// extruded along x so it reads as a ship slice, each tank's walls and its liquid as a filled
/// region under the free-surface markers, the incident sea surface along the section, the wave
/// probes and the load arrows.
///
/// One MarkerArray, fixed namespaces and ids, action ADD (rviz updates in place; the first
/// message starts with a DELETEALL that clears markers left by an earlier run). The section is
/// extruded over x in [−L/2, L/2], L = `extrusion_m` (0: the hull breadth):
///   hull               (base_frame, id 0) TRIANGLE_LIST solid, grey, alpha 0.4; only when the
///                      scenario has a hull (the outer flow is on; tank-only runs have none)
///   hull_outline       (base_frame, id 0) LINE_STRIP of the outline at x = 0, dark grey
///   tank_walls         (base_frame, id k) LINE_STRIP of tank k's inner outline (bottom, walls,
///                      roof, chamfers) at the front (x just beyond L/2), black
///   tank_liquid        (base_frame, id k) TRIANGLE_LIST: the liquid under the free-surface
///                      markers (ear-clipped; strips to the bottom if the outline is not
///                      simple), extruded just beyond the hull's ends; blue, its free surface
///                      light blue, opaque
///   tank_free_surface  (base_frame, id k) LINE_STRIP of the markers at the front, near white
///   sea                (world_frame, id 0) TRIANGLE_LIST: the incident sea over
///                      [sea_y_min, sea_y_max] extruded along x, cut where it is inside the hull
///                      at its current pose; translucent blue-green
///   sea_line           (world_frame, id 0) LINE_STRIP of the incident elevation at x = 0
///   wave_probes        (world_frame, id 0) SPHERE_LIST at the scenario's wave probes, orange
///   load/<name>        (world_frame, id 0) ARROW from the body origin, (F_y, F_z) scaled by
///                      `load_scale_m_per_n` (off at 0): every named load but `weight` and
///                      `hydrostatic` (each the whole displacement, 10-100 times the wave loads);
///                      `tank.<name>` less the tank's calm liquid weight (its sloshing part), and
///                      `load/static_balance` = hydrostatic + weight + the calm liquid weights
///                      (the restoring force about equilibrium), so the arrows sum to the total.
/// Triangle lists carry per-vertex colours shaded by the face's angle to a fixed light (rviz
/// draws them unlit), so the extrusion reads in 3-D. Line widths and sizes scale with the
/// section. update() reuses the message (no allocation after the first calls).
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"

namespace svs_ros {

/// `~markers/*` node parameters (defaults in config/node.yaml).
struct MarkerConfig {
  std::string world_frame = "world";     ///< frame of the sea and the probes
  std::string base_frame = "base_link";  ///< frame of the hull, tanks and liquid
  double extrusion_m = 0.0;         ///< `~markers/extrusion` length along x [m]; 0: the breadth
  double sea_y_min_m = -5.0;        ///< `~wave_profile/y_min`: first sea sample, earth y [m]
  double sea_y_max_m = 5.0;         ///< `~wave_profile/y_max` [m]
  int sea_points = 101;             ///< `~wave_profile/points`
  double load_scale_m_per_n = 0.0;  ///< `~markers/load_scale` arrow length per N/m; 0: off
};

class VesselMarkers {
 public:
  /// Precomputes the hull and tank geometry of `sim`'s scenario.
  VesselMarkers(const svs::VesselSimulation& sim, const MarkerConfig& config);
  ~VesselMarkers();
  /// The markers at the simulation's current state, every one stamped `stamp`. `loads` are
  /// the named loads (earth axes, about the body origin) when load arrows are on, else empty.
  const visualization_msgs::MarkerArray& update(
      const svs::VesselSimulation& sim, const ros::Time& stamp,
      const std::vector<std::pair<std::string, Eigen::Vector3d>>& loads = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace svs_ros
