#!/usr/bin/env python3
"""Stamp (or check) the weights digest of skill and HPS artifacts.

Every artifact records the SHA-256 of its weights file, checked on load
(mlps_skills/artifacts/digest.h):

  skill.yaml  format_version: 2,     weights: {file: weights.bin, sha256: <hex>, tensors: ...}
  hps.yaml    format: mlps_hps/2,    weights: {file: weights.pt, sha256: <hex>}

Artifacts saved before the digest existed (skill.yaml format_version 1, hps.yaml mlps_hps/1)
no longer load; this script turns them into the current version by adding the digest of the
weights file as it is now, changing nothing else in the yaml (a line edit, not a re-emit).
Only stamp weights you trust: the digest then vouches for them.

  scripts/stamp_digest.py artifacts/                 # every artifact below, recursively
  scripts/stamp_digest.py --check artifacts/         # exit 1 if any is unstamped or mismatched
  scripts/stamp_digest.py --restamp DIR              # replace a recorded digest that differs

An already stamped artifact whose digest matches is left alone; one whose digest differs is
an error unless --restamp (the weights were replaced on purpose). Folders of interrupted saves
(*.tmp-*, *.old-*) are skipped.
"""
import argparse
import hashlib
import os
import re
import sys

SKILL_YAML, HPS_YAML = "skill.yaml", "hps.yaml"


def sha256_of(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def write_atomic(path, text):
    tmp = path + ".stamp-tmp"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class StampError(Exception):
    pass


def stamp_skill(d, check, restamp):
    path = os.path.join(d, SKILL_YAML)
    lines = open(path).read().split("\n")
    ver = [i for i, l in enumerate(lines) if re.match(r"^format_version:\s*\S", l)]
    if len(ver) != 1:
        raise StampError(f"{path}: no single top-level format_version line")
    version = lines[ver[0]].split(":", 1)[1].strip()
    w = [i for i, l in enumerate(lines) if re.match(r"^weights:\s*$", l)]
    if len(w) != 1:
        raise StampError(f"{path}: no single block-style top-level 'weights:' line")
    # The weights block: indented lines after 'weights:'.
    end = w[0] + 1
    while end < len(lines) and (lines[end].startswith(" ") or not lines[end].strip()):
        end += 1
    block = range(w[0] + 1, end)
    file_line = [i for i in block if re.match(r"^  file:\s*\S", lines[i])]
    sha_line = [i for i in block if re.match(r"^  sha256:", lines[i])]
    if len(file_line) != 1:
        raise StampError(f"{path}: no 'weights.file' line")
    wfile = lines[file_line[0]].split(":", 1)[1].strip()
    actual = sha256_of(os.path.join(d, wfile))
    if version == "2":
        if len(sha_line) != 1:
            raise StampError(f"{path}: format_version 2 without a weights.sha256 line")
        recorded = lines[sha_line[0]].split(":", 1)[1].strip()
        if recorded == actual:
            return "ok"
        if check or not restamp:
            raise StampError(f"{path}: records sha256 {recorded} but {wfile} has {actual}"
                             " (--restamp to replace it)")
        lines[sha_line[0]] = f"  sha256: {actual}"
        write_atomic(path, "\n".join(lines))
        return "restamped"
    if version != "1":
        raise StampError(f"{path}: format_version {version} is unknown (stamps 1, checks 2)")
    if sha_line:
        raise StampError(f"{path}: format_version 1 already has a weights.sha256 line")
    if check:
        raise StampError(f"{path}: format_version 1, not stamped")
    lines[ver[0]] = "format_version: 2"
    lines.insert(file_line[0] + 1, f"  sha256: {actual}")
    write_atomic(path, "\n".join(lines))
    return "stamped"


def stamp_hps(d, check, restamp):
    path = os.path.join(d, HPS_YAML)
    lines = open(path).read().split("\n")
    fmt = [i for i, l in enumerate(lines) if re.match(r"^format:\s*\S", l)]
    if len(fmt) != 1:
        raise StampError(f"{path}: no single top-level format line")
    version = lines[fmt[0]].split(":", 1)[1].strip()
    w = [i for i, l in enumerate(lines) if re.match(r"^weights:", l)]
    actual = sha256_of(os.path.join(d, "weights.pt"))
    entry = f"weights: {{file: weights.pt, sha256: {actual}}}"
    if version == "mlps_hps/2":
        m = re.match(r"^weights:\s*\{file:\s*weights\.pt,\s*sha256:\s*([0-9a-f]+)\}\s*$",
                     lines[w[0]]) if len(w) == 1 else None
        if not m:
            raise StampError(f"{path}: mlps_hps/2 without a 'weights: {{file: weights.pt, "
                             "sha256: ...}' line")
        if m.group(1) == actual:
            return "ok"
        if check or not restamp:
            raise StampError(f"{path}: records sha256 {m.group(1)} but weights.pt has {actual}"
                             " (--restamp to replace it)")
        lines[w[0]] = entry
        write_atomic(path, "\n".join(lines))
        return "restamped"
    if version != "mlps_hps/1":
        raise StampError(f"{path}: format {version} is unknown (stamps mlps_hps/1, checks /2)")
    if w:
        raise StampError(f"{path}: mlps_hps/1 already has a weights line")
    if check:
        raise StampError(f"{path}: format mlps_hps/1, not stamped")
    lines[fmt[0]] = "format: mlps_hps/2"
    # After the agent config, before provenance (where hps_train writes it), else at the end.
    prov = [i for i, l in enumerate(lines) if re.match(r"^provenance:", l)]
    at = prov[0] if prov else len(lines) - (1 if lines and lines[-1] == "" else 0)
    lines.insert(at, entry)
    write_atomic(path, "\n".join(lines))
    return "stamped"


def artifact_dirs(root):
    if os.path.isfile(os.path.join(root, SKILL_YAML)) or os.path.isfile(
            os.path.join(root, HPS_YAML)):
        yield root
        return
    for cur, dirs, files in os.walk(root):
        dirs[:] = sorted(x for x in dirs if ".tmp-" not in x and ".old-" not in x)
        if SKILL_YAML in files or HPS_YAML in files:
            yield cur
            dirs[:] = []


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="+", help="artifact directories or folders holding them")
    ap.add_argument("--check", action="store_true", help="only check; change nothing")
    ap.add_argument("--restamp", action="store_true", help="replace a digest that differs")
    a = ap.parse_args()
    if a.check and a.restamp:
        ap.error("--check and --restamp exclude each other")
    failed = found = 0
    for root in a.paths:
        if not os.path.isdir(root):
            print(f"stamp_digest: '{root}' is not a directory", file=sys.stderr)
            failed += 1
            continue
        for d in artifact_dirs(root):
            found += 1
            try:
                if os.path.isfile(os.path.join(d, SKILL_YAML)):
                    what = stamp_skill(d, a.check, a.restamp)
                else:
                    what = stamp_hps(d, a.check, a.restamp)
                print(f"{what:9} {d}")
            except (StampError, OSError) as e:
                print(f"stamp_digest: {e}", file=sys.stderr)
                failed += 1
    if not found and not failed:
        print("stamp_digest: no artifact (skill.yaml or hps.yaml) found", file=sys.stderr)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
