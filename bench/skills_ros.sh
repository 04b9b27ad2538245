#!/usr/bin/env bash
# skills.ros_call_overhead_ratio, skills.calls_per_s: a lockstep sim_node (point robot, goal
# family, no episode end) and skill_server serving a synthetic 2 x 300 artifact
# (mlps_make_artifact), driven by skills_ros_client, which prints the BENCH lines (the
# in-process baseline is measured interleaved with the ROS calls, in the same client run).
# Three graphs, one after the other, each with a private roscore:
#   - two processes (the executables, TCPROS between them): the plain BENCH names;
#   - one nodelet manager with mlps_sim/SimNodelet and mlps_skills/SkillServerNodelet
#     (as src/mlps_bringup/launch/skills_inprocess.launch; skill_server steps the co-located sim
#     by function calls, mlps_sim/colocated_sim.h): the same names with _nodelet appended;
#     COLOCATE=0 makes that skill_server use the topics (messages passed by shared pointer);
#   - the shipped launch itself: `roslaunch mlps_bringup solve.launch` (what `make demo` runs:
#     sim + skill_server in one nodelet manager, hps_node on its own subscribed to the sim's
#     topics, sim time, its clock_period), on its course with a horizon long enough for the
#     bench, calling its `goal` skill (artifacts/point/goal) with z = 0 for 300 steps: names with
#     _shipped appended. SHIPPED_ARGS="colocate:=false" (or clock_period:=0, ...) passes
#     arguments to it. Skipped with ROBOT_CONFIG.
# INPROCESS=0 runs only the first, INPROCESS=1 only the second, SHIPPED=1 only the third (and
# SHIPPED=0 leaves it out). ROBOT_CONFIG=<sim yaml>
# switches the env (e.g. config/sim/ant_goal.yaml). USE_SIM_TIME=false runs the graphs on wall
# time: in lockstep sim_node publishes /clock every step, which wakes every node on sim time
# (about half of a call's time on a loaded 2-core machine); CLOCK_PERIOD=<sim s> keeps sim time
# but publishes /clock at most that often (sim_node's ~clock_period). Needs a sourced
# devel/setup.bash.
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
find_exe() { catkin_find --first-only "$1" "$2" 2>/dev/null; }
client=$(find_exe mlps_skills skills_ros_client); server=$(find_exe mlps_skills skill_server)
node=$(find_exe mlps_sim sim_node); make_art=$(find_exe mlps_skills mlps_make_artifact)
nodelet=$(find_exe nodelet nodelet)
if [ -z "$client" ] || [ -z "$server" ] || [ -z "$node" ] || [ -z "$make_art" ] || [ -z "$nodelet" ]; then
  echo "skills_ros.sh: skills_ros_client / skill_server / sim_node / mlps_make_artifact / nodelet not built"; exit 1
fi
source "$here/bench/lib_roscore.sh"
config=${ROBOT_CONFIG:-$here/config/sim/point_goal.yaml}
tmp=$(mktemp -d /tmp/skills_ros.XXXXXX)
bench_remove_on_exit "$tmp"
mkdir -p "$tmp/skills"
"$make_art" --sim-config "$config" --out "$tmp/skills/push" --name push --hidden 295 --layers 2 \
  --duration 100000 > /dev/null || exit 1

# run_graph tcp|nodelet: starts roscore and the graph, runs the client, stops the graph.
run_graph() {
  local kind=$1 suffix=$2 pids=() status
  roscore_start || return 1
  rosparam set /use_sim_time "${USE_SIM_TIME:-true}"  # as deployed: sim time on
  rosparam load "$config" /sim_bench
  rosparam set /sim_bench/config_dir "$(dirname "$config")"
  rosparam set /sim_bench/family/config/horizon 1000000
  rosparam set /sim_bench/marker_rate 0.0
  rosparam set /sim_bench/clock_period "${CLOCK_PERIOD:-0.0}"
  local server_args=(__name:=skill_bench _sim:=/sim_bench _action_ns:=/skills_bench
                     _skill_dir:="$tmp/skills" _feedback_every:=10 _reload_period:=0)
  if [ "$kind" = tcp ]; then
    "$node" __name:=sim_bench > "$tmp/sim.log" 2>&1 & pids+=($!)
    "$server" "${server_args[@]}" > "$tmp/server.log" 2>&1 & pids+=($!)
  else
    "$nodelet" manager __name:=bench_manager _num_worker_threads:=2 > "$tmp/manager.log" 2>&1 & pids+=($!)
    "$nodelet" load mlps_sim/SimNodelet bench_manager __name:=sim_bench > "$tmp/sim.log" 2>&1 & pids+=($!)
    "$nodelet" load mlps_skills/SkillServerNodelet bench_manager "${server_args[@]}" \
      _colocate:="$([ "${COLOCATE:-1}" = 0 ] && echo false || echo true)" \
      > "$tmp/server.log" 2>&1 & pids+=($!)
  fi
  bench_track "${pids[@]}"
  "$client" /skills_bench/push /sim_bench "$config" "$tmp/skills/push" "$suffix"
  status=$?
  [ $status -eq 0 ] || { echo "skills_ros.sh: client failed ($kind graph)"; tail -20 "$tmp"/*.log; }
  kill -INT "${pids[@]}" 2>/dev/null  # SIGINT: roscpp nodes unregister from the master
  wait "${pids[@]}" 2>/dev/null
  return $status
}

# run_shipped: roscore, solve.launch (sim config: the shipped one with 100000 steps per barrier),
# the client against /skills/goal, then the launch is stopped.
run_shipped() {
  local share launch_pid status sim_yaml=$tmp/shipped_sim.yaml
  share=$(rospack find mlps_bringup) || return 1
  /usr/bin/python3 - "$share/config/hps/solve/point_course_10b3c_one_coin_sim.yaml" "$sim_yaml" <<'PY' || return 1
import sys, yaml
cfg = yaml.safe_load(open(sys.argv[1]))
cfg["family"].setdefault("config", {})["steps_per_barrier"] = 100000  # no episode end
cfg["marker_rate"] = 0.0
yaml.safe_dump(cfg, open(sys.argv[2], "w"))
PY
  roscore_start || return 1
  # shellcheck disable=SC2086  # SHIPPED_ARGS: several roslaunch arguments
  roslaunch mlps_bringup solve.launch output:=log sim_config:="$sim_yaml" \
    sim_config_dir:="$share/config/sim" ${SHIPPED_ARGS:-} > "$tmp/shipped.log" 2>&1 &
  launch_pid=$!
  bench_track $launch_pid
  # The client's in-process baseline reads the same file: its relative config_files resolve
  # against its own folder, so it sits in config/sim's place.
  sed "s|\.\./|$share/config/|" "$sim_yaml" > "$tmp/shipped_sim_client.yaml"
  "$client" /skills/goal /sim "$tmp/shipped_sim_client.yaml" "$share/artifacts/point/goal" _shipped
  status=$?
  [ $status -eq 0 ] || { echo "skills_ros.sh: client failed (shipped graph)"; tail -20 "$tmp/shipped.log"; }
  kill -INT $launch_pid 2>/dev/null
  wait $launch_pid 2>/dev/null
  return $status
}

status=0
if [ "${INPROCESS:-}" != 1 ] && [ "${SHIPPED:-}" != 1 ]; then run_graph tcp "" || status=1; fi
if [ "${INPROCESS:-}" != 0 ] && [ "${SHIPPED:-}" != 1 ]; then run_graph nodelet _nodelet || status=1; fi
if [ -z "${INPROCESS:-}" ] && [ -z "${ROBOT_CONFIG:-}" ] && [ "${SHIPPED:-}" != 0 ]; then
  run_shipped || status=1
fi
exit $status
