#!/bin/bash
# The smoothness experiment (issue 7, item 6; the paper's Sec. 5 ablation): goal skills trained
# with different weights beta of the DTW smoothness loss (all else equal: config/skills/
# point_goal.yaml, fast profile, ITERATIONS (default 600, the shipped goal skills'; the results
# in docs/results/smoothness*/ before it were at 300, with the 300-iteration shipped skills of
# commit 39a0ca9), seed 0), each used by HPS on the point course 10b-3c in place of the shipped
# goal skill (bridge, gather, box stay the shipped MLPS skills).
# beta 1 and 0 are the shipped artifacts/point/goal and goal_opml; other betas are trained into
# RUN_DIR/goal_b<beta>. Per (beta, seed): RUN_DIR/hps_b<beta>_s<seed> (hps_train, then hps_eval
# over 20 episodes); mlps_eval (meta-test, z-sweep) per skill; copies to docs/results/smoothness/.
# Finished parts are skipped; a killed hps_train resumes from its checkpoint. RESULTS=DIR copies
# the results there instead (runs over retrained skills, kept beside the earlier ones).
# Usage: [RESULTS=DIR] [ITERATIONS=N] scripts/run_smoothness.sh [RUN_DIR (default runs/smoothness)] [BETAS (default "0 1 5")]
#        [SEEDS (default "0 1 2")]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/compute_env.sh
RUNS=${1:-runs/smoothness}
BETAS=${2:-0 1 5}
SEEDS=${3:-0 1 2}
RESULTS=${RESULTS:-docs/results/smoothness}
ITERATIONS=${ITERATIONS:-600}
mkdir -p "$RUNS" "$RESULTS"
skill_of() {
  case "$1" in
    1) echo "$PWD/artifacts/point/goal" ;;
    0) echo "$PWD/artifacts/point/goal_opml" ;;
    *) echo "$PWD/$RUNS/goal_b$1/skill" ;;
  esac
}
for b in $BETAS; do
  art=$(skill_of "$b")
  if [ ! -f "$art/skill.yaml" ]; then
    resume=()
    [ -d "$RUNS/goal_b$b/checkpoint" ] && resume=(--resume)
    echo "== goal beta $b: mlps_train --config config/skills/point_goal.yaml --profile fast --iterations $ITERATIONS --beta $b"
    devel/lib/mlps_skills/mlps_train --config config/skills/point_goal.yaml --profile fast \
      --iterations "$ITERATIONS" --beta "$b" --out "$RUNS/goal_b$b" --quiet "${resume[@]}"
  fi
  [ -f "$RESULTS/goal_b${b}_eval.txt" ] ||
    devel/lib/mlps_skills/mlps_eval --artifact "$art" --tasks 20 --sweep 5 | grep -E "^(meta-test|z-sweep)" > "$RESULTS/goal_b${b}_eval.txt"
  # The 10b-3c MLPS+HPS experiment with this goal skill (absolute path: the file lives in RUN_DIR).
  cfg="$RUNS/hps_b$b.yaml"
  sed "s#artifact: ../../artifacts/point/goal,#artifact: $art,#" config/hps/point_course_10b3c_learned.yaml > "$cfg"
  grep -q "artifact: $art," "$cfg" || { echo "could not set the goal artifact in $cfg" >&2; exit 1; }
  for s in $SEEDS; do
    out="$RUNS/hps_b${b}_s$s"
    if [ ! -f "$out/done" ]; then
      resume=()
      [ -d "$out/checkpoint" ] && resume=(--resume)
      echo "== HPS over goal beta $b, seed $s"
      devel/lib/mlps_hps/hps_train --config "$cfg" --seed "$s" --out "$out" "${resume[@]}" 2>&1 | tr '\r' '\n' | tail -1
      devel/lib/mlps_hps/hps_eval --config "$cfg" --artifact "$out/artifact" --episodes 20 > "$out/eval20.txt"
      touch "$out/done"
    fi
    cp "$out/eval.csv" "$RESULTS/hps_b${b}_s${s}_eval.csv"
    cp "$out/eval20.txt" "$RESULTS/hps_b${b}_s${s}_eval20.txt"
    echo "beta $b seed $s: $(tr '\n' ' ' < "$out/eval20.txt")"
  done
done
