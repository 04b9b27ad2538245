<!-- skills.launch in one process: a nodelet manager with sim_node (mlps_sim/SimNodelet) and
     skill_server (mlps_skills/SkillServerNodelet), the same classes, parameters, topics, actions
     and services as the executables. Between the two, roscpp passes the lockstep commands and
     observations as shared pointers (no serialization, no sockets), and skill_server runs the step
     its command causes on its own thread (no thread hand-over): a 300-step call is 3-7x faster
     than with two processes (bench/skills_ros.sh, BENCH *_nodelet lines; numbers in
     src/mlps_skills/README.md). Peers in other processes (clients, rosbag, rviz) connect over TCP
     as before.
     /clock: in lockstep sim_node publishes it every step and every node on sim time wakes for
     it (clients and rosout included), which then costs more than everything else of a step:
     clock_period:=0.5 publishes it at most every 0.5 s of sim time (other nodes' clocks lag the
     observations' stamps by less than that), use_sim_time:=false publish_clock:=false not at
     all, when nobody needs sim time. -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>  <!-- loopback unless ROS_IP says otherwise -->
  <!-- Debian's nodelet binary (manager and loaders) does not link our bind() interposer: preload
       it (found on LD_LIBRARY_PATH, which setup.bash sets), so that roscpp's XML-RPC server also
       binds loopback under a loopback ROS_IP (src/mlps_skills/README.md, "Network exposure"). -->
  <env name="LD_PRELOAD" value="libmlps_loopback_bind.so $(optenv LD_PRELOAD)"/>
  <arg name="config" default="$(find mlps_bringup)/config/skills_server/point_goal.yaml"
       doc="skill_server config YAML (config/skills_server/*.yaml): the skills it serves"/>
  <arg name="skill_dir" default=""
       doc="directory of skill artifacts to serve instead of config's skills; empty: none"/>
  <arg name="skill_order" default=""
       doc="with skill_dir: list of folder names, e.g. '[goal, bridge]'; empty: all, sorted"/>
  <arg name="sim_config" default="$(find mlps_bringup)/config/sim/point_goal.yaml"
       doc="sim nodelet config YAML (config/sim/*.yaml)"/>
  <arg name="sim_config_dir" default="$(find mlps_bringup)/config/sim"
       doc="base of sim_config's relative config_file paths"/>
  <arg name="robot" default=""
       doc="override the sim config's robot/name, e.g. point, ant; empty: keep it"/>
  <arg name="family" default=""
       doc="override the sim config's family/name, e.g. goal, box; empty: keep it"/>
  <arg name="mode" default="lockstep" doc="lockstep or realtime, for both nodelets"/>
  <arg name="sim" default="sim" doc="sim nodelet's name (namespace /&lt;sim&gt;)"/>
  <arg name="use_sim_time" default="true"
       doc="set /use_sim_time: true, nodes follow the sim's /clock; false, wall time"/>
  <arg name="publish_clock" default="true"
       doc="sim publishes /clock (false only with use_sim_time:=false)"/>
  <arg name="clock_period" default="0.0" doc="sim s between /clock messages; 0: every step"/>
  <arg name="manager" default="skills_manager" doc="nodelet manager's node name"/>
  <arg name="num_worker_threads" default="2"
       doc="manager worker threads: actions and services only (sim and obs loop have own)"/>
  <arg name="output" default="screen" doc="the nodes' output: screen or log"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node name="$(arg manager)" pkg="nodelet" type="nodelet" args="manager" output="$(arg output)"
        required="true">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
  <node name="$(arg sim)" pkg="nodelet" type="nodelet" args="load mlps_sim/SimNodelet $(arg manager)"
        output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg sim_config)"/>
    <param name="rosparam_file" value="$(arg sim_config)"/>
    <param name="config_dir" value="$(arg sim_config_dir)"/>
    <param if="$(eval robot != '')" name="robot/name" value="$(arg robot)"/>
    <param if="$(eval family != '')" name="family/name" value="$(arg family)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
    <param name="clock_period" value="$(arg clock_period)"/>
  </node>
  <node name="skill_server" pkg="nodelet" type="nodelet"
        args="load mlps_skills/SkillServerNodelet $(arg manager)" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="rosparam_file" value="$(arg config)"/>
    <param name="sim" value="/$(arg sim)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="config_dir" value="$(find mlps_bringup)/config/skills_server"/>
    <param if="$(eval skill_dir != '')" name="skill_dir" value="$(arg skill_dir)"/>
    <rosparam if="$(eval skill_order != '')" param="skill_order" subst_value="true">$(arg skill_order)</rosparam>
  </node>
</launch>
