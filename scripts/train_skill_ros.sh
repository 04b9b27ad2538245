#!/bin/bash
# Trains the point robot's goal skill through the ROS path: two sim_node + collector pairs and one
# trainer_node, separate processes (launch/train_distributed.launch on a roscore of its own, on a
# free port), with the budget of the in-process `mlps_train --config config/skills/point_goal.yaml
# --profile fast`, then meta-tests the artifact as scripts/train_point_skills.sh's runs are
# meta-tested (mlps_eval). Prints the wall time of the training and of the meta-test.
# Usage: [TINY=1] [ROUNDS=N] [UNPACED=1] [SEED=S] scripts/train_skill_ros.sh OUT_DIR
#   OUT_DIR/goal         the artifact (trainer_node's <out_dir>/<skill name>), OUT_DIR/checkpoint
#   OUT_DIR/launch.log   roslaunch's output, OUT_DIR/ros_log/ the nodes' logs (trainer*.log: rounds)
#   OUT_DIR/meta_test.txt  mlps_eval's report
# Budget (profile fast -> trainer_node / collectors): train_tasks 16 -> 2 actors x 8 task ids;
# initial_steps 300 -> min_transitions_per_task 300; train_steps 300 -> updates_per_round 300;
# iterations 80 (ROUNDS overrides) -> max_rounds; steps_prior / steps_extra_posterior 150 / 150 per
# task visit -> the same per collector visit; tasks_per_iteration 2 -> each of the 2 collectors
# visits one task per round (visits_per_artifact 1) and each round waits for those 600 new
# transitions (new_transitions_per_round), the artifact written every round. Not the same:
# in-process an iteration collects, then trains; here round 1 trains on the initial data alone.
# UNPACED=1: the collectors run at the sims' pace instead, artifact every 10 rounds (the first
# version of this loop). TINY=1: 2 rounds of 20 updates from 150 transitions per task (a check
# of the path, seconds).
set -euo pipefail
[ $# -eq 1 ] || { sed -n '2,21p' "$0" >&2; exit 2; }
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
OUT=$(realpath -m "$1")
[ -f devel/setup.bash ] || { echo "build first (make build): devel/setup.bash missing" >&2; exit 1; }
set +u; source devel/setup.bash; set -u  # ROS's setup scripts read unset variables
ROUNDS=${ROUNDS:-80} UPDATES=300 MIN_PER_TASK=300 EVERY=1 VISITS=1 NEW=600
if [ -n "${TINY:-}" ]; then ROUNDS=2 UPDATES=20 MIN_PER_TASK=150; fi
if [ -n "${UNPACED:-}" ]; then EVERY=10 VISITS=0 NEW=0; fi
mkdir -p "$OUT"
SKILL_CONFIG=$PWD/config/skills/point_goal.yaml
if [ -n "${SEED:-}" ]; then  # the same config with another training seed (mlps_train --seed)
  SKILL_CONFIG=$OUT/point_goal_seed$SEED.yaml
  printf 'base: %s\nmlps:\n  seed: %d\n' "$PWD/config/skills/point_goal.yaml" "$SEED" > "$SKILL_CONFIG"
fi
PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_IP=127.0.0.1 ROS_LOG_DIR="$OUT/ros_log"
echo "== train_distributed.launch (roscore on port $PORT): $ROUNDS rounds x $UPDATES updates -> $OUT"
start=$(date +%s.%N)
# The trainer is required="true": the launch ends when it exits after max_rounds.
roslaunch -p "$PORT" mlps_bringup train_distributed.launch output:=log out_dir:="$OUT" \
  skill_config:="$SKILL_CONFIG" profile:=fast skill_name:=goal \
  tasks_per_actor:=8 steps_prior:=150 steps_extra_posterior:=150 max_rounds:="$ROUNDS" \
  updates_per_round:="$UPDATES" min_transitions_per_task:="$MIN_PER_TASK" \
  artifact_every:="$EVERY" visits_per_artifact:="$VISITS" new_transitions_per_round:="$NEW" \
  > "$OUT/launch.log" 2>&1 || true
train_s=$(python3 -c "import time; print('%.1f' % (time.time() - $start))")
[ -f "$OUT/goal/skill.yaml" ] || { echo "no artifact in $OUT/goal: see $OUT/launch.log" >&2; exit 1; }
start=$(date +%s.%N)
devel/lib/mlps_skills/mlps_eval --artifact "$OUT/goal" > "$OUT/meta_test.txt"
eval_s=$(python3 -c "import time; print('%.1f' % (time.time() - $start))")
cat "$OUT/meta_test.txt"
echo "ROS path: training $train_s s wall ($ROUNDS rounds), meta-test $eval_s s; $OUT/goal"
