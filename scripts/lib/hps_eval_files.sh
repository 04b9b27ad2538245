# Sourced by run_hps_comparisons.sh and extend_hps_run.sh: the evaluation files of a finished
# hps_train run and their copy into a results directory, named the same by both.
# evaluate_run OUT CFG: with EVAL (the hps_eval binary) set, writes into OUT, for the final policy
# (artifact/) and the best one (artifact_best/, if kept), each file only once:
#   eval20.txt / best_eval20.txt                  20 episodes, the experiment's horizon
#   *_horizon<D>.txt      with EVAL_HORIZON=D     D calls allowed (--max-decisions D)
#   eval100_seed777.txt / best_eval100_seed777.txt with EVAL100=1: 100 other episodes
#   *_<name><T>.txt       with SKILL_DURATION=NAME=T: each of the above with skill NAME's calls
#                         running up to T low-level steps (--skill-duration NAME=T)
# Every hps_eval also gets the array EVAL_EXTRA if set (the runs' --set entries).
# copy_run_results OUT RESULTS PREFIX: copies eval.csv, done (as _wall.txt) and every file above to
# RESULTS/PREFIX_<file>.

evaluate_policy() {  # OUT CFG POLICY FILE EPISODES [hps_eval options]
  local out=$1 cfg=$2 policy=$3 file=$4 episodes=$5
  shift 5
  [ -d "$out/$policy" ] || return 0
  [ -f "$out/$file" ] || "$EVAL" --config "$cfg" --artifact "$out/$policy" --episodes "$episodes" \
    ${EVAL_EXTRA[@]+"${EVAL_EXTRA[@]}"} "$@" > "$out/$file"
}

evaluate_run() {  # OUT CFG
  local out=$1 cfg=$2 policy prefix suffix
  local variants=("")
  [ -n "${SKILL_DURATION:-}" ] && variants+=("$SKILL_DURATION")
  for variant in "${variants[@]}"; do
    local extra=()
    suffix=""
    if [ -n "$variant" ]; then
      extra=(--skill-duration "$variant")
      suffix="_${variant%%=*}${variant#*=}"
    fi
    for policy in artifact artifact_best; do
      prefix=$([ "$policy" = artifact ] && echo eval || echo best_eval)
      evaluate_policy "$out" "$cfg" "$policy" "${prefix}20$suffix.txt" 20 "${extra[@]}"
      if [ -n "${EVAL_HORIZON:-}" ]; then
        evaluate_policy "$out" "$cfg" "$policy" "${prefix}20_horizon$EVAL_HORIZON$suffix.txt" 20 \
          --max-decisions "$EVAL_HORIZON" "${extra[@]}"
      fi
      if [ -n "${EVAL100:-}" ]; then
        evaluate_policy "$out" "$cfg" "$policy" "${prefix}100_seed777$suffix.txt" 100 --seed 777 \
          "${extra[@]}"
      fi
    done
  done
}

copy_run_results() {  # OUT RESULTS PREFIX
  local out=$1 results=$2 prefix=$3 f
  mkdir -p "$results"
  cp "$out/eval.csv" "$results/${prefix}_eval.csv"
  cp "$out/done" "$results/${prefix}_wall.txt"
  for f in "$out"/*eval20*.txt "$out"/*eval100*.txt; do
    [ -f "$f" ] && cp "$f" "$results/${prefix}_$(basename "$f")"
  done
  return 0
}
