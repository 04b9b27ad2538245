#!/bin/bash
# Reproduces docs/experiments/dtw_vs_euclidean.md: DTW vs pointwise Euclidean distance (the
# paper's appendix figure) for the shipped point skills: dtw_cv on each skill for several seeds
# (each seed = another meta-test posterior z and other rollouts), the pairs in
# OUT_DIR/<skill>_s<seed>.csv, then the mean CV over the seeds (the page: SEEDS 0 1 2, skills goal
# bridge gather, pairs committed under docs/results/dtw_cv/; then make report).
# Usage: [SEEDS="0 1 2"] [EPISODES=10] [TASKS=5] [DTW_CV=path] docs/experiments/dtw_vs_euclidean.sh
#        [OUT_DIR (default runs/dtw_cv)] [skill ... (default goal bridge gather)]
# Skills: artifacts/point/<skill>, config/skills/point_<skill>.yaml.
set -euo pipefail
cd "$(dirname "$0")/../.."
source scripts/lib/compute_env.sh
OUT=${1:-runs/dtw_cv}
shift || true
SKILLS=("$@")
[ ${#SKILLS[@]} -eq 0 ] && SKILLS=(goal bridge gather)
DTW_CV=${DTW_CV:-devel/lib/mlps_skills/dtw_cv}
[ -x "$DTW_CV" ] || { echo "build first (make build) or set DTW_CV: $DTW_CV missing" >&2; exit 1; }
mkdir -p "$OUT"
for s in "${SKILLS[@]}"; do
  log="$OUT/$s.log"
  : > "$log"
  for seed in ${SEEDS:-0 1 2}; do
    echo "== $s seed $seed" | tee -a "$log"
    "$DTW_CV" --config "config/skills/point_$s.yaml" --artifact "artifacts/point/$s" \
      --tasks "${TASKS:-5}" --episodes "${EPISODES:-10}" --seed "$seed" \
      --out "$OUT/${s}_s$seed.csv" | tee -a "$log"
  done
  # Mean (and range) of each CV line over the seeds; nan (no pairs) is left out.
  awk -v skill="$s" '$1 == "CV" && $4 !~ /nan/ { k = $2 " " $3; n[k]++; sum[k] += $4;
        if (!(k in lo) || $4 < lo[k]) lo[k] = $4; if (!(k in hi) || $4 > hi[k]) hi[k] = $4 }
      END { for (k in n) printf "CV_MEAN %s %s %.4f (min %.4f max %.4f, %d seeds)\n",
            skill, k, sum[k] / n[k], lo[k], hi[k], n[k] }' "$log" | sort
done
