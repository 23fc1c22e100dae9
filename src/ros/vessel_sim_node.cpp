// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/vessel_sim_node.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/names.h>
#include <sloshing_vessel_sim/LoadBreakdown.h>
#include <sloshing_vessel_sim/TankFreeSurface.h>
#include <sloshing_vessel_sim/WaveProfile.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "sloshing_vessel_sim/ros/ros_param_source.hpp"
#include "sloshing_vessel_sim/ros/sea_state_conversions.hpp"

namespace svs_ros {

namespace {

constexpr double kMaxWrench = 1e12;  // |F_y|, |F_z| [N/m], |M_x| [N m/m] (as the scenario)

/// Rotation α about +x (docs/notation.md: positive turns +y towards +z).
geometry_msgs::Quaternion rollQuaternion(double alpha) {
  geometry_msgs::Quaternion q;
  q.x = std::sin(0.5 * alpha);
  q.y = 0.0;
  q.z = 0.0;
  q.w = std::cos(0.5 * alpha);
  return q;
}

}  // namespace

void NodeConfig::validate(svs::ConfigErrors& errors) const {
  errors.requireInRange("real_time_factor", real_time_factor, 0.01, 1000.0, "");
  errors.requireInRange("publish_rate", publish_rate_hz, 0.1, 1000.0, "Hz");
  errors.requireInRange("loads_rate", loads_rate_hz, 0.0, 100.0, "Hz");
  if (world_frame.empty()) errors.add("world_frame", "must not be empty");
  if (base_frame.empty()) errors.add("base_frame", "must not be empty");
  if (!world_frame.empty() && base_frame == world_frame)
    errors.add("base_frame", "must differ from world_frame ('" + world_frame + "')");
  errors.requireInRange("wave_profile.y_min", profile_y_min_m, -1e4, 1e4, "m");
  errors.requireInRange("wave_profile.y_max", profile_y_max_m, -1e4, 1e4, "m");
  if (profile_y_max_m <= profile_y_min_m)
    errors.add("wave_profile.y_max", "value " + svs::formatValue(profile_y_max_m) +
                                         " must be greater than wave_profile.y_min = " +
                                         svs::formatValue(profile_y_min_m));
  errors.requireIntInRange("wave_profile.points", profile_points, 2, 10000);
}

bool wrenchFromMsg(const geometry_msgs::Wrench& msg, Eigen::Vector3d* wrench,
                   std::string* error, std::string* ignored) {
  struct Used {
    const char* field;
    double value;
    const char* unit;
  };
  const Used used[3] = {{"force.y", msg.force.y, "N/m"},
                        {"force.z", msg.force.z, "N/m"},
                        {"torque.x", msg.torque.x, "N m/m"}};
  std::ostringstream bad;
  for (int i = 0; i < 3; ++i) {
    const double v = used[i].value;
    if (!std::isfinite(v) || std::abs(v) > kMaxWrench) {
      if (bad.tellp() > 0) bad << "; ";
      bad << used[i].field << ": value " << svs::formatValue(v)
          << " is outside the allowed range [-1e12, 1e12] " << used[i].unit;
    }
    (*wrench)[i] = v;
  }
  std::ostringstream unused;
  const Used others[3] = {{"force.x", msg.force.x, ""},
                          {"torque.y", msg.torque.y, ""},
                          {"torque.z", msg.torque.z, ""}};
  for (const Used& u : others)
    if (u.value != 0.0) {
      if (unused.tellp() > 0) unused << ", ";
      unused << u.field << " = " << svs::formatValue(u.value);
    }
  *error = bad.str();
  *ignored = unused.str();
  return error->empty();
}

VesselSimNode::VesselSimNode(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : nh_(nh), pnh_(private_nh) {
  RosParamSource params(pnh_);
  NodeConfig& n = node_config_;
  n.real_time_factor = params.getDouble("real_time_factor", n.real_time_factor);
  n.publish_rate_hz = params.getDouble("publish_rate", n.publish_rate_hz);
  n.loads_rate_hz = params.getDouble("loads_rate", n.loads_rate_hz);
  n.world_frame = params.getString("world_frame", n.world_frame);
  n.base_frame = params.getString("base_frame", n.base_frame);
  n.profile_y_min_m = params.getDouble("wave_profile.y_min", n.profile_y_min_m);
  n.profile_y_max_m = params.getDouble("wave_profile.y_max", n.profile_y_max_m);
  const long long points = params.getInt("wave_profile.points", n.profile_points);
  n.profile_points = points > 1000000 || points < 0 ? -1 : static_cast<int>(points);
  n.validate(params.errors());
  scenario_ = svs::loadScenarioConfig(params);  // throws ConfigError listing everything
  {
    svs::ConfigErrors names;  // tank names become topic names
    for (std::size_t k = 0; k < scenario_.vessel.tanks.size(); ++k) {
      const std::string& name = scenario_.vessel.tanks[k].name;
      std::string why;
      if (!ros::names::validate("tank/" + name + "/free_surface", why))
        names.add("tanks." + std::to_string(k) + ".name",
                  "'" + name + "' is not usable in a ROS topic name: " + why);
    }
    names.throwIfAny();
  }

  for (const auto& w : scenario_.waves.warnings("waves")) ROS_WARN_STREAM(w);
  sim_ = std::make_unique<svs::VesselSimulation>(scenario_);
  accepted_sea_state_ = scenario_.waves;
  profile_y_ = Eigen::VectorXd::LinSpaced(n.profile_points, n.profile_y_min_m, n.profile_y_max_m);
  ROS_INFO_STREAM("vessel_sim: " << (sim_->freeMotion() ? "free" : "prescribed") << " motion, "
                                 << sim_->numTanks() << " tank(s), time step "
                                 << scenario_.time_step_s << " s, real-time factor "
                                 << n.real_time_factor);

  profile_pub_ = pnh_.advertise<sloshing_vessel_sim::WaveProfile>("wave_profile", 10);
  sea_state_pub_ = pnh_.advertise<sloshing_vessel_sim::SeaState>("sea_state", 1, true);
  pose_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("pose", 10);
  twist_pub_ = pnh_.advertise<geometry_msgs::TwistStamped>("twist", 10);
  for (int k = 0; k < sim_->numTanks(); ++k)
    free_surface_pubs_.push_back(pnh_.advertise<sloshing_vessel_sim::TankFreeSurface>(
        "tank/" + sim_->tankConfig(k).name + "/free_surface", 10));
  if (n.loads_rate_hz > 0.0)
    loads_pub_ = pnh_.advertise<sloshing_vessel_sim::LoadBreakdown>("loads", 10);
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  sea_state_pub_.publish(toMsg(scenario_.waves));
  set_sea_state_srv_ = pnh_.advertiseService("set_sea_state", &VesselSimNode::onSetSeaState, this);
  reset_srv_ = pnh_.advertiseService("reset", &VesselSimNode::onReset, this);
  wrench_sub_ = pnh_.subscribe("control_wrench", 10, &VesselSimNode::onControlWrench, this);
  pump_commands_.assign(static_cast<std::size_t>(sim_->numTanks()), 0.0);
  pump_applied_ = pump_commands_;
  for (int k = 0; k < sim_->numTanks(); ++k) {
    tank_names_.push_back(sim_->tankConfig(k).name);
    pending_pump_flows_.push_back(std::make_unique<LatestValueBuffer<double>>());
    pump_subs_.push_back(pnh_.subscribe<std_msgs::Float64>(
        "tank/" + sim_->tankConfig(k).name + "/pump_flow", 10,
        [this, k](const std_msgs::Float64::ConstPtr& msg) { onPumpFlow(k, msg); }));
  }
}

VesselSimNode::~VesselSimNode() = default;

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

bool VesselSimNode::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  pending_reset_.put(true);
  res.success = true;
  res.message = "reset to the scenario start queued (applied before the next step)";
  return true;
}

void VesselSimNode::onControlWrench(const geometry_msgs::Wrench::ConstPtr& msg) {
  Eigen::Vector3d wrench;
  std::string error, ignored;
  if (!wrenchFromMsg(*msg, &wrench, &error, &ignored)) {
    ROS_WARN_STREAM("control_wrench rejected, nothing changed: " << error);
    return;
  }
  if (!ignored.empty())
    ROS_WARN_STREAM_THROTTLE(5.0, "control_wrench: "
                                      << ignored
                                      << " ignored (the section takes only force.y = F_y, "
                                         "force.z = F_z, torque.x = M_x; the others must be 0)");
  pending_wrench_.put(wrench);
}

void VesselSimNode::onPumpFlow(int k, const std_msgs::Float64::ConstPtr& msg) {
  const double q = msg->data;
  if (!std::isfinite(q) || std::abs(q) > 1e3) {
    ROS_WARN_STREAM("tank/" << tank_names_[static_cast<std::size_t>(k)]
                            << "/pump_flow rejected, nothing changed: "
                            << "data: value " << q
                            << " m^2/s is outside the allowed range [-1000, 1000]");
    return;
  }
  pending_pump_flows_[static_cast<std::size_t>(k)]->put(q);
}

void VesselSimNode::applyPumpFlows() {
  for (int k = 0; k < sim_->numTanks(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (auto q = pending_pump_flows_[i]->take()) pump_commands_[i] = *q;
    // Every step: a tank that left its limit takes the held command again.
    const double applied = sim_->setBallastFlow(k, pump_commands_[i]);
    if (applied != pump_commands_[i] && pump_applied_[i] == pump_commands_[i])
      ROS_WARN_STREAM("tank '" << sim_->tankConfig(k).name << "' is at its "
                               << (pump_commands_[i] > 0 ? "full" : "empty")
                               << " limit (liquid within 2 % of the side-wall "
                               << (pump_commands_[i] > 0 ? "top" : "bottom")
                               << "): pump flow " << pump_commands_[i]
                               << " m^2/s refused at t = " << sim_->time() << " s");
    pump_applied_[i] = applied;
  }
}

bool VesselSimNode::applyPending() {
  bool was_reset = false;
  if (pending_reset_.take()) {
    sim_->reset();
    step_failed_ = false;
    was_reset = true;
    for (auto& buffer : pending_pump_flows_) buffer->take();  // commands before the reset: gone
    std::fill(pump_commands_.begin(), pump_commands_.end(), 0.0);
    std::fill(pump_applied_.begin(), pump_applied_.end(), 0.0);
    {
      std::lock_guard<std::mutex> lock(sea_state_mutex_);
      accepted_sea_state_ = scenario_.waves;
    }
    sea_state_pub_.publish(toMsg(scenario_.waves));
    ROS_INFO("reset to the scenario start (t = 0, the scenario's sea and control wrench)");
  }
  if (auto change = pending_sea_state_.take()) {
    try {
      sim_->setSeaState(*change);
      ROS_INFO_STREAM("sea state changed at t = " << sim_->time() << " s to "
                                                  << svs::seaStateTypeName(change->type));
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("sea state change refused by the simulation: " << e.what());
    }
  }
  if (auto wrench = pending_wrench_.take()) {
    if (!sim_->freeMotion())
      ROS_WARN_THROTTLE(10.0, "control_wrench has no effect on a prescribed motion "
                              "(body.motion: prescribed)");
    try {
      sim_->setControlWrench(*wrench);
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("control_wrench rejected, nothing changed: " << e.what());
    }
  }
  return was_reset;
}

void VesselSimNode::publish() {
  const ros::Time stamp = ros::Time::now();
  const double t = sim_->time();
  const NodeConfig& n = node_config_;

  sim_->waves().elevation(profile_y_, t, &profile_eta_);
  sloshing_vessel_sim::WaveProfile profile;
  profile.header.stamp = stamp;
  profile.header.frame_id = n.world_frame;
  profile.sim_time = t;
  profile.y.assign(profile_y_.data(), profile_y_.data() + profile_y_.size());
  profile.eta.assign(profile_eta_.data(), profile_eta_.data() + profile_eta_.size());
  profile_pub_.publish(profile);

  // Pose (y_o, z_o, α) of the body frame B in the earth frame E (docs/notation.md).
  const Eigen::Vector3d q = sim_->pose();
  geometry_msgs::PoseStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = n.world_frame;
  pose.pose.position.x = 0.0;
  pose.pose.position.y = q[0];
  pose.pose.position.z = q[1];
  pose.pose.orientation = rollQuaternion(q[2]);
  pose_pub_.publish(pose);

  geometry_msgs::TransformStamped tf;
  tf.header = pose.header;
  tf.child_frame_id = n.base_frame;
  tf.transform.translation.x = 0.0;
  tf.transform.translation.y = q[0];
  tf.transform.translation.z = q[1];
  tf.transform.rotation = pose.pose.orientation;
  tf_broadcaster_->sendTransform(tf);

  const Eigen::Vector3d v = sim_->velocity();
  geometry_msgs::TwistStamped twist;
  twist.header = pose.header;
  twist.twist.linear.y = v[0];
  twist.twist.linear.z = v[1];
  twist.twist.angular.x = v[2];
  twist_pub_.publish(twist);

  for (int k = 0; k < sim_->numTanks(); ++k) {
    const svs::TankConfig& cfg = sim_->tankConfig(k);
    const Eigen::Matrix2Xd& markers = sim_->tankState(k).markers;  // tank frame
    sloshing_vessel_sim::TankFreeSurface fs;
    fs.header.stamp = stamp;
    fs.header.frame_id = n.base_frame;
    fs.sim_time = t;
    const Eigen::Index count = markers.cols();
    fs.y.resize(static_cast<std::size_t>(count));
    fs.z.resize(static_cast<std::size_t>(count));
    for (Eigen::Index i = 0; i < count; ++i) {
      fs.y[static_cast<std::size_t>(i)] = markers(0, i) + cfg.position_B.x();
      fs.z[static_cast<std::size_t>(i)] = markers(1, i) + cfg.position_B.y();
    }
    if (count > 0) {
      fs.eta_wall_neg = markers(1, 0) - cfg.fill_depth_m;
      fs.eta_wall_pos = markers(1, count - 1) - cfg.fill_depth_m;
    }
    fs.pump_flow = pump_applied_[static_cast<std::size_t>(k)];
    fs.pumped_volume = sim_->tank(k).pumpedVolume();
    free_surface_pubs_[static_cast<std::size_t>(k)].publish(fs);
  }
}

void VesselSimNode::publishLoads() {
  sloshing_vessel_sim::LoadBreakdown msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = node_config_.world_frame;
  msg.sim_time = sim_->time();
  for (const auto& [name, f] : sim_->loads()) {
    msg.names.push_back(name);
    msg.fy.push_back(f[0]);
    msg.fz.push_back(f[1]);
    msg.mx.push_back(f[2]);
  }
  loads_pub_.publish(msg);
}

void VesselSimNode::run() {
  ros::AsyncSpinner spinner(1);  // callbacks on their own thread; stepping stays here
  spinner.start();
  const double dt = scenario_.time_step_s;
  const double rtf = node_config_.real_time_factor;
  const double loads_rate = node_config_.loads_rate_hz;
  ros::WallRate rate(node_config_.publish_rate_hz);
  ros::WallTime last = ros::WallTime::now();
  ros::WallTime last_loads = last;
  ros::WallTime report_wall = last;
  double report_sim = sim_->time();
  double target_s = sim_->time();
  while (ros::ok()) {
    const ros::WallTime now = ros::WallTime::now();
    target_s += rtf * (now - last).toSec();
    last = now;
    if (applyPending()) {
      // reset() rebuilds the simulation (about as long as start-up): that wall time is no
      // backlog. The loads of the fresh start go out at once.
      last = ros::WallTime::now();
      target_s = sim_->time();
      report_sim = sim_->time();
      report_wall = last;
      last_loads = ros::WallTime();
    }
    const ros::WallTime step_start = ros::WallTime::now();
    while (!step_failed_ && sim_->time() + dt <= target_s + 1e-12) {
      try {
        applyPumpFlows();
        sim_->step();
      } catch (const std::exception& e) {
        step_failed_ = true;
        ROS_ERROR_STREAM("simulation step failed at t = " << sim_->time() << " s: " << e.what()
                                                          << "; stopped until ~reset");
        break;
      }
      // Falling behind wall time: drop the backlog rather than stall the graph.
      if ((ros::WallTime::now() - step_start).toSec() > 1.0 / node_config_.publish_rate_hz) {
        ROS_WARN_THROTTLE(5.0, "simulation slower than real_time_factor %.3g; dropping backlog",
                          rtf);
        target_s = sim_->time();
        break;
      }
      if (auto next = pending_reset_.take()) {  // keep a reset prompt under a long backlog
        pending_reset_.put(*next);
        break;
      }
    }
    if (step_failed_) target_s = sim_->time();
    publish();
    if (loads_rate > 0.0 && !step_failed_ && (now - last_loads).toSec() >= 1.0 / loads_rate) {
      last_loads = now;
      try {
        publishLoads();
      } catch (const std::exception& e) {
        ROS_WARN_STREAM_THROTTLE(10.0, "loads not available: " << e.what());
      }
    }
    const double report_elapsed = (now - report_wall).toSec();
    if (report_elapsed >= 10.0) {
      ROS_INFO_THROTTLE(9.0, "real-time factor %.3g achieved (requested %.3g), t = %.2f s",
                        (sim_->time() - report_sim) / report_elapsed, rtf, sim_->time());
      report_wall = now;
      report_sim = sim_->time();
    }
    rate.sleep();
  }
  spinner.stop();
}

}  // namespace svs_ros
