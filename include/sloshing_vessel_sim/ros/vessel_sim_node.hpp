// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The roscpp node: reads the scenario from private parameters, steps the core in
/// real-time-scaled time, publishes, and accepts sea-state changes. No physics here.
///
/// Topics (private namespace):
///   ~wave_profile (sloshing_vessel_sim/WaveProfile)  incident elevation along the section
///   ~sea_state    (sloshing_vessel_sim/SeaState, latched) the active sea state
/// Services:
///   ~set_sea_state (sloshing_vessel_sim/SetSeaState)  validated, then cross-faded in
#pragma once

#include <ros/ros.h>
#include <sloshing_vessel_sim/SetSeaState.h>

#include <string>

#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/waves/incident_wave_field.hpp"
#include "sloshing_vessel_sim/ros/latest_value_buffer.hpp"

namespace svs_ros {

/// Node-only parameters (the rest is the shared scenario schema).
struct NodeConfig {
  double real_time_factor = 1.0;  ///< `~real_time_factor` sim seconds per wall second, [0.01, 1000]
  double publish_rate_hz = 20.0;  ///< `~publish_rate` [Hz], [0.1, 1000]
  std::string world_frame = "world";  ///< `~world_frame` (REP-103 ENU, method.md §2)
  double profile_y_min_m = -5.0;      ///< `~wave_profile/y_min` [m]
  double profile_y_max_m = 5.0;       ///< `~wave_profile/y_max` [m], > y_min
  int profile_points = 101;           ///< `~wave_profile/points` [-], [2, 10000]
  void validate(svs::ConfigErrors& errors) const;
};

class VesselSimNode {
 public:
  /// Reads and validates every parameter. @throws svs::ConfigError listing all problems.
  VesselSimNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  /// Steps and publishes until ROS shuts down.
  void run();

 private:
  bool onSetSeaState(sloshing_vessel_sim::SetSeaState::Request& req,
                     sloshing_vessel_sim::SetSeaState::Response& res);
  void publish();

  ros::NodeHandle nh_, pnh_;
  NodeConfig node_config_;
  svs::ScenarioConfig scenario_;
  svs::IncidentWaveField waves_;
  double sim_time_s_ = 0.0;
  Eigen::VectorXd profile_y_, profile_eta_;
  LatestValueBuffer<svs::SeaStateConfig> pending_sea_state_;
  std::mutex sea_state_mutex_;  // guards accepted_sea_state_ (read by callbacks)
  svs::SeaStateConfig accepted_sea_state_;
  ros::Publisher profile_pub_, sea_state_pub_;
  ros::ServiceServer set_sea_state_srv_;
};

}  // namespace svs_ros
