<launch>
  <!-- rviz showing the section: hull, tanks with their liquid, the incident sea, the wave
       probes (~markers of vessel_sim) and tf. Included by sim.launch with rviz:=true.
       config: the rviz configuration (rviz/vessel.rviz: fixed frame world, camera along -x) -->
  <arg name="config" default="$(find sloshing_vessel_sim)/rviz/vessel.rviz"/>

  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)"/>
</launch>
