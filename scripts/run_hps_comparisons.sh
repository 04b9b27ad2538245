#!/bin/bash
# The paper's high-level comparison on the point course 10b-3c (issue 7, item 3): HPS, P-DQN, HyAR,
# the HHQN two-critic ablation, the epsilon-greedy ablation (same task, skills and 10k-call
# budget) and flat SAC on the dense reward (primitive actions, 100k steps). SKILLS=scripted (the
# default: the scripted course skills, config/hps/point_course_10b3c_scripted*.yaml) or
# SKILLS=learned (the shipped MLPS skills, config/hps/point_course_10b3c_learned*.yaml).
# Each (method, seed) is one hps_train run in RUN_DIR/<method>_s<seed>; its eval.csv is copied to
# docs/results/hps_10b3c_comparisons/ (scripted) or docs/results/hps_10b3c_learned_comparisons/.
# A killed run resumes from its checkpoint when the script is started again; finished runs are
# skipped. RESULTS=DIR copies the results there instead (e.g. runs over retrained skills, kept
# beside the earlier ones). A run that kept a best policy (artifact_best/) also gets it evaluated
# on 20 episodes (<method>_s<seed>_best_eval20.txt). With SKILLS=learned, GOAL_SUFFIX=S runs the
# experiments over artifacts/point/goal<S> and goal_opml<S> in place of goal and goal_opml (e.g.
# _600: the goal skills trained 600 iterations), GATHER_SUFFIX=S over artifacts/point/gather<S>
# in place of gather and BOX_SUFFIX=S over artifacts/point/box<S> in place of box; each config is then copied into RUN_DIR with its artifact paths made
# absolute. COURSE=C runs config/hps/point_course_<C>_<SKILLS>_<method>.yaml instead (default
# 10b3c; e.g. COURSE=10b3c_one_coin, the paper's Ant-mix gather-one-coin barriers), and the
# default RUN_DIR and results directory name C in place of 10b3c. EVAL_HORIZON=D also evaluates
# each policy with D calls allowed (hps_eval --max-decisions; <method>_s<seed>_eval20_horizon<D>.txt
# and _best_eval20_horizon<D>.txt): how many calls a policy needs beyond the experiment's horizon;
# EVAL100=1 also on 100 other episodes, SKILL_DURATION=NAME=T each with skill NAME's calls of up
# to T steps (scripts/hps_eval_files.sh names the files).
# HPS_BIN=DIR takes hps_train / hps_eval from DIR (default devel/lib/mlps_hps), e.g. copies that a
# rebuild of the workspace cannot overwrite under a running job.
# Usage: [SKILLS=learned [GOAL_SUFFIX=_600] [GATHER_SUFFIX=_t64] [BOX_SUFFIX=_300]] [COURSE=10b3c_one_coin] [EVAL_HORIZON=30] scripts/run_hps_comparisons.sh [RUN_DIR (default runs/hps_10b3c, or
#        runs/hps_10b3c_learned_cmp)] [SEEDS (default "0 1 2")]
#        [METHODS (default "hps pdqn hyar hhqn epsgreedy")]; flat SAC: METHODS=flat_sac
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/compute_env.sh
SKILLS=${SKILLS:-scripted}
COURSE=${COURSE:-10b3c}
case "$SKILLS" in
  scripted) default_results=docs/results/hps_${COURSE}_comparisons; default_runs=runs/hps_$COURSE ;;
  learned) default_results=docs/results/hps_${COURSE}_learned_comparisons; default_runs=runs/hps_${COURSE}_learned_cmp ;;
  *) echo "SKILLS must be scripted or learned, not '$SKILLS'" >&2; exit 2 ;;
esac
RESULTS=${RESULTS:-$default_results}
RUNS=${1:-$default_runs}
SEEDS=${2:-0 1 2}
METHODS=${3:-hps pdqn hyar hhqn epsgreedy}
TRAIN=${HPS_BIN:-devel/lib/mlps_hps}/hps_train
EVAL=${HPS_BIN:-devel/lib/mlps_hps}/hps_eval
source scripts/hps_eval_files.sh
[ -x "$TRAIN" ] || { echo "build first (make build): $TRAIN missing" >&2; exit 1; }
mkdir -p "$RUNS" "$RESULTS"
config_of() {
  case "$1" in
    hps) echo "config/hps/point_course_${COURSE}_$SKILLS.yaml" ;;
    flat_sac) echo "config/hps/point_course_${COURSE}_flat_sac.yaml" ;;
    *) echo "config/hps/point_course_${COURSE}_${SKILLS}_$1.yaml" ;;
  esac
}
GOAL_SUFFIX=${GOAL_SUFFIX:-}
GATHER_SUFFIX=${GATHER_SUFFIX:-}
BOX_SUFFIX=${BOX_SUFFIX:-}
# The experiment file of method $1: the shipped config, or its copy over the suffixed skills.
experiment_of() {
  local cfg
  cfg=$(config_of "$1")
  [ -f "$cfg" ] || { echo "unknown method '$1': no $cfg" >&2; exit 2; }
  if [ -z "$GOAL_SUFFIX$GATHER_SUFFIX$BOX_SUFFIX" ]; then echo "$cfg"; return; fi
  local out="$RUNS/$(basename "$cfg" .yaml)$GOAL_SUFFIX$GATHER_SUFFIX$BOX_SUFFIX.yaml" sed_args=() skill
  for skill in goal goal_opml gather box; do
    local suffix=$GOAL_SUFFIX
    [ "$skill" = gather ] && suffix=$GATHER_SUFFIX
    [ "$skill" = box ] && suffix=$BOX_SUFFIX
    [ -n "$suffix" ] && sed_args+=(-e "s#artifact: ../../artifacts/point/$skill,#artifact: $PWD/artifacts/point/$skill$suffix,#")
  done
  # every other artifact path absolute too, so RUN_DIR may be at any depth
  sed "${sed_args[@]}" -e "s#artifact: \.\./\.\./artifacts/#artifact: $PWD/artifacts/#" "$cfg" > "$out"
  if [ -n "$GOAL_SUFFIX" ] && ! grep -q "artifacts/point/goal\(_opml\)\?$GOAL_SUFFIX," "$out"; then
    echo "no goal artifact to replace in $cfg" >&2; exit 2
  fi
  if [ -n "$GATHER_SUFFIX" ] && ! grep -q "artifacts/point/gather$GATHER_SUFFIX," "$out"; then
    echo "no gather artifact to replace in $cfg" >&2; exit 2
  fi
  if [ -n "$BOX_SUFFIX" ] && ! grep -q "artifacts/point/box$BOX_SUFFIX," "$out"; then
    echo "no box artifact to replace in $cfg" >&2; exit 2
  fi
  echo "$out"
}
# Seeds outermost: every method gets its first seed before any gets its second.
for s in $SEEDS; do
  for m in $METHODS; do
    cfg=$(experiment_of "$m")
    out="$RUNS/${m}_s$s"
    if [ ! -f "$out/done" ]; then
      resume=()
      [ -d "$out/checkpoint" ] && resume=(--resume)
      rm -f "$out"/*eval20*.txt "$out"/*eval100*.txt  # evaluations of an earlier policy of this run
      echo "== $m seed $s: $TRAIN --config $cfg --seed $s --out $out ${resume[*]}"
      start=$(date +%s)
      "$TRAIN" --config "$cfg" --seed "$s" --out "$out" "${resume[@]}" 2>&1 | tr '\r' '\n' | tail -2
      echo "wall_s $(( $(date +%s) - start ))" > "$out/done"
    fi
    evaluate_run "$out" "$cfg"
    copy_run_results "$out" "$RESULTS" "${m}_s${s}"
    echo "$m seed $s: $(tr '\n' ' ' < "$out/eval20.txt")"
  done
done
