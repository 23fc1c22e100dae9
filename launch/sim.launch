<launch>
  <!-- The vessel simulation node.
       scenario:    the scenario file shared with the offline runner (config/default.yaml)
       node_config: the node-only parameters (rates, frames, published profile)
       real_time_factor: simulated seconds per wall-clock second -->
  <arg name="scenario" default="$(find sloshing_vessel_sim)/config/default.yaml"/>
  <arg name="node_config" default="$(find sloshing_vessel_sim)/config/node.yaml"/>
  <arg name="real_time_factor" default="1.0"/>

  <node pkg="sloshing_vessel_sim" type="vessel_sim_node" name="vessel_sim" output="screen"
        required="true">
    <rosparam command="load" file="$(arg scenario)"/>
    <rosparam command="load" file="$(arg node_config)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
  </node>
</launch>
