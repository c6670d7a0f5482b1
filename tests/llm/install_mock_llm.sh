#!/usr/bin/env bash
# Installs the third-party mock server @dwmkerr/mock-llm (pinned) into DEST/node_modules with
# npm, for tests/llm/mock_llm_test.cc. Idempotent. Without npm it prints why and exits 0:
# the test then skips with the same message.
#
#   tests/llm/install_mock_llm.sh build/npm
set -euo pipefail
dest=${1:?usage: install_mock_llm.sh DEST}
version=0.1.29
main="$dest/node_modules/@dwmkerr/mock-llm/dist/main.js"
if ! command -v npm >/dev/null 2>&1; then
  echo "install_mock_llm: npm not found; the mock-llm test will be skipped"
  exit 0
fi
if [[ -f "$main" ]] && grep -q "\"version\": \"$version\"" "$dest/node_modules/@dwmkerr/mock-llm/package.json"; then
  echo "install_mock_llm: @dwmkerr/mock-llm@$version already in $dest"
  exit 0
fi
mkdir -p "$dest"
npm install --prefix "$dest" --no-audit --no-fund --no-save --loglevel=error \
  "@dwmkerr/mock-llm@$version"
test -f "$main"
echo "install_mock_llm: installed @dwmkerr/mock-llm@$version into $dest"
