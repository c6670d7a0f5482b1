#!/usr/bin/env bash
# Lists that are written by hand must stay true:
# - every shipped transcript (data/transcripts/*.jsonl and data/transcripts/methods/*.jsonl) is
#   in the table of data/transcripts/README.md and in expected-outcomes.tsv, and every
#   transcript the table names is shipped;
# - every repository path a document names (docs/NAME.md, and src/ tests/ data/ scripts/
#   bench/ prompts/ files) exists. Paths under ../shared are outside the repository; paths
#   with placeholders (T-seedN, a/.cc pairs) are not file names.
set -euo pipefail
readme=data/transcripts/README.md
expected=data/transcripts/expected-outcomes.tsv
fail=0
shipped=0
for t in data/transcripts/*.jsonl data/transcripts/methods/*.jsonl; do
  [[ -e "$t" ]] || continue
  name=${t#data/transcripts/}
  shipped=$((shipped + 1))
  if ! grep -qF "| \`${name}\` |" "$readme"; then
    echo "FAIL $name is shipped but not listed in $readme"; fail=1
  fi
  if ! grep -qP "^\Q${name%.jsonl}\E\t" "$expected"; then
    echo "FAIL $name is shipped but has no line in $expected"; fail=1
  fi
done
if [[ $shipped -eq 0 ]]; then echo "FAIL: no shipped transcripts found"; exit 1; fi
while read -r listed; do
  if [[ ! -e "data/transcripts/$listed" ]]; then
    echo "FAIL $readme lists $listed, which is not shipped"; fail=1
  fi
done < <(grep -oP '^\| `\K[^`]+\.jsonl(?=` \|)' "$readme")

docs=(README.md docs/*.md data/transcripts/README.md prompts/README.md)
referenced=0
while IFS=: read -r doc path; do
  referenced=$((referenced + 1))
  if [[ ! -e "$path" ]]; then echo "FAIL $doc names $path, which does not exist"; fail=1; fi
done < <(grep -oP '(?<![\w./-])(docs/[\w.-]+\.md|(src|tests|data|scripts|bench|prompts)/[\w./-]+\.(md|sh|py|cc|h|json|jsonl|tsv|txt))(?![\w/])' \
           "${docs[@]}" | grep -v -e 'seedN' -e '\.h/\.cc' -e '/\.\.\.' || true)
if [[ $referenced -eq 0 ]]; then echo "FAIL: no document names a repository path"; exit 1; fi
[[ $fail -eq 0 ]] && echo "ok: $shipped shipped transcripts listed, $referenced document paths exist"
exit $fail
