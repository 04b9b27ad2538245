#!/usr/bin/env bash
# Runs every benchmark: each devel/lib/*/bench_* binary and each bench/*.sh (but this one).
# Each prints `BENCH <name> <value> <unit>` lines. Benchmarks are not tests: they never fail the
# build, but a crashed benchmark is reported.
set -uo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/compute_env.sh
status=0
for b in devel/lib/*/bench_*; do
  [ -x "$b" ] || continue
  "$b" || { echo "bench: $b exited with $?"; status=1; }
done
for s in bench/*.sh; do
  [ "$(basename "$s")" = "run_all.sh" ] && continue
  bash "$s" || { echo "bench: $s exited with $?"; status=1; }
done
exit $status
