#!/usr/bin/python3
"""Top-down picture of one course episode: the layout and the robot's path coloured by skill.

  scripts/plot_course.py TRACE.csv GEOMETRY.csv OUT.png [--per-row N] [--title T]

TRACE.csv and GEOMETRY.csv are what `hps_trace --out TRACE.csv --geometry GEOMETRY.csv` writes
(mlps_hps/episode_trace.h). The corridor runs along +y; it is drawn lying down (y to the right)
and wrapped into panels of N barriers each (default 5), so a 10-barrier course stays readable.
The call boundaries are marked with the decision index.
"""
import argparse
import csv
import sys

try:
    import matplotlib
except ImportError:  # e.g. a pyenv python3 first on PATH: Debian's has python3-matplotlib
    sys.exit("plot_course: no matplotlib in %s; run it with /usr/bin/python3 (apt-get install "
             "python3-matplotlib)" % sys.executable)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Patch, Rectangle  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

# Drawn bottom to top: floors, then what lies on them.
STYLE = {
    "floor": dict(fc="#e8e8e8", ec="none", z=0),
    "chasm": dict(fc="#30303a", ec="none", z=1),
    "gap": dict(fc="#30303a", ec="none", z=1),
    "bridge": dict(fc="#a0784a", ec="#6b4f2e", z=2),
    "wall": dict(fc="#777780", ec="#505058", z=3),
    "box": dict(fc="#d98c33", ec="#8a5518", z=3),
}
SKILL_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#e377c2"]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    return float(row[key])


def panels(segments, per_row):
    """[(y0, y1, [barrier indices])] covering the course, per_row barriers each."""
    segments = sorted(segments, key=lambda s: int(s["barrier"]))
    out = []
    for i in range(0, len(segments), per_row):
        chunk = segments[i:i + per_row]
        out.append((num(chunk[0], "y0"), num(chunk[-1], "y1"), [int(s["barrier"]) for s in chunk]))
    return out


def draw_layout(ax, geometry, y0, y1):
    pad = 1.0
    for g in geometry:
        kind = g["kind"]
        gx0, gy0, gx1, gy1 = (num(g, k) for k in ("x0", "y0", "x1", "y1"))
        if gy1 < y0 - pad or gy0 > y1 + pad:
            continue
        if kind in STYLE:
            s = STYLE[kind]
            ax.add_patch(Rectangle((gy0, gx0), gy1 - gy0, gx1 - gx0, facecolor=s["fc"],
                                   edgecolor=s["ec"], lw=0.6, zorder=s["z"]))
        elif kind in ("door", "coin", "goal"):
            cy, cx, r = (gy0 + gy1) / 2, (gx0 + gx1) / 2, (gx1 - gx0) / 2
            if kind == "door":  # the gap in the wall: a translucent band across it
                ax.add_patch(Rectangle((cy - 0.35, cx - r), 0.7, 2 * r, facecolor="#6fa8ff",
                                       alpha=0.5, edgecolor="none", zorder=3))
            elif kind == "coin":
                ax.add_patch(Circle((cy, cx), max(r, 0.35), facecolor="#ffd11a",
                                    edgecolor="#a88400", lw=0.8, zorder=4))
            else:
                final = g["barrier"] == "-1"
                ax.add_patch(Circle((cy, cx), r, facecolor="#33cc55", alpha=0.55 if final else 0.3,
                                    edgecolor="#1b7a31", lw=1.2 if final else 0.6, zorder=2))
        elif kind == "start":
            ax.plot([gy0], [gx0], marker="s", color="black", ms=6, zorder=6)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("geometry")
    ap.add_argument("out")
    ap.add_argument("--per-row", type=int, default=5, help="barriers per panel")
    ap.add_argument("--title", default=None)
    a = ap.parse_args()
    trace = read_csv(a.trace)
    geometry = read_csv(a.geometry)
    if not trace:
        sys.exit("plot_course: %s has no steps" % a.trace)
    segments = [g for g in geometry if g["kind"] == "segment"]
    if not segments:
        sys.exit("plot_course: %s has no segment rows (not a corridor course?)" % a.geometry)
    walls = [g for g in geometry if g["kind"] == "wall" and g["barrier"] == "-1"]
    xs = [num(g, "x0") for g in walls] + [num(g, "x1") for g in walls] or [-12.0, 12.0]
    xlo, xhi = min(xs), max(xs)

    skills = []
    for r in trace:
        if r["skill"] not in skills:
            skills.append(r["skill"])
    colour = {s: SKILL_COLOURS[i % len(SKILL_COLOURS)] for i, s in enumerate(skills)}
    start = next((g for g in geometry if g["kind"] == "start"), None)
    px = [num(start, "x0")] if start else []
    py = [num(start, "y0")] if start else []
    px += [num(r, "x") for r in trace]
    py += [num(r, "y") for r in trace]
    off = 1 if start else 0

    rows = panels(segments, max(1, a.per_row))
    span = max(y1 - y0 for y0, y1, _ in rows) + 8
    width = min(22.0, max(8.0, span / 7.0))
    height_per = width * (xhi - xlo + 6) / span + 0.6
    fig, axes = plt.subplots(len(rows), 1, figsize=(width, height_per * len(rows) + 0.8),
                             squeeze=False)
    family = {int(s["barrier"]): s["name"] for s in segments}
    last_y = num(segments[-1], "y1") if segments else 0
    for ax, (y0, y1, barriers) in zip(axes[:, 0], rows):
        lo = y0 - (4.5 if barriers[0] == 0 else 0.5)
        hi = y1 + (4.5 if abs(y1 - last_y) < 1e-9 else 0.5)
        draw_layout(ax, geometry, lo, hi)
        for s in segments:
            b = int(s["barrier"])
            if b in barriers:
                ax.axvline(num(s, "y0"), color="#bbbbbb", lw=0.6, ls=":", zorder=0)
                ax.text((num(s, "y0") + num(s, "y1")) / 2, xhi + 0.6, "%d: %s" % (b, family[b]),
                        ha="center", va="bottom", fontsize=8)
        # The path, one polyline per call (joined to the previous call's last point).
        i = 0
        while i < len(trace):
            j = i
            while j < len(trace) and trace[j]["decision"] == trace[i]["decision"]:
                j += 1
            first = max(i + off - 1, 0)  # the point this call starts from
            seg_x, seg_y = px[first:j + off], py[first:j + off]
            ax.plot(seg_y, seg_x, color=colour[trace[i]["skill"]], lw=1.8, zorder=5,
                    solid_capstyle="round")
            ax.plot([seg_y[0]], [seg_x[0]], marker="o", ms=4, color="white",
                    markeredgecolor=colour[trace[i]["skill"]], zorder=6)
            if lo <= seg_y[0] <= hi:
                ax.annotate(trace[i]["decision"], (seg_y[0], seg_x[0]), textcoords="offset points",
                            xytext=(3, 4), fontsize=7, zorder=7)
            i = j
        ax.plot([py[-1]], [px[-1]], marker="*", ms=10, color=colour[trace[-1]["skill"]],
                markeredgecolor="black", zorder=7)
        ax.set_xlim(lo, hi)
        ax.set_ylim(xlo - 0.5, xhi + 2.5)
        ax.set_aspect("equal")
        ax.set_xlabel("y (along the course)")
        ax.set_ylabel("x")
        ax.tick_params(labelsize=7)

    handles = [Line2D([], [], color=colour[s], lw=2.5, label="skill: " + s) for s in skills]
    present = {g["kind"] for g in geometry}
    layout_handles = [
        ("wall", Patch(facecolor=STYLE["wall"]["fc"], label="wall")),
        ("door", Patch(facecolor="#6fa8ff", alpha=0.5, label="door")),
        ("bridge", Patch(facecolor=STYLE["bridge"]["fc"], label="bridge")),
        ("chasm", Patch(facecolor=STYLE["chasm"]["fc"], label="chasm / gap")),
        ("gap", Patch(facecolor=STYLE["gap"]["fc"], label="chasm / gap")),
        ("box", Patch(facecolor=STYLE["box"]["fc"], label="box")),
        ("coin", Line2D([], [], marker="o", ls="", color="#ffd11a", markeredgecolor="#a88400",
                        label="coin")),
        ("goal", Line2D([], [], marker="o", ls="", color="#33cc55", alpha=0.6, label="goal")),
    ]
    labels = set()
    for kind, h in layout_handles:
        if kind in present and h.get_label() not in labels:
            labels.add(h.get_label())
            handles.append(h)
    handles += [Line2D([], [], marker="o", ls="", color="white", markeredgecolor="black",
                       label="call start (decision)"),
                Line2D([], [], marker="s", ls="", color="black", label="start")]
    ret = sum(num(r, "reward") for r in trace)
    ncalls = len({r["decision"] for r in trace})
    title = a.title or "%d barriers, %d calls, %d low-level steps, return %.0f" % (
        len(segments), ncalls, len(trace), ret)
    fig.suptitle(title, fontsize=10)
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 7), fontsize=8,
               frameon=False)
    fig.tight_layout(rect=(0, 0.06 if len(rows) > 1 else 0.12, 1, 0.96))
    fig.savefig(a.out, dpi=130)
    print("wrote %s (%d steps, %d calls, skills: %s)" % (a.out, len(trace), ncalls,
                                                           ", ".join(skills)))


if __name__ == "__main__":
    main()
