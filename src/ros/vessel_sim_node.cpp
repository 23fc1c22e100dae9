// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/vessel_sim_node.hpp"

#include <sloshing_vessel_sim/WaveProfile.h>

#include "sloshing_vessel_sim/ros/ros_param_source.hpp"
#include "sloshing_vessel_sim/ros/sea_state_conversions.hpp"

namespace svs_ros {

void NodeConfig::validate(svs::ConfigErrors& errors) const {
  errors.requireInRange("real_time_factor", real_time_factor, 0.01, 1000.0, "");
  errors.requireInRange("publish_rate", publish_rate_hz, 0.1, 1000.0, "Hz");
  if (world_frame.empty()) errors.add("world_frame", "must not be empty");
  errors.requireInRange("wave_profile.y_min", profile_y_min_m, -1e4, 1e4, "m");
  errors.requireInRange("wave_profile.y_max", profile_y_max_m, -1e4, 1e4, "m");
  if (profile_y_max_m <= profile_y_min_m)
    errors.add("wave_profile.y_max", "value " + svs::formatValue(profile_y_max_m) +
                                         " must be greater than wave_profile.y_min = " +
                                         svs::formatValue(profile_y_min_m));
  errors.requireIntInRange("wave_profile.points", profile_points, 2, 10000);
}

VesselSimNode::VesselSimNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : nh_(nh), pnh_(private_nh) {
  RosParamSource params(pnh_);
  NodeConfig& n = node_config_;
  n.real_time_factor = params.getDouble("real_time_factor", n.real_time_factor);
  n.publish_rate_hz = params.getDouble("publish_rate", n.publish_rate_hz);
  n.world_frame = params.getString("world_frame", n.world_frame);
  n.profile_y_min_m = params.getDouble("wave_profile.y_min", n.profile_y_min_m);
  n.profile_y_max_m = params.getDouble("wave_profile.y_max", n.profile_y_max_m);
  const long long points = params.getInt("wave_profile.points", n.profile_points);
  n.profile_points = points > 1000000 || points < 0 ? -1 : static_cast<int>(points);
  n.validate(params.errors());
  scenario_ = svs::loadScenarioConfig(params);  // throws ConfigError listing everything

  for (const auto& w : scenario_.waves.warnings("waves")) ROS_WARN_STREAM(w);
  waves_ = svs::IncidentWaveField(scenario_.waves, 0.0);
  accepted_sea_state_ = scenario_.waves;
  profile_y_ = Eigen::VectorXd::LinSpaced(n.profile_points, n.profile_y_min_m, n.profile_y_max_m);

  profile_pub_ = pnh_.advertise<sloshing_vessel_sim::WaveProfile>("wave_profile", 10);
  sea_state_pub_ = pnh_.advertise<sloshing_vessel_sim::SeaState>("sea_state", 1, true);
  sea_state_pub_.publish(toMsg(scenario_.waves));
  set_sea_state_srv_ = pnh_.advertiseService("set_sea_state", &VesselSimNode::onSetSeaState, this);
}

bool VesselSimNode::onSetSeaState(sloshing_vessel_sim::SetSeaState::Request& req,
                                  sloshing_vessel_sim::SetSeaState::Response& res) {
  svs::ConfigErrors errors;
  svs::SeaStateConfig base;
  {
    std::lock_guard<std::mutex> lock(sea_state_mutex_);
    base = accepted_sea_state_;
  }
  const svs::SeaStateConfig config = fromMsg(req.sea_state, base, errors);
  if (!errors.empty()) {
    res.success = false;
    res.message = svs::ConfigError(errors.messages()).what();
    ROS_WARN_STREAM("set_sea_state rejected, nothing changed: " << res.message);
    return true;
  }
  {
    std::lock_guard<std::mutex> lock(sea_state_mutex_);
    accepted_sea_state_ = config;
  }
  pending_sea_state_.put(config);
  for (const auto& w : config.warnings("sea_state")) ROS_WARN_STREAM(w);
  res.success = true;
  res.message = "";
  sea_state_pub_.publish(toMsg(config));
  return true;
}

void VesselSimNode::publish() {
  waves_.elevation(profile_y_, sim_time_s_, &profile_eta_);
  sloshing_vessel_sim::WaveProfile msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = node_config_.world_frame;
  msg.sim_time = sim_time_s_;
  msg.y.assign(profile_y_.data(), profile_y_.data() + profile_y_.size());
  msg.eta.assign(profile_eta_.data(), profile_eta_.data() + profile_eta_.size());
  profile_pub_.publish(msg);
}

void VesselSimNode::run() {
  ros::AsyncSpinner spinner(1);  // services on their own thread; stepping stays here
  spinner.start();
  const double dt = scenario_.time_step_s;
  const double rtf = node_config_.real_time_factor;
  ros::WallRate rate(node_config_.publish_rate_hz);
  ros::WallTime last = ros::WallTime::now();
  double target_s = 0.0;
  while (ros::ok()) {
    const ros::WallTime now = ros::WallTime::now();
    target_s += rtf * (now - last).toSec();
    last = now;
    const ros::WallTime step_start = ros::WallTime::now();
    while (sim_time_s_ + dt <= target_s + 1e-12) {
      if (auto change = pending_sea_state_.take()) {
        waves_.setSeaState(*change, sim_time_s_);
        ROS_INFO_STREAM("sea state changed at t = " << sim_time_s_ << " s to "
                                                    << svs::seaStateTypeName(change->type));
      }
      sim_time_s_ += dt;
      // Falling behind wall time: drop the backlog rather than stall the graph.
      if ((ros::WallTime::now() - step_start).toSec() > 1.0 / node_config_.publish_rate_hz) {
        ROS_WARN_THROTTLE(5.0, "simulation slower than real_time_factor %.3g; dropping backlog",
                          rtf);
        target_s = sim_time_s_;
        break;
      }
    }
    publish();
    rate.sleep();
  }
  spinner.stop();
}

}  // namespace svs_ros
