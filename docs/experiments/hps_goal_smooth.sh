#!/bin/bash
# Reproduces docs/experiments/hps_goal_smooth.md: HPS on goal_smooth (5 doorways, door x 7.5 ->
# 3.5) over each shipped point goal skill in turn, HPS seeds 0-4, then the report
# (scripts/report_goal_smooth.py). Killed runs resume; finished runs are skipped.
# About 25 runs of 1-2 minutes on one core.
# Usage: [SEEDS="0 1 2 3 4"] [SKILLS="goal goal_600 goal_b5 goal_opml goal_opml_600"]
#        docs/experiments/hps_goal_smooth.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
SEEDS=${SEEDS:-0 1 2 3 4}
SKILLS=${SKILLS:-goal goal_600 goal_b5 goal_opml goal_opml_600}
for skill in $SKILLS; do
  SET="skills.goal.artifact=artifacts/point/$skill" EVAL100=1 \
    RESULTS=docs/results/hps_goal_smooth/$skill \
    scripts/run_hps_comparisons.sh config/hps/point_goal_smooth runs/hps_goal_smooth/$skill \
    "$SEEDS" hps
done
/usr/bin/python3 scripts/report_goal_smooth.py docs/results/hps_goal_smooth
