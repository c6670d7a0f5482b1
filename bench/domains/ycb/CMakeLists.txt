ifl_add_bench(NAME bench_ycb SRCS ycb_bench.cc DEPS ifl::domains)
