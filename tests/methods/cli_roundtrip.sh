#!/bin/bash
# `run` with a fixture-serving command provider and --llm-record, then `demo --transcript`
# replaying that transcript: both must reach the goal with the same final trace line.
# The replies are hand-written fixtures (tests/data/fixtures), not model output.
set -euo pipefail
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fixture=tests/data/fixtures/collision_repair.fixture.jsonl
"$bin" run --task unstack --seed 7 --scene tests/data/fixtures/covered_unstack.scene.json \
  --budget 40 --no-cache \
  --llm "command:python3 tests/data/fixtures/serve_fixture.py $fixture $work/state" \
  --llm-record "$work/t.jsonl" --out "$work/runs" > "$work/run.txt"
grep -q "== Result: SUCCESS" "$work/run.txt"
grep -q '"success": true' "$work/runs/instructflow-unstack-seed7.json"
test "$(wc -l < "$work/t.jsonl")" -eq 5
# The scene comes from the options file beside the transcript.
"$bin" demo --task unstack --seed 7 --transcript "$work/t.jsonl" --out "$work/demo" > "$work/demo.txt"
diff <(grep "== Result" "$work/run.txt") <(grep "== Result" "$work/demo.txt")
# No shipped transcript: a clear error, exit code 2.
set +e
"$bin" demo --task unstack --seed 123456 > /dev/null 2> "$work/err.txt"
code=$?
set -e
test "$code" -eq 2
grep -q "no shipped transcript for task unstack seed 123456" "$work/err.txt"
echo "cli round trip ok"
