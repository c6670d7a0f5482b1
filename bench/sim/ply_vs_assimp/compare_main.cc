// One-off measurement behind docs/ycb.md "PLY reader": sim::ReadPly (hand-written) against
// assimp's PLY importer on the same files — agreement, median load time, and what each does
// with broken files. Built and run by run.sh (needs libassimp-dev, which the project does not
// depend on); not part of the CMake build.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "sim/ply_mesh.h"

namespace ifl::sim {
Result<TriangleMesh> ReadMeshAssimp(const std::filesystem::path& path, bool join);
}  // namespace ifl::sim

using namespace ifl::sim;

namespace {

template <typename F>
double MedianMs(F f, int n) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

std::string Outcome(const ifl::Result<TriangleMesh>& m) {
  return m ? fmt::format("ok, {} vertices, {} triangles", m->vertices.size(), m->triangles.size())
           : m.error().ToString();
}

}  // namespace

// compare_main --time FILE...   |   compare_main --errors FILE...
int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const bool timing = std::string(argv[1]) == "--time";
  for (int k = 2; k < argc; ++k) {
    const std::filesystem::path p = argv[k];
    const auto own = ReadPly(p);
    const auto as = ReadMeshAssimp(p, false);
    fmt::print("{}\n  own:    {}\n  assimp: {}\n", p.filename().string(), Outcome(own),
               Outcome(as));
    if (!timing || !own || !as) continue;
    fmt::print("  centroid difference {:.1e} m\n",
               (VolumeCentroid(*own) - VolumeCentroid(*as)).norm());
    const int n = 31;
    const double t_own = MedianMs([&] { (void)ReadPly(p); }, n);
    const double t_as = MedianMs([&] { (void)ReadMeshAssimp(p, false); }, n);
    const double t_join = MedianMs([&] { (void)ReadMeshAssimp(p, true); }, n);
    fmt::print(
        "  median of {} loads: own {:.1f} ms, assimp {:.1f} ms (own/assimp = {:.1f}), "
        "assimp + JoinIdenticalVertices {:.1f} ms\n",
        n, t_own, t_as, t_own / t_as, t_join);
  }
  return 0;
}
