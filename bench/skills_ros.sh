#!/usr/bin/env bash
# skills.ros_call_overhead_ratio, skills.calls_per_s: starts a private roscore, a lockstep
# sim_node (point robot, goal family, no episode end) and skill_server serving a synthetic
# 2 x 300 artifact (mlps_make_artifact), then runs skills_ros_client, which prints the BENCH
# lines (the in-process baseline is measured in the same run). ROBOT_CONFIG=<sim yaml> switches
# the env (e.g. config/sim/ant_goal.yaml). USE_SIM_TIME=false runs the graph on wall time: in
# lockstep sim_node publishes /clock every step, which wakes every node (about half of a call's
# time on a loaded 2-core machine). Needs a sourced devel/setup.bash.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
find_exe() { catkin_find --first-only "$1" "$2" 2>/dev/null; }
client=$(find_exe mlps_skills skills_ros_client); server=$(find_exe mlps_skills skill_server)
node=$(find_exe mlps_sim sim_node); make_art=$(find_exe mlps_skills mlps_make_artifact)
if [ -z "$client" ] || [ -z "$server" ] || [ -z "$node" ] || [ -z "$make_art" ]; then
  echo "skills_ros.sh: skills_ros_client / skill_server / sim_node / mlps_make_artifact not built"; exit 1
fi
source "$here/bench/lib_roscore.sh"
config=${ROBOT_CONFIG:-$here/config/sim/point_goal.yaml}
tmp=$(mktemp -d /tmp/skills_ros.XXXXXX)
bench_remove_on_exit "$tmp"
mkdir -p "$tmp/skills"
"$make_art" --sim-config "$config" --out "$tmp/skills/push" --name push --hidden 295 --layers 2 \
  --duration 100000 > /dev/null || exit 1
roscore_start || exit 1
rosparam set /use_sim_time "${USE_SIM_TIME:-true}"  # as deployed: sim time on
rosparam load "$config" /sim_bench
rosparam set /sim_bench/config_dir "$(dirname "$config")"
rosparam set /sim_bench/family/config/horizon 1000000
rosparam set /sim_bench/marker_rate 0.0
"$node" __name:=sim_bench > "$tmp/sim.log" 2>&1 &
bench_track $!
"$server" __name:=skill_bench _sim:=/sim_bench _action_ns:=/skills_bench _skill_dir:="$tmp/skills" \
  _feedback_every:=10 _reload_period:=0 > "$tmp/server.log" 2>&1 &
bench_track $!
"$client" /skills_bench/push /sim_bench "$config" "$tmp/skills/push"
status=$?
[ $status -eq 0 ] || { echo "skills_ros.sh: client failed"; tail -20 "$tmp/sim.log" "$tmp/server.log"; }
exit $status
