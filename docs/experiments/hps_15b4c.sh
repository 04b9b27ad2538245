#!/bin/bash
# Reproduces docs/experiments/hps_15b4c.md: every row of its tables, on the paper's 15b-4c
# (config/hps/point_15b4c_one_coin/, over the gather-one-coin skill and, from the box_gentle rows
# on, the 3/4-force box skill, swapped in with --set), then the report. One RUN_DIR per seed, runs
# continued on copies (scripts/extend_hps_run.sh). Killed runs resume; finished ones are skipped.
# The idle5_box500 rows (and their 40k / 60k / 70k continuations) were measured with OpenBLAS's
# Cooperlake kernels (the page says so); CORETYPE=Haswell reruns them with this tree's default.
# PARTS (default all, in this order): gather1c box_gentle time_in_state idle5 idle15 box500 forward_kl
# method report.
# Usage: [CORETYPE=Cooperlake] docs/experiments/hps_15b4c.sh [PART ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
RUN=scripts/run_hps_comparisons.sh
EXTEND=scripts/extend_hps_run.sh
X=config/hps/point_15b4c_one_coin
G1C="skills.gather.artifact=artifacts/point/gather_one_coin"
GENTLE="$G1C skills.box.artifact=artifacts/point/box_gentle"
R=docs/results/hps_15b4c_one_coin_box_gentle
export EVAL_HORIZON=30

gather1c() {  # over the 0.915 box skill (box) and gather_one_coin, one seed
  SET=$G1C EVAL_HORIZON= RESULTS=docs/results/hps_15b4c_one_coin_gather1c \
    $RUN $X runs/hps_15b4c_one_coin_g1c 0 epsgreedy_h30_g90=base
}

box_gentle() {  # 30-call training episodes, no penalty, box 300; then to 60k; 15-call episodes
  local s
  SET=$GENTLE RESULTS=$R $RUN $X runs/hps15g "0 1 2 3" epsgreedy_h30_g90=base
  for s in 0 1; do
    SET=$GENTLE RESULTS=${R}_60k $EXTEND runs/hps15g runs/hps15g60_s$s epsgreedy_h30_g90 $s 60000 $X/base.yaml
  done
  SET=$GENTLE RESULTS=$R $RUN $X runs/hps15h15 "0 1" epsgreedy_h15_g90=h15
}

time_in_state() {  # 15-call episodes + calls made in the state, to 60k
  local s
  for s in 0 1; do
    SET=$GENTLE RESULTS=${R}_time $RUN $X runs/hps15t_s$s $s epsgreedy_h15_g90_time=h15_time
    SET=$GENTLE RESULTS=${R}_time_60k $EXTEND runs/hps15t_s$s runs/hps15t60_s$s epsgreedy_h15_g90_time $s 60000 $X/h15_time.yaml
  done
}

idle5() {  # idle-call penalty 5, to 60k and 90k, each also with 500-step box calls
  local s
  for s in 0 1 2 3; do
    SET=$GENTLE RESULTS=${R}_idle5 $RUN $X runs/hps15i_s$s $s epsgreedy_h30_g90_idle5=idle5
    SET=$GENTLE EVAL100=1 SKILL_DURATION=box=500 RESULTS=${R}_idle5_60k \
      $EXTEND runs/hps15i_s$s runs/hps15i60_s$s epsgreedy_h30_g90_idle5 $s 60000 $X/idle5.yaml
    SET=$GENTLE EVAL100=1 SKILL_DURATION=box=500 RESULTS=${R}_idle5_90k \
      $EXTEND runs/hps15i60_s$s runs/hps15i90_s$s epsgreedy_h30_g90_idle5 $s 90000 $X/idle5.yaml
  done
}

idle15() {  # idle-call penalty 15 instead, to 60k
  local s
  for s in 0 1; do
    SET=$GENTLE RESULTS=${R}_idle15 $RUN $X runs/hps15p_s$s $s epsgreedy_h30_g90_idle15=idle15
    SET=$GENTLE EVAL100=1 RESULTS=${R}_idle15_60k \
      $EXTEND runs/hps15p_s$s runs/hps15p60_s$s epsgreedy_h30_g90_idle15 $s 60000 $X/idle15.yaml
  done
}

box500() {  # + trained with 500-step box calls; seeds 0, 1 to 60k; the wasted calls
  local s m=epsgreedy_h30_g90_idle5_box500
  for s in 0 1 2 3; do
    OPENBLAS_CORETYPE=${CORETYPE:-Cooperlake} SET=$GENTLE EVAL100=1 RESULTS=${R}_idle5_box500 \
      $RUN $X runs/hps15b5_s$s $s $m=idle5_box500
    SET=$GENTLE OPENBLAS_CORETYPE=${CORETYPE:-Cooperlake} scripts/wasted_calls.sh $X/idle5_box500.yaml \
      runs/hps15b5_s$s/${m}_s$s/artifact 100 40 > ${R}_idle5_box500/${m}_s${s}_wasted_calls.txt
  done
  for s in 0 1; do
    OPENBLAS_CORETYPE=${CORETYPE:-Cooperlake} SET=$GENTLE EVAL100=1 RESULTS=${R}_idle5_box500_60k \
      $EXTEND runs/hps15b5_s$s runs/hps15b5_60_s$s $m $s 60000 $X/idle5_box500.yaml
  done
}

forward_kl() {  # the stuck runs continued with the forward KL (one key changed) and unchanged
  local s m=epsgreedy_h30_g90_idle5_box500
  for s in 2 3; do
    SET=$GENTLE EVAL100=1 RESUME_WITH_CHANGES=1 RESULTS=docs/results/hps_15b4c_box500_forward_kl \
      $EXTEND runs/hps15b5_s$s runs/hps15b5_fkl40_s$s $m $s 40000 $X/idle5_box500_fkl.yaml
    SET=$GENTLE EVAL100=1 RESULTS=docs/results/hps_15b4c_box500_40k \
      $EXTEND runs/hps15b5_s$s runs/hps15b5_40_s$s $m $s 40000 $X/idle5_box500.yaml
  done
  SET=$GENTLE EVAL100=1 RESUME_WITH_CHANGES=1 RESULTS=docs/results/hps_15b4c_box500_forward_kl \
    $EXTEND runs/hps15b5_60_s1 runs/hps15b5_fkl70_s1 $m 1 70000 $X/idle5_box500_fkl.yaml
  SET=$GENTLE EVAL100=1 RESULTS=docs/results/hps_15b4c_box500_70k_haswell \
    $EXTEND runs/hps15b5_60_s1 runs/hps15b5_70h_s1 $m 1 70000 $X/idle5_box500.yaml
}

method() {  # the method: the forward KL from the start, seeds 0-3 (seed 1: the shipped policy)
  local s
  for s in 0 1 2 3; do
    SET=$GENTLE EVAL100=1 RESULTS=docs/results/hps_15b4c_box500_forward_kl \
      $RUN $X runs/hps15fkl_s$s $s epsgreedy_h30_g90_idle5_box500_fkl=idle5_box500_fkl
  done
}

PARTS=("$@")
[ ${#PARTS[@]} -eq 0 ] && PARTS=(gather1c box_gentle time_in_state idle5 idle15 box500 forward_kl method report)
for part in "${PARTS[@]}"; do
  case "$part" in
    gather1c | box_gentle | time_in_state | idle5 | idle15 | box500 | forward_kl | method) "$part" ;;
    report) make report ;;
    *) echo "unknown part '$part' (see the header)" >&2; exit 2 ;;
  esac
done
