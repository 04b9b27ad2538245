#!/bin/bash
# Reproduces docs/experiments/time.md: the wall time of every committed training run and of the
# demo (bench/train_wall.sh: BENCH train.<...>.wall_s from the runs' logs, demo.wall_s timed now,
# which needs a build), then the micro-benchmarks (make bench).
# Usage: docs/experiments/time.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
make build
(source devel/setup.bash && bash bench/train_wall.sh)
make bench
