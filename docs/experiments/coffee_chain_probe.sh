#!/bin/bash
# Where make-coffee over five learned skills breaks (docs/experiments/hps_make_coffee_learned.md,
# "All five learned"): is it the learned pull's start after the learned reach, or HPS's choice
# of the pull's z? Writes docs/results/coffee_chain_probe/:
#   reach_end.txt       where the learned reach leaves the hand (10 tasks of its family)
#   pull_{own,near}_*   the pull pilot on 20 held-out tasks and a 3^4 z grid on 10, from its own
#                       start (12 cm above the mug) and from the reach's end
#                       (mlps_eval --family-set near_mug_fraction=1)
#   probe_pull_l3.txt   every pull z of a 3^4 grid after the first four calls of HPS seed 0's
#                       best policy on layout 3 (its decisions from hps_trace, below)
# Needs a build (make build). About 3 minutes of one core.
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
OUT=docs/results/coffee_chain_probe
BIN=devel/lib
mkdir -p "$OUT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

$BIN/mlps_skills/mlps_eval --artifact artifacts/gripper/reach --tasks 10 --seed 2 \
  --trace "$tmp/reach.csv" --trace-tasks 10 > /dev/null
python3 - "$tmp/reach.csv" > "$OUT/reach_end.txt" <<'PY'
import csv, sys
first = {}
for r in csv.DictReader(open(sys.argv[1])):
    h = [float(r["hand_%d" % i]) for i in range(3)]
    m = [float(r["mug_%d" % i]) for i in range(3)]
    d = [a - b for a, b in zip(h, m)]
    if r["task"] not in first and sum(x * x for x in d) ** 0.5 < 0.05:  # hand_success
        first[r["task"]] = d
print("task hand-mug dx dy dz at the first step within hand_success (0.05 m) of the mug")
for t, d in first.items():
    print(t, " ".join("%.3f" % x for x in d))
dz = [d[2] for d in first.values()]
lat = [max(abs(d[0]), abs(d[1])) for d in first.values()]
print("dz %.3f..%.3f, max |dx|,|dy| %.3f" % (min(dz), max(dz), max(lat)))
PY

pull=artifacts/gripper_pilot/pull_bc_iter210
for v in own near; do
  start=(); [ $v = near ] && start=(--family-set near_mug_fraction=1)
  $BIN/mlps_skills/mlps_eval --artifact $pull --tasks 20 --seed 2 "${start[@]}" \
    > "$OUT/pull_${v}_tasks20_seed2.txt"
  $BIN/mlps_skills/mlps_eval --artifact $pull --tasks 10 --seed 2 --sweep 3 "${start[@]}" \
    > "$OUT/pull_${v}_sweep3_tasks10_seed2.txt"
done

# The unit z of HPS seed 0's best policy on layout 3 (runs/hps_coffee_learned_pull/layout3/
# hps_s0/artifact_best; its hps_trace: docs/results/coffee_chain_probe/trace_l3_best.txt),
# mapped through the push's and button's bounds; return and reach take no z.
$BIN/mlps_hps/hps_probe --config config/hps/gripper_make_coffee_learned/pull_learned.yaml \
  --set env.family_config.seed=3 --call 0:-0.2596,0.9809,-0.6011,0.1760 \
  --call 1:-0.8862,0.3662,-0.9728,-0.5544 --call 2 --call 3 --skill 4 --grid 3 \
  > "$OUT/probe_pull_l3.txt"
for f in "$OUT"/pull_*.txt; do echo "$f: $(grep -E 'meta-test|z-sweep' "$f" | tail -1)"; done
tail -1 "$OUT/reach_end.txt"
echo "$OUT/probe_pull_l3.txt: $(tail -1 "$OUT/probe_pull_l3.txt")"
