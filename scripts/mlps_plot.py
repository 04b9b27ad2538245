#!/usr/bin/env python3
"""Plots of an mlps_train run directory (python3-matplotlib, numpy only).

  mlps_plot.py RUN_DIR [--out DIR]

Writes into DIR (default RUN_DIR):
  learning_curves.png  meta-test success/return, collected returns, losses (Q, V, policy,
                       InfoNCE, smoothness, KL), z statistics against environment steps
  embedding.png        the paper's embedding figure: the collected z (z_collected.csv) as a 2-D
                       scatter coloured by the first hidden parameter (classical MDS when
                       z has more than 2 dims, a strip plot for 1 dim)
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for r in rows:
        for k, v in r.items():
            try:
                x = float(v)
            except (TypeError, ValueError):
                x = math.nan
            cols.setdefault(k, []).append(x)
    return {k: np.array(v) for k, v in cols.items()}


def mds(x, dims=2):
    """Classical (Torgerson) MDS of the rows of x."""
    d2 = np.sum((x[:, None, :] - x[None, :, :]) ** 2, axis=-1)
    n = d2.shape[0]
    j = np.eye(n) - np.ones((n, n)) / n
    b = -0.5 * j @ d2 @ j
    w, v = np.linalg.eigh(b)
    idx = np.argsort(w)[::-1][:dims]
    return v[:, idx] * np.sqrt(np.maximum(w[idx], 0))


def learning_curves(m, out):
    x = m["env_steps"]
    panels = [
        ("meta-test success", ["meta_success"]),
        ("meta-test return", ["meta_return"]),
        ("collected episodes", ["collect_return"]),
        ("critic", ["q_loss", "v_loss"]),
        ("actor", ["policy_loss", "log_pi"]),
        ("encoder", ["nce", "smooth", "kl"]),
        ("z statistics", ["z_norm", "z_var"]),
    ]
    fig, axes = plt.subplots(2, 4, figsize=(16, 7))
    for ax, (title, keys) in zip(axes.flat, panels):
        for k in keys:
            if k not in m:
                continue
            y = m[k]
            ok = ~np.isnan(y)
            ax.plot(x[ok], y[ok], marker="o" if title.startswith("meta") else None, ms=3, label=k)
        ax.set_title(title)
        ax.set_xlabel("environment steps")
        ax.legend(fontsize=7)
    axes.flat[-1].axis("off")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def embedding(z, out):
    zcols = sorted([k for k in z if k.startswith("z") and k[1:].isdigit()], key=lambda s: int(s[1:]))
    fixed = {"repeat", "task", "return", "success"}
    params = [k for k in z if k not in fixed and k not in zcols]
    if not zcols:
        print("no z columns (discrete skill): no embedding plot", file=sys.stderr)
        return
    Z = np.stack([z[k] for k in zcols], axis=1)
    if Z.shape[1] > 2:
        P, xl, yl = mds(Z), "MDS 1", "MDS 2"
    elif Z.shape[1] == 2:
        P, xl, yl = Z, zcols[0], zcols[1]
    else:
        P, xl, yl = np.stack([Z[:, 0], np.zeros(len(Z))], axis=1), zcols[0], ""
    c = z[params[0]] if params else None
    fig, ax = plt.subplots(figsize=(6, 5))
    sc = ax.scatter(P[:, 0], P[:, 1], c=c, cmap="viridis", s=18)
    if params:
        fig.colorbar(sc, ax=ax, label=params[0])
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    ax.set_title("collected skill parameters z")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    out = a.out or a.run_dir
    os.makedirs(out, exist_ok=True)
    mpath = os.path.join(a.run_dir, "metrics.csv")
    if os.path.exists(mpath):
        learning_curves(read_csv(mpath), os.path.join(out, "learning_curves.png"))
        print(os.path.join(out, "learning_curves.png"))
    zpath = os.path.join(a.run_dir, "z_collected.csv")
    if os.path.exists(zpath):
        embedding(read_csv(zpath), os.path.join(out, "embedding.png"))
        print(os.path.join(out, "embedding.png"))


if __name__ == "__main__":
    main()
