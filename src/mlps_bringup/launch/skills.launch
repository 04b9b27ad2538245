<!-- skill_server (one ExecuteSkill action server per skill under /skills/<name>) and, unless
     with_sim:=false, the sim_node it drives. Scripted skills from a YAML list by default;
     skill_dir:=DIR serves every artifact in DIR instead (k = sorted folders, or skill_order), each
     under its skill.yaml name; a DIR with two folders of one name (artifacts/point) needs
     skill_order to pick one per name, e.g.
     skill_dir:=$(rospack find mlps_bringup)/artifacts/point skill_order:="[goal, bridge, gather, box]"
     A crashed sim_node is respawned (sim.launch) and skill_server stays up: the goal it was
     running ends ABORTED within a few seconds, the next one runs on the new sim_node. -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>  <!-- loopback unless ROS_IP says otherwise -->
  <arg name="config" default="$(find mlps_bringup)/config/skills_server/point_goal.yaml"
       doc="skill_server config YAML (config/skills_server/*.yaml): the skills it serves"/>
  <arg name="skill_dir" default=""
       doc="directory of skill artifacts to serve instead of config's skills; empty: none"/>
  <arg name="skill_order" default=""
       doc="with skill_dir: list of folder names, e.g. '[goal, bridge]'; empty: all, sorted"/>
  <arg name="robot" default=""
       doc="robot/name override for sim.launch, e.g. point, ant; empty: sim_config's"/>
  <arg name="family" default=""
       doc="family/name override for sim.launch, e.g. goal, box; empty: sim_config's"/>
  <arg name="sim_config" default="$(find mlps_bringup)/config/sim/point_goal.yaml"
       doc="sim_node config YAML (config/sim/*.yaml)"/>
  <arg name="mode" default="lockstep"
       doc="lockstep or realtime, for both sim_node and skill_server"/>
  <arg name="sim" default="sim"
       doc="sim_node's name (namespace /&lt;sim&gt;) that skill_server drives"/>
  <arg name="with_sim" default="true"
       doc="true: start sim_node too (sim.launch); false: use one already running"/>
  <arg name="output" default="screen" doc="the nodes' output: screen or log"/>

  <include if="$(arg with_sim)" file="$(dirname)/sim.launch">
    <arg name="config" value="$(arg sim_config)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="family" value="$(arg family)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="name" value="$(arg sim)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <node name="skill_server" pkg="mlps_skills" type="skill_server" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="rosparam_file" value="$(arg config)"/>
    <param name="sim" value="/$(arg sim)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="config_dir" value="$(find mlps_bringup)/config/skills_server"/>
    <param if="$(eval skill_dir != '')" name="skill_dir" value="$(arg skill_dir)"/>
    <rosparam if="$(eval skill_order != '')" param="skill_order" subst_value="true">$(arg skill_order)</rosparam>
  </node>
</launch>
