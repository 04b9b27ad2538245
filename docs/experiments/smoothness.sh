#!/bin/bash
# Reproduces docs/experiments/smoothness.md: goal skills by smoothness weight beta (0: the shipped
# goal_opml, 1: goal, 5: goal_b5, trained here), each used by HPS on the paper's 10b-3c in place
# of the shipped goal skill (over gather_one_coin), with the reverse and the forward KL, 6 seeds;
# then the paper's HPS at 10k calls on our two-coin course per beta; then the report.
# then the smoothness loss of every skill trained with and without it (loss); then the report.
# PARTS (default all, in this order): goal_b5 paper_course two_coin loss report.
# Killed runs resume; finished parts are skipped.
# Usage: [ITERATIONS=N (two_coin's goal skills, default 300)] docs/experiments/smoothness.sh [PART ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh

goal_b5() {
  [ -f artifacts/point/goal_b5/skill.yaml ] && return 0
  devel/lib/mlps_skills/mlps_train --config config/skills/point_goal.yaml --profile fast \
    --iterations 300 --beta 5 --out runs/smooth/goal_b5 --quiet
  cp -r runs/smooth/goal_b5/skill artifacts/point/goal_b5
}

paper_course() {
  local s
  local skills="skills.goal.artifact=artifacts/point/goal_b5 skills.gather.artifact=artifacts/point/gather_one_coin"
  for s in 0 1 2 3 4 5; do
    SET=$skills RESULTS=docs/results/hps_10b3c_one_coin_gather1c_goal_b5 scripts/run_hps_comparisons.sh \
      config/hps/point_10b3c_one_coin runs/rkl_b5_s$s $s epsgreedy_h20_g90=base
    SET=$skills RESULTS=docs/results/hps_10b3c_one_coin_forward_kl_goal_b5 scripts/run_hps_comparisons.sh \
      config/hps/point_10b3c_one_coin runs/fkl_b5_s$s $s epsgreedy_h20_g90_fkl=fkl
  done
}

two_coin() {
  # The paper's HPS (point_10b3c/base.yaml, 10k calls) on our two-coin 10b-3c over goal skills of
  # beta 0 / 1 / 5 (the shipped goal_opml and goal; beta 5 trained into runs/smoothness/goal_b5
  # with ITERATIONS, default 300 as the others), swapped in with --set skills.goal.artifact; bridge,
  # gather and box stay the shipped MLPS skills. Per (beta, seed): runs/smoothness/hps_b<beta>_s<seed>
  # (hps_train, then hps_eval over 20 episodes); mlps_eval (meta-test, z-sweep) per skill; copies
  # to docs/results/smoothness_stepscale/.
  local RUNS=runs/smoothness BETAS="0 1 5" SEEDS="0 1 2" RESULTS=docs/results/smoothness_stepscale
  local ITERATIONS=${ITERATIONS:-300}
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
    # The 10b-3c MLPS+HPS experiment with this goal skill.
    cfg=config/hps/point_10b3c/base.yaml
    set_goal=(--set "skills.goal.artifact=$art")
    for s in $SEEDS; do
      out="$RUNS/hps_b${b}_s$s"
      if [ ! -f "$out/done" ]; then
        resume=()
        [ -d "$out/checkpoint" ] && resume=(--resume)
        echo "== HPS over goal beta $b, seed $s"
        devel/lib/mlps_hps/hps_train --config "$cfg" "${set_goal[@]}" --seed "$s" --out "$out" "${resume[@]}" 2>&1 | tr '\r' '\n' | tail -1
        devel/lib/mlps_hps/hps_eval --config "$cfg" "${set_goal[@]}" --artifact "$out/artifact" --episodes 20 > "$out/eval20.txt"
        touch "$out/done"
      fi
      cp "$out/eval.csv" "$RESULTS/hps_b${b}_s${s}_eval.csv"
      cp "$out/eval20.txt" "$RESULTS/hps_b${b}_s${s}_eval20.txt"
      echo "beta $b seed $s: $(tr '\n' ' ' < "$out/eval20.txt")"
    done
  done
}

loss() {
  # The paper's smoothness loss measured after training (mlps_eval --smoothness): every shipped
  # skill trained with and without it, 50 meta-test tasks (seed 2, not the training tasks), one
  # deterministic episode each with its inferred z; docs/results/smoothness_loss/<robot>_<skill>.txt
  # (every task's parameters and z, then the summary lines; scripts/embedding_mds.py draws them).
  local RESULTS=docs/results/smoothness_loss a f
  mkdir -p "$RESULTS"
  for a in point/goal_opml point/goal point/goal_b5 point/goal_opml_600 point/goal_600 \
    point/bridge_opml point/bridge point/gather_one_coin_opml point/gather_one_coin \
    gripper/button_opml gripper/button gripper_pilot/push_opml_bc_iter80 gripper_pilot/push_bc_iter80 \
    gripper_pilot/push_bc_s1_best \
    gripper_pilot/pull_bc_iter210; do
    f="$RESULTS/${a//\//_}.txt"
    [ -s "$f" ] && continue
    devel/lib/mlps_skills/mlps_eval --artifact "artifacts/$a" --tasks 50 --seed 2 --smoothness > "$f.tmp"
    mv "$f.tmp" "$f"
    echo "$a: $(tail -1 "$f")"
  done
  local R=$RESULTS
  /usr/bin/python3 scripts/embedding_mds.py docs/figures/smoothness_embedding_goal.png \
    --title "goal skills by beta, 50 held-out tasks" "beta 0 (goal_opml)=$R/point_goal_opml.txt" \
    "beta 1 (goal)=$R/point_goal.txt" "beta 5 (goal_b5)=$R/point_goal_b5.txt"
  /usr/bin/python3 scripts/embedding_mds.py docs/figures/smoothness_embedding_coffee.png \
    --title "coffee skills, 50 held-out tasks (MDS of z in R^4)" \
    "button, beta 0=$R/gripper_button_opml.txt" "button, beta 0.1=$R/gripper_button.txt" \
    "push pilot, beta 0=$R/gripper_pilot_push_opml_bc_iter80.txt" \
    "push pilot, beta 0.1=$R/gripper_pilot_push_bc_iter80.txt" \
    "pull pilot, beta 0.1=$R/gripper_pilot_pull_bc_iter210.txt"
}

PARTS=("$@")
[ ${#PARTS[@]} -eq 0 ] && PARTS=(goal_b5 paper_course two_coin loss report)
for part in "${PARTS[@]}"; do
  case "$part" in
    goal_b5 | paper_course | two_coin | loss) "$part" ;;
    report) make report ;;
    *) echo "unknown part '$part' (goal_b5 paper_course two_coin loss report)" >&2; exit 2 ;;
  esac
done
