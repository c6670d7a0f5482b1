# The fake grounder/simulator pair is shared with tests/ccsp (compiled in here, so the
# benchmark builds with IFL_BUILD_TESTS=OFF as in the release preset).
ifl_add_bench(NAME bench_ccsp
  SRCS ccsp_throughput_bench.cc ${PROJECT_SOURCE_DIR}/tests/ccsp/fake_world.cc
  DEPS ifl::ccsp)
target_include_directories(bench_ccsp PRIVATE ${PROJECT_SOURCE_DIR}/tests/ccsp)
