#!/usr/bin/env bash
# Reproduces the PLY reader measurement of docs/ycb.md: a generated YCB google_16k-like mesh
# (16,002 vertices, 32,000 triangles, binary and ASCII) loaded by sim::ReadPly and by assimp,
# their errors on broken files, compile time and size. Needs a configured build (for
# libifl_core.a) and libassimp-dev (not a project dependency: apt-get install libassimp-dev).
#   bench/sim/ply_vs_assimp/run.sh [BUILD_DIR]     (default build)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
if [[ ! -f /usr/include/assimp/Importer.hpp ]]; then
  echo "run.sh: libassimp-dev is not installed (apt-get install libassimp-dev)" >&2
  exit 2
fi
core="$build/src/core/libifl_core.a"
[[ -f $core ]] || { echo "run.sh: $core missing (build ifl_core first)" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
flags=(-std=c++23 -O2 -g -I"$root/src" -I/usr/include/eigen3)

python3 "$here/gen_ply.py" mesh16k.ply binary >/dev/null
python3 "$here/gen_ply.py" mesh16k_ascii.ply ascii >/dev/null
printf 'ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n' >truncated_ascii.ply
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 9\n' >bad_index.ply
head -c 400000 mesh16k.ply >truncated_binary.ply

echo "== compile (CPU seconds, one TU each)"
(sed -n '1,15p' "$root/src/sim/ply_mesh.cc"; sed -n '/^Vec3 VolumeCentroid/,$p' "$root/src/sim/ply_mesh.cc") >ply_rest.cc
for src in "$root/src/sim/ply_mesh.cc" ply_rest.cc "$here/assimp_mesh.cc"; do
  /usr/bin/time -f "  $(basename "$src"): %U s user, %e s wall" g++ "${flags[@]}" -ffunction-sections -c "$src" -o "$(basename "$src").o"
done
g++ "${flags[@]}" -c "$here/compare_main.cc" -o compare_main.o
g++ compare_main.o ply_mesh.cc.o assimp_mesh.cc.o "$core" -lassimp -lfmt -o compare

echo "== load"
./compare --time mesh16k.ply mesh16k_ascii.ply
echo "== broken files"
./compare --errors truncated_ascii.ply bad_index.ply truncated_binary.ply

echo "== size (stripped executables that load one mesh; shared libraries they add)"
printf '#include <cstdio>\n#include "sim/ply_mesh.h"\nint main(int, char** a) { auto m = ifl::sim::ReadPly(a[1]); std::printf("%%zu\\n", m ? m->vertices.size() : 0); }\n' >own.cc
printf '#include <cstdio>\n#include "sim/ply_mesh.h"\nnamespace ifl::sim { Result<TriangleMesh> ReadMeshAssimp(const std::filesystem::path&, bool); }\nint main(int, char** a) { auto m = ifl::sim::ReadMeshAssimp(a[1], false); std::printf("%%zu\\n", m ? m->vertices.size() : 0); }\n' >as.cc
g++ "${flags[@]}" own.cc ply_mesh.cc.o "$core" -lfmt -Wl,--gc-sections -s -o own
g++ "${flags[@]}" as.cc assimp_mesh.cc.o "$core" -lassimp -lfmt -Wl,--gc-sections -s -o as
echo "  own reader: $(stat -c %s own) bytes; assimp reader: $(stat -c %s as) bytes"
size ply_mesh.cc.o assimp_mesh.cc.o | sed 's/^/  /'
for lib in libassimp.so.5 libdraco.so.7 libminizip.so.1; do
  path="$(ldd as | awk -v l="$lib" '$1 == l {print $3}')"
  [[ -n $path ]] && echo "  $lib: $(stat -L -c %s "$path") bytes"
done
