#!/usr/bin/env bash
# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (the `asan` preset, a
# Debug build in build-asan/): configures, builds, runs every test, and prints a summary with
# the wall times. Every sanitizer report of every process (tests, the instructflow binary the
# CLI tests start) is written to build-asan/sanitizer-reports/, so a report from a subprocess
# whose test still passed is not lost; any report fails the run.
#
#   scripts/asan.sh                 # configure, build, run all (jobs: nproc)
#   JOBS=1 scripts/asan.sh -R CliGoals   # extra arguments go to ctest
#
# Third-party leaks are suppressed in scripts/lsan.supp (each with its reason).
# halt_on_error: the first error aborts the process (UBSan too: -fno-sanitize-recover). The
# sandbox worker (instructflow-worker) is built without sanitizers: it limits its own address
# space, which ASan's shadow memory cannot live with (src/program/CMakeLists.txt). The Python
# extension is not built either; python.pytest is reported as skipped (tests/python).
# Exit code: 0 when every test passed and no report was written, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-$(nproc)}
reports=$PWD/build-asan/sanitizer-reports
log=$PWD/build-asan/asan-suite.log

start=$(date +%s)
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
built=$(date +%s)

rm -rf "$reports"
mkdir -p "$reports"
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=0:strict_string_checks=1:log_path=$reports/asan${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:log_path=$reports/ubsan${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
set +e
ctest --preset asan -j "$jobs" "$@" 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
set -e
tested=$(date +%s)

shopt -s nullglob
found=()
for f in "$reports"/*; do
  if grep -qE "ERROR: |runtime error:" "$f"; then found+=("$f"); fi
done
echo
echo "== ASan/UBSan suite summary"
echo "build: $((built - start)) s wall (jobs $jobs), tests: $((tested - built)) s wall"
grep -E "tests passed|tests failed" "$log" | tail -1 || true
grep -E "^\s+[0-9]+ - .*\((Failed|Subprocess aborted|Timeout|SEGFAULT|Exception)" "$log" || true
grep -E "Skipped|Not Run" "$log" | sed 's/^/skipped: /' || true
if ((${#found[@]})); then
  echo "sanitizer reports: ${#found[@]} (in $reports):"
  for f in "${found[@]}"; do
    echo "  $(basename "$f"): $(grep -m1 -E "ERROR: |runtime error:|SUMMARY:" "$f" || head -1 "$f")"
  done
  status=1
else
  echo "sanitizer reports: none"
fi
exit $((status == 0 ? 0 : 1))
