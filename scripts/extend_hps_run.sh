#!/bin/bash
# Continues a finished hps_train run of scripts/run_hps_comparisons.sh to more high-level steps, on
# a copy (the source run and its results stay as they were): copies SRC_RUN_DIR to DST_RUN_DIR
# (once), resumes its <method>_s<seed> run from the checkpoint with hps_train --resume --steps
# STEPS over the experiment file CONFIG (the one the run was trained with, and the same SET as
# run_hps_comparisons.sh was given), then evaluates the final and the best policy on 20 episodes,
# within the experiment's horizon and, with EVAL_HORIZON=D, with D calls allowed (the same files as
# run_hps_comparisons.sh writes); EVAL100=1 also on 100 other episodes (hps_eval --episodes 100
# --seed 777: eval100_seed777.txt, best_eval100_seed777.txt), 20 episodes being coarse (0.05 per
# episode); SKILL_DURATION=NAME=T each of them with skill NAME's calls of up to T low-level steps
# (the file names: scripts/lib/hps_eval_files.sh); with RESULTS=DIR it copies them there. A killed
# run resumes when started again; a finished one only gets the evaluations it does not have yet.
# RESUME_WITH_CHANGES=1 continues with CONFIG's settings where they differ from the checkpoint's
# (hps_train --resume-with-changes: e.g. a key changed to test it on a run that was already
# stuck; without it hps_train refuses a changed experiment).
# HPS_BIN=DIR takes hps_train / hps_eval from DIR (default devel/lib/mlps_hps), e.g. copies that
# a rebuild of the workspace cannot overwrite under a running job.
# Usage: [SET="KEY=VALUE ..."] [EVAL_HORIZON=30] [EVAL100=1] [SKILL_DURATION=box=500]
#        [RESULTS=docs/results/X] [RESUME_WITH_CHANGES=1]
#        scripts/extend_hps_run.sh SRC_RUN_DIR DST_RUN_DIR METHOD SEED STEPS CONFIG
#   e.g. scripts/extend_hps_run.sh runs/hps15i_s2 runs/hps15i60_s2 epsgreedy_h30_g90_idle5 2 60000 \
#          config/hps/point_15b4c_one_coin/idle5.yaml
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
[ $# -eq 6 ] || { sed -n '2,23p' "$0" >&2; exit 2; }
src=$1 dst=$2 m=$3 s=$4 steps=$5 cfg=$6
BIN=${HPS_BIN:-devel/lib/mlps_hps}
EVAL=$BIN/hps_eval
source scripts/lib/hps_eval_files.sh
[ -x "$BIN/hps_train" ] || { echo "build first (make build): $BIN/hps_train missing" >&2; exit 1; }
[ -d "$src/${m}_s$s/checkpoint" ] || { echo "no run to extend: $src/${m}_s$s/checkpoint" >&2; exit 2; }
if [ ! -d "$dst" ]; then
  cp -r "$src" "$dst"
  rm -f "$dst/${m}_s$s/done" "$dst/${m}_s$s"/*eval20*.txt "$dst/${m}_s$s"/*eval100*.txt
fi
[ -f "$cfg" ] || { echo "no experiment file $cfg" >&2; exit 2; }
SET_ARGS=()
for kv in ${SET:-}; do SET_ARGS+=(--set "$kv"); done
EVAL_EXTRA=("${SET_ARGS[@]}")  # hps_eval_files.sh passes them to every hps_eval
out="$dst/${m}_s$s"
resume=--resume
[ "${RESUME_WITH_CHANGES:-0}" = 1 ] && resume=--resume-with-changes
if [ ! -f "$out/done" ]; then
  echo "== $m seed $s: $BIN/hps_train --config $cfg --seed $s --out $out ${SET_ARGS[*]} $resume --steps $steps"
  start=$(date +%s)
  "$BIN/hps_train" --config "$cfg" --seed "$s" --out "$out" "${SET_ARGS[@]}" "$resume" --steps "$steps" 2>&1 |
    tr '\r' '\n' | tail -2 | tee "$dst/train.log"
  echo "wall_s $(( $(date +%s) - start ))" > "$out/done"
fi
evaluate_run "$out" "$cfg"
[ -n "${RESULTS:-}" ] && copy_run_results "$out" "$RESULTS" "${m}_s${s}"
echo "$m seed $s: $(tr '\n' ' ' < "$out/eval20.txt")"
