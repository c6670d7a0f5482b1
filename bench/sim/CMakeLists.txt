ifl_add_bench(NAME bench_ik
  SRCS ik_bench.cc
  DEPS ifl::sim)
