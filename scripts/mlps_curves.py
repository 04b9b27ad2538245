#!/usr/bin/env python3
"""Meta-test success of several mlps_train runs on one figure (python3-matplotlib, numpy only).

  mlps_curves.py OUT.png [--title T] LABEL=METRICS_CSV ...

Each run's periodic meta-test success (the meta_success column of its metrics.csv, on the
run's own held-out test tasks) against environment steps, one line per run, in the order given.
A run still training (metrics_partial.csv) plots as far as it got; its label says so if it
contains "partial".
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def meta_tests(path):
    steps, success = [], []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            try:
                s = float(row["meta_success"])
            except (KeyError, ValueError):
                continue
            if math.isnan(s):
                continue
            steps.append(float(row["env_steps"]) / 1e3)
            success.append(s)
    return steps, success


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+", metavar="LABEL=METRICS_CSV")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    fig, ax = plt.subplots(figsize=(7, 4))
    for spec in a.runs:
        label, sep, path = spec.partition("=")
        if not sep:
            sys.exit(f"mlps_curves.py: '{spec}' is not LABEL=METRICS_CSV")
        steps, success = meta_tests(path)
        if not steps:
            sys.exit(f"mlps_curves.py: no meta-test rows in {path}")
        ax.plot(steps, success, marker=".", label=label)
    ax.set_xlabel("env steps (thousands)")
    ax.set_ylabel("meta-test success")
    ax.set_ylim(-0.05, 1.05)
    ax.axhline(0.9, color="grey", lw=0.8, ls="--")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    if a.title:
        ax.set_title(a.title, fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)


if __name__ == "__main__":
    main()
