#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (docs/fuzzing.md): configures and builds the `fuzz`
# preset (clang-19, build-fuzz/) if needed, then runs each target for N seconds on a temporary
# copy of its committed corpus fuzz/corpus/<target>/ (the repository is never modified).
# Exits 1 when a target crashes, leaks, trips a sanitizer, hangs or runs out of memory, and
# prints the reproducer's path.
#
#   scripts/fuzz.sh [--seconds N] [--jobs J] [--keep] [TARGET...]
#
#   --seconds N  run each target N seconds (default 60)
#   --jobs J     run up to J targets at once (default 1), each at `nice -n 19`
#   --keep       keep the working directory (grown corpora, logs) also when all targets pass
#   TARGET       graph_reply constraint action_list scene_json task_file transcript
#                exchange_response worker_protocol (default: all)
# Environment: IFL_FUZZ_WORK=DIR (working directory, default a new one under $TMPDIR),
# IFL_FUZZ_ARGS="..." (extra libFuzzer flags), IFL_JOBS (build parallelism, default 2).
set -euo pipefail
cd "$(dirname "$0")/.."

all=(graph_reply constraint action_list scene_json task_file transcript exchange_response
     worker_protocol)
seconds=60
jobs=1
keep=0
targets=()
usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --seconds) seconds="${2:?--seconds needs a value}"; shift 2 ;;
    --seconds=*) seconds="${1#*=}"; shift ;;
    --jobs) jobs="${2:?--jobs needs a value}"; shift 2 ;;
    --jobs=*) jobs="${1#*=}"; shift ;;
    --keep) keep=1; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "fuzz.sh: error: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: error: --seconds must be a positive integer, not '$seconds'" >&2; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: error: --jobs must be a positive integer, not '$jobs'" >&2; exit 2; }
[[ ${#targets[@]} -gt 0 ]] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: error: unknown target '$t' (known: ${all[*]})" >&2; exit 2; }
done

if ! command -v clang++-19 >/dev/null; then
  echo "fuzz.sh: error: clang++-19 not found; install it with IFL_FUZZ=1 scripts/setup.sh" >&2
  exit 2
fi
if [[ ! -f build-fuzz/build.ninja ]]; then
  cmake --preset fuzz >/dev/null
fi
nice -n 10 cmake --build build-fuzz -j"${IFL_JOBS:-2}" --target "${targets[@]}"

work="${IFL_FUZZ_WORK:-$(mktemp -d "${TMPDIR:-/tmp}/ifl-fuzz.XXXXXX")}"
mkdir -p "$work"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

# One target: a copy of its corpus, the run, its log; the run's status is the exit code.
run_one() {
  local t="$1" dir="$work/$1"
  rm -rf "$dir"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp fuzz/corpus/"$t"/* "$dir/corpus/"
  local dict=()
  [[ -f fuzz/dict/$t.dict ]] && dict=(-dict="fuzz/dict/$t.dict")
  # -timeout: one input running longer is a hang; -rss_limit_mb: a memory blow-up is a finding.
  # shellcheck disable=SC2086
  TMPDIR="$dir" nice -n 19 build-fuzz/fuzz/"$t" "$dir/corpus" "${dict[@]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" ${IFL_FUZZ_ARGS:-} \
    >"$dir/log" 2>&1
}

summary() {  # the final numbers of a target's run, from its log
  local t="$1" log="$work/$1/log" last
  last="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  stat() { grep -Eo "stat::$1: *[0-9]+" "$log" | grep -Eo '[0-9]+$' || echo '?'; }
  field() { grep -Eo "$1: [0-9]+" <<<"$last" | grep -Eo '[0-9]+' || echo '?'; }
  printf '%-18s %10s runs %8s exec/s  cov %6s  ft %6s  corpus %s\n' "$t" \
    "$(stat number_of_executed_units)" "$(stat average_exec_per_sec)" "$(field cov)" \
    "$(field ft)" "$(field corp)"
}

declare -A pids=()
failed=()
finish() {  # waits for target $1 and reports it
  local t="$1"
  if wait "${pids[$t]}"; then
    summary "$t"
  else
    failed+=("$t")
    echo "FAIL $t (log: $work/$t/log)"
    grep -E 'ERROR: |SUMMARY: |runtime error:|what\(\):' "$work/$t/log" | head -5 | sed 's/^/  /'
    for a in "$work/$t"/artifacts/*; do
      [[ -e "$a" ]] && echo "  reproducer: $a (rerun: build-fuzz/fuzz/$t $a)"
    done
  fi
  unset "pids[$t]"
}

echo "fuzzing ${targets[*]} for ${seconds} s each (${jobs} at a time) in $work"
running=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids[$t]=$!
  running+=("$t")
  if [[ ${#running[@]} -ge $jobs ]]; then
    finish "${running[0]}"
    running=("${running[@]:1}")
  fi
done
for t in "${running[@]}"; do finish "$t"; done

if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz.sh: ${#failed[@]} target(s) failed: ${failed[*]}; working directory kept: $work" >&2
  exit 1
fi
if [[ $keep -eq 0 && -z "${IFL_FUZZ_WORK:-}" ]]; then
  rm -rf "$work"
else
  echo "working directory: $work"
fi
