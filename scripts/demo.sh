#!/usr/bin/env bash
# The demo of `make demo`: launches sim_node on the point robot with the scripted doorway
# controller (launch/demo.launch, headless) on a private roscore port, prints the controller's
# progress and result, and exits 0 only if the robot reached the goal through the door.
# Needs a sourced devel/setup.bash. Extra arguments go to roslaunch (e.g. mode:=realtime).
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
# Loopback only: a machine whose hostname does not resolve must still run the graph.
[ -n "${ROS_IP:-}" ] || export ROS_HOSTNAME=${ROS_HOSTNAME:-127.0.0.1}
log=$(mktemp /tmp/mlps_demo.XXXXXX.log)
trap 'rm -f "$log"' EXIT
echo "demo: roslaunch launch/demo.launch (roscore on port $port)"
# The controller is required: when it exits, roslaunch shuts everything down.
timeout -s INT 180 roslaunch -p "$port" "$here/launch/demo.launch" "$@" 2>&1 | tee "$log" |
  grep --line-buffered -E "doorway_controller:|sim_node:|ERROR|FATAL|Error"
result=$(grep -E "doorway_controller: RESULT" "$log" | tail -n 1)
if [ -z "$result" ]; then
  echo "demo: FAILED (the controller printed no result; last lines of the launch:)"
  tail -n 20 "$log"
  exit 1
fi
echo "demo: ${result#*RESULT }"
[[ "$result" == *"RESULT SUCCESS"* ]]
