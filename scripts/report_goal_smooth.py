#!/usr/bin/python3
"""REPORT lines and the figure of docs/experiments/hps_goal_smooth.md, from
docs/results/hps_goal_smooth/<skill>/hps_s<seed>_eval.csv (hps_goal_smooth.sh): per goal skill
training and HPS seed, the first evaluation (10 episodes, every 100 calls) with success >= 0.9 and
the mean success over the evaluations (the area under the learning curve); per training their
means over the seeds; MLPS minus OPML in that area with the skill training as the unit and a 95%
hierarchical bootstrap interval (trainings resampled within each arm, then seeds within each
training). The test is the page's, fixed before the runs. make_report.py calls goal_smooth().

  scripts/report_goal_smooth.py [RESULTS_DIR] [--figure PNG]
"""
import csv
import glob
import os
import re
import sys

import numpy as np

SOLVED = 0.9
MLPS = ("goal", "goal_600")            # beta 1, 300 and 600 iterations
OPML = ("goal_opml", "goal_opml_600")  # beta 0, the same trainings otherwise
OTHER = ("goal_b5",)                   # beta 5: reported beside, not in the test


def _curve(path):
    """(steps, success) of one run's periodic evaluations (hps_train repeats the last one)."""
    with open(path) as f:
        by_step = {int(r["high_level_steps"]): float(r["success_rate"]) for r in csv.DictReader(f)}
    steps = sorted(by_step)
    return np.array(steps), np.array([by_step[s] for s in steps])


def runs_of(results):
    """{skill: {seed: (steps, success)}}"""
    out = {}
    for path in glob.glob(os.path.join(results, "*", "hps_s*_eval.csv")):
        skill = os.path.basename(os.path.dirname(path))
        seed = int(re.search(r"hps_s(\d+)_eval\.csv$", path).group(1))
        out.setdefault(skill, {})[seed] = _curve(path)
    return out


def first_solved(steps, success):
    hit = np.nonzero(success >= SOLVED)[0]
    return int(steps[hit[0]]) if len(hit) else None


def arm_difference(runs, draws=10000, seed=0):
    """MLPS minus OPML in the mean area, trainings as the unit; 95% hierarchical bootstrap."""
    area = {k: np.array([runs[k][s][1].mean() for s in sorted(runs[k])]) for k in MLPS + OPML}
    point = np.mean([area[k].mean() for k in MLPS]) - np.mean([area[k].mean() for k in OPML])
    rng = np.random.default_rng(seed)

    def arm_mean(arm):
        picked = rng.choice(len(arm), size=len(arm), replace=True)
        return np.mean([rng.choice(area[arm[i]], size=len(area[arm[i]])).mean() for i in picked])

    diffs = [arm_mean(MLPS) - arm_mean(OPML) for _ in range(draws)]
    return point, np.percentile(diffs, 2.5), np.percentile(diffs, 97.5)


def goal_smooth(results, report, figure=None):
    d = os.path.join(results, "hps_goal_smooth")
    runs = runs_of(d)
    if not all(k in runs for k in MLPS + OPML):
        print("report_goal_smooth: runs missing in %s (docs/experiments/hps_goal_smooth.sh)" % d)
        return
    for skill in MLPS + OPML + OTHER:
        if skill not in runs:
            continue
        seeds = sorted(runs[skill])
        first = [first_solved(*runs[skill][s]) for s in seeds]
        area = [runs[skill][s][1].mean() for s in seeds]
        report("goal_smooth.%s.seeds" % skill, len(seeds))
        report("goal_smooth.%s.first_solved_per_seed" % skill,
               ",".join(str(x) if x is not None else "never" for x in first))
        report("goal_smooth.%s.area" % skill, "%.3f +- %.3f" % (np.mean(area), np.std(area)))
        finals = []
        for s in seeds:
            f = os.path.join(d, skill, "hps_s%d_eval100_seed777.txt" % s)
            if os.path.exists(f):
                finals.append(float(re.search(r"success_rate (\S+)", open(f).read()).group(1)))
        if finals:
            report("goal_smooth.%s.final_eval100_per_seed" % skill, ",".join("%g" % x for x in finals))
    point, lo, hi = arm_difference(runs)
    report("goal_smooth.area_mlps_minus_opml", "%.3f [%.3f, %.3f]" % (point, lo, hi))
    if figure:
        _plot(runs, figure)


def _plot(runs, figure):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    for skill in MLPS + OPML + OTHER:
        if skill not in runs:
            continue
        curves = [runs[skill][s] for s in sorted(runs[skill])]
        steps = curves[0][0]
        ys = np.array([c[1] for c in curves if len(c[1]) == len(steps)])
        style = "--" if skill in OPML else (":" if skill in OTHER else "-")
        ax.plot(steps, ys.mean(axis=0), style, label="%s (%d seeds)" % (skill, len(ys)))
    ax.set_xlabel("HPS calls (high-level steps)")
    ax.set_ylabel("success (10 evaluation episodes)")
    ax.set_title("goal_smooth (5 doors, x 7.5 -> 3.5): HPS over each goal skill")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    print("figure %s" % figure)


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    fig = sys.argv[sys.argv.index("--figure") + 1] if "--figure" in sys.argv else \
        "docs/figures/hps_goal_smooth_success.png"
    if fig in args:
        args.remove(fig)
    goal_smooth(os.path.dirname(args[0].rstrip("/")) if args else "docs/results",
                lambda n, v: print("REPORT %s %s" % (n, v)), fig)
