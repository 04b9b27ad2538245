#!/bin/bash
# Reproduces docs/experiments/hps_make_coffee_scripted.md: HPS on make-coffee over the scripted
# coffee skills (config/hps/gripper_make_coffee_scripted/), 3 HPS seeds on each of the layouts
# LAYOUTS (make_coffee's seed; layout 0 is the one the settings were checked on, 1 and 2 were
# never used before these runs), each policy evaluated on 20 and 100 episodes; then the
# baselines METHODS on the same layouts. Killed runs resume; finished ones are skipped.
# Usage: [LAYOUTS="0 1 2"] [SEEDS="0 1 2"] [METHODS="hps pdqn hyar hhqn"]
#        docs/experiments/hps_make_coffee_scripted.sh [RUN_DIR (default runs/hps_make_coffee)]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
RUNS=${1:-runs/hps_make_coffee}
for method in ${METHODS:-hps pdqn hyar hhqn}; do
  for layout in ${LAYOUTS:-0 1 2}; do
    SET="env.family_config.seed=$layout" EVAL100=1 \
      RESULTS=docs/results/hps_make_coffee_scripted/layout$layout \
      scripts/run_hps_comparisons.sh config/hps/gripper_make_coffee_scripted \
      "$RUNS/layout$layout" "${SEEDS:-0 1 2}" "$method"
  done
done
