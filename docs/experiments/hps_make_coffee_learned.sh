#!/bin/bash
# Reproduces docs/experiments/hps_make_coffee_learned.md: make-coffee over learned coffee skills
# (config/hps/gripper_make_coffee_learned/: the push and chain button, the learned return and
# reach, the scripted pull), HPS and the baselines METHODS at the same budget (10k calls; flat
# SAC 100k primitive steps), SEEDS on each of LAYOUTS (make_coffee's seed; 3 and 4 were never
# used while choosing settings), each final policy evaluated on 20 and 100 episodes. Seeds
# outermost, so every method and layout gets seed 0 first. Killed runs resume; finished ones are
# skipped. About 6-12 min per run on the shared 2-core machine. Then the success curves.
# opml (opml.yaml: the same HPS over the OPML arm's push and button) is one of the METHODS.
# Usage: [LAYOUTS="3 4"] [SEEDS="0 1 2"] [METHODS="hps opml pdqn hyar hhqn flat_sac"]
#        docs/experiments/hps_make_coffee_learned.sh [RUN_DIR (default runs/hps_coffee_learned)]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
RUNS=${1:-runs/hps_coffee_learned}
for seed in ${SEEDS:-0 1 2}; do
  for layout in ${LAYOUTS:-3 4}; do
    SET="env.family_config.seed=$layout" EVAL100=1 \
      RESULTS=docs/results/hps_make_coffee_learned/layout$layout \
      scripts/run_hps_comparisons.sh config/hps/gripper_make_coffee_learned \
      "$RUNS/layout$layout" "$seed" "${METHODS:-hps opml pdqn hyar hhqn flat_sac}"
  done
done
# The success curves of the page, from the result files (mean +- 1 std over the seeds there).
for layout in ${LAYOUTS:-3 4}; do
  D=docs/results/hps_make_coffee_learned/layout$layout
  curves=()
  for m in hps opml hhqn pdqn hyar; do
    files=$(ls "$D/${m}"_s*_eval.csv 2>/dev/null | paste -sd, || true)
    [ -n "$files" ] && curves+=("$m=$files")
  done
  /usr/bin/python3 scripts/hps_plot.py "${curves[@]}" \
    --out "docs/figures/hps_make_coffee_learned_layout${layout}_success.png" \
    --title "make-coffee over learned skills, layout $layout (held out)"
done
