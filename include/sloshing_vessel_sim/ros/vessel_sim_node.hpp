// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The roscpp node: reads the scenario from private parameters, runs the vessel through
/// svs::VesselSimulation in real-time-scaled time, publishes, and accepts sea-state changes,
/// control wrenches, pump commands, pause/resume and resets. No physics here: conversions,
/// threading, publishing. docs/ros_interface.md is the topic reference.
///
/// Time: with `~publish_clock` the node publishes /clock (the simulation time), stamps every
/// message with the simulation time of the state it carries and publishes states every
/// 1/`~publish_rate` simulated seconds; otherwise stamps are wall time and states go out every
/// 1/`~publish_rate` wall seconds.
///
/// Callbacks run on a spinner thread and only hand validated values to the stepping thread
/// (LatestValueBuffer); every solver call happens in run().
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/WrenchStamped.h>
#include <ros/ros.h>
#include <sloshing_vessel_sim/SeaState.h>
#include <sloshing_vessel_sim/SetSeaState.h>
#include <std_msgs/Float64.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "sloshing_vessel_sim/core/simulation/scenario_config.hpp"
#include "sloshing_vessel_sim/core/simulation/vessel_simulation.hpp"
#include "sloshing_vessel_sim/ros/latest_value_buffer.hpp"
#include "sloshing_vessel_sim/ros/vessel_markers.hpp"

namespace svs_ros {

/// Node-only parameters (the rest is the shared scenario schema); defaults in config/node.yaml.
struct NodeConfig {
  double real_time_factor = 1.0;  ///< `~real_time_factor` sim seconds per wall second, [0.01, 1000]
  double publish_rate_hz = 20.0;  ///< `~publish_rate` [Hz], [0.1, 1000] (simulated Hz with the clock)
  double loads_rate_hz = 2.0;     ///< `~loads_rate` [Hz], [0, 100]; 0: ~loads off
  double markers_rate_hz = 10.0;  ///< `~markers_rate` [Hz], [0, 100]; 0: ~markers off
  bool publish_clock = false;     ///< `~publish_clock`: /clock and simulation-time stamps
  double wrench_timeout_s = 0.5;  ///< `~control_wrench_timeout` [simulated s], [0, 1e4]; 0: hold
  std::string world_frame = "world";     ///< `~world_frame` (REP-103 ENU, docs/notation.md)
  std::string base_frame = "base_link";  ///< `~base_frame` body frame B (tf child)
  std::string imu_frame = "imu_link";    ///< `~imu/frame_id`, fixed to B (on /tf_static)
  Eigen::Vector2d imu_position_B = Eigen::Vector2d::Zero();  ///< `~imu/position` [y, z] in B [m]
  double profile_y_min_m = -5.0;      ///< `~wave_profile/y_min` [m]
  double profile_y_max_m = 5.0;       ///< `~wave_profile/y_max` [m], > y_min
  int profile_points = 101;           ///< `~wave_profile/points` [-], [2, 10000]
  double marker_extrusion_m = 0.0;    ///< `~markers/extrusion` [m], [0, 1e4]; 0: the breadth
  double marker_load_scale = 0.0;     ///< `~markers/load_scale` [m per N/m], [0, 1e3]; 0: off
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
  /// A wrench from ~control_wrench: the axes it is in, and when the stepping thread took it.
  struct WrenchCommand {
    Eigen::Vector3d wrench = Eigen::Vector3d::Zero();
    bool body_axes = true;
  };

  bool onSetSeaState(sloshing_vessel_sim::SetSeaState::Request& req,
                     sloshing_vessel_sim::SetSeaState::Response& res);
  void onWaveParameters(const sloshing_vessel_sim::SeaState::ConstPtr& msg);
  /// Validates a sea state from the service or the topic; "" and queued, or every error.
  std::string acceptSeaState(const sloshing_vessel_sim::SeaState& msg);
  bool onReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onPause(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onResume(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void onControlWrench(const geometry_msgs::WrenchStamped::ConstPtr& msg);
  void onPumpFlow(int tank, const std_msgs::Float64::ConstPtr& msg);

  // Stepping thread.
  /// Hands the new pump commands to the simulation (held there, over the schedules).
  void applyPumpFlows();
  /// After a step: logs the new pump limit events, takes the applied flows.
  void reportPumps();
  /// Applies the queued reset, sea state and wrench. True after a reset.
  bool applyPending();
  /// Returns the wrench to zero once no command came for ~control_wrench_timeout.
  void expireWrench();
  /// Advances the simulation towards `target_s`, publishing on the simulation-time schedule
  /// with the clock; stops at a failure, a queued reset or when the wall budget is spent.
  void advance(double target_s, double wall_budget_s);
  void step();
  ros::Time stamp() const;
  void publishClock();
  void publishState();
  void publishLoads();
  void publishMarkers();
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status);
  int firstTankOnReducedModel() const;  // −1 if every tank is on its BEM

  ros::NodeHandle nh_, pnh_;
  NodeConfig node_config_;
  svs::ScenarioConfig scenario_;
  std::unique_ptr<svs::VesselSimulation> sim_;  // touched by the stepping thread only
  std::unique_ptr<VesselMarkers> markers_;
  Eigen::VectorXd profile_y_, profile_eta_;

  // Stepping-thread state.
  bool step_failed_ = false;
  std::string failure_;
  long step_failures_ = 0;
  bool paused_ = false;
  double next_state_s_ = 0, next_loads_s_ = 0, next_markers_s_ = 0;  // simulation-time schedule
  double last_wrench_s_ = -1;  // simulation time the held wrench was taken; −1: none held
  std::vector<double> pump_applied_;  // per tank, the last step's [m²/s]
  bool pump_limited_ = false;         // a pump is stopped at a tank limit
  std::size_t ballast_events_seen_ = 0;
  long pump_refusals_ = 0;
  double achieved_rtf_ = 0;

  // Callback → stepping thread.
  LatestValueBuffer<svs::SeaStateConfig> pending_sea_state_;
  LatestValueBuffer<WrenchCommand> pending_wrench_;
  LatestValueBuffer<bool> pending_reset_;
  std::atomic<bool> pause_requested_{false};
  std::vector<std::unique_ptr<LatestValueBuffer<double>>> pending_pump_flows_;
  std::vector<std::string> tank_names_;  // set once, read by callbacks
  std::vector<double> max_pump_flows_;   // each tank's pump range [m^2/s per m], the same
  std::mutex sea_state_mutex_;           // guards accepted_sea_state_ (read by callbacks)
  svs::SeaStateConfig accepted_sea_state_;

  ros::Publisher clock_pub_, profile_pub_, sea_state_pub_, pose_pub_, twist_pub_, imu_pub_,
      loads_pub_, markers_pub_;
  std::vector<ros::Publisher> free_surface_pubs_;
  ros::Subscriber wrench_sub_, wave_sub_;
  std::vector<ros::Subscriber> pump_subs_;
  ros::ServiceServer set_sea_state_srv_, reset_srv_, pause_srv_, resume_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  std::unique_ptr<tf2_ros::StaticTransformBroadcaster> static_tf_broadcaster_;
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
};

}  // namespace svs_ros
