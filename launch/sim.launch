<!-- sim_node on one robot x task family, configured from a YAML file (config/sim/*.yaml) loaded
     into its private namespace; robot/family/mode args override the file's values.
     A sim_node that crashes is started again (respawn, after respawn_delay s) and the rest of the
     launch stays up: skill_server ends the goal it was running ABORTED and the next goal finds
     the new sim_node (src/mlps_skills/README.md, "Robustness"). required:=true respawn:=false
     instead ends the whole launch with sim_node (roslaunch refuses both at once). -->
<launch>
  <arg name="config" default="$(dirname)/../config/sim/point_goal.yaml"/>
  <arg name="robot" default=""/>    <!-- e.g. point, ant (its robot.config must fit) -->
  <arg name="family" default=""/>   <!-- e.g. goal, bridge, gather, box, course -->
  <arg name="mode" default=""/>     <!-- lockstep or realtime -->
  <!-- Where the config's relative config_file paths resolve (rosparam loses the file's place). -->
  <arg name="config_dir" default="$(dirname)/../config/sim"/>
  <arg name="name" default="sim"/>
  <arg name="use_sim_time" default="true"/>
  <arg name="output" default="screen"/>
  <arg name="required" default="false"/>
  <arg name="respawn" default="true"/>
  <arg name="respawn_delay" default="1.0"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node name="$(arg name)" pkg="mlps_sim" type="sim_node" output="$(arg output)"
        required="$(arg required)" respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
    <rosparam command="load" file="$(arg config)"/>
    <param if="$(eval config_dir != '')" name="config_dir" value="$(arg config_dir)"/>
    <param if="$(eval robot != '')" name="robot/name" value="$(arg robot)"/>
    <param if="$(eval family != '')" name="family/name" value="$(arg family)"/>
    <param if="$(eval mode != '')" name="mode" value="$(arg mode)"/>
  </node>
</launch>
