#!/usr/bin/env bash
# Format check of `make test`: clang-format --dry-run --Werror (the committed .clang-format) over
# every *.cpp and *.h of src/ and bench/. Prints one line with the count of unformatted files
# (LIST=1 names them; `make format` formats them) and fails when there is any.
# Usage: scripts/lib/check_format.sh [JUNIT_FILE]   (a one-case JUnit XML file for test_summary.py)
set -uo pipefail
cd "$(dirname "$0")/../.."
junit=${1:-}
mapfile -t files < <(find src bench -name '*.cpp' -o -name '*.h' | sort)
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
line="format: ${#bad[@]} of ${#files[@]} C++ files not formatted (clang-format --dry-run --Werror; make format)"
[ "${LIST:-0}" = 1 ] && printf '  %s\n' "${bad[@]}"
echo "$line"
if [ -n "$junit" ]; then
  mkdir -p "$(dirname "$junit")"
  failure=""
  [ ${#bad[@]} -gt 0 ] && failure="<failure message=\"$line\"/>"
  printf '<?xml version="1.0"?>\n<testsuite name="habits" tests="1" failures="%d"><testcase classname="habits" name="clang_format">%s</testcase></testsuite>\n' \
    "$([ ${#bad[@]} -gt 0 ] && echo 1 || echo 0)" "$failure" > "$junit"
fi
[ ${#bad[@]} -eq 0 ]
