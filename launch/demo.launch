<!-- Headless demo: sim_node (point robot, goal family, lockstep) and the scripted doorway
     controller, which drives through the door to the goal and ends the launch (required). -->
<launch>
  <arg name="config" default="$(dirname)/../config/sim/point_goal.yaml"/>
  <arg name="mode" default="lockstep"/>
  <arg name="timeout" default="60"/>
  <include file="$(dirname)/sim.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="name" value="sim"/>
  </include>
  <node name="doorway_controller" pkg="mlps_sim" type="doorway_controller" output="screen"
        required="true">
    <param name="sim" value="/sim"/>
    <param name="timeout" value="$(arg timeout)"/>
    <param name="print_every" value="25"/>
  </node>
</launch>
