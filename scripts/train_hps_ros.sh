#!/bin/bash
# Trains an HPS policy through the ROS path and evaluates it beside the in-process hps_train on
# the same experiment, seed and number of transitions. The graph (solve.launch train:=true
# explore:=true, on a roscore of its own on a free port): sim_node, skill_server (the shipped
# MLPS skills), hps_node exploring and recording its decisions on /hps_node/transition, and
# hps_trainer_node training on them live (hps_train's agent, replay and update schedule) and
# writing <OUT>/artifact every ARTIFACT_EVERY transitions, all separate processes;
# scripts/lib/hps_ros_driver.py sends the exploring solves and reloads hps_node with each new
# artifact. hps_node starts from the untrained policy of the experiment's seed (hps_train with one
# episode and no update: <OUT>/init). Not the same as in-process: hps_node explores with its
# policy from the start (hps_train acts uniformly for train.start_steps) and acts with a policy up
# to ARTIFACT_EVERY transitions old.
# Usage: [EXPERIMENT=config/hps/point_2b/learned.yaml] [SEED=S] [STEPS=3000] [ARTIFACT_EVERY=50]
#        [INPROCESS=0] scripts/train_hps_ros.sh OUT_DIR
#   SEED: the experiment's seed for every part (an overlay OUT_DIR/experiment.yaml); default its own
#   OUT_DIR/artifact           the policy (trainer's last write, at STEPS transitions)
#   OUT_DIR/eval20.txt, eval100_seed777.txt   hps_eval of it: 20 episodes, 100 of seed 777
#   OUT_DIR/inprocess/         hps_train of the same experiment, seed and steps, and its evals
#   OUT_DIR/wall.txt           wall s of each; OUT_DIR/launch.log, ros_log/, driver.log
set -euo pipefail
[ $# -eq 1 ] || { sed -n '2,21p' "$0" >&2; exit 2; }
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
OUT=$(realpath -m "$1")
EXPERIMENT=$(realpath "${EXPERIMENT:-config/hps/point_2b/learned.yaml}")
STEPS=${STEPS:-3000} EVERY=${ARTIFACT_EVERY:-50}
if [ -n "${SEED:-}" ]; then  # the trainer node reads a file: an overlay that sets the seed
  mkdir -p "$OUT"
  printf 'base: %s\nseed: %s\n' "$EXPERIMENT" "$SEED" > "$OUT/experiment.yaml"
  COURSE_DIR=$(basename "$(dirname "$EXPERIMENT")")
  EXPERIMENT=$OUT/experiment.yaml
fi
[ -f devel/setup.bash ] || { echo "build first (make build): devel/setup.bash missing" >&2; exit 1; }
set +u; source devel/setup.bash; set -u  # ROS's setup scripts read unset variables
BIN=devel/lib/mlps_hps
mkdir -p "$OUT"
now() { date +%s.%N; }
since() { python3 -c "import time; print('%.1f' % (time.time() - $1))"; }
evaluate() {  # ARTIFACT_DIR PREFIX
  "$BIN/hps_eval" --config "$EXPERIMENT" --artifact "$1" --episodes 20 > "$2eval20.txt"
  "$BIN/hps_eval" --config "$EXPERIMENT" --artifact "$1" --episodes 100 --seed 777 \
    > "$2eval100_seed777.txt"
}
# The sim and skill configs of the experiment's course (only the 2-barrier one so far).
case "${COURSE_DIR:-$(basename "$(dirname "$EXPERIMENT")")}" in
  point_2b) SIM=config/hps/solve/point_course_2b_sim.yaml MAXD=4 ;;
  *) echo "train_hps_ros: no sim config for $EXPERIMENT (known: config/hps/point_2b/*)" >&2; exit 2 ;;
esac
SKILLS=config/hps/solve/point_course_learned_skills.yaml

"$BIN/hps_train" --config "$EXPERIMENT" --out "$OUT/init" --set train.steps=1 --overwrite \
  > "$OUT/init.log" 2>&1
PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_IP=127.0.0.1 ROS_LOG_DIR="$OUT/ros_log"
echo "== solve.launch train:=true (roscore on port $PORT): $STEPS transitions -> $OUT/artifact"
start=$(now)
roslaunch -p "$PORT" mlps_bringup solve.launch output:=log train:=true explore:=true \
  artifact:="$OUT/init/artifact" experiment:="$EXPERIMENT" train_out:="$OUT" \
  artifact_every:="$EVERY" max_transitions:="$STEPS" sim_config:="$PWD/$SIM" \
  skill_config:="$PWD/$SKILLS" max_decisions:="$MAXD" > "$OUT/launch.log" 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null || true' EXIT
python3 scripts/lib/hps_ros_driver.py --out-dir "$OUT" | tee "$OUT/driver.log"
kill -INT $launch; wait $launch || true; trap - EXIT
ros_s=$(since "$start")
grep -h "done after" "$OUT"/ros_log/*/hps_trainer_node*.log "$OUT"/ros_log/hps_trainer_node*.log \
  2>/dev/null | tail -1 || true
[ -f "$OUT/artifact/hps.yaml" ] || { echo "no artifact in $OUT: see $OUT/launch.log" >&2; exit 1; }
evaluate "$OUT/artifact" "$OUT/"
echo "ros_s $ros_s" > "$OUT/wall.txt"
if [ "${INPROCESS:-1}" != 0 ]; then
  start=$(now)
  "$BIN/hps_train" --config "$EXPERIMENT" --out "$OUT/inprocess" --set train.steps="$STEPS" \
    --overwrite > "$OUT/inprocess.log" 2>&1
  echo "inprocess_s $(since "$start")" >> "$OUT/wall.txt"
  evaluate "$OUT/inprocess/artifact" "$OUT/inprocess/"
fi
for f in "$OUT"/eval*.txt "$OUT"/inprocess/eval*.txt; do
  [ -f "$f" ] && echo "${f#$OUT/}: $(grep -o 'success_rate [0-9.]*\|mean_barriers [0-9.]*' "$f" | tr '\n' ' ')"
done
cat "$OUT/wall.txt"
