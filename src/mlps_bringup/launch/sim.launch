<!-- sim_node on one robot x task family, configured from a YAML file (config/sim/*.yaml) loaded
     into its private namespace; robot/family/mode args override the file's values.
     A sim_node that crashes is started again (respawn, after respawn_delay s) and the rest of the
     launch stays up: skill_server ends the goal it was running ABORTED and the next goal finds
     the new sim_node (src/mlps_skills/README.md, "Robustness"). required:=true respawn:=false
     instead ends the whole launch with sim_node (roslaunch refuses both at once). -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>  <!-- loopback unless ROS_IP says otherwise -->
  <arg name="config" default="$(find mlps_bringup)/config/sim/point_goal.yaml"
       doc="sim config YAML (config/sim/*.yaml), loaded into sim_node's private namespace"/>
  <arg name="robot" default=""
       doc="robot/name override, e.g. point, ant (its robot config must fit); empty: config's"/>
  <arg name="family" default=""
       doc="family/name override, e.g. goal, bridge, gather, box, course; empty: config's"/>
  <arg name="mode" default="" doc="mode override: lockstep or realtime; empty: the config's"/>
  <arg name="config_dir" default="$(find mlps_bringup)/config/sim"
       doc="base of the config's relative config_file paths (rosparam loses the file's place)"/>
  <arg name="name" default="sim"
       doc="sim_node's node name: its topics and services are under &lt;ns&gt;/&lt;name&gt;"/>
  <arg name="use_sim_time" default="true"
       doc="set /use_sim_time: true, nodes follow sim_node's /clock; false, wall time"/>
  <arg name="output" default="screen" doc="sim_node's output: screen or log"/>
  <arg name="required" default="false"
       doc="true: the launch ends when sim_node ends (needs respawn:=false)"/>
  <arg name="respawn" default="true"
       doc="true: restart sim_node when it crashes (not together with required:=true)"/>
  <arg name="respawn_delay" default="1.0" doc="s before a crashed sim_node is started again"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node name="$(arg name)" pkg="mlps_sim" type="sim_node" output="$(arg output)"
        required="$(arg required)" respawn="$(arg respawn)" respawn_delay="$(arg respawn_delay)">
    <rosparam command="load" file="$(arg config)"/>
    <param name="rosparam_file" value="$(arg config)"/>
    <param if="$(eval config_dir != '')" name="config_dir" value="$(arg config_dir)"/>
    <param if="$(eval robot != '')" name="robot/name" value="$(arg robot)"/>
    <param if="$(eval family != '')" name="family/name" value="$(arg family)"/>
    <param if="$(eval mode != '')" name="mode" value="$(arg mode)"/>
  </node>
</launch>
