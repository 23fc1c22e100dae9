// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
#include <ros/ros.h>

#include "sloshing_vessel_sim/core/common/config_error.hpp"
#include "sloshing_vessel_sim/ros/vessel_sim_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "vessel_sim");
  // Handles live in main: when the last NodeHandle dies ROS shuts down, and with it the
  // console, so a fatal message from the catch below would be lost.
  const ros::NodeHandle nh, private_nh("~");
  try {
    svs_ros::VesselSimNode node(nh, private_nh);
    node.run();
  } catch (const svs::ConfigError& e) {
    ROS_FATAL_STREAM("refusing to start: " << e.what());
    return 2;
  }
  return 0;
}
