#!/bin/bash
# Runs the experiments of one config/hps/<folder>/ over seeds: each (method, seed) is one
# hps_train run in RUN_DIR/<method>_s<seed>, evaluated with hps_eval on 20 episodes (the final
# policy, and the best one if the run kept it: artifact_best/), and its eval.csv, wall time and
# evaluations are copied to RESULTS (default RUN_DIR/results) as <method>_s<seed>_*.
# METHODS (default "hps pdqn hyar hhqn epsgreedy"): experiment files of the folder by name,
# `hps` being base.yaml; NAME=FILE runs FILE (a path without .yaml, relative to the folder) under
# the name NAME, e.g. "epsgreedy_h20_g90=base flat_sac=../point_flat_sac/10b3c_one_coin".
# SET="KEY=VALUE ..." passes each entry to hps_train and hps_eval as --set, e.g. other skill
# artifacts: SET="skills.gather.artifact=artifacts/point/gather_one_coin" (paths relative to the
# repository root; the run records the resolved experiment, so a resume needs the same SET).
# A killed run resumes from its checkpoint when the script is started again; finished runs are
# skipped. EVAL_HORIZON=D also evaluates each policy with D calls allowed (hps_eval
# --max-decisions; *_horizon<D>.txt), EVAL100=1 also on 100 other episodes, SKILL_DURATION=NAME=T
# each with skill NAME's calls of up to T steps (scripts/lib/hps_eval_files.sh names the files).
# HPS_BIN=DIR takes hps_train / hps_eval from DIR (default devel/lib/mlps_hps), e.g. copies that a
# rebuild of the workspace cannot overwrite under a running job.
# Usage: [SET="KEY=VALUE ..."] [RESULTS=DIR] [EVAL_HORIZON=30] [EVAL100=1] [SKILL_DURATION=box=500]
#        scripts/run_hps_comparisons.sh EXPERIMENT_DIR RUN_DIR [SEEDS (default "0 1 2")] [METHODS]
#   e.g. scripts/run_hps_comparisons.sh config/hps/point_10b3c_scripted runs/hps_10b3c
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
[ $# -ge 2 ] || { sed -n '2,21p' "$0" >&2; exit 2; }
EXPERIMENTS=${1%/}
RUNS=$2
SEEDS=${3:-0 1 2}
METHODS=${4:-hps pdqn hyar hhqn epsgreedy}
RESULTS=${RESULTS:-$RUNS/results}
TRAIN=${HPS_BIN:-devel/lib/mlps_hps}/hps_train
EVAL=${HPS_BIN:-devel/lib/mlps_hps}/hps_eval
source scripts/lib/hps_eval_files.sh
[ -x "$TRAIN" ] || { echo "build first (make build): $TRAIN missing" >&2; exit 1; }
[ -d "$EXPERIMENTS" ] || { echo "no experiment folder $EXPERIMENTS (config/hps/<folder>)" >&2; exit 2; }
SET_ARGS=()
for kv in ${SET:-}; do SET_ARGS+=(--set "$kv"); done
EVAL_EXTRA=("${SET_ARGS[@]}")  # hps_eval_files.sh passes them to every hps_eval
mkdir -p "$RUNS" "$RESULTS"
# Seeds outermost: every method gets its first seed before any gets its second.
for s in $SEEDS; do
  for entry in $METHODS; do
    m=${entry%%=*} file=${entry#*=}
    [ "$file" = hps ] && file=base
    cfg="$EXPERIMENTS/$file.yaml"
    [ -f "$cfg" ] || { echo "unknown method '$entry': no $cfg" >&2; exit 2; }
    out="$RUNS/${m}_s$s"
    if [ ! -f "$out/done" ]; then
      # No checkpoint yet (killed before the first one): start over, deleting the partial run.
      resume=(--overwrite)
      { [ -d "$out/checkpoint" ] || [ -d "$out/checkpoint.prev" ]; } && resume=(--resume)
      rm -f "$out"/*eval20*.txt "$out"/*eval100*.txt  # evaluations of an earlier policy of this run
      echo "== $m seed $s: $TRAIN --config $cfg --seed $s --out $out ${SET_ARGS[*]} ${resume[*]}"
      start=$(date +%s)
      "$TRAIN" --config "$cfg" --seed "$s" --out "$out" "${SET_ARGS[@]}" "${resume[@]}" 2>&1 |
        tr '\r' '\n' | tail -2
      echo "wall_s $(( $(date +%s) - start ))" > "$out/done"
    fi
    evaluate_run "$out" "$cfg"
    copy_run_results "$out" "$RESULTS" "${m}_s${s}"
    echo "$m seed $s: $(tr '\n' ' ' < "$out/eval20.txt")"
  done
done
