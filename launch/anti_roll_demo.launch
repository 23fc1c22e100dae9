<launch>
  <!-- Active anti-roll moment (fins / gyro stabiliser) on the default barge
       (config/default.yaml: B = 3 m, T = 0.6 m, one 1.73 m tank; roll period 2.35 s, own roll
       damping ratio ~0.015) in an irregular beam sea peaking at its roll resonance
       (JONSWAP Hs = 0.1 m, Tp = 2.4 s, seed 7). docs/controllers.md.
         roslaunch sloshing_vessel_sim anti_roll_demo.launch [rviz:=true] [enabled:=false]
       start_time:=T: the controller switches on at simulation time T [s] (before: uncontrolled)
       enabled:=false starts the controller switched off (compare; switch it on with
         rosservice call /anti_roll_moment_controller/enable "data: true")
       controller_config: the controller's parameters (config/controllers/anti_roll_moment.yaml)
       real_time_factor, rviz: as sim.launch -->
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="enabled" default="true"/>
  <arg name="start_time" default="0.0"/>
  <arg name="controller_config"
       default="$(find sloshing_vessel_sim)/config/controllers/anti_roll_moment.yaml"/>

  <include file="$(find sloshing_vessel_sim)/launch/sim.launch">
    <arg name="scenario" value="$(find sloshing_vessel_sim)/config/default.yaml"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sim_time" value="true"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <!-- Scenario overrides, loaded after the scenario file (same namespace as the node). -->
  <rosparam ns="vessel_sim">
    waves: {type: irregular, spectrum: jonswap, hs: 0.1, tp: 2.4, gamma: 3.3, seed: 7,
            ramp_time: 9.0}
  </rosparam>

  <node pkg="sloshing_vessel_sim" type="anti_roll_moment_controller.py"
        name="anti_roll_moment_controller" output="screen" required="true">
    <rosparam command="load" file="$(arg controller_config)"/>
    <param name="enabled" value="$(arg enabled)"/>
    <param name="start_time" value="$(arg start_time)"/>
  </node>
</launch>
