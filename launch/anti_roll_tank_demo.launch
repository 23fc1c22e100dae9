<launch>
  <!-- Active anti-roll tank: the barge with two side tanks (config/two_side_tanks.yaml, port and
       starboard, 1.9 m apart) whose pump is driven against the roll, in an irregular beam sea
       peaking near its roll resonance (roll period 2.43 s; JONSWAP Hs = 0.1 m, Tp = 2.4 s,
       seed 7). The scenario's scheduled transfer is switched off (the controller owns the pump);
       its steady heeling moment stays. docs/controllers.md.
         roslaunch sloshing_vessel_sim anti_roll_tank_demo.launch [rviz:=true] [enabled:=false]
       start_time:=T: the controller switches on at simulation time T [s] (before: uncontrolled)
       enabled:=false starts the controller switched off (switch it on with
         rosservice call /anti_roll_tank_controller/enable "data: true")
       controller_config: config/controllers/anti_roll_tank.yaml; real_time_factor, rviz: as
       sim.launch -->
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="enabled" default="true"/>
  <arg name="start_time" default="0.0"/>
  <arg name="controller_config"
       default="$(find sloshing_vessel_sim)/config/controllers/anti_roll_tank.yaml"/>

  <include file="$(find sloshing_vessel_sim)/launch/sim.launch">
    <arg name="scenario" value="$(find sloshing_vessel_sim)/config/two_side_tanks.yaml"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sim_time" value="true"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <rosparam ns="vessel_sim">
    control: {transfer: []}
    waves: {type: irregular, spectrum: jonswap, hs: 0.1, tp: 2.4, gamma: 3.3, seed: 7,
            ramp_time: 9.0}
  </rosparam>

  <node pkg="sloshing_vessel_sim" type="anti_roll_tank_controller.py"
        name="anti_roll_tank_controller" output="screen" required="true">
    <rosparam command="load" file="$(arg controller_config)"/>
    <param name="enabled" value="$(arg enabled)"/>
    <param name="start_time" value="$(arg start_time)"/>
  </node>
</launch>
