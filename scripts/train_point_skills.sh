#!/bin/bash
# Trains the point robot's skills of the paper with the fast profile and ships them:
#   artifacts/point/<skill>/            the skill artifact (skill.yaml + weights.bin)
#   docs/results/skills/<skill>/        metrics.csv and z_collected.csv of the run
# Usage: [ITERATIONS=N] scripts/train_point_skills.sh [RUN_DIR (default runs/skills)] [skill ...]
# ITERATIONS overrides the profile's outer iterations (mlps_train --iterations; recorded in the
# artifact's provenance and config_effective.yaml).
# Skills: goal goal_opml bridge gather box (default: all), and the variants gather_one_coin
# (config/skills/point_gather_one_coin.yaml) and box_gentle (point_box.yaml with
# --set action_scale=0.75 --seed 2: the robot pushes at 3/4 force; docs/mlps_training.md). One process each after the other
# (~4 min of one core each); a killed run resumes from its checkpoint when started again.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
RUNS=${1:-runs/skills}
shift || true
SKILLS=("$@")
[ ${#SKILLS[@]} -eq 0 ] && SKILLS=(goal goal_opml bridge gather box)
TRAIN=devel/lib/mlps_skills/mlps_train
[ -x "$TRAIN" ] || { echo "build first (make build): $TRAIN missing" >&2; exit 1; }
for s in "${SKILLS[@]}"; do
  base=${s%_opml}
  extra=()
  [ "$s" != "$base" ] && extra=(--beta 0)   # OPML: the same config without the smoothness loss
  # box_gentle: seed 2, the best of seeds 0-5 on a selection seed (docs/experiments/skills_point.sh box_scale)
  if [ "$s" = box_gentle ]; then base=box; extra=(--set action_scale=0.75 --seed 2); fi
  [ -n "${ITERATIONS:-}" ] && extra+=(--iterations "$ITERATIONS")
  out="$RUNS/$s"
  # No checkpoint yet (killed before the first one): start over, deleting the partial run.
  resume=(--overwrite)
  { [ -d "$out/checkpoint" ] || [ -d "$out/checkpoint.prev" ]; } && resume=(--resume)
  echo "== $s: $TRAIN --config config/skills/point_$base.yaml --profile fast ${extra[*]} --out $out"
  "$TRAIN" --config "config/skills/point_$base.yaml" --profile fast "${extra[@]}" --out "$out" \
    --quiet "${resume[@]}"
  rm -rf "artifacts/point/$s" && mkdir -p artifacts/point docs/results/skills/"$s"
  cp -r "$out/skill" "artifacts/point/$s"
  cp "$out/metrics.csv" "$out/z_collected.csv" docs/results/skills/"$s"/
done
