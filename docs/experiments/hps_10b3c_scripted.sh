#!/bin/bash
# Reproduces docs/experiments/hps_10b3c_scripted.md: HPS and the PAMDP comparisons (P-DQN, HyAR,
# the HHQN and epsilon-greedy ablations) on 10b-3c over the scripted skills, 3 seeds each
# (config/hps/point_10b3c_scripted/), the report, and one episode of the shipped policy drawn top
# down. Killed runs resume; finished ones are skipped.
# Usage: docs/experiments/hps_10b3c_scripted.sh [RUN_DIR (default runs/hps_10b3c)]
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
RUNS=${1:-runs/hps_10b3c}
RESULTS=docs/results/hps_10b3c_comparisons scripts/run_hps_comparisons.sh \
  config/hps/point_10b3c_scripted "$RUNS" "0 1 2" "hps pdqn hyar hhqn epsgreedy"
make report
devel/lib/mlps_hps/hps_trace --config config/hps/point_10b3c_scripted/base.yaml \
  --artifact artifacts/hps/point_course_10b3c_scripted --out "$RUNS/trace.csv" \
  --geometry "$RUNS/geometry.csv"
/usr/bin/python3 scripts/plot_course.py "$RUNS/trace.csv" "$RUNS/geometry.csv" docs/figures/course_topdown.png
