#!/bin/bash
# Reproduces docs/experiments/skills_point.md: the MLPS skills of the point robot and their OPML
# twins (training and shipping them), gather_one_coin to 900 iterations, the box skill at full and
# 3/4 force, the mlps_eval measurements and the report. PARTS (default all, in this order):
#   train        scripts/train_point_skills.sh for every shipped skill (runs/skills)
#   box_scale    the box skill at full and 3/4 force, 6 seeds each (runs/box_scale)
#   gather_900   gather_one_coin on to 900 iterations, 2 seeds (runs/g1c)
#   eval         mlps_eval of every shipped skill on 20 / 50 tasks and 200 tasks of seeds 2, 3
#   report       make report
# Killed runs resume; finished parts are skipped where the part says so.
# Usage: docs/experiments/skills_point.sh [PART ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh

train() {
  ITERATIONS=300 scripts/train_point_skills.sh runs/skills goal goal_opml bridge bridge_opml gather
  scripts/train_point_skills.sh runs/skills box box_gentle  # the profile's 80 iterations
  ITERATIONS=600 scripts/train_point_skills.sh runs/skills gather_one_coin gather_one_coin_opml
}

box_scale() {
  # The box skill at full force and at 3/4 force (mlps_train --set action_scale=0.75), seeds 0-5 of
  # the fast profile (80 iterations, ~75 s of one core each): at full force the robot lifts the box
  # over the gap and falls in (docs/mlps_training.md). Each run's policy is evaluated with mlps_eval
  # on 200 tasks of a selection seed (--seed 1) and of mlps_eval's default seed (the number
  # reported); artifacts/point/box_gentle is the 3/4-force run best on the selection seed.
  #   runs/box_scale/<full|gentle>_s<seed>/     the mlps_train runs (skipped when already trained)
  #   docs/results/box_action_scale/<full|gentle>_s<seed>_{select,test}.txt   mlps_eval's last line
  local RUNS=runs/box_scale SEEDS="0 1 2 3 4 5"
  TRAIN=devel/lib/mlps_skills/mlps_train
  EVAL=devel/lib/mlps_skills/mlps_eval
  [ -x "$TRAIN" ] || { echo "build first (make build): $TRAIN missing" >&2; exit 1; }
  OUT=docs/results/box_action_scale
  mkdir -p "$RUNS" "$OUT"
  for s in $SEEDS; do
    for variant in full gentle; do
      extra=()
      [ "$variant" = gentle ] && extra=(--set action_scale=0.75)
      run="$RUNS/${variant}_s$s"
      if [ ! -f "$run/skill/skill.yaml" ]; then
        resume=()
        [ -d "$run/checkpoint" ] && resume=(--resume)
        "$TRAIN" --config config/skills/point_box.yaml --profile fast "${extra[@]}" --seed "$s" \
          --out "$run" --quiet "${resume[@]}"
      fi
      "$EVAL" --artifact "$run/skill" --tasks 200 --seed 1 | tail -1 > "$OUT/${variant}_s${s}_select.txt"
      "$EVAL" --artifact "$run/skill" --tasks 200 | tail -1 > "$OUT/${variant}_s${s}_test.txt"
      echo "$variant seed $s: select $(cat "$OUT/${variant}_s${s}_select.txt") | test $(cat "$OUT/${variant}_s${s}_test.txt")"
    done
  done
}

gather_900() {
  # gather_one_coin trained on to 900 iterations: seeds 0 and 1, each
  # run to 600 iterations (seed 0's is the shipped gather_one_coin, bit for bit), then continued on a
  # copy to 900 (mlps_train --resume --iterations 900; skill_best there is the best periodic
  # meta-test of iterations 610-900). Every policy (600, 900, the 900 run's skill_best) is measured
  # with mlps_eval on 100 tasks of --seed 1 (the selection seed: the shipped one is the best there)
  # and on 200 tasks each of --seeds 2 and 3 (the report seeds of gather_one_coin) into
  # docs/results/gather_one_coin_900/; ships the selected one as artifacts/point/gather_one_coin_900
  # with its metrics.csv in docs/results/skills/gather_one_coin_900/. Killed runs resume.
  local BIN=devel/lib/mlps_skills RUNS=runs/g1c
  OUT=docs/results/gather_one_coin_900
  [ -x "$BIN/mlps_train" ] || { echo "build first (make build): $BIN/mlps_train missing" >&2; exit 1; }
  train_g1c() {  # seed iterations dir
    local resume=()
    [ -d "$3/checkpoint" ] && resume=(--resume)
    "$BIN/mlps_train" --config config/skills/point_gather_one_coin.yaml --profile fast --seed "$1" \
      --iterations "$2" --out "$3" --quiet "${resume[@]}"
  }
  mkdir -p "$RUNS" "$OUT"
  for s in 0 1; do
    [ -d "$RUNS/s$s/skill" ] || train_g1c "$s" 600 "$RUNS/s$s"
    [ -d "$RUNS/s${s}_900" ] || cp -r "$RUNS/s$s" "$RUNS/s${s}_900"
    [ -f "$RUNS/s${s}_900/skill/skill.yaml" ] &&
      grep -q "iteration: 900" "$RUNS/s${s}_900/skill/skill.yaml" || train_g1c "$s" 900 "$RUNS/s${s}_900"
    cp "$RUNS/s${s}_900/metrics.csv" "$OUT/s${s}_900_metrics.csv"
  done
  best="" best_rate=-1
  for policy in s0/skill s1/skill s0_900/skill s1_900/skill s0_900/skill_best s1_900/skill_best; do
    name=${policy//\//_}
    for run in "100 1" "200 2" "200 3"; do
      set -- $run
      "$BIN/mlps_eval" --artifact "$RUNS/$policy" --tasks "$1" --seed "$2" | tail -1 \
        > "$OUT/${name}_tasks$1_seed$2.txt"
    done
    rate=$(sed 's/.*success rate \([0-9.]*\).*/\1/' "$OUT/${name}_tasks100_seed1.txt")
    echo "$policy: $(cat "$OUT/${name}_tasks100_seed1.txt" "$OUT/${name}_tasks200_seed2.txt" "$OUT/${name}_tasks200_seed3.txt" | tr '\n' ' ')"
    if awk -v a="$rate" -v b="$best_rate" 'BEGIN { exit !(a > b) }'; then best=$policy best_rate=$rate; fi
  done
  echo "selected on seed 1: $best ($best_rate)"
  rm -rf artifacts/point/gather_one_coin_900 && cp -r "$RUNS/$best" artifacts/point/gather_one_coin_900
  mkdir -p docs/results/skills/gather_one_coin_900
  cp "$RUNS/${best%%/*}/metrics.csv" docs/results/skills/gather_one_coin_900/
}

eval_skills() {
  local s
  for s in goal goal_opml goal_600 goal_opml_600 bridge bridge_opml gather gather_one_coin \
    gather_one_coin_opml box box_gentle; do
    [ -d "artifacts/point/$s" ] || continue
    echo "== $s"
    for tasks in 20 50; do
      devel/lib/mlps_skills/mlps_eval --artifact "artifacts/point/$s" --tasks "$tasks" --sweep 5
    done
    for seed in 2 3; do
      devel/lib/mlps_skills/mlps_eval --artifact "artifacts/point/$s" --tasks 200 --seed "$seed" | tail -1
    done
  done
}

PARTS=("$@")
[ ${#PARTS[@]} -eq 0 ] && PARTS=(train box_scale gather_900 eval report)
for part in "${PARTS[@]}"; do
  case "$part" in
    train | box_scale | gather_900) "$part" ;;
    eval) eval_skills ;;
    report) make report ;;
    *) echo "unknown part '$part' (train box_scale gather_900 eval report)" >&2; exit 2 ;;
  esac
done
