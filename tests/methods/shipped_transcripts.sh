#!/usr/bin/env bash
# Replays every shipped transcript (data/transcripts/*.jsonl of InstructFlow, and
# data/transcripts/methods/<method>--<task>-seed<N>.jsonl of the other methods; all recorded
# from a model) through the live twin with `instructflow demo` and checks that the episode ends
# as it did when recorded (data/transcripts/expected-outcomes.tsv): same status, same number of
# feedback rounds. The method comes from the options file beside each transcript. The HTML
# report `demo` writes beside each record is checked too: one section per round, the graph
# SVG for the methods with a planner, pictures for the tabletop tasks, and the verdict.
set -euo pipefail
bin="$1"
expected=data/transcripts/expected-outcomes.tsv
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail=0
checked=0
for t in data/transcripts/*.jsonl data/transcripts/methods/*.jsonl; do
  [[ -e "$t" ]] || continue
  name=${t#data/transcripts/}
  name=${name%.jsonl}
  task=$(basename "$name")
  task=${task#*--}
  task=${task%-seed*}
  seed=${name##*-seed}
  line=$(grep -P "^${name}\t" "$expected" || true)
  if [[ -z "$line" ]]; then
    echo "FAIL $name: no expected outcome in $expected"; fail=1; continue
  fi
  want_status=$(cut -f2 <<<"$line")
  want_rounds=$(cut -f3 <<<"$line")
  log="$out/${name//\//_}.log"
  if ! "$bin" demo --task "$task" --seed "$seed" --transcript "$t" --out "$out" > "$log" 2>&1; then
    echo "FAIL $name: demo exited non-zero"; tail -20 "$log"; fail=1; continue
  fi
  result=$(grep "^== Result:" "$log" || true)
  if [[ "$result" != "== Result: ${want_status} "*"after ${want_rounds} feedback round"[s:]* ]]; then
    echo "FAIL $name: expected ${want_status} after ${want_rounds} rounds, got: ${result:-no result line}"
    tail -20 "$log"; fail=1; continue
  fi
  report=$(sed -n 's/^Episode report: \(.*\) (open it in a browser)$/\1/p' "$log")
  if [[ -z "$report" || ! -s "$report" ]]; then
    echo "FAIL $name: demo printed no episode report"; tail -5 "$log"; fail=1; continue
  fi
  sections=$(grep -o '<section class="round"' "$report" | wc -l)
  if [[ $sections -ne $((want_rounds + 1)) ]]; then
    echo "FAIL $name: the report $report has $sections round sections, want $((want_rounds + 1))"
    fail=1; continue
  fi
  verdict=failure
  [[ "$want_status" == SUCCESS ]] && verdict=success
  if ! grep -q "<section id=\"verdict\" class=\"verdict $verdict\">" "$report"; then
    echo "FAIL $name: the report $report has no $verdict verdict"; fail=1; continue
  fi
  if grep -q '"method": "instructflow' "$t.options.json" && ! grep -q '<div class="graph">' "$report"; then
    echo "FAIL $name: the report $report has no instruction graph SVG"; fail=1; continue
  fi
  if ! grep -q 'src="data:image/png;base64,' "$report"; then
    echo "FAIL $name: the report $report has no pictures of the scene (or canvas)"; fail=1; continue
  fi
  echo "ok   $name: $result; report: $sections round sections"
  checked=$((checked + 1))
done
if [[ $checked -eq 0 && $fail -eq 0 ]]; then echo "FAIL: no transcripts found"; exit 1; fi
exit $fail
