#!/bin/bash
# Where an HPS policy's calls pass nothing: replays N episodes with hps_trace (seeds FIRST ..
# FIRST+N-1) and counts, per barrier family and called skill, the calls that passed no barrier,
# with how many of them ran the skill's whole duration (low_steps = the longest low_steps seen
# for that skill). Prints the episodes solved, one line per (family, skill) with a wasted call and,
# for HPS, how many calls the critic rated another skill above (pi_d stopped following Q there;
# P-DQN calls its critic's argmax, so 0 there).
# SKILL_DURATION=NAME=T replays them with skill NAME's calls of up to T steps (hps_trace
# --skill-duration; the policy as trained). SET="KEY=VALUE ..." as for scripts/run_hps_comparisons.sh
# (hps_trace --set: the experiment the policy was trained with).
# Usage: [HPS_BIN=DIR] [SKILL_DURATION=box=500] [SET=...] scripts/wasted_calls.sh CONFIG ARTIFACT
#        [FIRST (default 100)] [N (default 40)]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
[ $# -ge 2 ] || { sed -n '2,11p' "$0" >&2; exit 2; }
cfg=$1 artifact=$2 first=${3:-100} n=${4:-40}
TRACE=${HPS_BIN:-devel/lib/mlps_hps}/hps_trace
[ -x "$TRACE" ] || { echo "build first (make build): $TRACE missing" >&2; exit 1; }
options=()
[ -n "${SKILL_DURATION:-}" ] && options=(--skill-duration "$SKILL_DURATION")
for kv in ${SET:-}; do options+=(--set "$kv"); done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for ((s = first; s < first + n; ++s)); do
  "$TRACE" --config "$cfg" --artifact "$artifact" --out "$tmp/trace.csv" --seed "$s" "${options[@]}" > "$tmp/$s.txt"
done
echo "episodes $n solved $(cat "$tmp"/[0-9]*.txt | grep -c '^success 1' || true)"
# call lines: call C at_barrier B (family) skill NAME [z ...] low_steps L reward R barriers P reason X
cat "$tmp"/[0-9]*.txt | awk '
  $1 == "call" {
    for (i = 1; i <= NF; ++i) { if ($i == "low_steps") steps = $(i + 1); if ($i == "reward") r = $(i + 1) }
    fam = $5; gsub(/[()]/, "", fam); key = fam " " $7
    calls[key]++; if (steps > longest[$7]) longest[$7] = steps
    if (r + 0 <= 0) { wasted[key]++; wsteps[key, wasted[key]] = steps }
    # hps_trace appends "[pi_d NAME P ...] q NAME Q ..." for HPS and P-DQN: is the called skill the one the critic rates highest?
    for (i = 1; i <= NF; ++i) if ($i == "q") break
    if (i < NF) {
      best = ""; for (j = i + 1; j < NF; j += 2) { qv[$j] = $(j + 1) + 0; if (best == "" || qv[$j] > qv[best]) best = $j }
      rated++; if (best != $7) { other++; if (r + 0 <= 0) wasted_other++ }
      if (r + 0 <= 0) rated_wasted++
    }
  }
  END {
    if (rated > 0)
      printf "critic rates another skill above the called one: %d of %d calls, %d of the %d that passed nothing\n", other, rated, wasted_other, rated_wasted
    for (k in wasted) {
      split(k, p, " "); full = 0
      for (j = 1; j <= wasted[k]; ++j) if (wsteps[k, j] == longest[p[2]]) full++
      printf "barrier %s skill %s: %d of %d calls passed nothing, %d of them ran %d steps\n", p[1], p[2], wasted[k], calls[k], full, longest[p[2]]
    }
  }' | sort
