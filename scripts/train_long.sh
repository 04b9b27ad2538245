#!/usr/bin/env bash
# Usage: scripts/train_long.sh NAME CONFIG [mlps_train options ...]
# A long mlps_train run that survives kills and machine changes: runs/NAME holds the run (full
# checkpoints with the replay, outside git) and restarts/NAME its restart point (the checkpoint
# without the replay, the metrics and the best skill; rewritten at every checkpoint; commit it).
# Starts the run, resumes it from runs/NAME/checkpoint, or, on a machine without that, starts it
# from restarts/NAME (mlps_train --resume-from: the replay is refilled by the restored policy).
# Pass the same options every time (the profile, seed, --set ...): a resume checks them.
# MLPS_BIN: the folder of mlps_train (default devel/lib/mlps_skills); NICE: nice level (0).
# Writes the log to runs/NAME.log. Runtime: the run's, see docs/experiments/ant_tier.md and
# coffee_skills.md for the planned wall times.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
name=$1 config=$2
shift 2
bin=${MLPS_BIN:-devel/lib/mlps_skills}
run=runs/$name restart=restarts/$name
mkdir -p runs restarts
if [ -d "$run/checkpoint" ] || [ -d "$run/checkpoint.prev" ]; then
  start=(--resume)
elif [ -f "$restart/state.yaml" ]; then
  start=(--resume-from "$restart")
elif [ -f "$run/metrics.csv" ]; then
  # Killed before its first checkpoint: nothing to resume, start it again.
  echo "train_long.sh: $run has no checkpoint yet; starting it again" >>"runs/$name.log"
  start=(--overwrite)
else
  start=()
fi
exec nice -n "${NICE:-0}" "$bin/mlps_train" --config "$config" --out "$run" "${start[@]}" \
  --restart-point "$restart" "$@" >>"runs/$name.log" 2>&1
