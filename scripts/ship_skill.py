#!/usr/bin/python3
"""Ship a trained skill: copy a run's artifact under artifacts/<robot>/<name>/, evaluate it on
held-out tasks with mlps_eval, and record that evaluation and the run's training wall time in
its provenance (skill.yaml `provenance.metrics`: heldout_tasks, heldout_seed, heldout_success,
heldout_success_at_end, heldout_return, wall_seconds). The weights are copied unchanged, so
their digest still holds. The run's metrics.csv (and z_collected.csv, demonstrations.txt) go to
--results, where the docs' curves read them.

    scripts/ship_skill.py RUN_DIR artifacts/gripper/button [--which skill] [--tasks 100]
        [--seed 2] [--results docs/results/skills/gripper_button] [--mlps-eval PATH] [--force]
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys

EVAL_LINE = re.compile(r"meta-test: (\d+) tasks, success rate ([0-9.]+) \(at the last step "
                       r"([0-9.]+)\), mean return (\S+)")


def wall_seconds(metrics_csv, up_to_iteration):
    """Sum of the `seconds` column over the iterations up to the artifact's."""
    total = 0.0
    with open(metrics_csv) as f:
        for row in csv.DictReader(f):
            if int(row["iteration"]) <= up_to_iteration:
                total += float(row["seconds"])
    return total


def evaluate(mlps_eval, artifact, tasks, seed):
    out = subprocess.run([mlps_eval, "--artifact", artifact, "--tasks", str(tasks), "--seed",
                          str(seed)], check=True, capture_output=True, text=True).stdout
    m = EVAL_LINE.search(out)
    if not m:
        sys.exit("ship_skill: no meta-test line in mlps_eval's output:\n" + out[-2000:])
    return {"heldout_tasks": int(m.group(1)), "heldout_seed": seed,
            "heldout_success": float(m.group(2)), "heldout_success_at_end": float(m.group(3)),
            "heldout_return": float(m.group(4))}


def set_metrics(skill_yaml, values):
    """Sets keys of provenance.metrics in place (text edit: the file's other lines unchanged)."""
    with open(skill_yaml) as f:
        lines = f.read().split("\n")
    try:
        prov = lines.index("provenance:")
        start = lines.index("  metrics:", prov) + 1
    except ValueError:
        sys.exit("ship_skill: %s has no provenance.metrics" % skill_yaml)
    end = start
    while end < len(lines) and lines[end].startswith("    "):
        end += 1
    metrics = dict(l.strip().split(": ", 1) for l in lines[start:end])
    metrics.update({k: repr(v) if isinstance(v, float) else str(v) for k, v in values.items()})
    lines[start:end] = ["    %s: %s" % kv for kv in sorted(metrics.items())]
    with open(skill_yaml, "w") as f:
        f.write("\n".join(lines))
    return metrics


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("run")
    p.add_argument("dest")
    p.add_argument("--which", default="skill", choices=["skill", "skill_best"])
    p.add_argument("--tasks", type=int, default=100)
    p.add_argument("--seed", type=int, default=2)
    p.add_argument("--results")
    p.add_argument("--mlps-eval", default="devel/lib/mlps_skills/mlps_eval")
    p.add_argument("--force", action="store_true", help="replace an existing dest")
    a = p.parse_args()
    src = os.path.join(a.run, a.which)
    if not os.path.exists(os.path.join(src, "skill.yaml")):
        sys.exit("ship_skill: no artifact at %s" % src)
    if os.path.exists(a.dest):
        if not a.force:
            sys.exit("ship_skill: %s exists (--force replaces it)" % a.dest)
        shutil.rmtree(a.dest)
    shutil.copytree(src, a.dest)
    skill_yaml = os.path.join(a.dest, "skill.yaml")
    with open(skill_yaml) as f:
        text = f.read()
    it = re.search(r"^    iteration: ([0-9.e+]+)$", text, re.M)
    values = evaluate(a.mlps_eval, a.dest, a.tasks, a.seed)
    metrics_csv = os.path.join(a.run, "metrics.csv")
    # Artifacts of runs older than the trainer's own wall_seconds get it from the run's CSV.
    if "    wall_seconds:" not in text and it and os.path.exists(metrics_csv):
        values["wall_seconds"] = wall_seconds(metrics_csv, int(float(it.group(1))))
    metrics = set_metrics(skill_yaml, values)
    evaluate(a.mlps_eval, a.dest, 1, a.seed)  # the edited file still loads (digest, keys)
    if a.results:
        os.makedirs(a.results, exist_ok=True)
        for name in ("metrics.csv", "z_collected.csv", "demonstrations.txt",
                     "config_effective.yaml"):
            if os.path.exists(os.path.join(a.run, name)):
                shutil.copy(os.path.join(a.run, name), a.results)
    print("shipped %s -> %s: %s" % (src, a.dest, ", ".join(
        "%s %s" % (k, metrics[k]) for k in sorted(metrics) if k.startswith(("heldout", "wall")))))


if __name__ == "__main__":
    main()
