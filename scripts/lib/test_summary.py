#!/usr/bin/env python3
"""Adds up every JUnit XML file under a results folder (gtest and rostest alike) and prints the
closing line `N passed, M failed`. Exits 1 when anything failed or no test ran."""
import pathlib
import sys
import xml.etree.ElementTree as ET


def main() -> int:
    root = pathlib.Path(sys.argv[1])
    log = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else None
    passed, failed, skipped = 0, 0, 0
    failures = []
    for f in sorted(root.rglob("*.xml")):
        try:
            tree = ET.parse(f)
        except ET.ParseError as e:
            failed += 1
            failures.append(f"{f.name}: unreadable result ({e})")
            continue
        cases = list(tree.getroot().iter("testcase"))
        if not cases:
            # A suite with no cases but an error count is a crashed or missing test binary.
            errs = int(tree.getroot().get("errors", 0)) + int(tree.getroot().get("failures", 0))
            if errs:
                failed += errs
                failures.append(f"{f.name}: test did not run")
            continue
        # rostest writes a wrapper case per .test file (rostest-*.xml) beside the real cases
        # (rosunit-*.xml): the wrapper counts only when it fails (e.g. the test node crashed).
        wrapper = f.name.startswith("rostest-")
        for c in cases:
            name = f"{c.get('classname')}.{c.get('name')}"
            if c.find("failure") is not None or c.find("error") is not None:
                failed += 1
                failures.append(name)
            elif wrapper:
                continue
            elif c.find("skipped") is not None or c.get("status") == "notrun":
                skipped += 1
            else:
                passed += 1
    for name in failures:
        print(f"FAILED: {name}")
    if failures and log is not None and log.exists():
        print(f"(details in {log})")
    line = f"{passed} passed, {failed} failed"
    if skipped:
        line += f", {skipped} skipped"
    print(line)
    return 0 if failed == 0 and passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
