#!/usr/bin/env bash
# The demo of `make demo`: launches mlps_bringup's solve.launch headless on a private roscore port:
# sim_node (point robot, the paper's obstacle course 10b-3c, whose coin barriers are
# gather-one-coin), skill_server (the shipped MLPS skills, artifacts/point/) and hps_node (the
# shipped HPS policy trained over them, artifacts/hps/point_course_10b3c_one_coin_learned_epsgreedy_h20_g90)
# as separate ROS nodes. Prints each high-level decision (skill, z, Q, outcome) and the result,
# and exits 0 only if the course was solved. Needs a sourced devel/setup.bash or
# install/setup.bash (the launch, configs and artifacts come from `rospack find mlps_bringup`).
# Extra arguments go to roslaunch (e.g. headless:=false for rviz). DEMO=15b4c runs the paper's 15b-4c (box barriers
# added) with the 15b-4c policy and its skills (box_gentle with 500-step calls; artifacts/hps/
# point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle, success 0.95
# in hps_eval, so about 1 run in 20 fails); DEMO=10b3c_two_coin runs our two-coin variant of
# the course (artifacts/hps/point_course_10b3c_learned_epsgreedy_h20); DEMO=10b3c_scripted that
# one over the scripted course skills (artifacts/hps/point_course_10b3c_scripted); DEMO=2b the 2-barrier course with the rostest's
# fixture artifact; DEMO=2b_learned the 2-barrier course with the
# shipped MLPS skills and the HPS policy trained over them (artifacts/hps/point_course_2b_learned);
# DEMO=make_coffee_scripted the gripper making coffee (push, button, return, reach, pull; layout 1)
# over the scripted coffee skills (artifacts/hps/gripper_make_coffee_scripted_layout1);
# DEMO=make_coffee the same over learned coffee skills (the push, a pilot policy, the chain button,
# return and reach; the pull scripted), 5 calls, layout 3 (artifacts/hps/gripper_make_coffee_learned_layout3;
# docs/experiments/coffee_skills.md).
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port
# Loopback only: a machine whose hostname does not resolve must still run the graph.
[ -n "${ROS_IP:-}" ] || export ROS_HOSTNAME=${ROS_HOSTNAME:-127.0.0.1}
# ROS_IP=127.x also binds TCPROS and every rospy server to loopback (ROS_HOSTNAME alone does not).
export ROS_IP=${ROS_IP:-127.0.0.1}
source "$here/scripts/lib/compute_env.sh"
share=$(rospack find mlps_bringup) || { echo "demo: mlps_bringup not found: source devel/setup.bash" >&2; exit 2; }
log=$(mktemp /tmp/mlps_demo.XXXXXX.log)
trap 'rm -f "$log"' EXIT
course=()
case "${DEMO:-10b3c}" in
  10b3c) course=("artifact:=$share/artifacts/hps/point_course_10b3c_one_coin_learned_epsgreedy_h20_g90"
                 "skill_config:=$share/config/hps/solve/point_course_learned_skills.yaml"
                 "sim_config:=$share/config/hps/solve/point_course_10b3c_one_coin_sim.yaml" "max_decisions:=10") ;;
  15b4c) course=("artifact:=$share/artifacts/hps/point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle"
                 "skill_config:=$share/config/hps/solve/point_course_15b4c_one_coin_skills.yaml"
                 "sim_config:=$share/config/hps/solve/point_course_15b4c_one_coin_sim.yaml" "max_decisions:=15") ;;
  10b3c_two_coin) course=("artifact:=$share/artifacts/hps/point_course_10b3c_learned_epsgreedy_h20"
                 "skill_config:=$share/config/hps/solve/point_course_learned_skills.yaml"
                 "sim_config:=$share/config/hps/solve/point_course_10b3c_sim.yaml" "max_decisions:=10") ;;
  10b3c_scripted) course=("artifact:=$share/artifacts/hps/point_course_10b3c_scripted"
                          "skill_config:=$share/config/hps/solve/point_course_2b_skills.yaml"
                          "sim_config:=$share/config/hps/solve/point_course_10b3c_sim.yaml" "max_decisions:=10") ;;
  2b_learned) course=("artifact:=$share/artifacts/hps/point_course_2b_learned"
                      "skill_config:=$share/config/hps/solve/point_course_learned_skills.yaml"
                      "sim_config:=$share/config/hps/solve/point_course_2b_sim.yaml" "max_decisions:=4") ;;
  2b) course=("artifact:=$(rospack find mlps_hps)/test/fixtures/point_course_2b_small"
              "skill_config:=$share/config/hps/solve/point_course_2b_skills.yaml"
              "sim_config:=$share/config/hps/solve/point_course_2b_sim.yaml" "max_decisions:=10") ;;
  make_coffee_scripted) course=("artifact:=$share/artifacts/hps/gripper_make_coffee_scripted_layout1"
                                "skill_config:=$share/config/hps/solve/gripper_make_coffee_scripted_skills.yaml"
                                "sim_config:=$share/config/hps/solve/gripper_make_coffee_layout1_sim.yaml" "max_decisions:=5"
                                "rviz_config:=$share/rviz/make_coffee.rviz" "marker_scale:=0.05") ;;
  make_coffee) course=("artifact:=$share/artifacts/hps/gripper_make_coffee_learned_layout3"
                       "skill_config:=$share/config/hps/solve/gripper_make_coffee_learned_skills.yaml"
                       "sim_config:=$share/config/hps/solve/gripper_make_coffee_layout3_sim.yaml" "max_decisions:=5"
                       "rviz_config:=$share/rviz/make_coffee.rviz" "marker_scale:=0.05") ;;
  *) echo "demo: DEMO must be 10b3c, 15b4c, 10b3c_two_coin, 10b3c_scripted, 2b, 2b_learned, make_coffee_scripted or make_coffee, not '$DEMO'" >&2; exit 2 ;;
esac
echo "demo: roslaunch mlps_bringup solve.launch solve_on_start:=true ${course[*]//$share\//} (roscore on port $port)"
# hps_node is required when solving on start: when it exits, roslaunch shuts everything down.
timeout -s INT 300 roslaunch -p "$port" mlps_bringup solve.launch solve_on_start:=true "${course[@]}" "$@" 2>&1 |
  tee "$log" | grep --line-buffered -E "hps_node: (step|solve|RESULT)|ERROR|FATAL|Error"
result=$(grep -E "hps_node: RESULT" "$log" | tail -n 1)
if [ -z "$result" ]; then
  echo "demo: FAILED (hps_node printed no result; last lines of the launch:)"
  tail -n 20 "$log"
  exit 1
fi
echo "demo: ${result#*RESULT }"
[[ "$result" == *"RESULT SUCCESS"* ]]
