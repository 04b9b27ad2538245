<!-- skills.launch in one process: a nodelet manager with sim_node (mlps_sim/SimNodelet) and
     skill_server (mlps_skills/SkillServerNodelet), the same classes, parameters, topics, actions
     and services as the executables; solve.launch includes it (its default, colocate:=true).
     The co-located sim: in lockstep skill_server finds the sim nodelet in its process
     (mlps_sim/colocated_sim.h) and steps it by a function call, with no message per step
     (/diagnostics "sim link: co-located"; ~colocate:=false on skill_server: the topics). sim_node
     still publishes its topics: /clock every clock_period s of sim time (0: every step), the
     observation and tf with it, at most 20 times a wall second, at every episode end and where
     each call ends. A 300-step call of solve.launch then takes 1.8-3.7x the same steps
     in-process on the loaded 2-core machine, against 16-43x as two processes
     (bench/skills_ros.sh, numbers in src/mlps_skills/README.md). Peers in other processes (clients, hps_node, rosbag, rviz)
     connect over TCP as before; a collector or a second skill_server elsewhere drives the same
     sim over its command topic.
     /clock: in lockstep every /clock message wakes every node on sim time (clients and rosout
     included), which costs more than the step: clock_period:=0.5 publishes it at most every
     0.5 s of sim time (other nodes' clocks lag the observations' stamps by less than that),
     use_sim_time:=false publish_clock:=false not at all, when nobody needs sim time.
     Failures: the sim and skill_server share one process, so a crash of either (MuJoCo, a
     skill) takes both and the manager, which is required: the launch ends. sim_respawn:=true
     (solve.launch) loads the sim nodelet again when its loader exits (rosnode kill /sim, or an
     unload): the call running then ends ABORTED ("sim_node /sim went away"), the next one runs
     on the new sim. -->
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
  <arg name="robot_config" default=""
       doc="override the sim config's robot/config_file, e.g. config/robots/ant.yaml; empty: keep"/>
  <arg name="family_config" default=""
       doc="override the sim config's family/config_file; empty: keep it"/>
  <arg name="sim_respawn" default="false"
       doc="true: load the sim nodelet again when its loader exits; false: the launch ends then"/>
  <arg name="mode" default="lockstep" doc="lockstep or realtime, for both nodelets"/>
  <arg name="sim" default="sim" doc="sim nodelet's name (namespace /&lt;sim&gt;)"/>
  <arg name="use_sim_time" default="true"
       doc="set /use_sim_time: true, nodes follow the sim's /clock; false, wall time"/>
  <arg name="publish_clock" default="true"
       doc="sim publishes /clock (false only with use_sim_time:=false)"/>
  <arg name="clock_period" default="0.0" doc="sim s between /clock messages; 0: every step"/>
  <arg name="manager" default="skills_manager" doc="nodelet manager's node name"/>
  <arg name="action_ns" default="" doc="skill_server's action namespace; empty: the config's"/>
  <arg name="colocate" default="true"
       doc="true: skill_server steps the sim nodelet by function calls; false: by its topics"/>
  <arg name="num_worker_threads" default="2"
       doc="manager worker threads: actions and services only (sim and obs loop have own)"/>
  <arg name="output" default="screen" doc="the nodes' output: screen or log"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <node name="$(arg manager)" pkg="nodelet" type="nodelet" args="manager" output="$(arg output)"
        required="true">
    <param name="num_worker_threads" value="$(arg num_worker_threads)"/>
  </node>
  <node name="$(arg sim)" pkg="nodelet" type="nodelet" args="load mlps_sim/SimNodelet $(arg manager)"
        output="$(arg output)" required="$(eval not sim_respawn)" respawn="$(arg sim_respawn)"
        respawn_delay="1.0">
    <rosparam command="load" file="$(arg sim_config)"/>
    <param name="rosparam_file" value="$(arg sim_config)"/>
    <param name="config_dir" value="$(arg sim_config_dir)"/>
    <param if="$(eval robot != '')" name="robot/name" value="$(arg robot)"/>
    <param if="$(eval family != '')" name="family/name" value="$(arg family)"/>
    <param if="$(eval robot_config != '')" name="robot/config_file" value="$(arg robot_config)"/>
    <param if="$(eval family_config != '')" name="family/config_file" value="$(arg family_config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="publish_clock" value="$(arg publish_clock)"/>
    <param name="clock_period" value="$(arg clock_period)"/>
  </node>
  <node name="skill_server" pkg="nodelet" type="nodelet"
        args="load mlps_skills/SkillServerNodelet $(arg manager)" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="rosparam_file" value="$(arg config)"/>
    <param name="sim" value="/$(arg sim)"/>
    <param if="$(eval action_ns != '')" name="action_ns" value="$(arg action_ns)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="colocate" value="$(arg colocate)"/>
    <param name="config_dir" value="$(find mlps_bringup)/config/skills_server"/>
    <param if="$(eval skill_dir != '')" name="skill_dir" value="$(arg skill_dir)"/>
    <rosparam if="$(eval skill_order != '')" param="skill_order" subst_value="true">$(arg skill_order)</rosparam>
  </node>
</launch>
