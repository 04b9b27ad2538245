#!/bin/bash
# The box skill at full force and at 3/4 force (mlps_train --set action_scale=0.75), seeds 0-5 of
# the fast profile (80 iterations, ~75 s of one core each): at full force the robot lifts the box
# over the gap and falls in (docs/mlps_training.md). Each run's policy is evaluated with mlps_eval
# on 200 tasks of a selection seed (--seed 1) and of mlps_eval's default seed (the number
# reported); artifacts/point/box_gentle is the 3/4-force run best on the selection seed.
#   RUN_DIR/<full|gentle>_s<seed>/     the mlps_train runs (skipped when already trained)
#   docs/results/box_action_scale/<full|gentle>_s<seed>_{select,test}.txt   mlps_eval's last line
# Usage: scripts/box_action_scale.sh [RUN_DIR (default runs/box_scale)] [SEEDS (default "0 1 2 3 4 5")]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/compute_env.sh
RUNS=${1:-runs/box_scale}
SEEDS=${2:-0 1 2 3 4 5}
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
