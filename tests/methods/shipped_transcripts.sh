#!/usr/bin/env bash
# Replays every shipped transcript (data/transcripts/*.jsonl, recorded from a model) through the
# live twin with `instructflow demo` and checks that the episode ends as it did when recorded
# (data/transcripts/expected-outcomes.tsv): same status, same number of feedback rounds.
set -euo pipefail
bin="$1"
expected=data/transcripts/expected-outcomes.tsv
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail=0
checked=0
for t in data/transcripts/*.jsonl; do
  name=$(basename "$t" .jsonl)
  task=${name%-seed*}
  seed=${name##*-seed}
  line=$(grep -P "^${name}\t" "$expected" || true)
  if [[ -z "$line" ]]; then
    echo "FAIL $name: no expected outcome in $expected"; fail=1; continue
  fi
  want_status=$(cut -f2 <<<"$line")
  want_rounds=$(cut -f3 <<<"$line")
  if ! "$bin" demo --task "$task" --seed "$seed" --out "$out" > "$out/$name.log" 2>&1; then
    echo "FAIL $name: demo exited non-zero"; tail -20 "$out/$name.log"; fail=1; continue
  fi
  result=$(grep "^== Result:" "$out/$name.log" || true)
  if [[ "$result" != "== Result: ${want_status} "*"after ${want_rounds} feedback rounds"* ]]; then
    echo "FAIL $name: expected ${want_status} after ${want_rounds} rounds, got: ${result:-no result line}"
    tail -20 "$out/$name.log"; fail=1; continue
  fi
  echo "ok   $name: $result"
  checked=$((checked + 1))
done
if [[ $checked -eq 0 && $fail -eq 0 ]]; then echo "FAIL: no transcripts found"; exit 1; fi
exit $fail
