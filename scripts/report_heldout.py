"""REPORT lines of docs/experiments/hps_heldout.md, from docs/results/hps_heldout_10b3c/layout<L>/
(hps_heldout.sh): per method and layout the runs whose final policy solves its layout (success
>= 0.9 on the 100 episodes of seed 777) and their mean barriers, the totals, and HPS minus P-DQN
in mean barriers over the paired (layout, seed) runs with a 95% bootstrap interval. make_report.py
calls heldout(); the tests are the page's, fixed before the runs."""
import glob
import os
import re

import numpy as np

SOLVED = 0.9
HPS, PDQN = "epsgreedy_h20_g90", "pdqn_h20_g90"


def _key_values(path):
    with open(path) as f:
        return dict(line.split() for line in f if line.strip())


def final_policies(results):
    """{(method, layout, seed): (success_rate, mean_barriers)} of every evaluated run."""
    runs = {}
    for path in glob.glob(os.path.join(results, "layout*", "*_s*_eval100_seed777.txt")):
        layout = int(re.search(r"layout(\d+)", path).group(1))
        m = re.match(r"(.+)_s(\d+)_eval100_seed777\.txt$", os.path.basename(path))
        if not m:  # the best policy's (<method>_s<seed>_best_eval100_...): not the test's
            continue
        kv = _key_values(path)
        runs[(m.group(1), layout, int(m.group(2)))] = (float(kv["success_rate"]),
                                                       float(kv["mean_barriers"]))
    return runs


def paired_difference(a, b, draws=10000, seed=0):
    """Mean of a - b over paired runs and its 95% percentile bootstrap interval."""
    d = np.asarray(a) - np.asarray(b)
    rng = np.random.default_rng(seed)
    means = rng.choice(d, size=(draws, len(d)), replace=True).mean(axis=1)
    return d.mean(), np.percentile(means, 2.5), np.percentile(means, 97.5)


def heldout(results, report, name="heldout10"):
    d = os.path.join(results, "hps_heldout_10b3c")
    runs = final_policies(d)
    if not runs:
        return
    for method in sorted({m for m, _, _ in runs}):
        mine = {k: v for k, v in runs.items() if k[0] == method}
        for layout in sorted({l for _, l, _ in mine}):
            here = [v for k, v in mine.items() if k[1] == layout]
            report("%s.%s.layout%d.solved" % (name, method, layout),
                   "%d/%d" % (sum(s >= SOLVED for s, _ in here), len(here)))
            report("%s.%s.layout%d.barriers" % (name, method, layout),
                   " ".join("%g" % b for _, b in here))
        report("%s.%s.solved" % (name, method),
               "%d/%d" % (sum(s >= SOLVED for s, _ in mine.values()), len(mine)))
    pairs = sorted((l, s) for m, l, s in runs if m == HPS and (PDQN, l, s) in runs)
    if len(pairs) >= 2:
        diff, lo, hi = paired_difference([runs[(HPS, l, s)][1] for l, s in pairs],
                                         [runs[(PDQN, l, s)][1] for l, s in pairs])
        report("%s.hps_minus_pdqn_barriers" % name,
               "%.2f [%.2f, %.2f] over %d pairs" % (diff, lo, hi, len(pairs)))
