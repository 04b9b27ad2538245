#!/bin/bash
# Reproduces docs/experiments/hps_heldout.md: the chosen 10b-3c settings rerun unchanged on course
# layouts never used while choosing them (the course's seed, env.family_config.seed; every
# setting was chosen on layout 0). Per layout and HPS seed, each method (an experiment file of
# config/hps/point_10b3c_one_coin/, named as hps_10b3c.sh names it) is trained for 30k calls and
# its final and best policies evaluated on 20 and on 100 other episodes (seed 777). The
# METHOD_GROUPS run one after the other (the HPS variants first, then the comparisons); within a
# group seeds are the outer loop and layouts the next, so a partial run covers every layout.
# Killed runs resume; finished ones are skipped.
# Usage: [LAYOUTS="1 2 3"] [SEEDS="0 1 2"] [METHOD_GROUPS="..."]
#        docs/experiments/hps_heldout.sh [RUN_DIR (default runs/hps_heldout)]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
RUNS=${1:-runs/hps_heldout}
# Groups are separated by ";", the methods of a group by spaces.
default="epsgreedy_h20_g90=base epsgreedy_h20_g90_fkl=fkl;"
default+="pdqn_h20_g90=pdqn opml_epsgreedy_h20_g90=opml"
METHOD_GROUPS=${METHOD_GROUPS:-$default}
IFS=';' read -r -a groups <<< "$METHOD_GROUPS"
for methods in "${groups[@]}"; do
  for seed in ${SEEDS:-0 1 2}; do
    for layout in ${LAYOUTS:-1 2 3}; do
      SET="skills.gather.artifact=artifacts/point/gather_one_coin env.family_config.seed=$layout" \
        EVAL100=1 RESULTS=docs/results/hps_heldout_10b3c/layout$layout \
        scripts/run_hps_comparisons.sh config/hps/point_10b3c_one_coin "$RUNS/layout$layout" \
        "$seed" "$methods"
    done
  done
done
