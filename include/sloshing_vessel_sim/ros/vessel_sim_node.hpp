// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The roscpp node: reads the scenario from private parameters, runs the vessel through
/// svs::VesselSimulation in real-time-scaled time, publishes, and accepts sea-state changes,
/// control wrenches and resets. No physics here: conversions, threading, publishing.
///
/// Topics (private namespace):
///   ~wave_profile (sloshing_vessel_sim/WaveProfile)  incident elevation along the section
///   ~sea_state    (sloshing_vessel_sim/SeaState, latched) the active sea state
///   ~pose         (geometry_msgs/PoseStamped)  body pose in ~world_frame; also tf
///                 ~world_frame -> ~base_frame
///   ~twist        (geometry_msgs/TwistStamped) body velocity, ~world_frame axes
///   ~tank/<name>/free_surface (sloshing_vessel_sim/TankFreeSurface) markers, body frame
///   ~loads        (sloshing_vessel_sim/LoadBreakdown) named loads, at ~loads_rate
///   ~control_wrench (sub, geometry_msgs/Wrench) force.y, force.z, torque.x
///   ~tank/<name>/pump_flow (sub, std_msgs/Float64) ballast pump flow into the tank through
///                 its bottom [m²/s per m], + fills, [−1000, 1000]; held until the next
///                 command or ~reset; refused (0) while the tank is at its full/empty limit
///                 (applied flow and pumped volume in ~tank/<name>/free_surface)
/// Services:
///   ~set_sea_state (sloshing_vessel_sim/SetSeaState)  validated, then cross-faded in
///   ~reset         (std_srvs/Trigger)  back to the scenario's start
/// Callbacks run on a spinner thread and only hand validated values to the stepping thread
/// (LatestValueBuffer); every solver call happens in run().
#pragma once

#include <geometry_msgs/Wrench.h>
#include <std_msgs/Float64.h>
#include <ros/ros.h>
#include <sloshing_vessel_sim/SetSeaState.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"
#include "sloshing_vessel_sim/ros/latest_value_buffer.hpp"

namespace svs_ros {

/// Node-only parameters (the rest is the shared scenario schema).
struct NodeConfig {
  double real_time_factor = 1.0;  ///< `~real_time_factor` sim seconds per wall second, [0.01, 1000]
  double publish_rate_hz = 20.0;  ///< `~publish_rate` [Hz], [0.1, 1000]
  double loads_rate_hz = 2.0;     ///< `~loads_rate` [Hz], [0, 100]; 0: ~loads off
  std::string world_frame = "world";     ///< `~world_frame` (REP-103 ENU, method.md §2)
  std::string base_frame = "base_link";  ///< `~base_frame` body frame B (tf child)
  double profile_y_min_m = -5.0;      ///< `~wave_profile/y_min` [m]
  double profile_y_max_m = 5.0;       ///< `~wave_profile/y_max` [m], > y_min
  int profile_points = 101;           ///< `~wave_profile/points` [-], [2, 10000]
  void validate(svs::ConfigErrors& errors) const;
};

/// A control wrench message checked and converted to (F_y, F_z, M_x); false (with every bad
/// field named in `error`) if a used component is not finite or |·| > 1e12. Non-zero unused
/// components (force.x, torque.y, torque.z) are listed in `ignored` and dropped.
bool wrenchFromMsg(const geometry_msgs::Wrench& msg, Eigen::Vector3d* wrench,
                   std::string* error, std::string* ignored);

class VesselSimNode {
 public:
  /// Reads and validates every parameter. @throws svs::ConfigError listing all problems.
  VesselSimNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh);
  ~VesselSimNode();
  /// Steps and publishes until ROS shuts down.
  void run();

 private:
  bool onSetSeaState(sloshing_vessel_sim::SetSeaState::Request& req,
                     sloshing_vessel_sim::SetSeaState::Response& res);
  bool onReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void onControlWrench(const geometry_msgs::Wrench::ConstPtr& msg);
  void onPumpFlow(int tank, const std_msgs::Float64::ConstPtr& msg);
  /// Sets every tank's commanded pump flow for the coming step (stepping thread).
  void applyPumpFlows();
  /// Applies the queued reset, sea state and wrench (stepping thread). True after a reset.
  bool applyPending();
  void publish();
  void publishLoads();

  ros::NodeHandle nh_, pnh_;
  NodeConfig node_config_;
  svs::ScenarioConfig scenario_;
  std::unique_ptr<svs::VesselSimulation> sim_;  // touched by the stepping thread only
  bool step_failed_ = false;
  Eigen::VectorXd profile_y_, profile_eta_;
  LatestValueBuffer<svs::SeaStateConfig> pending_sea_state_;
  LatestValueBuffer<Eigen::Vector3d> pending_wrench_;
  LatestValueBuffer<bool> pending_reset_;
  std::vector<std::unique_ptr<LatestValueBuffer<double>>> pending_pump_flows_;
  std::vector<double> pump_commands_, pump_applied_;  // stepping thread
  std::vector<std::string> tank_names_;                // set once, read by callbacks
  std::mutex sea_state_mutex_;  // guards accepted_sea_state_ (read by callbacks)
  svs::SeaStateConfig accepted_sea_state_;
  ros::Publisher profile_pub_, sea_state_pub_, pose_pub_, twist_pub_, loads_pub_;
  std::vector<ros::Publisher> free_surface_pubs_;
  ros::Subscriber wrench_sub_;
  std::vector<ros::Subscriber> pump_subs_;
  ros::ServiceServer set_sea_state_srv_, reset_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
};

}  // namespace svs_ros
