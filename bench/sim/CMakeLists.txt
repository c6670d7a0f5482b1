ifl_add_bench(NAME bench_ik
  SRCS ik_bench.cc
  DEPS ifl::sim)
ifl_add_bench(NAME bench_twin SRCS twin_bench.cc DEPS ifl::sim)
