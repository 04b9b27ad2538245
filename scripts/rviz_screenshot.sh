#!/usr/bin/env bash
# A screenshot of rviz after a solve: starts Xvfb on a free display, launches mlps_bringup's
# solve.launch with headless:=false (rviz with the package's config) on a private roscore port,
# starts a solve once rviz listens, waits for its result and `SETTLE` more wall seconds
# (default 4), saves the screen as a PNG (ImageMagick's import) and stops everything it started. Needs a sourced devel/setup.bash or install/setup.bash.
#   scripts/rviz_screenshot.sh docs/figures/rviz_course.png
#   DEMO=make_coffee_scripted scripts/rviz_screenshot.sh docs/figures/rviz_make_coffee.png
# DEMO picks the solve as scripts/demo.sh does (10b3c or make_coffee_scripted here); extra
# arguments go to roslaunch.
set -uo pipefail
out=${1:?usage: rviz_screenshot.sh OUT.png [roslaunch args]}
shift
here=$(cd "$(dirname "$0")/.." && pwd)
for tool in Xvfb import rviz roslaunch; do
  command -v "$tool" >/dev/null || { echo "rviz_screenshot: $tool not found (.ci/debian-packages.txt)" >&2; exit 2; }
done
share=$(rospack find mlps_bringup) || { echo "rviz_screenshot: source devel/setup.bash" >&2; exit 2; }
case "${DEMO:-10b3c}" in
  10b3c) solve=("rviz_config:=$share/rviz/solve_course.rviz") ;;
  make_coffee_scripted) solve=("artifact:=$share/artifacts/hps/gripper_make_coffee_scripted_layout1"
                               "skill_config:=$share/config/hps/solve/gripper_make_coffee_scripted_skills.yaml"
                               "sim_config:=$share/config/hps/solve/gripper_make_coffee_layout1_sim.yaml"
                               "max_decisions:=5" "rviz_config:=$share/rviz/make_coffee.rviz"
                               "marker_scale:=0.05") ;;
  *) echo "rviz_screenshot: DEMO must be 10b3c or make_coffee_scripted, not '$DEMO'" >&2; exit 2 ;;
esac
settle=${SETTLE:-4}
size=${SIZE:-1280x800}

# A free display: the first :N from 90 on with neither a lock file nor a socket.
display=90
while [ -e /tmp/.X$display-lock ] || [ -e /tmp/.X11-unix/X$display ]; do display=$((display + 1)); done
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export DISPLAY=:$display LIBGL_ALWAYS_SOFTWARE=1
source "$here/scripts/lib/compute_env.sh"
log=$(mktemp /tmp/mlps_rviz_shot.XXXXXX.log)
xvfb_pid="" launch_pid="" client_pid="" result=""
stop() {
  [ -n "$client_pid" ] && kill "$client_pid" 2>/dev/null
  # roslaunch ends its nodes on SIGINT; then the X server.
  if [ -n "$launch_pid" ] && kill -0 "$launch_pid" 2>/dev/null; then
    kill -INT "$launch_pid"
    for _ in $(seq 100); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$launch_pid" 2>/dev/null && kill -KILL "$launch_pid"
  fi
  if [ -n "$xvfb_pid" ]; then
    kill "$xvfb_pid" 2>/dev/null
    wait "$xvfb_pid" 2>/dev/null
  fi
  rm -f "$log" "$result"
}
trap stop EXIT

Xvfb ":$display" -screen 0 "${size}x24" -nolisten tcp >/dev/null 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do [ -e /tmp/.X11-unix/X$display ] && break; sleep 0.1; done
[ -e /tmp/.X11-unix/X$display ] || { echo "rviz_screenshot: Xvfb did not start on :$display" >&2; exit 1; }

# hps_node serves /hps_node/solve; the solve starts once rviz subscribes to the scene and the
# decisions, so that it draws every marker, and the picture is taken after the solve's result
# (the whole path and every decision's label; the nodes stay up until the script stops them).
roslaunch -p "$port" mlps_bringup solve.launch headless:=false output:=screen "${solve[@]}" "$@" \
  >"$log" 2>&1 &
launch_pid=$!
subscribed() {  # rviz is among the subscribers of topic $1
  rostopic info "$1" 2>/dev/null | sed -n '/^Subscribers:/,$p' | grep -q '/rviz'
}
wait_until() {  # wait_until SECONDS WHAT COMMAND...: polls COMMAND; fails with WHAT
  local limit=$((SECONDS + $1)) what=$2
  shift 2
  until "$@"; do
    if ! kill -0 "$launch_pid" 2>/dev/null || [ $SECONDS -gt $limit ]; then
      echo "rviz_screenshot: $what; last lines of the launch:" >&2
      tail -n 20 "$log" >&2
      return 1
    fi
    sleep 0.5
  done
}
# (The nodes' own output reaches the log only in blocks: stdout to a file is buffered.)
ready() { subscribed /sim/scene && subscribed /hps_node/markers; }
wait_until 180 "rviz did not subscribe to /sim/scene and /hps_node/markers" ready || exit 1
result=$(mktemp /tmp/mlps_rviz_shot.XXXXXX.result)
/usr/bin/python3 "$here/scripts/solve_once.py" >"$result" 2>>"$log" &
client_pid=$!
solved() { [ -s "$result" ]; }
wait_until 300 "the solve did not end" solved || exit 1
sleep "$settle"  # rviz redraws at its frame rate (10 Hz in the config; slower in software GL)
mkdir -p "$(dirname "$out")"
import -display ":$display" -window root "$out" || exit 1
echo "rviz_screenshot: $out ($(identify -format '%wx%h' "$out")); $(cat "$result")"
