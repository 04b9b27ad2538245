#!/bin/bash
# gather_one_coin trained on to 900 iterations (docs/RESULTS.md section 1): seeds 0 and 1, each
# run to 600 iterations (seed 0's is the shipped gather_one_coin, bit for bit), then continued on a
# copy to 900 (mlps_train --resume --iterations 900; skill_best there is the best periodic
# meta-test of iterations 610-900). Every policy (600, 900, the 900 run's skill_best) is measured
# with mlps_eval on 100 tasks of --seed 1 (the selection seed: the shipped one is the best there)
# and on 200 tasks each of --seeds 2 and 3 (the report seeds of gather_one_coin) into
# docs/results/gather_one_coin_900/; ships the selected one as artifacts/point/gather_one_coin_900
# with its metrics.csv in docs/results/skills/gather_one_coin_900/. Killed runs resume.
# Usage: [BIN=DIR (mlps_train, mlps_eval; default devel/lib/mlps_skills)] scripts/gather_one_coin_900.sh [RUN_DIR (default runs/g1c)]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/compute_env.sh
BIN=${BIN:-devel/lib/mlps_skills}
RUNS=${1:-runs/g1c}
OUT=docs/results/gather_one_coin_900
[ -x "$BIN/mlps_train" ] || { echo "build first (make build): $BIN/mlps_train missing" >&2; exit 1; }
train() {  # seed iterations dir
  local resume=()
  [ -d "$3/checkpoint" ] && resume=(--resume)
  "$BIN/mlps_train" --config config/skills/point_gather_one_coin.yaml --profile fast --seed "$1" \
    --iterations "$2" --out "$3" --quiet "${resume[@]}"
}
mkdir -p "$RUNS" "$OUT"
for s in 0 1; do
  [ -d "$RUNS/s$s/skill" ] || train "$s" 600 "$RUNS/s$s"
  [ -d "$RUNS/s${s}_900" ] || cp -r "$RUNS/s$s" "$RUNS/s${s}_900"
  [ -f "$RUNS/s${s}_900/skill/skill.yaml" ] &&
    grep -q "iteration: 900" "$RUNS/s${s}_900/skill/skill.yaml" || train "$s" 900 "$RUNS/s${s}_900"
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
