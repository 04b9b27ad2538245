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
source "$here/bench/lib_roscore.sh"
config="$here/config/sim/point_goal.yaml"
roscore_start || exit 1
# As deployed: sim time on, so every node also handles /clock.
rosparam set /use_sim_time true
rosparam load "$config" /sim_bench
rosparam set /sim_bench/config_dir "$(dirname "$config")"
rosparam set /sim_bench/family/config/horizon 1000000
rosparam set /sim_bench/marker_rate 0.0
log=$(mktemp /tmp/ros_lockstep.XXXXXX.log)
bench_remove_on_exit "$log"
"$node" __name:=sim_bench > "$log" 2>&1 &
bench_track $!
"$client" /sim_bench "${STEPS:-20000}" "$config"
status=$?
[ $status -eq 0 ] || { echo "ros_lockstep.sh: client failed; sim_node said:"; cat "$log"; }
exit $status
