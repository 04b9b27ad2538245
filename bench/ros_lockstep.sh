#!/usr/bin/env bash
# ros.lockstep_steps_per_s: starts a private roscore and a lockstep sim_node (point robot, goal
# family, horizon raised so that no episode ends), then runs ros_lockstep_client, which prints
# the BENCH lines (round trips/s and the same env stepped in-process as the baseline).
# Needs a sourced devel/setup.bash. STEPS=N overrides the number of round trips.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
client=$(catkin_find --first-only mlps_sim ros_lockstep_client 2>/dev/null)
node=$(catkin_find --first-only mlps_sim sim_node 2>/dev/null)
if [ -z "$client" ] || [ -z "$node" ]; then
  echo "ros_lockstep.sh: ros_lockstep_client / sim_node not built (source devel/setup.bash)"; exit 1
fi
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
# Loopback only: a machine whose hostname does not resolve must still run the graph.
[ -n "${ROS_IP:-}" ] || export ROS_HOSTNAME=${ROS_HOSTNAME:-127.0.0.1}
config="$here/config/sim/point_goal.yaml"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
roscore -p "$port" > /dev/null 2>&1 &
pids+=($!)
for _ in $(seq 100); do rosparam list > /dev/null 2>&1 && break; sleep 0.1; done
# As deployed: sim time on, so every node also handles /clock.
rosparam set /use_sim_time true
rosparam load "$config" /sim_bench
rosparam set /sim_bench/config_dir "$(dirname "$config")"
rosparam set /sim_bench/family/config/horizon 1000000
rosparam set /sim_bench/marker_rate 0.0
log=$(mktemp /tmp/ros_lockstep.XXXXXX.log)
"$node" __name:=sim_bench > "$log" 2>&1 &
pids+=($!)
"$client" /sim_bench "${STEPS:-20000}" "$config"
status=$?
[ $status -eq 0 ] || { echo "ros_lockstep.sh: client failed; sim_node said:"; cat "$log"; }
rm -f "$log"
exit $status
