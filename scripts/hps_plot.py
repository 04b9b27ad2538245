#!/usr/bin/python3
"""Learning curves of HPS runs, like the paper's figures: mean and one standard deviation over
seeds, one curve per method.

  scripts/hps_plot.py RUN_DIR... [--metric success_rate] [--out curves.png] [--title T]

Each RUN_DIR is an `hps_train --out` directory (its eval.csv is read) or an eval.csv file. Runs are grouped into
methods by their parent directory name (runs/hps/seed0, runs/hps/seed1 -> "hps"), or give
explicit groups as LABEL=DIR1,DIR2,... . Curves are interpolated onto a common step grid and
drawn only where every seed of the method has data. Also prints one summary line per method.
"""
import argparse
import csv
import os
import sys

try:
    import matplotlib
except ImportError:  # e.g. a pyenv python3 first on PATH: Debian's has python3-matplotlib
    sys.exit("hps_plot: no matplotlib in %s; run it with /usr/bin/python3 (apt-get install "
             "python3-matplotlib)" % sys.executable)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METRICS = ("success_rate", "mean_return", "mean_barriers", "mean_decisions")


def read_eval(run_dir):
    # A run dir (its eval.csv) or an eval.csv copied elsewhere (docs/results/...).
    path = run_dir if run_dir.endswith(".csv") else os.path.join(run_dir, "eval.csv")
    if not os.path.exists(path):
        sys.exit("hps_plot: %s has no eval.csv (not an hps_train output dir?)" % run_dir)
    rows = list(csv.DictReader(open(path)))
    # The final evaluation repeats the last step; keep the last row per step.
    by_step = {}
    for r in rows:
        by_step[int(r["high_level_steps"])] = r
    steps = sorted(by_step)
    return steps, by_step


def groups_from_args(items):
    groups = {}
    for item in items:
        if "=" in item:
            label, dirs = item.split("=", 1)
            groups.setdefault(label, []).extend(d for d in dirs.split(",") if d)
        else:
            label = os.path.basename(os.path.dirname(os.path.abspath(item.rstrip("/"))))
            groups.setdefault(label, []).append(item)
    return groups


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run dirs, or LABEL=DIR1,DIR2")
    ap.add_argument("--metric", default="success_rate", choices=METRICS)
    ap.add_argument("--out", default="hps_curves.png")
    ap.add_argument("--title", default="")
    args = ap.parse_args()

    fig, ax = plt.subplots(figsize=(9, 4))
    for label, dirs in groups_from_args(args.runs).items():
        curves = []
        for d in dirs:
            steps, rows = read_eval(d)
            curves.append((np.array(steps, float), np.array([float(rows[s][args.metric]) for s in steps])))
        lo = max(c[0][0] for c in curves)
        hi = min(c[0][-1] for c in curves)
        grid = np.unique(np.concatenate([c[0] for c in curves]))
        grid = grid[(grid >= lo) & (grid <= hi)]
        if grid.size == 0:
            print("hps_plot: %s: the seeds share no step range; skipped" % label)
            continue
        ys = np.stack([np.interp(grid, x, y) for x, y in curves])
        mean, std = ys.mean(0), ys.std(0)
        (line,) = ax.plot(grid, mean, label="%s (%d seeds)" % (label, len(dirs)))
        ax.fill_between(grid, mean - std, mean + std, alpha=0.2, color=line.get_color())
        print("%s: seeds %d, final %s %.3f +- %.3f at %d steps" %
              (label, len(dirs), args.metric, mean[-1], std[-1], int(grid[-1])))
    ax.set_xlabel("high-level steps")
    ax.set_ylabel(args.metric.replace("_", " "))
    if args.title:  # over the whole figure: centred over the axes it runs off the left edge
        fig.suptitle(args.title, fontsize="medium")
    ax.grid(alpha=0.3)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small")  # beside the curves
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print("wrote %s" % args.out)


if __name__ == "__main__":
    main()
