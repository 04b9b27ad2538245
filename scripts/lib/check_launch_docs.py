#!/usr/bin/env python3
"""Launch-doc check of `make test`: every settable <arg> of the packages' src/*/launch/*.launch and
of the rostest files src/*/test/*.test (one with default=, or a required one with neither default= nor value=) must carry a doc= so that
`roslaunch --ros-args FILE` lists it. The <arg value=...> constants and the <arg>s passed to an
<include> are not settable and are left out. Prints one line with the count of args without a
doc (each one named above it) and fails when there is any; an unparsable launch file fails too.
--junit FILE writes the result as a one-case JUnit XML file (counted by test_summary.py).
Python 3 standard library only.
Usage: check_launch_docs.py [--root DIR] [--junit FILE]"""
import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape


def settable_args(root):
    """The <arg> elements of a launch tree that a user can set (not under <include>)."""
    out = []

    def walk(elem):
        for child in elem:
            if child.tag == "include":
                continue
            if child.tag == "arg" and "value" not in child.attrib:
                out.append(child)
            walk(child)

    walk(root)
    return out


def main():
    here = pathlib.Path(__file__).resolve().parent
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=str(here.parent.parent))
    ap.add_argument("--junit")
    args = ap.parse_args()
    root = pathlib.Path(args.root)
    files = sorted(root.glob("src/*/launch/*.launch")) + sorted(root.glob("src/*/test/*.test"))
    total, missing, broken = 0, [], []
    for f in files:
        rel = f.relative_to(root)
        try:
            tree = ET.parse(f)
        except ET.ParseError as e:
            broken.append(f"{rel}: not parsable ({e})")
            continue
        for arg in settable_args(tree.getroot()):
            total += 1
            if not arg.get("doc", "").strip():
                missing.append(f"{rel}: arg '{arg.get('name')}' has no doc=")
    for msg in broken + missing:
        print(f"  {msg}")
    ok = not missing and not broken and total > 0
    line = (f"launch docs: {len(missing)} of {total} settable launch args without doc= "
            f"({len(files)} files in src/*/launch/ and src/*/test/)")
    if broken:
        line += f", {len(broken)} not parsable"
    print(line)
    if args.junit:
        failure = "" if ok else f'<failure message="{escape(line, {chr(34): "&quot;"})}"/>'
        pathlib.Path(args.junit).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(args.junit).write_text(
            '<?xml version="1.0"?>\n<testsuite name="habits" tests="1" failures="'
            f'{0 if ok else 1}"><testcase classname="habits" name="launch_docs">{failure}'
            "</testcase></testsuite>\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
