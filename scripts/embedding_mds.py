#!/usr/bin/env python3
"""The paper's smoothness figure: the latent z of each meta-test task, by classical MDS to 2-D
when z has more than 2 dims, coloured by a hidden task parameter, one panel per skill, titled
with the skill's normalised smoothness loss (python3-matplotlib, numpy only).

  embedding_mds.py OUT.png [--param NAME] [--title T] LABEL=MLPS_EVAL_OUTPUT ...

Each input is the output of `mlps_eval --artifact A --tasks N --smoothness` (its `task i
NAME=V ... z=[...]` lines and the `smoothness:` line), e.g. docs/results/smoothness_loss/*.txt.
--param: the hidden parameter that colours the points (default: each file's first one).
"""
import argparse
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mlps_plot import mds  # noqa: E402

TASK = re.compile(r"^task \d+ (?P<params>.*?) z=\[(?P<z>[^\]]*)\] return \S+ success (?P<ok>\d)")
LOSS = re.compile(r"normalized loss ([0-9.]+)")
META = re.compile(r"^meta-test: \d+ tasks, success rate ([0-9.]+)", re.M)


def read(path):
    """(params as {name: array}, z [n, d], success [n], normalised loss or None, meta-test)."""
    params, zs, ok = {}, [], []
    text = open(path).read()
    for line in text.splitlines():
        m = TASK.match(line)
        if not m:
            continue
        for kv in m.group("params").split():
            k, v = kv.split("=")
            params.setdefault(k, []).append(float(v))
        zs.append([float(x) for x in m.group("z").split(",")])
        ok.append(m.group("ok") == "1")
    if not zs:
        sys.exit("embedding_mds.py: no `task i ... z=[...]` lines in %s" % path)
    loss, meta = LOSS.search(text), META.search(text)
    return ({k: np.array(v) for k, v in params.items()}, np.array(zs), np.array(ok),
            float(loss.group(1)) if loss else None, float(meta.group(1)) if meta else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("inputs", nargs="+", metavar="LABEL=FILE")
    ap.add_argument("--param")
    ap.add_argument("--title")
    a = ap.parse_args()
    panels = []
    for spec in a.inputs:
        if "=" not in spec:
            sys.exit("embedding_mds.py: '%s' is not LABEL=FILE" % spec)
        label, path = spec.split("=", 1)
        panels.append((label,) + read(path))
    fig, axes = plt.subplots(1, len(panels), figsize=(3.6 * len(panels), 3.4), squeeze=False)
    for ax, (label, params, z, ok, loss, meta) in zip(axes[0], panels):
        name = a.param or next(iter(params))
        if name not in params:
            sys.exit("embedding_mds.py: no parameter '%s' in %s (has %s)" % (name, label, ", ".join(params)))
        p = mds(z) if z.shape[1] > 2 else z
        sc = ax.scatter(p[:, 0], p[:, 1], c=params[name], cmap="viridis_r", s=18,
                        edgecolors=np.where(ok, "none", "red"), linewidths=0.8)
        fig.colorbar(sc, ax=ax, label=name)
        sub = []
        if loss is not None:
            sub.append("normalised loss %.2f" % loss)
        if meta is not None:
            sub.append("meta-test %.2f" % meta)
        ax.set_title(label + ("\n" + ", ".join(sub) if sub else ""), fontsize=9)
        ax.set_xlabel("MDS 1" if z.shape[1] > 2 else "z0")
        ax.set_ylabel("MDS 2" if z.shape[1] > 2 else "z1")
        ax.tick_params(labelsize=7)
    if a.title:
        fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("wrote %s (red edge: a task the skill failed)" % a.out)


if __name__ == "__main__":
    main()
