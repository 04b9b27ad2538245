<!-- Solve a long-horizon task with a trained HPS artifact: sim_node (robot x task family),
     skill_server (the skills the artifact was trained over: scripted from a YAML list, or
     learned artifacts from skill_dir) and hps_node, which chooses (k, z) each high-level step and
     calls /skills/<name>. Start a solve with the action /hps_node/solve (mlps_msgs/Solve), or
     solve_on_start:=true to solve once and end the launch; train:=true adds hps_trainer_node,
     which trains on the transitions hps_node records (e.g. with explore:=true). Defaults: what
     `make demo` runs, all shipped: the point robot on the paper's obstacle course 10b-3c (coin
     barriers gather-one-coin), the shipped MLPS skills (artifacts/point/) and the HPS policy
     trained over them (artifacts/hps/point_course_10b3c_one_coin_learned_epsgreedy_h20_g90).
     The graph: by default (colocate:=true) sim and skill_server are nodelets in one nodelet
     manager (skills_manager, launch/skills_inprocess.launch): skill_server steps the sim by a
     function call (no message per step; a 300-step call takes about twice its steps in-process
     on the loaded 2-core machine), and hps_node (its own process) pays one ROS round trip per
     skill call. Their names, parameters, topics and
     services are those of the separate nodes; colocate:=false runs sim_node and skill_server as
     two processes instead (a lockstep ROS round trip per step). A crash of the manager's process
     ends the launch (skill_server is in it); the sim alone is loaded again if its loader exits
     (the call then ends ABORTED). With colocate:=false a crashed sim_node is respawned alone.
     Example:
       roslaunch mlps_bringup solve.launch solve_on_start:=true
       roslaunch mlps_bringup solve.launch artifact:=runs/hps/artifact headless:=false -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>  <!-- loopback unless ROS_IP says otherwise -->
  <arg name="artifact" default="$(find mlps_bringup)/artifacts/hps/point_course_10b3c_one_coin_learned_epsgreedy_h20_g90"
       doc="HPS artifact directory hps_node loads; default: the shipped point course policy"/>
  <!-- sim_node -->
  <arg name="sim_config" default="$(find mlps_bringup)/config/hps/solve/point_course_10b3c_one_coin_sim.yaml"
       doc="sim_node config (config/sim style); default: point on course 10b-3c, one coin"/>
  <arg name="sim_config_dir" default="$(find mlps_bringup)/config/sim"
       doc="base of sim_config's relative config_file paths"/>
  <arg name="robot" default="" doc="robot/name override, e.g. point, ant; empty: sim_config's"/>
  <arg name="robot_config" default=""
       doc="robot/config_file override, e.g. config/robots/ant.yaml; empty: sim_config's"/>
  <arg name="family" default="" doc="family/name override, e.g. course; empty: sim_config's"/>
  <arg name="family_config" default=""
       doc="family/config_file override, e.g. config/families/course_10b3c.yaml"/>
  <!-- skill_server -->
  <arg name="skill_config" default="$(find mlps_bringup)/config/hps/solve/point_course_learned_skills.yaml"
       doc="skill_server's YAML list of skills; default: the shipped learned MLPS skills"/>
  <arg name="skill_dir" default=""
       doc="directory of learned skill artifacts to serve instead of skill_config; empty: none"/>
  <arg name="skill_order" default=""
       doc="with skill_dir: folder names, e.g. '[doorway, bridge, gather, box]'; empty: all"/>
  <!-- hps_node -->
  <arg name="max_decisions" default="10"
       doc="high-level decisions (k, z) per solve before the episode ends"/>
  <arg name="explore" default="false"
       doc="true: hps_node's exploring policy; false: the deterministic one"/>
  <arg name="record" default="false"
       doc="true: publish /hps_node/transition (train:=true turns it on)"/>
  <arg name="solve_on_start" default="false"
       doc="true: solve once, print RESULT and end the launch; false: serve /hps_node/solve"/>
  <arg name="skill_timeout" default="60.0"
       doc="s a skill call may take, then it counts as NO_RESULT"/>
  <arg name="startup_timeout" default="120.0"
       doc="s hps_node waits for the first observation and for ListSkills"/>
  <!-- hps_trainer_node -->
  <arg name="train" default="false"
       doc="true: add hps_trainer_node, which trains on hps_node's transitions"/>
  <arg name="experiment" default="$(find mlps_bringup)/config/hps/point_10b3c_one_coin/base.yaml"
       doc="config/hps experiment file for hps_trainer_node (agent, skills, state, train)"/>
  <arg name="train_out" default="/tmp/hps_trainer"
       doc="hps_trainer_node's out_dir: it writes &lt;train_out&gt;/artifact"/>
  <arg name="artifact_every" default="50"
       doc="transitions between two artifact writes of hps_trainer_node"/>
  <arg name="max_transitions" default="0"
       doc="hps_trainer_node writes its artifact and exits after this many; 0: never"/>
  <!-- graph -->
  <arg name="colocate" default="true"
       doc="true: sim and skill_server as nodelets of one manager, sim stepped by calls; false: two processes"/>
  <arg name="clock_period" default="1.0"
       doc="sim s between /clock messages (0: every step); colocated calls publish observations with it"/>
  <arg name="lockstep" default="true"
       doc="true: sim_node and skill_server in lockstep; false: sim_node steps in real time"/>
  <arg name="headless" default="true" doc="true: no rviz; false: start rviz"/>
  <arg name="rviz_config" default="$(find mlps_bringup)/rviz/solve_course.rviz"
       doc="rviz config with headless:=false; rviz/make_coffee.rviz frames the coffee table"/>
  <arg name="marker_scale" default="1.0"
       doc="size of hps_node's decision markers: 1 for the courses, 0.05 for the coffee table"/>
  <arg name="output" default="screen" doc="the nodes' output: screen or log"/>

  <param name="/use_sim_time" value="true"/>
  <!-- colocate: one nodelet manager; the sim is loaded again if its loader exits. -->
  <include if="$(arg colocate)" file="$(dirname)/skills_inprocess.launch">
    <arg name="config" value="$(arg skill_config)"/>
    <arg name="skill_dir" value="$(arg skill_dir)"/>
    <arg name="skill_order" value="$(arg skill_order)"/>
    <arg name="sim_config" value="$(arg sim_config)"/>
    <arg name="sim_config_dir" value="$(arg sim_config_dir)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="robot_config" value="$(arg robot_config)"/>
    <arg name="family" value="$(arg family)"/>
    <arg name="family_config" value="$(arg family_config)"/>
    <arg name="mode" value="$(eval 'lockstep' if lockstep else 'realtime')"/>
    <arg name="sim" value="sim"/>
    <arg name="action_ns" value="/skills"/>
    <arg name="clock_period" value="$(arg clock_period)"/>
    <arg name="sim_respawn" value="true"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <!-- colocate:=false: two processes. sim_node is respawned when it crashes; skill_server and
       hps_node stay up (the skill call that was running ends ABORTED). -->
  <group unless="$(arg colocate)">
    <node name="sim" pkg="mlps_sim" type="sim_node" output="$(arg output)" respawn="true"
          respawn_delay="1.0">
      <param name="clock_period" value="$(arg clock_period)"/>
      <rosparam command="load" file="$(arg sim_config)"/>
      <param name="rosparam_file" value="$(arg sim_config)"/>
      <param name="config_dir" value="$(arg sim_config_dir)"/>
      <param if="$(eval robot != '')" name="robot/name" value="$(arg robot)"/>
      <param if="$(eval robot_config != '')" name="robot/config_file" value="$(arg robot_config)"/>
      <param if="$(eval family != '')" name="family/name" value="$(arg family)"/>
      <param if="$(eval family_config != '')" name="family/config_file" value="$(arg family_config)"/>
      <param if="$(arg lockstep)" name="mode" value="lockstep"/>
      <param unless="$(arg lockstep)" name="mode" value="realtime"/>
    </node>

    <node name="skill_server" pkg="mlps_skills" type="skill_server" output="$(arg output)" required="true">
      <rosparam command="load" file="$(arg skill_config)"/>
      <param name="rosparam_file" value="$(arg skill_config)"/>
      <param name="sim" value="/sim"/>
      <param name="action_ns" value="/skills"/>
      <param if="$(arg lockstep)" name="mode" value="lockstep"/>
      <param unless="$(arg lockstep)" name="mode" value="realtime"/>
      <param name="config_dir" value="$(find mlps_bringup)/config/skills_server"/>
      <param if="$(eval skill_dir != '')" name="skill_dir" value="$(arg skill_dir)"/>
      <rosparam if="$(eval skill_order != '')" param="skill_order" subst_value="true">$(arg skill_order)</rosparam>
    </node>
  </group>

  <node name="hps_node" pkg="mlps_hps" type="hps_node" output="$(arg output)" required="$(arg solve_on_start)">
    <param name="artifact" value="$(arg artifact)"/>
    <param name="sim" value="/sim"/>
    <param name="action_ns" value="/skills"/>
    <param name="list_skills" value="/skill_server/list_skills"/>
    <param name="max_decisions" value="$(arg max_decisions)"/>
    <param name="explore" value="$(arg explore)"/>
    <param name="record" value="$(arg record)"/>
    <param if="$(arg train)" name="record" value="true"/>
    <param name="solve_on_start" value="$(arg solve_on_start)"/>
    <param name="skill_timeout" value="$(arg skill_timeout)"/>
    <param name="startup_timeout" value="$(arg startup_timeout)"/>
    <param name="frame_id" value="world"/>
    <param name="marker_scale" value="$(arg marker_scale)"/>
  </node>

  <node if="$(arg train)" name="hps_trainer_node" pkg="mlps_hps" type="hps_trainer_node" output="$(arg output)">
    <param name="experiment" value="$(arg experiment)"/>
    <rosparam param="topics">[/hps_node/transition]</rosparam>
    <param name="out_dir" value="$(arg train_out)"/>
    <param name="artifact_every" value="$(arg artifact_every)"/>
    <param name="max_transitions" value="$(arg max_transitions)"/>
  </node>

  <!-- Debian's rviz binary does not link the loopback bind() interposer: preload it, so that its
       XML-RPC server listens on loopback like every other node (src/mlps_skills/README.md). -->
  <node unless="$(arg headless)" name="rviz" pkg="rviz" type="rviz" output="log"
        args="-d $(arg rviz_config)">
    <env name="LD_PRELOAD" value="libmlps_loopback_bind.so $(optenv LD_PRELOAD)"/>
  </node>
</launch>
