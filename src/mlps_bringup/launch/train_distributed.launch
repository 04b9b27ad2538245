<!-- Actor-learner MLPS training on one machine: two actors (sim_node + collector, in the
     namespaces /actor0 and /actor1, splitting the task ids) feeding one trainer_node, which
     writes <out_dir>/<skill name> (the artifact) and checkpoint/ every artifact_every rounds;
     the collectors act with that artifact as soon as it exists (hot reload).
     Multi-machine: src/mlps_skills/README.md ("Scale-out"); machine="..." attributes or one
     launch per machine with the same ROS_MASTER_URI. -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>  <!-- loopback unless ROS_IP says otherwise -->
  <arg name="sim_config" default="$(find mlps_bringup)/config/sim/point_goal.yaml"
       doc="sim config YAML of both actors' sim_nodes"/>
  <arg name="skill_config" default="$(find mlps_bringup)/config/skills_server/trainer_point_goal.yaml"
       doc="trainer_node's skill config; its mlps.train_tasks must be 2 x tasks_per_actor"/>
  <arg name="robot" default="" doc="robot/name override for both sims; empty: sim_config's"/>
  <arg name="family" default="" doc="family/name override for both sims; empty: sim_config's"/>
  <arg name="out_dir" default="/tmp/mlps_distributed"
       doc="trainer's output dir: the artifact (a folder named after the skill) and checkpoint/"/>
  <arg name="tasks_per_actor" default="2"
       doc="task ids per actor (actor0: 0..n-1, actor1: n..2n-1)"/>
  <!-- Per task visit (PEARL), in this order and in whole episodes: -->
  <arg name="steps_prior" default="400" doc="steps per task visit with z from the prior"/>
  <arg name="steps_posterior" default="0"
       doc="steps per task visit with z from the posterior, kept as context"/>
  <arg name="steps_extra_posterior" default="400"
       doc="steps per task visit with z from the posterior, not kept"/>
  <arg name="rounds" default="0" doc="collector passes over its tasks; 0: forever"/>
  <arg name="max_rounds" default="0"
       doc="trainer rounds, then it stops and ends the launch; 0: until shutdown"/>
  <arg name="skill_name" default="point_goal"
       doc="the skill's name in skill_config (the artifact folder the collectors act with)"/>
  <arg name="profile" default="" doc="a profile of skill_config; empty: the file's settings"/>
  <arg name="updates_per_round" default="100" doc="trainer_node: gradient steps per round"/>
  <arg name="min_transitions_per_task" default="200"
       doc="trainer_node: transitions every task needs before the first round"/>
  <arg name="artifact_every" default="1" doc="trainer_node: rounds between artifact writes"/>
  <arg name="visits_per_artifact" default="0"
       doc="collectors: task visits per new artifact after the first pass (0: unpaced)"/>
  <arg name="new_transitions_per_round" default="0"
       doc="trainer_node: fresh transitions each round after the first waits for (0: none)"/>
  <arg name="output" default="screen" doc="the nodes' output: screen or log"/>
  <param name="/use_sim_time" value="false"/>  <!-- two sims: each keeps its own clock topic off -->

  <group ns="actor0">
    <include file="$(dirname)/sim.launch">
      <arg name="config" value="$(arg sim_config)"/>
      <arg name="robot" value="$(arg robot)"/>
      <arg name="family" value="$(arg family)"/>
      <arg name="use_sim_time" value="false"/>
      <arg name="output" value="$(arg output)"/>
    </include>
    <param name="sim/publish_clock" value="false"/>
    <param name="sim/marker_rate" value="0.0"/>
    <node name="collector" pkg="mlps_skills" type="collector" output="$(arg output)">
      <param name="sim" value="sim"/>
      <param name="tasks" value="$(arg tasks_per_actor)"/>
      <param name="first_task" value="0"/>
      <param name="steps_prior" value="$(arg steps_prior)"/>
      <param name="steps_posterior" value="$(arg steps_posterior)"/>
      <param name="steps_extra_posterior" value="$(arg steps_extra_posterior)"/>
      <param name="rounds" value="$(arg rounds)"/>
      <param name="seed" value="1"/>
      <param name="artifact" value="$(arg out_dir)/$(arg skill_name)"/>
      <param name="visits_per_artifact" value="$(arg visits_per_artifact)"/>
    </node>
  </group>
  <group ns="actor1">
    <include file="$(dirname)/sim.launch">
      <arg name="config" value="$(arg sim_config)"/>
      <arg name="robot" value="$(arg robot)"/>
      <arg name="family" value="$(arg family)"/>
      <arg name="use_sim_time" value="false"/>
      <arg name="output" value="$(arg output)"/>
    </include>
    <param name="sim/publish_clock" value="false"/>
    <param name="sim/marker_rate" value="0.0"/>
    <node name="collector" pkg="mlps_skills" type="collector" output="$(arg output)">
      <param name="sim" value="sim"/>
      <param name="tasks" value="$(arg tasks_per_actor)"/>
      <param name="first_task" value="$(arg tasks_per_actor)"/>
      <param name="steps_prior" value="$(arg steps_prior)"/>
      <param name="steps_posterior" value="$(arg steps_posterior)"/>
      <param name="steps_extra_posterior" value="$(arg steps_extra_posterior)"/>
      <param name="rounds" value="$(arg rounds)"/>
      <param name="seed" value="2"/>
      <param name="artifact" value="$(arg out_dir)/$(arg skill_name)"/>
      <param name="visits_per_artifact" value="$(arg visits_per_artifact)"/>
    </node>
  </group>
  <node name="trainer" pkg="mlps_skills" type="trainer_node" output="$(arg output)" required="true">
    <param name="skill_config" value="$(arg skill_config)"/>
    <rosparam param="topics">[/actor0/sim/transition, /actor1/sim/transition]</rosparam>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="max_rounds" value="$(arg max_rounds)"/>
    <param name="profile" value="$(arg profile)"/>
    <param name="updates_per_round" value="$(arg updates_per_round)"/>
    <param name="min_transitions_per_task" value="$(arg min_transitions_per_task)"/>
    <param name="artifact_every" value="$(arg artifact_every)"/>
    <param name="new_transitions_per_round" value="$(arg new_transitions_per_round)"/>
  </node>
</launch>
