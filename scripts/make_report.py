#!/usr/bin/python3
"""The figures and numbers of the results pages (docs/results.md and docs/experiments/*.md), from
the CSVs the runs committed under docs/results/ (run with /usr/bin/python3: Debian's
python3-matplotlib). `make report` runs it.

  scripts/make_report.py [--results docs/results] [--figures docs/figures]

Prints one line per number the pages quote (`REPORT <name> <value>`; each page names the lines it
quotes), and writes:
  <comparison>_success.png / _barriers.png  HPS learning curves, mean +- 1 std over seeds, one pair
                            per directory of COMPARISONS (hps_plot.py)
  skills_meta_test.png      periodic meta-test success per skill against iterations, one panel
                            per task family (MLPS solid, OPML dashed)
  embedding_goal.png        collected z of the goal skills (beta 0, 1, 5; 300 and 600 iterations)
                            coloured by door x
  smoothness_hps10onecoin_{reverse,forward}_kl.png, hps_10b3c_one_coin_pdqn_vs_hps_success.png
"""
import argparse
import csv
import glob
import math
import os
import re
import subprocess
import sys

try:
    import matplotlib
except ImportError:
    sys.exit("make_report: no matplotlib in %s; run it with /usr/bin/python3" % sys.executable)
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_goal_smooth import goal_smooth  # noqa: E402
from report_heldout import heldout  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
LABELS = {"hps": "HPS (joint critic)", "opml": "OPML+HPS", "pdqn": "P-DQN", "hyar": "HyAR", "hhqn": "HHQN (two critics)",
          "epsgreedy": "HPS, epsilon-greedy k", "flat_sac": "flat SAC (dense)",
          "epsgreedy_h20": "HPS, eps-greedy k, uniform z, 20-call training episodes",
          "opml_epsgreedy_h20": "OPML+HPS, the same exploration", "pdqn_h20": "P-DQN, 20-call training episodes",
          "epsgreedy_h20_twin": "the same HPS, twin critic",
          "epsgreedy_h20_g90": "HPS: eps-greedy k, uniform z, 20-call episodes, gamma 0.9",
          "opml_epsgreedy_h20_g90": "OPML+HPS (that HPS)", "pdqn_h20_g90": "P-DQN (20-call episodes, gamma 0.9)",
          "hyar_h20_g90": "HyAR (20-call episodes, gamma 0.9)",
          "hhqn_epsgreedy_h20_g90": "HHQN: that HPS with two critics",
          "epsgreedy_h20_g90_fkl": "MLPS+HPS (eps-greedy k, gamma 0.9), pi_d by the forward KL",
          "opml_epsgreedy_h20_g90_fkl": "OPML+HPS (the same HPS), pi_d by the forward KL"}
# Counted in primitive steps, not skill calls: reported, but kept out of the call-axis figures.
PRIMITIVE_STEP_METHODS = {"flat_sac"}
LATE_STEP = 10000  # "late" evaluations of the 30k-call runs: how well a run keeps what it learned


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def key_values(path):
    """hps_eval's output / evaluation.txt: one "key value" pair per line."""
    with open(path) as f:
        return dict(line.split() for line in f if line.strip())


def report(name, value):
    print("REPORT %s %s" % (name, value))


def runs_of(d):
    """{method: [<method>_s<seed>_eval.csv, ...]} of a results directory, sorted by file name."""
    runs = {}
    for p in sorted(glob.glob(os.path.join(d, "*_s*_eval.csv"))):
        m = re.match(r"(.+)_s(\d+)_eval\.csv$", os.path.basename(p))
        runs.setdefault(m.group(1), []).append(p)
    return runs


def success_rate_of(f):
    """The success rate an mlps_eval output file reports (its first "success rate X")."""
    return float(re.search(r"success rate ([0-9.]+)", open(f).read()).group(1))


def meta_test_400(stem):
    """The mean success of <stem>_tasks200_seed2.txt and _seed3.txt (mlps_eval's 400 report tasks),
    or None if either is missing."""
    files = ["%s_tasks200_seed%d.txt" % (stem, s) for s in (2, 3)]
    return np.mean([success_rate_of(f) for f in files]) if all(map(os.path.exists, files)) else None


def first_solved(eval_csv):
    """The first high-level step whose evaluation solved the course, or None."""
    return next((int(r["high_level_steps"]) for r in rows(eval_csv) if float(r["success_rate"]) >= 1.0),
                None)


def comparisons(results, figures, name="hps_10b3c_comparisons", prefix="hps10", skills="scripted skills",
                course="10b-3c"):
    d = os.path.join(results, name)
    runs = runs_of(d)
    if not runs:
        print("make_report: no runs in %s (scripts/run_hps_comparisons.sh writes them)" % d)
        return
    order = [m for m in LABELS if m in runs] + [m for m in runs if m not in LABELS]
    for metric in ("success_rate", "mean_barriers"):
        groups = ["%s=%s" % (LABELS.get(m, m), ",".join(runs[m])) for m in order
                  if m not in PRIMITIVE_STEP_METHODS]
        out = os.path.join(figures, "%s_%s.png" % (name.replace("/", "_"),
                                                   "success" if metric == "success_rate" else "barriers"))
        title = "%s, %s" % (course, skills) if course.startswith("make-coffee") else \
            "point course %s, %s" % (course, skills)
        subprocess.run([sys.executable, os.path.join(HERE, "hps_plot.py"), *groups, "--metric", metric,
                        "--out", out, "--title", title],
                       check=True, stdout=subprocess.DEVNULL)
    for m in order:
        finals = {"success_rate": [], "mean_barriers": [], "mean_decisions": []}
        for p in runs[m]:
            kv = key_values(p.replace("_eval.csv", "_eval20.txt"))
            for k in finals:
                finals[k].append(float(kv[k]))
        n = len(runs[m])
        report("%s.%s.seeds" % (prefix, m), n)
        for k, v in finals.items():
            report("%s.%s.eval20_%s" % (prefix, m, k), "%.2f +- %.2f" % (np.mean(v), np.std(v)))
            report("%s.%s.eval20_%s_per_seed" % (prefix, m, k), ",".join("%g" % x for x in v))
        # first high-level step at which the 5-episode evaluation solved the course, per seed
        first = [first_solved(p) for p in runs[m]]
        report("%s.%s.first_solved_step" % (prefix, m),
               ",".join(str(x) if x is not None else "never" for x in first))
        # per run one row per step (hps_train repeats its final evaluation as the last row)
        late = [r for p in runs[m] for r in {x["high_level_steps"]: x for x in rows(p)}.values()
                if int(r["high_level_steps"]) >= LATE_STEP]
        if len(late) > 2 * n:  # runs longer than the late step, not just a final row
            solved = sum(float(r["success_rate"]) >= 1.0 for r in late)
            report("%s.%s.evals_from_%d_solved" % (prefix, m, LATE_STEP), "%d of %d" % (solved, len(late)))
            report("%s.%s.evals_from_%d_mean_barriers" % (prefix, m, LATE_STEP),
                   "%.2f" % np.mean([float(r["mean_barriers"]) for r in late]))
        # hps_train's artifact_best (the best 5-episode evaluation), re-evaluated on 20 episodes;
        # the final policies with a longer high-level horizon (30 calls instead of the course's
        # tpamdp.max_decisions); both on 100 other episodes (hps_eval --seed 777); and each with
        # box calls of up to 500 steps instead of the trained 300 (--skill-duration box=500),
        # where the runs kept such evaluations
        labels = (("best_eval20", ("success_rate", "mean_barriers")),
                  ("eval20_horizon30", ("success_rate", "mean_barriers", "mean_decisions")),
                  ("eval100_seed777", ("success_rate", "mean_barriers")),
                  ("best_eval100_seed777", ("success_rate", "mean_barriers")))
        labels += (("eval20_box500", ("success_rate", "mean_barriers")),
                   ("best_eval20_box500", ("success_rate", "mean_barriers")),
                   ("eval20_horizon30_box500", ("success_rate", "mean_barriers", "mean_decisions")),
                   ("eval100_seed777_box500", ("success_rate", "mean_barriers")),
                   ("best_eval100_seed777_box500", ("success_rate", "mean_barriers")))
        for label, keys in labels:
            files = [p.replace("_eval.csv", "_%s.txt" % label) for p in runs[m]]
            if all(os.path.exists(f) for f in files):
                for k in keys:
                    report("%s.%s.%s_%s_per_seed" % (prefix, m, label, k),
                           ",".join("%g" % float(key_values(f)[k]) for f in files))


def meta_test(results, figures):
    skills = sorted(os.path.basename(os.path.dirname(p))
                    for p in glob.glob(os.path.join(results, "skills", "*", "metrics.csv")))
    if not skills:
        return
    # One panel per task family, MLPS solid and OPML (beta 0) dashed, so that the curves of a
    # family can be told apart.
    panels = ["goal", "bridge", "gather", "box"]
    panel_of = lambda s: next((p for p in panels if s.startswith(p)), panels[-1])
    fig, axes = plt.subplots(1, len(panels), figsize=(4 * len(panels), 3.6), sharey=True)
    for s in skills:
        r = [x for x in rows(os.path.join(results, "skills", s, "metrics.csv")) if x["meta_success"] != "nan"]
        it = [int(x["iteration"]) for x in r]
        ok = [float(x["meta_success"]) for x in r]
        ax = axes[panels.index(panel_of(s))]
        ax.plot(it, ok, marker="o", ms=2, lw=1, ls="--" if "opml" in s else "-", label=s)
        report("skill.%s.meta_success_last" % s, "%.2f" % ok[-1])
        report("skill.%s.meta_success_best" % s, "%.2f" % max(ok))
    for ax, p in zip(axes, panels):
        ax.set_title(p)
        ax.set_xlabel("iteration")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    axes[0].set_ylabel("periodic meta-test success (10 tasks)")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "skills_meta_test.png"), dpi=120)
    plt.close(fig)


def spearman(a, b):
    ra = np.argsort(np.argsort(a)).astype(float)
    rb = np.argsort(np.argsort(b)).astype(float)
    return float(np.corrcoef(ra, rb)[0, 1])


def latent_order(d, name):
    """From a run's z_collected.csv (the posterior z of the training tasks; the hidden parameter
    is its column before z0): the rank correlation of latent distance with hidden-parameter
    distance over all pairs of samples, and the best single z dimension's |Spearman| with the
    parameter, reported as embedding.<name>.*, with the iterations in which the DTW smoothness
    term acted (metrics.csv). Returns (hidden, z, rho, best)."""
    r = rows(os.path.join(d, "z_collected.csv"))
    column = list(r[0].keys())[list(r[0].keys()).index("z0") - 1]
    hidden = np.array([float(x[column]) for x in r])
    z = np.array([[float(x["z0"]), float(x["z1"])] for x in r])
    i, j = np.triu_indices(len(hidden), 1)
    rho = spearman(np.abs(hidden[i] - hidden[j]), np.linalg.norm(z[i] - z[j], axis=1))
    best = max(abs(spearman(hidden, z[:, 0])), abs(spearman(hidden, z[:, 1])))
    report("embedding.%s.distance_spearman" % name, "%.2f" % rho)
    report("embedding.%s.best_dim_abs_spearman" % name, "%.2f" % best)
    metrics = os.path.join(d, "metrics.csv")
    if os.path.exists(metrics):
        m = rows(metrics)
        report("embedding.%s.dtw_active_iterations" % name,
               "%d of %d" % (sum(float(x["dtw_active"]) > 0 for x in m), len(m)))
    return hidden, z, rho, best


def embedding_mlps_vs_opml(results):
    """The same numbers for the other skills trained with and without the smoothness loss
    (bridge: wind; gather-one-coin: the first coin's x), docs/experiments/skills_point.md."""
    for s in ("bridge", "bridge_opml", "gather_one_coin", "gather_one_coin_opml"):
        d = os.path.join(results, "skills", s)
        if os.path.exists(os.path.join(d, "z_collected.csv")):
            latent_order(d, s)


def skills_eval(results):
    """mlps_eval of the skills trained with and without the smoothness loss or with beta 5
    (docs/experiments/skills_point.md, smoothness.md), from docs/results/skills_eval/<skill>_{eval20,eval50,tasks200_seed2,tasks200_seed3}.txt."""
    d = os.path.join(results, "skills_eval")
    for f in sorted(glob.glob(os.path.join(d, "*_eval*.txt"))):
        m = re.match(r"(.+)_eval(\d+)\.txt$", os.path.basename(f))
        report("skills_eval.%s.meta_test_%s" % m.groups(), "%.3f" % success_rate_of(f))
        cov = re.search(r"coverage ([0-9.]+)", open(f).read())
        if cov:
            report("skills_eval.%s.sweep_coverage_%s" % m.groups(), cov.group(1))
    for f in sorted(glob.glob(os.path.join(d, "*_tasks200_seed2.txt"))):
        stem = f[:-len("_tasks200_seed2.txt")]
        rate = meta_test_400(stem)
        if rate is not None:
            report("skills_eval.%s.meta_test_400" % os.path.basename(stem), "%.4f" % rate)


def embedding(results, figures):
    # the shipped goal skills (beta 1 and 0, 300 and 600 iterations) and the smoothness
    # experiment's beta-5 one (docs/experiments/smoothness.md)
    sources = {"goal": os.path.join(results, "skills", "goal"),
               "goal_opml": os.path.join(results, "skills", "goal_opml"),
               "goal_600": os.path.join(results, "skills", "goal_600"),  # the same runs, 600 iterations
               "goal_opml_600": os.path.join(results, "skills", "goal_opml_600"),
               "goal_b5": os.path.join(results, "smoothness_stepscale", "goal_b5"),
               "goal_b5_600": os.path.join(results, "smoothness_goal600", "goal_b5")}
    pairs = [s for s, d in sources.items() if os.path.exists(os.path.join(d, "z_collected.csv"))]
    if not pairs:
        return
    # Rows: 300 and 600 iterations; columns: beta 0 (OPML), 1 (MLPS), 5.
    grid = {"goal_opml": (0, 0), "goal": (0, 1), "goal_b5": (0, 2),
            "goal_opml_600": (1, 0), "goal_600": (1, 1), "goal_b5_600": (1, 2)}
    fig, axes = plt.subplots(2, 3, figsize=(14, 8), squeeze=False)
    for ax in axes.flat:
        ax.set_visible(False)
    for s in pairs:
        ax = axes[grid[s]]
        ax.set_visible(True)
        hidden, z, rho, best = latent_order(sources[s], s)
        sc = ax.scatter(z[:, 0], z[:, 1], c=hidden, cmap="viridis", s=25)
        fig.colorbar(sc, ax=ax, label="door x (hidden)")
        ax.set_title("%s, beta %s: rank corr. %.2f" % (s, "015"[grid[s][1]], rho))
        ax.set_xlabel("z0")
        ax.set_ylabel("z1")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "embedding_goal.png"), dpi=120)
    plt.close(fig)


def gather_tasks(results):
    """The gather variants of docs/mlps_training.md ("gather with more training tasks"): meta-test
    on 400 held-out tasks, z-sweep coverage, and from the collected z of the training tasks how
    often coin 1 / both coins / the goal were reached and how well the posterior orders the coins."""
    d = os.path.join(results, "gather_tasks")
    for run in sorted(os.listdir(d)) if os.path.isdir(d) else []:
        mt = os.path.join(d, run, "meta_test_400.txt")
        if os.path.exists(mt):
            rates = [float(re.search(r"success rate ([0-9.]+)", line).group(1)) for line in open(mt)]
            report("gather.%s.meta_test_400" % run, "%.3f" % np.mean(rates))
        sw = os.path.join(d, run, "sweep_100.txt")
        if os.path.exists(sw):
            report("gather.%s.sweep_coverage_100" % run, re.search(r"coverage ([0-9.]+)", open(sw).read()).group(1))
        zc = os.path.join(d, run, "z_collected.csv")
        if run == "shipped":  # artifacts/point/gather's run keeps its CSVs with the other skills'
            zc = os.path.join(results, "skills", "gather", "z_collected.csv")
        if not os.path.exists(zc):
            continue
        r = rows(zc)
        ret = np.array([float(x["return"]) for x in r])
        z = np.array([[float(x["z0"]), float(x["z1"])] for x in r])
        # returns: coin 1 is +10 plus ~5 of progress, both coins +20 plus ~11
        report("gather.%s.collected_coin1_both_success" % run, "%.2f, %.2f, %.2f" % (
            np.mean(ret > 12), np.mean(ret > 30), np.mean([float(x["success"]) for x in r])))
        for c in ("coin1_x", "coin2_x"):
            v = np.array([float(x[c]) for x in r])
            report("gather.%s.best_dim_abs_spearman_%s" % (run, c),
                   "%.2f" % max(abs(spearman(v, z[:, 0])), abs(spearman(v, z[:, 1]))))


def gather_one_coin_900(results):
    """gather_one_coin trained on to 900 iterations, 2 seeds (docs/experiments/skills_point.sh gather_900): each
    policy's mlps_eval success on the selection seed (100 tasks) and on the 400 report tasks."""
    d = os.path.join(results, "gather_one_coin_900")
    for sel in sorted(glob.glob(os.path.join(d, "*_tasks100_seed1.txt"))):
        name = os.path.basename(sel)[:-len("_tasks100_seed1.txt")]
        report("gather_one_coin_900.%s.select_100" % name, "%.3f" % success_rate_of(sel))
        rate = meta_test_400(os.path.join(d, name))
        if rate is not None:
            report("gather_one_coin_900.%s.meta_test_400" % name, "%.4f" % rate)


def box_action_scale(results):
    """The box skill at full and at 3/4 force, per seed (docs/experiments/skills_point.sh box_scale): mlps_eval's
    success on 200 tasks of the selection seed and of the default (reported) seed."""
    d = os.path.join(results, "box_action_scale")
    if not os.path.isdir(d):
        return
    for variant in ("full", "gentle"):
        for split in ("select", "test"):
            files = sorted(glob.glob(os.path.join(d, "%s_s*_%s.txt" % (variant, split))),
                           key=lambda f: int(re.search(r"_s([0-9]+)_", f).group(1)))
            rates = [success_rate_of(f) for f in files]
            if rates:
                report("box.%s.%s_200" % (variant, split), ", ".join("%.3f" % r for r in rates))
                report("box.%s.%s_200_mean" % (variant, split), "%.3f" % np.mean(rates))


# The HPS comparison directories under docs/results (scripts/run_hps_comparisons.sh writes them):
# (directory, REPORT prefix, skills in the figure title, course).
COMPARISONS = [
    ("hps_10b3c_comparisons", "hps10", "scripted skills", "10b-3c"),
    ("hps_10b3c_learned_comparisons", "hps10learned", "MLPS skills", "10b-3c"),
    # the same experiments over the skills retrained with context_step_scale: own (goal, goal_opml)
    ("hps_10b3c_learned_stepscale", "hps10stepscale", "MLPS skills, step-scaled goal encoder", "10b-3c"),
    ("hps_10b3c_learned_stepscale_cmp", "hps10stepscalecmp",
     "MLPS skills, step-scaled goal encoder, 10k calls", "10b-3c"),
    # the gamma-0.9 variant there with pi_d fitted by the forward KL (discrete_loss forward_kl)
    ("hps_10b3c_learned_forward_kl", "hps10learnedforwardkl",
     "MLPS skills, discrete_loss forward_kl", "10b-3c"),
    # over the goal skills trained 600 iterations (the shipped ones since then)
    ("hps_10b3c_goal600", "hps10goal600", "MLPS skills, goal skill of 600 iterations", "10b-3c"),
    ("hps_10b3c_goal600_cmp", "hps10goal600cmp",
     "MLPS skills, goal skill of 600 iterations, 10k calls", "10b-3c"),
    # the paper's Ant-mix version of the course: gather-one-coin barriers (COURSE=10b3c_one_coin),
    # over the shipped skills and with the gather skill trained on gather-one-coin
    ("hps_10b3c_one_coin_learned_comparisons", "hps10onecoin",
     "gather-one-coin barriers, MLPS skills", "10b-3c"),
    ("hps_10b3c_one_coin_gather1c", "hps10onecoingather1c",
     "gather-one-coin barriers, MLPS skills, gather-one-coin skill", "10b-3c"),
    ("hps_10b3c_one_coin_gather1c_goal600", "hps10onecoingather1cgoal600",
     "gather-one-coin barriers and skill, goal skills of 600 iterations", "10b-3c"),
    # MLPS+HPS and OPML+HPS there with pi_d fitted by the forward KL (discrete_loss forward_kl)
    ("hps_10b3c_one_coin_forward_kl", "hps10onecoinforwardkl",
     "gather-one-coin barriers and skill, discrete_loss forward_kl", "10b-3c"),
    # the smoothness experiment there: the same runs over the goal skill trained with beta 5
    # (artifacts/point/goal_b5), with either discrete loss
    ("hps_10b3c_one_coin_forward_kl_goal_b5", "hps10onecoinforwardklgoalb5",
     "gather-one-coin barriers and skill, goal skill beta 5, discrete_loss forward_kl", "10b-3c"),
    ("hps_10b3c_one_coin_gather1c_goal_b5", "hps10onecoingather1cgoalb5",
     "gather-one-coin barriers and skill, goal skill beta 5", "10b-3c"),
    # P-DQN of hps_10b3c_one_coin_gather1c continued from 30k to 90k calls
    ("hps_10b3c_one_coin_pdqn_90k", "hps10onecoinpdqn90k",
     "gather-one-coin barriers and skill, P-DQN to 90k calls", "10b-3c"),
    ("hps_15b4c_one_coin_learned_comparisons", "hps15onecoin",
     "gather-one-coin barriers, MLPS skills", "15b-4c"),
    ("hps_15b4c_one_coin_gather1c", "hps15onecoingather1c",
     "gather-one-coin barriers, MLPS skills, gather-one-coin skill", "15b-4c"),
    # and with the box skill trained at 3/4 force (artifacts/point/box_gentle), 30k and 60k calls
    ("hps_15b4c_one_coin_box_gentle", "hps15onecoinboxgentle",
     "gather-one-coin barriers and skill, box at 3/4 force", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_60k", "hps15onecoinboxgentle60k",
     "gather-one-coin barriers and skill, box at 3/4 force, 60k calls", "15b-4c"),
    # the same with calls made so far in the state (15-call training episodes), and with a
    # penalty on calls that pass nothing (30-call training episodes)
    ("hps_15b4c_one_coin_box_gentle_time", "hps15onecoinboxgentletime",
     "box at 3/4 force, calls made in the state", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_time_60k", "hps15onecoinboxgentletime60k",
     "box at 3/4 force, calls made in the state, 60k calls", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_idle5", "hps15onecoinboxgentleidle5",
     "box at 3/4 force, idle-call penalty 5", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_idle5_60k", "hps15onecoinboxgentleidle560k",
     "box at 3/4 force, idle-call penalty 5, 60k calls", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_idle5_90k", "hps15onecoinboxgentleidle590k",
     "box at 3/4 force, idle-call penalty 5, 90k calls", "15b-4c"),
    # trained with box calls of up to 500 steps (the box family's horizon) instead of 300
    ("hps_15b4c_one_coin_box_gentle_idle5_box500", "hps15onecoinboxgentleidle5box500",
     "box at 3/4 force, idle-call penalty 5, box calls of 500 steps", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_idle5_box500_60k", "hps15onecoinboxgentleidle5box50060k",
     "box at 3/4 force, idle-call penalty 5, box calls of 500 steps, 60k calls", "15b-4c"),
    # the box500 runs continued with pi_d fitted by the forward KL (seed 1 from 60k to 70k,
    # seeds 2 and 3 from 30k to 40k) or unchanged (the controls), and trained with it from scratch
    ("hps_15b4c_box500_forward_kl", "hps15box500forwardkl",
     "box500, discrete_loss forward_kl (from a checkpoint, or _fkl from scratch)", "15b-4c"),
    ("hps_15b4c_box500_40k", "hps15box50040k",
     "box500, 40k calls (control of the forward-KL seeds 2 and 3)", "15b-4c"),
    ("hps_15b4c_box500_70k_haswell", "hps15box50070khaswell",
     "box500, 70k calls, Haswell kernels (control of the forward-KL seed 1)", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_idle15", "hps15onecoinboxgentleidle15",
     "box at 3/4 force, idle-call penalty 15", "15b-4c"),
    ("hps_15b4c_one_coin_box_gentle_idle15_60k", "hps15onecoinboxgentleidle1560k",
     "box at 3/4 force, idle-call penalty 15, 60k calls", "15b-4c"),
    # make-coffee (gripper) over the scripted coffee skills, one directory per layout (the family
    # seed); layout 0 is the one the settings were checked on
    ("hps_make_coffee_scripted/layout0", "coffee0", "scripted coffee skills", "make-coffee layout 0"),
    ("hps_make_coffee_scripted/layout1", "coffee1", "scripted coffee skills", "make-coffee layout 1"),
    ("hps_make_coffee_scripted/layout2", "coffee2", "scripted coffee skills", "make-coffee layout 2"),
    # make-coffee over learned coffee skills (docs/experiments/hps_make_coffee_learned.md): the
    # held-out layouts 3 and 4, HPS and the baselines, then HPS over a second skill seed or the
    # learned pull
    ("hps_make_coffee_learned/layout3", "coffeelearned3", "learned skills", "make-coffee layout 3"),
    ("hps_make_coffee_learned/layout4", "coffeelearned4", "learned skills", "make-coffee layout 4"),
    ("hps_make_coffee_learned_button_s1/layout3", "coffeelearnedbutton1_3",
     "learned skills, second button seed", "make-coffee layout 3"),
    ("hps_make_coffee_learned_button_s1/layout4", "coffeelearnedbutton1_4",
     "learned skills, second button seed", "make-coffee layout 4"),
    ("hps_make_coffee_learned_push_s1/layout3", "coffeelearnedpush1_3",
     "learned skills, second push seed", "make-coffee layout 3"),
    ("hps_make_coffee_learned_push_s1/layout4", "coffeelearnedpush1_4",
     "learned skills, second push seed", "make-coffee layout 4"),
    ("hps_make_coffee_learned_pull/layout3", "coffeelearnedpull3", "all five learned", "make-coffee layout 3"),
    ("hps_make_coffee_learned_pull/layout4", "coffeelearnedpull4", "all five learned", "make-coffee layout 4"),
]


def solved_of(eval_csvs):
    """(solved, runs) over the final policies of these runs (hps_eval, 20 episodes: success 1)."""
    return (sum(float(key_values(p.replace("_eval.csv", "_eval20.txt"))["success_rate"]) >= 1.0
                for p in eval_csvs), len(eval_csvs))


def final_policies_solving(results, pairs):
    """solved_of the runs of each (dir, method)."""
    return solved_of([p for d, method in pairs for p in runs_of(os.path.join(results, d)).get(method, [])])


def fisher_one_sided(a_solved, a_runs, b_solved, b_runs):
    """P(A solves >= a_solved | both groups' total), A and B exchangeable (Fisher's exact test)."""
    total, solved = a_runs + b_runs, a_solved + b_solved
    denom = math.comb(total, a_runs)
    return sum(math.comb(solved, k) * math.comb(total - solved, a_runs - k)
               for k in range(a_solved, min(solved, a_runs) + 1)) / denom


def mlps_vs_opml(results):
    """MLPS+HPS vs OPML+HPS on the paper's 10b-3c, over both discrete losses (docs/experiments/hps_10b3c.md)."""
    g1c, fkl = "hps_10b3c_one_coin_gather1c", "hps_10b3c_one_coin_forward_kl"
    m = final_policies_solving(results, [(g1c, "epsgreedy_h20_g90"), (fkl, "epsgreedy_h20_g90_fkl")])
    o = final_policies_solving(results, [(g1c, "opml_epsgreedy_h20_g90"),
                                         (fkl, "opml_epsgreedy_h20_g90_fkl")])
    if m[1] and o[1]:
        report("hps10onecoin.mlps_vs_opml.final_policies_solving", "MLPS %d of %d, OPML %d of %d" % (m + o))
        report("hps10onecoin.mlps_vs_opml.fisher_one_sided_p", "%.3f" % fisher_one_sided(*m, *o))


def smoothness_hps(results, figures):
    """docs/experiments/smoothness.md on the paper's 10b-3c: final policies solving it over the goal skills with beta 0
    (goal_opml), 1 (goal) and 5 (goal_b5), with either discrete loss, and Fisher's one-sided test
    of beta 1 and 5 together against beta 0."""
    for loss, base, b5, suffix in (("reverse_kl", "hps_10b3c_one_coin_gather1c",
                                    "hps_10b3c_one_coin_gather1c_goal_b5", ""),
                                   ("forward_kl", "hps_10b3c_one_coin_forward_kl",
                                    "hps_10b3c_one_coin_forward_kl_goal_b5", "_fkl")):
        method = "epsgreedy_h20_g90" + suffix
        base_runs = runs_of(os.path.join(results, base))
        files = {0: base_runs.get("opml_" + method, []), 1: base_runs.get(method, []),
                 5: runs_of(os.path.join(results, b5)).get(method, [])}
        if not files[5]:
            continue
        beta = {b: solved_of(f) for b, f in files.items()}
        subprocess.run([sys.executable, os.path.join(HERE, "hps_plot.py"),
                        *["beta %d=%s" % (b, ",".join(f)) for b, f in files.items()],
                        "--metric", "success_rate",
                        "--out", os.path.join(figures, "smoothness_hps10onecoin_%s.png" % loss),
                        "--title", "paper's 10b-3c, goal skills by smoothness weight beta, %s" % loss],
                       check=True, stdout=subprocess.DEVNULL)
        report("smoothness.hps10onecoin.%s.final_policies_solving" % loss,
               ", ".join("beta %d %d of %d" % (b, *v) for b, v in beta.items()))
        smooth = (beta[1][0] + beta[5][0], beta[1][1] + beta[5][1])
        report("smoothness.hps10onecoin.%s.beta_1_and_5_vs_0_fisher_one_sided_p" % loss,
               "%.3f" % fisher_one_sided(*smooth, *beta[0]))


def pdqn_vs_hps(results, figures):
    """P-DQN continued to 90k calls beside HPS's 30k-call runs on the paper's 10b-3c (the same
    task, skills, episodes and gamma; docs/experiments/hps_10b3c.md): how many calls each needs to solve it."""
    hps = runs_of(os.path.join(results, "hps_10b3c_one_coin_gather1c")).get("epsgreedy_h20_g90", [])
    pdqn = runs_of(os.path.join(results, "hps_10b3c_one_coin_pdqn_90k")).get("pdqn_h20_g90", [])
    if not (hps and pdqn):
        return
    hps_first, pdqn_first = [first_solved(p) for p in hps], [first_solved(p) for p in pdqn]
    # a run that never solved it counts as infinitely slow in the median
    median = lambda v: float(np.median([x if x is not None else math.inf for x in v]))
    report("hps10onecoin.pdqn_vs_hps.median_first_solved", "HPS %g (%d seeds), P-DQN %g (%d seeds)"
           % (median(hps_first), len(hps), median(pdqn_first), len(pdqn)))
    report("hps10onecoin.pdqn_vs_hps.pdqn_seeds_solved_by_90k", "%d of %d" % (
        sum(x is not None for x in pdqn_first), len(pdqn)))
    out = os.path.join(figures, "hps_10b3c_one_coin_pdqn_vs_hps_success.png")
    subprocess.run([sys.executable, os.path.join(HERE, "hps_plot.py"), "HPS=" + ",".join(hps),
                    "P-DQN=" + ",".join(pdqn), "--metric", "success_rate", "--out", out, "--title",
                    "point course 10b-3c (gather-one-coin), HPS 30k and P-DQN 90k calls"],
                   check=True, stdout=subprocess.DEVNULL)


def dtw_cv(results):
    """DTW vs pointwise Euclidean distance (docs/experiments/dtw_vs_euclidean.md): from the pairs of
    docs/experiments/dtw_vs_euclidean.sh (<skill>_s<seed>.csv), per skill, pair kind (same task, neighbour tasks) and
    distance the coefficient of variation std / mean over the pairs of each seed, reported as the
    mean (min-max) over the seeds (dtw_cv's own CV lines, as summary.txt averages them)."""
    for name in ("dtw_cv", "dtw_cv_stepscale"):
        d = os.path.join(results, name)
        by_skill = {}
        for f in sorted(glob.glob(os.path.join(d, "*_s*.csv"))):
            m = re.match(r"(.+)_s(\d+)\.csv$", os.path.basename(f))
            by_skill.setdefault(m.group(1), []).append(f)
        for skill, files in by_skill.items():
            pairs = [rows(f) for f in files]
            for kind in ("same", "neighbour"):
                for dist in ("dtw", "euclidean"):
                    cvs = []
                    for r in pairs:
                        v = np.array([float(x[dist]) for x in r if x["pair"] == kind])
                        if len(v) > 1:
                            cvs.append(v.std() / v.mean())
                    if cvs:
                        report("%s.%s.%s_%s_cv" % (name, skill, kind, dist), "%.2f (%.2f-%.2f, %d seeds)"
                               % (np.mean(cvs), min(cvs), max(cvs), len(cvs)))


def smoothness_10k(results):
    """The smoothness experiment's earlier runs of the paper's HPS on our two-coin 10b-3c at 10k calls
    (docs/experiments/smoothness.sh two_coin; docs/experiments/smoothness.md): barriers of each seed's final
    policy per beta, and each goal skill's mlps_eval (meta-test success, z-sweep coverage)."""
    for name in ("smoothness", "smoothness_stepscale", "smoothness_goal600"):
        d = os.path.join(results, name)
        if not os.path.isdir(d):
            continue
        for f in sorted(glob.glob(os.path.join(d, "goal_b*_eval.txt"))):
            beta = re.match(r"goal_b(\d+)_eval\.txt$", os.path.basename(f)).group(1)
            report("%s.beta%s.meta_test_20" % (name, beta), "%.3f" % success_rate_of(f))
            cov = re.search(r"coverage ([0-9.]+)", open(f).read())
            if cov:
                report("%s.beta%s.sweep_coverage_20" % (name, beta), cov.group(1))
        for method, files in runs_of(d).items():
            beta = method[len("hps_b"):]
            report("%s.beta%s.hps_eval20_mean_barriers_per_seed" % (name, beta),
                   ",".join("%g" % float(key_values(p.replace("_eval.csv", "_eval20.txt"))["mean_barriers"])
                            for p in files))


def smoothness_loss(results):
    """The smoothness loss of each skill measured after training (docs/experiments/smoothness.sh loss;
    mlps_eval --smoothness over 50 meta-test tasks): normalized (both distances over their mean) and
    the raw loss at the skill's kappa, with the meta-test success of the same tasks."""
    for f in sorted(glob.glob(os.path.join(results, "smoothness_loss", "*.txt"))):
        name = os.path.basename(f)[:-len(".txt")]
        text = open(f).read()
        m = re.search(r"normalized loss ([0-9.]+), loss ([0-9.]+) \(kappa ([0-9.e+-]+)\)", text)
        if not m:
            continue
        report("smoothness_loss.%s.normalized" % name, m.group(1))
        report("smoothness_loss.%s.raw_at_kappa_%s" % (name, m.group(3)), m.group(2))
        report("smoothness_loss.%s.meta_test_50" % name, "%.2f" % success_rate_of(f))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--results", default="docs/results")
    ap.add_argument("--figures", default="docs/figures")
    a = ap.parse_args()
    os.makedirs(a.figures, exist_ok=True)
    for name, prefix, skills, course in COMPARISONS:
        comparisons(a.results, a.figures, name, prefix, skills, course)
    meta_test(a.results, a.figures)
    embedding(a.results, a.figures)
    embedding_mlps_vs_opml(a.results)
    skills_eval(a.results)
    gather_tasks(a.results)
    gather_one_coin_900(a.results)
    box_action_scale(a.results)
    mlps_vs_opml(a.results)
    smoothness_hps(a.results, a.figures)
    pdqn_vs_hps(a.results, a.figures)
    dtw_cv(a.results)
    smoothness_10k(a.results)
    smoothness_loss(a.results)
    heldout(a.results, report)
    goal_smooth(a.results, report, os.path.join(a.figures, "hps_goal_smooth_success.png"))
    print("figures in %s" % a.figures)


if __name__ == "__main__":
    main()
