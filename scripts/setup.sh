#!/usr/bin/env bash
# Installs every dependency from Debian's packages, then configures and builds (preset `dev`,
# into build/). Idempotent and non-interactive: packages already present are not reinstalled.
#
#   scripts/setup.sh            # install what is missing, configure, build
#   IFL_WERROR=ON scripts/setup.sh   # as CI does: warnings are errors
#   IFL_FUZZ=1 scripts/setup.sh      # also clang-19 and libFuzzer for scripts/fuzz.sh
#                                    # (docs/fuzzing.md; the fuzz build itself is not run)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev nlohmann-json3-dev libfmt-dev libspdlog-dev libcli11-dev
  libmujoco-dev libqhull-dev libosmesa6-dev liblodepng-dev libgraphviz-dev libcairo2-dev chromium
  python3 python3-dev python3-numpy pybind11-dev libseccomp-dev
  python3-pytest python3-setuptools python3-wheel python3-pip
  libcurl4-openssl-dev libssl-dev libsqlite3-dev libcpp-httplib-dev libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  slurm-wlm munge
)
# The fuzz preset's compiler and its sanitizer and libFuzzer runtimes (docs/fuzzing.md), only
# on request: about 500 MB installed. (libclang-rt-19-dev holds -fsanitize=fuzzer's runtime;
# it is only recommended by clang-19, and libfuzzer-19-dev's standalone libFuzzer.a is unused.)
if [[ "${IFL_FUZZ:-0}" == 1 ]]; then
  packages+=(clang-19 libclang-rt-19-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages present"
fi

cmake --preset dev -DIFL_WERROR="${IFL_WERROR:-OFF}"
cmake --build --preset dev -j "$(nproc)"
echo "setup: built into build/ (try: build/instructflow --help)"
