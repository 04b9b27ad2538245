<!-- Records sim_node's Transition stream(s) with rosbag, for trainer_node's `bags` parameter:
       roslaunch mlps_bringup record.launch bag:=/tmp/point_goal.bag
     Any Transition topic can be listed (e.g. "/actor0/sim/transition /actor1/sim/transition").
     Start it next to sim.launch (or train_distributed.launch) and a collector. hps_node's
     decisions for hps_trainer_node's `bags` the same way (solve.launch record:=true):
       roslaunch mlps_bringup record.launch bag:=/tmp/decisions.bag topics:=/hps_node/transition
     docs/ros_training_loop.md has both loops. -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>  <!-- loopback unless ROS_IP says otherwise -->
  <!-- Debian's rosbag: its XML-RPC server on loopback too (src/mlps_skills/README.md, "Network exposure") -->
  <env name="LD_PRELOAD" value="libmlps_loopback_bind.so $(optenv LD_PRELOAD)"/>
  <arg name="bag" default="/tmp/mlps_transitions.bag" doc="bag file to write (rosbag record -O)"/>
  <arg name="topics" default="/sim/transition"
       doc="topics to record, space-separated (default: sim.launch's sim_node; /hps_node/transition for HPS)"/>
  <arg name="output" default="log" doc="rosbag's output: log or screen"/>
  <node name="$(anon record_transitions)" pkg="rosbag" type="record" output="$(arg output)"
        args="--tcpnodelay -O $(arg bag) $(arg topics)"/>
</launch>
