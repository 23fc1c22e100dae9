<launch>
  <!-- Ballast (heel) control: the barge with two side tanks (config/two_side_tanks.yaml) under a
       steady heeling moment M_x = 1300 N m/m (an off-centre load; the scenario's own 100 N m/m
       heels it only 0.3 deg): 3.8 deg of heel at C44 ~ 19400 N m/rad per m. The controller
       pumps port -> starboard until the low-passed roll is zero; the scenario's scheduled
       transfer is switched off. Regular beam waves as in the scenario. docs/controllers.md.
         roslaunch sloshing_vessel_sim ballast_demo.launch [rviz:=true] [start_time:=20]
       start_time: simulation time [s] at which the controller switches on (0: from the start;
         later, the heel builds up first and the levelling is seen; again after ~reset)
       heeling_moment: the steady M_x [N m/m]
       controller_config: config/controllers/ballast.yaml; real_time_factor, rviz: as sim.launch -->
  <arg name="rviz" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="start_time" default="20.0"/>
  <arg name="heeling_moment" default="1300.0"/>
  <arg name="controller_config"
       default="$(find sloshing_vessel_sim)/config/controllers/ballast.yaml"/>

  <include file="$(find sloshing_vessel_sim)/launch/sim.launch">
    <arg name="scenario" value="$(find sloshing_vessel_sim)/config/two_side_tanks.yaml"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="sim_time" value="true"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <rosparam ns="vessel_sim" subst_value="true">
    control: {transfer: [], constant_wrench: {fy: 0.0, fz: 0.0, mx: $(arg heeling_moment)}}
  </rosparam>

  <node pkg="sloshing_vessel_sim" type="ballast_controller.py" name="ballast_controller"
        output="screen" required="true">
    <rosparam command="load" file="$(arg controller_config)"/>
    <param name="start_time" value="$(arg start_time)"/>
  </node>
</launch>
