<?xml version="1.0"?>
<package format="3">
  <name>sloshing_vessel_sim</name>
  <version>0.1.0</version>
  <description>
    Real-time simulation of a ship or barge section in a seaway with fully nonlinear sloshing
    in its tanks, coupled to the vessel's sway, heave and roll (B-spline higher-order BEM,
    transient free-surface Green function, ISITIMFB coupling). ROS-free solver core, a roscpp
    node, and an offline command-line runner.
  </description>
  <maintainer email="maintainers@sloshing-vessel-sim.invalid">sloshing_vessel_sim maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_srvs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>diagnostic_updater</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libcerf-dev</depend>
  <depend>tbb</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>libcli11-dev</build_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>rospy</test_depend>
</package>
