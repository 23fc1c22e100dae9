// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include "sloshing_vessel_sim/ros/vessel_sim_node.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/names.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/Imu.h>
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
  errors.requireInRange("markers_rate", markers_rate_hz, 0.0, 100.0, "Hz");
  errors.requireInRange("control_wrench_timeout", wrench_timeout_s, 0.0, 1e4, "s");
  if (world_frame.empty()) errors.add("world_frame", "must not be empty");
  if (base_frame.empty()) errors.add("base_frame", "must not be empty");
  if (!world_frame.empty() && base_frame == world_frame)
    errors.add("base_frame", "must differ from world_frame ('" + world_frame + "')");
  if (imu_frame.empty()) errors.add("imu.frame_id", "must not be empty");
  if (imu_frame == world_frame || imu_frame == base_frame)
    errors.add("imu.frame_id", "'" + imu_frame + "' must differ from world_frame and base_frame");
  errors.requireInRange("imu.position.0", imu_position_B.x(), -1e4, 1e4, "m");
  errors.requireInRange("imu.position.1", imu_position_B.y(), -1e4, 1e4, "m");
  errors.requireInRange("markers.extrusion", marker_extrusion_m, 0.0, 1e4, "m");
  errors.requireInRange("markers.load_scale", marker_load_scale, 0.0, 1e3, "m per N/m");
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
  svs::YamlParamSource params = privateParameters(pnh_);
  NodeConfig& n = node_config_;
  n.real_time_factor = params.getDouble("real_time_factor", n.real_time_factor);
  n.publish_rate_hz = params.getDouble("publish_rate", n.publish_rate_hz);
  n.loads_rate_hz = params.getDouble("loads_rate", n.loads_rate_hz);
  n.markers_rate_hz = params.getDouble("markers_rate", n.markers_rate_hz);
  n.publish_clock = params.getBool("publish_clock", n.publish_clock);
  n.wrench_timeout_s = params.getDouble("control_wrench_timeout", n.wrench_timeout_s);
  n.world_frame = params.getString("world_frame", n.world_frame);
  n.base_frame = params.getString("base_frame", n.base_frame);
  n.imu_frame = params.getString("imu.frame_id", n.imu_frame);
  if (params.has("imu.position")) {
    const std::vector<double> p = params.getList("imu.position");
    if (p.size() == 2)
      n.imu_position_B = Eigen::Vector2d(p[0], p[1]);
    else
      params.errors().add("imu.position", "must be a list [y, z] of 2 numbers (body frame, m), "
                                          "got " + std::to_string(p.size()));
  }
  n.profile_y_min_m = params.getDouble("wave_profile.y_min", n.profile_y_min_m);
  n.profile_y_max_m = params.getDouble("wave_profile.y_max", n.profile_y_max_m);
  const long long points = params.getInt("wave_profile.points", n.profile_points);
  n.profile_points = points > 1000000 || points < 0 ? -1 : static_cast<int>(points);
  n.marker_extrusion_m = params.getDouble("markers.extrusion", n.marker_extrusion_m);
  n.marker_load_scale = params.getDouble("markers.load_scale", n.marker_load_scale);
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
  for (const auto& w : sim_->warnings()) ROS_WARN_STREAM(w);
  accepted_sea_state_ = scenario_.waves;
  profile_y_ = Eigen::VectorXd::LinSpaced(n.profile_points, n.profile_y_min_m, n.profile_y_max_m);
  bool use_sim_time = false;
  ros::param::get("/use_sim_time", use_sim_time);
  ROS_INFO_STREAM("vessel_sim: " << (sim_->freeMotion() ? "free" : "prescribed") << " motion, "
                                 << sim_->numTanks() << " tank(s), time step "
                                 << scenario_.time_step_s << " s, real-time factor "
                                 << n.real_time_factor << ", "
                                 << (n.publish_clock ? "publishing /clock (simulation-time stamps)"
                                                     : "wall-clock stamps"));
  if (n.publish_clock && !use_sim_time)
    ROS_WARN("publish_clock is on but /use_sim_time is not set: other nodes will stamp with wall "
             "time while this one stamps with simulation time");

  if (n.publish_clock) clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  profile_pub_ = pnh_.advertise<sloshing_vessel_sim::WaveProfile>("wave_profile", 10);
  sea_state_pub_ = pnh_.advertise<sloshing_vessel_sim::SeaState>("sea_state", 1, true);
  pose_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("pose", 10);
  twist_pub_ = pnh_.advertise<geometry_msgs::TwistStamped>("twist", 10);
  imu_pub_ = pnh_.advertise<sensor_msgs::Imu>("imu", 10);
  for (int k = 0; k < sim_->numTanks(); ++k)
    free_surface_pubs_.push_back(pnh_.advertise<sloshing_vessel_sim::TankFreeSurface>(
        "tank/" + sim_->tankConfig(k).name + "/free_surface", 10));
  if (n.loads_rate_hz > 0.0)
    loads_pub_ = pnh_.advertise<sloshing_vessel_sim::LoadBreakdown>("loads", 10);
  if (n.markers_rate_hz > 0.0) {
    MarkerConfig mc;
    mc.world_frame = n.world_frame;
    mc.base_frame = n.base_frame;
    mc.extrusion_m = n.marker_extrusion_m;
    mc.sea_y_min_m = n.profile_y_min_m;
    mc.sea_y_max_m = n.profile_y_max_m;
    mc.sea_points = n.profile_points;
    mc.load_scale_m_per_n = n.marker_load_scale;
    markers_ = std::make_unique<VesselMarkers>(*sim_, mc);
    markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 2);
  }
  tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  static_tf_broadcaster_ = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  {
    geometry_msgs::TransformStamped imu_tf;
    imu_tf.header.stamp = stamp();
    imu_tf.header.frame_id = n.base_frame;
    imu_tf.child_frame_id = n.imu_frame;
    imu_tf.transform.translation.y = n.imu_position_B.x();
    imu_tf.transform.translation.z = n.imu_position_B.y();
    imu_tf.transform.rotation.w = 1.0;
    static_tf_broadcaster_->sendTransform(imu_tf);
  }
  sea_state_pub_.publish(toMsg(scenario_.waves));
  set_sea_state_srv_ = pnh_.advertiseService("set_sea_state", &VesselSimNode::onSetSeaState, this);
  reset_srv_ = pnh_.advertiseService("reset", &VesselSimNode::onReset, this);
  pause_srv_ = pnh_.advertiseService("pause", &VesselSimNode::onPause, this);
  resume_srv_ = pnh_.advertiseService("resume", &VesselSimNode::onResume, this);
  // Controller inputs: no Nagle batching on their TCP links (small messages go out at once).
  const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
  wrench_sub_ = pnh_.subscribe("control_wrench", 10, &VesselSimNode::onControlWrench, this,
                               no_delay);
  wave_sub_ = pnh_.subscribe("wave_parameters", 10, &VesselSimNode::onWaveParameters, this);
  pump_applied_.assign(static_cast<std::size_t>(sim_->numTanks()), 0.0);
  for (int k = 0; k < sim_->numTanks(); ++k) {
    tank_names_.push_back(sim_->tankConfig(k).name);
    max_pump_flows_.push_back(sim_->maxPumpFlow(k));
    pending_pump_flows_.push_back(std::make_unique<LatestValueBuffer<double>>());
    pump_subs_.push_back(pnh_.subscribe<std_msgs::Float64>(
        "tank/" + sim_->tankConfig(k).name + "/pump_flow", 10,
        [this, k](const std_msgs::Float64::ConstPtr& msg) { onPumpFlow(k, msg); },
        ros::VoidConstPtr(), no_delay));
  }
  diagnostics_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh_);
  diagnostics_->setHardwareID("sloshing_vessel_sim");
  diagnostics_->add("simulation", this, &VesselSimNode::diagnose);
}

VesselSimNode::~VesselSimNode() = default;

// ---------------------------------------------------------------------------------------------
// Callbacks (spinner thread): validate, then hand over.

std::string VesselSimNode::acceptSeaState(const sloshing_vessel_sim::SeaState& msg) {
  svs::ConfigErrors errors;
  svs::SeaStateConfig base;
  {
    std::lock_guard<std::mutex> lock(sea_state_mutex_);
    base = accepted_sea_state_;
  }
  const svs::SeaStateConfig config = fromMsg(msg, base, errors);
  if (!errors.empty()) return svs::ConfigError(errors.messages()).what();
  {
    std::lock_guard<std::mutex> lock(sea_state_mutex_);
    accepted_sea_state_ = config;
  }
  pending_sea_state_.put(config);
  for (const auto& w : config.warnings("sea_state")) ROS_WARN_STREAM(w);
  sea_state_pub_.publish(toMsg(config));
  return "";
}

bool VesselSimNode::onSetSeaState(sloshing_vessel_sim::SetSeaState::Request& req,
                                  sloshing_vessel_sim::SetSeaState::Response& res) {
  res.message = acceptSeaState(req.sea_state);
  res.success = res.message.empty();
  if (!res.success) ROS_WARN_STREAM("set_sea_state rejected, nothing changed: " << res.message);
  return true;
}

void VesselSimNode::onWaveParameters(const sloshing_vessel_sim::SeaState::ConstPtr& msg) {
  const std::string error = acceptSeaState(*msg);
  if (!error.empty())
    ROS_WARN_STREAM("wave_parameters rejected, the sea is unchanged: " << error);
}

bool VesselSimNode::onReset(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  pending_reset_.put(true);
  res.success = true;
  res.message = "reset to the scenario start queued (applied before the next step)";
  return true;
}

bool VesselSimNode::onPause(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  const bool was = pause_requested_.exchange(true);
  res.success = true;
  res.message = was ? "already paused" : "paused (simulation time stops; ~resume continues)";
  return true;
}

bool VesselSimNode::onResume(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  const bool was = pause_requested_.exchange(false);
  res.success = true;
  res.message = was ? "resumed" : "not paused";
  return true;
}

void VesselSimNode::onControlWrench(const geometry_msgs::WrenchStamped::ConstPtr& msg) {
  WrenchCommand command;
  const std::string& frame = msg->header.frame_id;
  const NodeConfig& n = node_config_;
  if (frame.empty() || frame == n.base_frame) {
    command.body_axes = true;
  } else if (frame == n.world_frame) {
    command.body_axes = false;
  } else {
    ROS_WARN_STREAM("control_wrench rejected, nothing changed: header.frame_id: '"
                    << frame << "' is not one of '" << n.base_frame << "' (or empty: body axes), '"
                    << n.world_frame << "' (earth axes)");
    return;
  }
  std::string error, ignored;
  if (!wrenchFromMsg(msg->wrench, &command.wrench, &error, &ignored)) {
    ROS_WARN_STREAM("control_wrench rejected, nothing changed: " << error);
    return;
  }
  if (!ignored.empty())
    ROS_WARN_STREAM_THROTTLE(5.0, "control_wrench: "
                                      << ignored
                                      << " ignored (the section takes only force.y = F_y, "
                                         "force.z = F_z, torque.x = M_x; the others must be 0)");
  pending_wrench_.put(command);
}

void VesselSimNode::onPumpFlow(int k, const std_msgs::Float64::ConstPtr& msg) {
  const double q = msg->data;
  const double range = max_pump_flows_[static_cast<std::size_t>(k)];
  if (!std::isfinite(q) || std::abs(q) > range) {
    ROS_WARN_STREAM("tank/" << tank_names_[static_cast<std::size_t>(k)]
                            << "/pump_flow rejected, nothing changed: "
                            << "data: value " << q << " m^2/s is outside the allowed range ["
                            << -range << ", " << range
                            << "] (0.1 breadth sqrt(g height) of the tank)");
    return;
  }
  pending_pump_flows_[static_cast<std::size_t>(k)]->put(q);
}

// ---------------------------------------------------------------------------------------------
// Stepping thread.

void VesselSimNode::applyPumpFlows() {
  for (int k = 0; k < sim_->numTanks(); ++k)
    if (auto q = pending_pump_flows_[static_cast<std::size_t>(k)]->take()) {
      try {
        sim_->commandPump(k, *q);  // held, overrides the schedules touching tank k
      } catch (const std::exception& e) {
        ROS_WARN_STREAM("tank/" << tank_names_[static_cast<std::size_t>(k)]
                                << "/pump_flow rejected, nothing changed: " << e.what());
      }
    }
}

void VesselSimNode::reportPumps() {
  const std::vector<svs::BallastLimitEvent>& events = sim_->ballastEvents();
  for (; ballast_events_seen_ < events.size(); ++ballast_events_seen_) {
    const svs::BallastLimitEvent& e = events[ballast_events_seen_];
    const std::string& tank = tank_names_[static_cast<std::size_t>(e.tank)];
    if (e.resumed) {
      ROS_INFO_STREAM("tank '" << tank << "' is no longer " << e.limit << ": " << e.pump
                               << " runs again at t = " << e.time_s << " s");
    } else {
      ++pump_refusals_;
      ROS_WARN_STREAM("tank '" << tank << "' is " << e.limit << " (liquid within 2 % of the "
                               << "side-wall " << (e.limit == "full" ? "top" : "bottom")
                               << "): " << e.pump << " stopped at t = " << e.time_s << " s");
    }
  }
  pump_limited_ = false;
  for (const svs::BallastPumpState& p : sim_->ballast().pumps()) pump_limited_ |= p.limited;
  for (int k = 0; k < sim_->numTanks(); ++k)
    pump_applied_[static_cast<std::size_t>(k)] = sim_->appliedPumpFlow(k);
}

bool VesselSimNode::applyPending() {
  bool was_reset = false;
  if (pending_reset_.take()) {
    sim_->reset();
    step_failed_ = false;
    failure_.clear();
    was_reset = true;
    last_wrench_s_ = -1;
    next_state_s_ = next_loads_s_ = next_markers_s_ = 0.0;
    for (auto& buffer : pending_pump_flows_) buffer->take();  // commands before the reset: gone
    std::fill(pump_applied_.begin(), pump_applied_.end(), 0.0);
    pump_limited_ = false;
    ballast_events_seen_ = 0;  // reset() cleared the core's list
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
  if (auto command = pending_wrench_.take()) {
    if (!sim_->freeMotion())
      ROS_WARN_THROTTLE(10.0, "control_wrench has no effect on a prescribed motion "
                              "(body.motion: prescribed)");
    const Eigen::Vector3d& constant = scenario_.vessel.constant_wrench;
    try {
      if (command->body_axes) {
        sim_->setBodyControlWrench(command->wrench);
        sim_->setControlWrench(constant);
      } else {
        sim_->setControlWrench(constant + command->wrench);
        sim_->setBodyControlWrench(Eigen::Vector3d::Zero());
      }
      last_wrench_s_ = sim_->time();
    } catch (const std::exception& e) {
      ROS_WARN_STREAM("control_wrench rejected, nothing changed: " << e.what());
    }
  }
  return was_reset;
}

void VesselSimNode::expireWrench() {
  const double timeout = node_config_.wrench_timeout_s;
  if (last_wrench_s_ < 0.0 || timeout <= 0.0 || sim_->time() - last_wrench_s_ <= timeout) return;
  sim_->setControlWrench(scenario_.vessel.constant_wrench);
  sim_->setBodyControlWrench(Eigen::Vector3d::Zero());
  ROS_WARN_STREAM_THROTTLE(5.0, "control_wrench: no command for " << timeout
                                    << " s (control_wrench_timeout) at t = " << sim_->time()
                                    << " s: the control wrench is back to zero");
  last_wrench_s_ = -1;
}

void VesselSimNode::step() {
  try {
    applyPumpFlows();
    expireWrench();
    sim_->step();
    reportPumps();
  } catch (const std::exception& e) {
    step_failed_ = true;
    ++step_failures_;
    std::ostringstream why;
    why << "simulation step failed at t = " << sim_->time() << " s: " << e.what();
    failure_ = why.str();
    ROS_ERROR_STREAM(failure_ << "; no state is published until ~reset");
  }
}

void VesselSimNode::advance(double target_s, double wall_budget_s) {
  const double dt = scenario_.time_step_s;
  const bool clock = node_config_.publish_clock;
  const ros::WallTime start = ros::WallTime::now();
  auto due = [this](double* next, double rate_hz) {
    if (rate_hz <= 0.0 || sim_->time() < *next - 1e-9) return false;
    // The next instant on the grid k / rate after the current time.
    *next = (std::floor(sim_->time() * rate_hz + 1e-6) + 1.0) / rate_hz;
    return true;
  };
  auto publishDue = [&] {
    if (!clock || step_failed_) return;
    publishClock();
    if (due(&next_state_s_, node_config_.publish_rate_hz)) publishState();
    if (due(&next_loads_s_, node_config_.loads_rate_hz)) publishLoads();
    if (due(&next_markers_s_, node_config_.markers_rate_hz)) publishMarkers();
  };
  publishDue();  // the state at the start and after a reset
  while (!step_failed_ && sim_->time() + dt <= target_s + 1e-12) {
    step();
    publishDue();
    if ((ros::WallTime::now() - start).toSec() > wall_budget_s) break;  // caller drops backlog
    if (auto next = pending_reset_.take()) {  // keep a reset prompt under a long backlog
      pending_reset_.put(*next);
      break;
    }
  }
}

ros::Time VesselSimNode::stamp() const {
  if (node_config_.publish_clock) {  // rounded to the nanosecond (27.15 s, not 27.149999999)
    ros::Time t;
    t.fromNSec(static_cast<uint64_t>(std::llround(std::max(0.0, sim_->time()) * 1e9)));
    return t;
  }
  return ros::Time::now();
}

void VesselSimNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = stamp();
  clock_pub_.publish(c);
}

void VesselSimNode::publishState() {
  const ros::Time now = stamp();
  const double t = sim_->time();
  const NodeConfig& n = node_config_;

  sim_->waves().elevation(profile_y_, t, &profile_eta_);
  sloshing_vessel_sim::WaveProfile profile;
  profile.header.stamp = now;
  profile.header.frame_id = n.world_frame;
  profile.sim_time = t;
  profile.y.assign(profile_y_.data(), profile_y_.data() + profile_y_.size());
  profile.eta.assign(profile_eta_.data(), profile_eta_.data() + profile_eta_.size());
  profile_pub_.publish(profile);

  // Pose (y_o, z_o, α) of the body frame B in the earth frame E (docs/notation.md).
  const Eigen::Vector3d q = sim_->pose();
  geometry_msgs::PoseStamped pose;
  pose.header.stamp = now;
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

  svs::PlanarMotion m;
  m.q = q;
  m.v = sim_->velocity();
  m.a = sim_->acceleration();
  geometry_msgs::TwistStamped twist;
  twist.header = pose.header;
  twist.twist.linear.y = m.v[0];
  twist.twist.linear.z = m.v[1];
  twist.twist.angular.x = m.v[2];
  twist_pub_.publish(twist);

  // An ideal (noise-free) IMU fixed to the body at ~imu/position, axes parallel to B.
  const svs::ImuReading r = svs::imuReading(m, n.imu_position_B, scenario_.gravity_m_s2);
  sensor_msgs::Imu imu;
  imu.header.stamp = now;
  imu.header.frame_id = n.imu_frame;
  imu.orientation = pose.pose.orientation;
  imu.angular_velocity.x = r.roll_rate_rad_s;
  imu.linear_acceleration.y = r.specific_force_B.x();
  imu.linear_acceleration.z = r.specific_force_B.y();
  imu_pub_.publish(imu);

  for (int k = 0; k < sim_->numTanks(); ++k) {
    const svs::TankConfig& cfg = sim_->tankConfig(k);
    const Eigen::Matrix2Xd& markers = sim_->tankState(k).markers;  // tank frame
    sloshing_vessel_sim::TankFreeSurface fs;
    fs.header.stamp = now;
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
    fs.reduced_model = sim_->onReducedModel(k);
    free_surface_pubs_[static_cast<std::size_t>(k)].publish(fs);
  }
}

void VesselSimNode::publishLoads() {
  if (!loads_pub_) return;
  sloshing_vessel_sim::LoadBreakdown msg;
  msg.header.stamp = stamp();
  msg.header.frame_id = node_config_.world_frame;
  msg.sim_time = sim_->time();
  try {
    for (const auto& [name, f] : sim_->loads()) {
      msg.names.push_back(name);
      msg.fy.push_back(f[0]);
      msg.fz.push_back(f[1]);
      msg.mx.push_back(f[2]);
    }
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(10.0, "loads not available at t = " << sim_->time() << " s: "
                                                                  << e.what());
    return;
  }
  loads_pub_.publish(msg);
}

void VesselSimNode::publishMarkers() {
  if (!markers_) return;
  std::vector<std::pair<std::string, Eigen::Vector3d>> loads;
  if (node_config_.marker_load_scale > 0.0) {
    try {
      loads = sim_->loads();
    } catch (const std::exception&) {
      loads.clear();  // arrows left out for this frame; ~loads reports why
    }
  }
  markers_pub_.publish(markers_->update(*sim_, stamp(), loads));
}

int VesselSimNode::firstTankOnReducedModel() const {
  for (int k = 0; k < sim_->numTanks(); ++k)
    if (sim_->onReducedModel(k)) return k;
  return -1;
}

void VesselSimNode::diagnose(diagnostic_updater::DiagnosticStatusWrapper& status) {
  using diagnostic_msgs::DiagnosticStatus;
  const NodeConfig& n = node_config_;
  if (step_failed_)
    status.summary(DiagnosticStatus::ERROR, failure_ + "; call ~reset to recover");
  else if (paused_)
    status.summary(DiagnosticStatus::WARN, "paused (~resume continues)");
  else if (achieved_rtf_ < 0.8 * n.real_time_factor)
    status.summaryf(DiagnosticStatus::WARN, "behind: real-time factor %.3g of %.3g requested",
                    achieved_rtf_, n.real_time_factor);
  else if (const int k = firstTankOnReducedModel(); k >= 0)
    status.summary(DiagnosticStatus::WARN,
                   "tank " + tank_names_[static_cast<std::size_t>(k)] +
                       " runs on its reduced model: its BEM could not continue (see its last "
                       "model switch)");
  else if (pump_limited_)
    status.summary(DiagnosticStatus::WARN, "a pump is stopped at a tank limit");
  else
    status.summary(DiagnosticStatus::OK, "running");
  status.add("simulation time [s]", sim_->time());
  status.add("real-time factor requested", n.real_time_factor);
  status.add("real-time factor achieved", achieved_rtf_);
  status.add("paused", paused_);
  status.add("step failures", step_failures_);
  status.add("pump refusals", pump_refusals_);
  if (const svs::CoupledSimulation* c = sim_->coupled()) {
    status.add("coupling stages", c->statistics().stages);
    status.add("coupling mean iterations", c->statistics().meanIterations());
    status.add("coupling max iterations", c->statistics().max_iterations);
  }
  for (int k = 0; k < sim_->numTanks(); ++k) {
    const std::string tank = "tank " + tank_names_[static_cast<std::size_t>(k)] + ": ";
    const svs::TankEvents& e = sim_->tank(k).events();
    if (!step_failed_) {
      try {
        status.add(tank + "volume error", sim_->tankDiagnostics(k).volume_error);
      } catch (const std::exception& ex) {
        status.add(tank + "volume error", std::string("not available: ") + ex.what());
      }
    }
    status.add(tank + "roof contacts", e.roof_contact);
    status.add(tank + "wall crossings", e.wall_crossing);
    status.add(tank + "steep crests", e.steep_crest);
    status.add(tank + "overturnings", e.overturning);
    status.add(tank + "recoveries", e.recoveries);
    status.add(tank + "breaking dissipations", e.breaking_dissipation);
    status.add(tank + "breaking absorber steps", e.breaking_absorber);
    status.add(tank + "absorbed energy [J/m]", sim_->tank(k).absorbedEnergy());
    status.add(tank + "model", sim_->onReducedModel(k) ? "reduced (modal)" : "BEM");
    status.add(tank + "model switches", e.model_switches);
    status.add(tank + "time on the reduced model [s]", e.reduced_model_time_s);
    const auto& log = sim_->tank(k).modelSwitches();
    if (!log.empty())
      status.add(tank + "last model switch",
                 "t = " + std::to_string(log.back().time_s) + " s, " +
                     (log.back().to_reduced ? "to the reduced model: " : "back to the BEM: ") +
                     log.back().reason);
    status.add(tank + "pump limit events", e.ballast_limit);
    status.add(tank + "pump flow applied [m^2/s]", pump_applied_[static_cast<std::size_t>(k)]);
  }
}

void VesselSimNode::run() {
  ros::AsyncSpinner spinner(1);  // callbacks on their own thread; stepping stays here
  spinner.start();
  const NodeConfig& n = node_config_;
  const double dt = scenario_.time_step_s;
  const double rtf = n.real_time_factor;
  const double publish_period = 1.0 / n.publish_rate_hz;
  // Wake about once per simulation step of wall time (at most 1 kHz, at least the publish rate).
  ros::WallRate rate(1.0 / std::clamp(dt / rtf, 1e-3, publish_period));
  ros::WallTime last = ros::WallTime::now();
  ros::WallTime next_publish = last, next_loads = last, next_markers = last;
  ros::WallTime next_diag = last + ros::WallDuration(1.0);  // the first with a measured factor
  ros::WallTime report_wall = last, rtf_wall = last;
  double report_sim = sim_->time(), rtf_sim = sim_->time();
  double target_s = sim_->time();
  while (ros::ok()) {
    const ros::WallTime now = ros::WallTime::now();
    paused_ = pause_requested_.load();
    if (!paused_ && !step_failed_) target_s += rtf * (now - last).toSec();
    last = now;
    if (applyPending()) {
      target_s = sim_->time();
      report_sim = rtf_sim = sim_->time();
      report_wall = rtf_wall = now;
      next_publish = next_loads = next_markers = now;
    }
    if (!paused_) {
      advance(target_s, publish_period);
      // Behind wall time: drop the backlog rather than stall the graph.
      if (!step_failed_ && sim_->time() + dt <= target_s - rtf * publish_period) {
        ROS_WARN_THROTTLE(5.0, "simulation slower than real_time_factor %.3g; dropping backlog",
                          rtf);
        target_s = sim_->time();
      }
    } else if (n.publish_clock && now >= next_publish) {
      next_publish = now + ros::WallDuration(publish_period);
      publishClock();  // time stands still; late joiners still get it
    }
    if (!n.publish_clock && !step_failed_) {  // wall-clock mode: publish on the wall schedule
      if (now >= next_publish) {
        next_publish = now + ros::WallDuration(publish_period);
        publishState();
      }
      if (n.loads_rate_hz > 0.0 && now >= next_loads) {
        next_loads = now + ros::WallDuration(1.0 / n.loads_rate_hz);
        publishLoads();
      }
      if (n.markers_rate_hz > 0.0 && now >= next_markers) {
        next_markers = now + ros::WallDuration(1.0 / n.markers_rate_hz);
        publishMarkers();
      }
    }
    if (now >= next_diag) {
      const double elapsed = (now - rtf_wall).toSec();
      if (elapsed > 0.0) achieved_rtf_ = (sim_->time() - rtf_sim) / elapsed;
      rtf_wall = now;
      rtf_sim = sim_->time();
      next_diag = now + ros::WallDuration(1.0);
      diagnostics_->force_update();
    }
    const double report_elapsed = (now - report_wall).toSec();
    if (report_elapsed >= 10.0) {
      if (!paused_ && !step_failed_)
        ROS_INFO("real-time factor %.3g achieved (requested %.3g), t = %.2f s",
                 (sim_->time() - report_sim) / report_elapsed, rtf, sim_->time());
      report_wall = now;
      report_sim = sim_->time();
    }
    rate.sleep();
  }
  spinner.stop();
}

}  // namespace svs_ros
