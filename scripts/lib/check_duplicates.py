#!/usr/bin/env python3
"""Copy-paste check of `make test`: finds runs of >= MIN_LINES identical lines (whitespace
normalised; blank, brace-only and #include lines left out) between or within the C++ files of
src/ and bench/, prints one line with their count and fails when it exceeds the committed
baseline (scripts/lib/duplicates_baseline.txt), so new copy-paste fails while the old is visible.
--list prints every run; --junit FILE writes the result as a one-case JUnit XML file (counted by
test_summary.py). Python 3 standard library only.
Usage: check_duplicates.py [--root DIR] [--list] [--junit FILE]"""
import argparse
import pathlib
import re
import sys
from xml.sax.saxutils import escape

MIN_LINES = 8
SKIP = re.compile(r"^([{}()\[\];,]*|#include\b.*)$")


def code_lines(path):
    """(line number, normalised text) of the lines that count."""
    out = []
    for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        text = " ".join(line.split())
        if not SKIP.match(text):
            out.append((n, text))
    return out


def duplicate_runs(files):
    """Maximal runs of kept lines that lie in a window of MIN_LINES seen more than once."""
    lines = {f: code_lines(f) for f in files}
    windows = {}
    for f, kept in lines.items():
        for i in range(len(kept) - MIN_LINES + 1):
            key = "\n".join(t for _, t in kept[i:i + MIN_LINES])
            windows.setdefault(key, []).append((f, i))
    marked = {f: [False] * len(kept) for f, kept in lines.items()}
    for places in windows.values():
        if len(places) < 2:
            continue
        for f, i in places:
            for j in range(i, i + MIN_LINES):
                marked[f][j] = True
    runs = []
    for f, flags in marked.items():
        i = 0
        while i < len(flags):
            if not flags[i]:
                i += 1
                continue
            j = i
            while j + 1 < len(flags) and flags[j + 1]:
                j += 1
            runs.append((f, lines[f][i][0], lines[f][j][0], j - i + 1))
            i = j + 1
    return runs


def main():
    here = pathlib.Path(__file__).resolve().parent
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=str(here.parent.parent))
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--junit")
    args = ap.parse_args()
    root = pathlib.Path(args.root)
    files = sorted(p for d in ("src", "bench") for p in (root / d).rglob("*")
                   if p.suffix in (".cpp", ".h") and p.is_file())
    runs = duplicate_runs(files)
    baseline = int((here / "duplicates_baseline.txt").read_text().split()[0])
    if args.list:
        for f, a, b, n in sorted(runs):
            print(f"{f.relative_to(root)}:{a}-{b} ({n} lines)")
    ok = len(runs) <= baseline
    line = (f"duplicates: {len(runs)} runs of >= {MIN_LINES} identical lines in {len(files)} "
            f"C++ files (baseline {baseline}; --list shows them)")
    print(line + ("" if ok else " FAILED: new copy-paste"))
    if args.junit:
        failure = "" if ok else f'<failure message="{escape(line)}"/>'
        pathlib.Path(args.junit).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(args.junit).write_text(
            '<?xml version="1.0"?>\n<testsuite name="habits" tests="1" failures="'
            f'{0 if ok else 1}"><testcase classname="habits" name="duplicates">{failure}'
            "</testcase></testsuite>\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
