<launch>
  <!-- The vessel simulation node.
       scenario:    the scenario file shared with the offline runner (config/default.yaml)
       overrides:   an optional YAML file loaded last, over the scenario and the node config
                    (e.g. another sea, or rates)
       node_config: the node-only parameters (rates, frames, IMU, markers)
       real_time_factor: simulated seconds per wall-clock second
       sim_time:    true: the node publishes /clock and every node runs on simulation time
                    (/use_sim_time); false: wall-clock stamps (docs/ros_interface.md, "Time")
       rviz:        true: also start rviz with rviz/vessel.rviz -->
  <arg name="scenario" default="$(find sloshing_vessel_sim)/config/default.yaml"/>
  <arg name="overrides" default=""/>
  <arg name="node_config" default="$(find sloshing_vessel_sim)/config/node.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="sim_time" default="true"/>
  <arg name="rviz" default="false"/>

  <param name="/use_sim_time" value="$(arg sim_time)"/>
  <node pkg="sloshing_vessel_sim" type="vessel_sim_node" name="vessel_sim" output="screen"
        required="true">
    <rosparam command="load" file="$(arg scenario)"/>
    <rosparam command="load" file="$(arg node_config)"/>
    <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="publish_clock" value="$(arg sim_time)"/>
  </node>

  <include if="$(arg rviz)" file="$(find sloshing_vessel_sim)/launch/rviz.launch"/>
</launch>
