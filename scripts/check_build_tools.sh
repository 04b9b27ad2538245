#!/usr/bin/env bash
# `make check-build-tools`: builds the workspace with each catkin build tool, in a temporary
# workspace of its own (a copy of src/, config/, artifacts/ and bench/), installs it, and runs the
# install-space demo there (src/mlps_bringup/test/install_demo.sh: make demo's solve from the
# install space alone, the copied sources, build/devel dirs and this checkout hidden):
#   catkin_make           catkin_make install
#   catkin_make_isolated  catkin_make_isolated --install        (prefix install_isolated/)
#   catkin_build          catkin config --install && catkin build   (Debian catkin-tools)
#   colcon                colcon build                          (Debian python3-colcon-ros)
# Each build is -j1 (JOBS=N to change), Release, tests off, through ccache when it is there (with
# CCACHE_BASEDIR the temporary workspace, so objects compiled in another workspace are reused).
# TESTS=1 builds with tests on and, for catkin build and colcon, then runs every gtest (the
# ROS-free cores' and the ROS layers' unit tests, no roscore) through the tool's own test command,
# and its result summary decides pass / fail:
#   catkin_build  catkin build --no-deps PKG --catkin-make-args run_tests_PKG_gtest   (each PKG
#                 with gtests), then catkin_test_results build
#   colcon        colcon test --ctest-args -R _gtest_, then colcon test-result --verbose
# TESTS=all runs every test instead (`catkin build --catkin-make-args run_tests`, `colcon test`:
# the rostests too). catkin_make and catkin_make_isolated ignore TESTS (`make test` runs
# catkin_make's tests).
# Not part of `make test`: each tool builds the whole workspace again, more than an hour on
# the loaded 2-core machine even with ccache (docs/install.md), the demo ~15 s, the gtests ~3 min.
# Prints one line per tool and closes with `build tools: N passed, M failed`; exits non-zero when
# any failed. KEEP=1 keeps the workspaces; WORKDIR=DIR builds in DIR/TOOL instead of a fresh
# temporary folder (the same paths again let ccache reuse the objects of an earlier run).
# Usage: [TESTS=1|all] [WORKDIR=DIR] scripts/check_build_tools.sh [TOOL...]   (default: all four)
set -uo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
export PATH=/usr/bin:/bin:$PATH OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
export OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-Haswell}
jobs=${JOBS:-1}
tools=("$@")
[ ${#tools[@]} -gt 0 ] || tools=(catkin_make catkin_make_isolated catkin_build colcon)
case "${TESTS:-}" in
  "" | 0) tests="" testing=OFF ;;
  1 | all) tests=$TESTS testing=ON ;;
  *) echo "check_build_tools: TESTS='$TESTS' (allowed: 1 for the gtests, all for every test)" >&2
     exit 2 ;;
esac
if [ -n "${WORKDIR:-}" ]; then
  tmp=$WORKDIR && mkdir -p "$tmp"
else
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/mlps_build_tools.XXXXXX")
  [ -n "${KEEP:-}" ] || trap 'rm -rf "$tmp"' EXIT
fi
cmake_args=(-DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=$testing)
if command -v ccache > /dev/null; then
  cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

build() {  # build TOOL: builds and installs the workspace in the current directory
  case "$1" in
    catkin_make) catkin_make -j"$jobs" "${cmake_args[@]}" install ;;
    catkin_make_isolated) catkin_make_isolated -j"$jobs" --install --cmake-args "${cmake_args[@]}" ;;
    catkin_build) catkin init && catkin config --install --cmake-args "${cmake_args[@]}" &&
                  catkin build -j"$jobs" -p1 --no-status ;;
    colcon) colcon build --executor sequential --event-handlers console_direct- \
              --cmake-args "${cmake_args[@]}" ;;
    *) echo "check_build_tools: unknown tool '$1' (allowed: catkin_make, catkin_make_isolated," \
            "catkin_build, colcon)" >&2; return 2 ;;
  esac
}

run_tests() {  # run_tests TOOL: the tests through the tool's own command, then its result summary
  case "$1" in
    catkin_build)
      if [ "$tests" = all ]; then
        catkin build -j"$jobs" -p1 --no-status --catkin-make-args run_tests || return
      else
        for pkg in $(grep -l catkin_add_gtest src/*/CMakeLists.txt | cut -d/ -f2); do
          catkin build -j"$jobs" -p1 --no-status --no-deps "$pkg" \
            --catkin-make-args "run_tests_${pkg}_gtest" || return
        done
      fi
      catkin_test_results build ;;
    colcon)
      local only=()
      [ "$tests" = all ] || only=(--ctest-args -R _gtest_)
      colcon test --executor sequential --event-handlers console_direct- "${only[@]}" || return
      colcon test-result --verbose ;;
    *) echo "(TESTS covers catkin_build and colcon)" ;;
  esac
}

# tests_summary LOG BUILD_DIR: the tool's summary line ("N tests, E errors, F failures, S
# skipped"; catkin_test_results counts each gtest case twice, colcon test-result adds one per
# ctest test) and the gtest cases in BUILD_DIR's gtest-*.xml; fails when the line is missing,
# nothing ran, or any test errored or failed.
tests_summary() {
  local line files cases
  line=$(grep -E '^Summary: [0-9]+ tests' "$1" | tail -n 1) || return 1
  files=$(find "$2" -name 'gtest-*.xml' -path '*test_results*' | sort -u)
  cases=$(xargs -r grep -ho '<testsuites tests="[0-9]*"' <<< "$files" | grep -o '[0-9]*' |
          awk '{n += $1} END {print n + 0}')
  echo "${line#Summary: } ($cases gtest cases in $(grep -c . <<< "$files") gtest binaries)"
  awk '{exit !($2 > 0 && $4 == 0 && $6 == 0)}' <<< "${line//,/}"
}

passed=0 failed=0
for tool in "${tools[@]}"; do
  ws=$tmp/$tool
  mkdir -p "$ws/src"
  # The packages, without the src/CMakeLists.txt link an earlier catkin_make left.
  cp -a "$here"/src/mlps_* "$ws/src/" && cp -a "$here/config" "$here/artifacts" "$here/bench" "$ws/"
  prefix=$ws/install
  [ "$tool" = catkin_make_isolated ] && prefix=$ws/install_isolated
  start=$(date +%s)
  (cd "$ws" && renice -n 5 "$BASHPID" > /dev/null && export CCACHE_BASEDIR=$ws && build "$tool") \
    > "$tmp/$tool.build.log" 2>&1
  rc=$?
  secs=$(($(date +%s) - start))
  if [ $rc -ne 0 ]; then
    tail -n 30 "$tmp/$tool.build.log"
    echo "check_build_tools: $tool: FAILED to build (${secs} s; log: $tmp/$tool.build.log)"
    failed=$((failed + 1))
    continue
  fi
  hide=()
  for d in "$ws/src" "$ws/config" "$ws/artifacts" "$ws/bench" "$ws"/build* "$ws"/devel* "$ws/log" \
           "$here/src" "$here/config" "$here/artifacts" "$here/devel" "$here/build"; do
    [ -d "$d" ] && hide+=(--hide "$d")
  done
  ok=1
  if demo=$(bash "$here/src/mlps_bringup/test/install_demo.sh" --install "$prefix" "${hide[@]}" 2>&1); then
    result="built and installed in ${secs} s; $(tail -n 1 <<< "$demo")"
  else
    echo "$demo" | tail -n 25
    result="built in ${secs} s, but the install-space demo FAILED"
    ok=0
  fi
  if [ -n "$tests" ] && { [ "$tool" = catkin_build ] || [ "$tool" = colcon ]; }; then
    start=$(date +%s)
    (cd "$ws" && renice -n 5 "$BASHPID" > /dev/null && run_tests "$tool") > "$tmp/$tool.test.log" 2>&1
    rc=$?
    summary=$(tests_summary "$tmp/$tool.test.log" "$ws/build")
    src=$?
    result+="; tests (TESTS=$tests) in $(($(date +%s) - start)) s: ${summary:-no summary}"
    if [ $rc -ne 0 ] || [ $src -ne 0 ]; then
      tail -n 40 "$tmp/$tool.test.log"
      result+=" FAILED (log: $tmp/$tool.test.log)"
      ok=0
    fi
  fi
  if [ $ok -eq 1 ]; then
    echo "check_build_tools: $tool: ok, $result"
    passed=$((passed + 1))
  else
    echo "check_build_tools: $tool: $result"
    failed=$((failed + 1))
  fi
  [ -n "${KEEP:-}" ] || rm -rf "$ws"
done
echo "build tools: $passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
