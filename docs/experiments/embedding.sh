#!/bin/bash
# Reproduces docs/experiments/embedding.md: the latent-order numbers of every skill (REPORT
# embedding.<skill>.*) and the figure embedding_goal.png, from the committed z_collected.csv of
# the shipped skills (docs/results/skills/<skill>/, written by scripts/train_point_skills.sh, which
# docs/experiments/skills_point.sh runs) and of the beta-5 goal skills. No training.
# Usage: docs/experiments/embedding.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
make report | grep -E "^REPORT embedding\." || true
