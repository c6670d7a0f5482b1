# The fake grounder/simulator pair is the tests' (ifl_fake_world, tests/support), built also
# with IFL_BUILD_TESTS=OFF as in the release preset. The real families read their programs
# from tests/data/programs and start instructflow-worker processes.
ifl_add_bench(NAME bench_ccsp
  SRCS ccsp_throughput_bench.cc
  DEPS ifl::ccsp ifl::program ifl::domains ifl::sim ifl_fake_world)
target_compile_definitions(bench_ccsp PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_ccsp instructflow-worker)
# YCB grasp draws and pick + place samples through CCSP (see docs/ycb.md).
ifl_add_bench(NAME bench_ccsp_ycb
  SRCS ycb_ccsp_bench.cc
  DEPS ifl::ccsp ifl::program ifl::domains ifl::sim ifl_fake_world ifl_ycb_standins)
target_compile_definitions(bench_ccsp_ycb PRIVATE IFL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bench_ccsp_ycb instructflow-worker)
