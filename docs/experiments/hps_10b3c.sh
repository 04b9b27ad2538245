#!/bin/bash
# Reproduces docs/experiments/hps_10b3c.md: HPS over the MLPS skills on the paper's 10b-3c
# (config/hps/point_10b3c_one_coin/, over the gather-one-coin skill) with the comparisons, P-DQN
# continued to 90k calls, the forward-KL runs, our two-coin course (config/hps/point_10b3c/) and
# the report. Killed runs resume; finished ones are skipped. PARTS (default all, in this order):
# paper_course pdqn_90k forward_kl two_coin report.
# Usage: docs/experiments/hps_10b3c.sh [PART ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
RUN=scripts/run_hps_comparisons.sh
ONE_COIN=config/hps/point_10b3c_one_coin
# The paper's course is served by the gather-one-coin skill (the experiment files name gather).
export SET="skills.gather.artifact=artifacts/point/gather_one_coin"

paper_course() {  # the HPS variant and the comparisons, 30k calls
  local r=docs/results/hps_10b3c_one_coin_gather1c
  RESULTS=$r $RUN $ONE_COIN runs/g1c "0 1 2 3 4 5" "epsgreedy_h20_g90=base opml_epsgreedy_h20_g90=opml"
  RESULTS=$r $RUN $ONE_COIN runs/g1c "0 1 2" "pdqn_h20_g90=pdqn hhqn_epsgreedy_h20_g90=hhqn"
  RESULTS=$r $RUN $ONE_COIN runs/g1c "0 1 2 3" hyar_h20_g90=hyar
  SET= RESULTS=$r $RUN $ONE_COIN runs/g1c 0 flat_sac=../point_flat_sac/10b3c_one_coin
}

pdqn_90k() {  # P-DQN continued on a copy from 30k to 90k calls, per seed
  local s
  for s in 0 1 2; do
    RESULTS=docs/results/hps_10b3c_one_coin_pdqn_90k scripts/extend_hps_run.sh runs/g1c \
      runs/pdqn90_s$s pdqn_h20_g90 $s 90000 $ONE_COIN/pdqn.yaml
  done
}

forward_kl() {  # pi_d fitted by the forward KL, MLPS+HPS and OPML+HPS
  RESULTS=docs/results/hps_10b3c_one_coin_forward_kl $RUN $ONE_COIN runs/fkl "0 1 2 3 4 5" \
    "epsgreedy_h20_g90_fkl=fkl opml_epsgreedy_h20_g90_fkl=opml_fkl"
}

two_coin() {  # our two-coin course: the same variant, reverse and forward KL
  SET= RESULTS=docs/results/hps_10b3c_learned_stepscale $RUN config/hps/point_10b3c runs/g90 \
    "0 1 2 3 4 5" epsgreedy_h20_g90
  SET= RESULTS=docs/results/hps_10b3c_learned_forward_kl $RUN config/hps/point_10b3c runs/fkl2c \
    "0 1 2 3 4 5" epsgreedy_h20_g90_fkl
}

PARTS=("$@")
[ ${#PARTS[@]} -eq 0 ] && PARTS=(paper_course pdqn_90k forward_kl two_coin report)
for part in "${PARTS[@]}"; do
  case "$part" in
    paper_course | pdqn_90k | forward_kl | two_coin) "$part" ;;
    report) make report ;;
    *) echo "unknown part '$part' (paper_course pdqn_90k forward_kl two_coin report)" >&2; exit 2 ;;
  esac
done
